// Reading and editing dump files (docs/crosscheck.md) in tests: the raws a stage wrote, and a
// flipped bit the crosscheck must find at its stage, word and lane.
#pragma once

#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "fixed/hex_dump.hpp"
#include "kernels/kernel_common.hpp"

namespace testsupport {

// The raws of a dump of `lanes` lanes of format `f`.
inline std::vector<std::int64_t> read_dump(const std::string& path, int lanes, const hls4pc::fx::Format& f) {
    return hls4pc::kernels::unpack(hls4pc::fx::read_hex_dump(path, lanes, f.width), f);
}

// The lines of a text file.
inline std::vector<std::string> lines_of(const std::string& path) {
    std::vector<std::string> v;
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
}

// Flips bit `bit` of word `word` of a dump (MSB-first hex, spec section 2) in place.
inline void flip_bit(const std::string& path, std::size_t word, int bit) {
    auto lines = lines_of(path);
    REQUIRE(word < lines.size());
    std::string& w = lines[word];
    const std::size_t digit = w.size() - 1 - (std::size_t)bit / 4;
    REQUIRE(digit < w.size());
    const std::string hex = "0123456789abcdef";
    w[digit] = hex[(std::size_t)((int)hex.find(w[digit]) ^ (1 << (bit % 4)))];
    std::ofstream out(path, std::ios::trunc);
    for (const auto& l : lines) out << l << "\n";
}

}  // namespace testsupport
