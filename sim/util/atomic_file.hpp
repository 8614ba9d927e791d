// Output files appear whole or not at all: content goes to "<path>.tmp.<pid>" and is renamed
// over `path` only after it was written and flushed without error, so a failed run never
// leaves a half-written dump or report for a script to pick up.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace hls4pc {

// Throws InputError naming `path` when it cannot be created, written or renamed.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

// For an output written after minutes of work: checked first, so that the work is not lost
// on a bad path. Throws InputError "<option> <path>: ..." when `path` is a directory or a
// file cannot be created beside it; leaves nothing behind.
void check_output_file(const std::string& path, const std::string& option);

}  // namespace hls4pc
