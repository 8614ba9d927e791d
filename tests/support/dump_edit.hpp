// Edits of dump files (docs/crosscheck.md) for the crosscheck tests: a flipped bit must be
// found at its stage, word and lane.
#pragma once

#include <catch2/catch.hpp>

#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

namespace testsupport {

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
