// The stream dump format shared with HLS/RTL testbenches (spec section 2): one word a
// line, lowercase hex without 0x, most significant digit first, zero-padded to
// ceil(L*P/4) digits. The reader also takes upper case, a 0x prefix and missing padding;
// anything else is an InputError naming the file and line.
#pragma once

#include <istream>
#include <ostream>
#include <string>

#include "fixed/packed_stream.hpp"

namespace hls4pc::fx {

// Parses a whole dump into words of `lanes` x `lane_bits`. `name` is what errors quote
// (the file path). Blank lines at the very end are ignored; a blank line before a word is
// an error. An empty dump is an error unless `allow_empty`.
PackedStream parse_hex_dump(std::istream& in, const std::string& name, int lanes, int lane_bits,
                            bool allow_empty = false);
PackedStream read_hex_dump(const std::string& path, int lanes, int lane_bits, bool allow_empty = false);

// One word in the canonical spelling (no newline).
std::string format_hex_word(const PackedStream& s, std::size_t word_index);
void write_hex_dump(std::ostream& out, const PackedStream& s);
// Atomic: the file appears only once fully written.
void write_hex_dump(const std::string& path, const PackedStream& s);

}  // namespace hls4pc::fx
