// The testbench code of docs/crosscheck.md ("Step 3"), exactly as the page shows it: the
// ```cpp block holding read_dump is cut out of the page here, compiled with g++ and the
// vendored ap_types (../shared/vendor, checked against its SHA256SUMS first) as an HLS C
// simulation compiles it, and run on dumps whose zero-padded words start with "0b" and "0d"
// — which the ap_types' string constructor takes for base prefixes unless "0x" comes first
// (spec section 10). Every word must come out with its bits, at widths up to and over 64
// bits, and write_dump's output must read back through the simulator's own reader. Skipped
// with a message when ../shared/vendor, g++ or sha256sum is absent.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fixed/hex_dump.hpp"
#include "support/dump_edit.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"
#include "support/vendor.hpp"

namespace fs = std::filesystem;
using testsupport::shell;
using testsupport::slurp;
using testsupport::lines_of;

namespace {

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The ```cpp blocks of a Markdown page that contain `needle`.
std::vector<std::string> cpp_blocks_with(const std::string& page, const std::string& needle) {
    std::vector<std::string> blocks;
    const std::string open = "```cpp\n", close = "\n```";
    for (std::size_t at = page.find(open); at != std::string::npos; at = page.find(open, at)) {
        const std::size_t begin = at + open.size(), end = page.find(close, begin);
        REQUIRE(end != std::string::npos);
        const std::string block = page.substr(begin, end - begin + 1);
        if (block.find(needle) != std::string::npos) blocks.push_back(block);
        at = end + close.size();
    }
    return blocks;
}

// The C-simulation model of hls::stream that ../shared/vendor/README.md describes (Xilinx's
// hls_stream.h is not open source): what the snippet needs of it.
const char* kHlsStream = R"cpp(#pragma once
#include <cstddef>
#include <deque>
#include <iostream>
namespace hls {
template <typename T>
class stream {
public:
    void write(const T& v) { q_.push_back(v); }
    T read() {
        if (q_.empty()) {
            std::cerr << "WARNING: read() on an empty hls::stream\n";
            return T();
        }
        T v = q_.front();
        q_.pop_front();
        return v;
    }
    bool empty() const { return q_.empty(); }
    std::size_t size() const { return q_.size(); }
private:
    std::deque<T> q_;
};
}  // namespace hls
)cpp";

// Reads w<W>.hex with the page's read_dump, prints each word's bits nibble by nibble through
// range() (not through the string code under test) to w<W>.bits, and writes the words back
// with the page's write_dump to w<W>.out.
const char* kHarness = R"cpp(#include "dump_snippet.hpp"
#include <fstream>
#include <string>
template <int W>
void check(const std::string& dir) {
    const std::string base = dir + "/w" + std::to_string(W);
    hls::stream<ap_uint<W>> in, copy;
    read_dump<W>(base + ".hex", in);
    std::ofstream bits(base + ".bits");
    int words = 0;
    while (!in.empty()) {
        const ap_uint<W> w = in.read();
        for (int lo = ((W + 3) / 4 - 1) * 4; lo >= 0; lo -= 4) {
            const int hi = lo + 3 < W ? lo + 3 : W - 1;
            bits << "0123456789abcdef"[w.range(hi, lo).to_uint()];
        }
        bits << "\n";
        copy.write(w);
        ++words;
    }
    write_dump<W>(copy, base + ".out", words);
}
int main(int argc, char** argv) {
    if (argc != 2) return 2;
    check<8>(argv[1]);
    check<24>(argv[1]);
    check<72>(argv[1]);
    check<256>(argv[1]);
    return 0;
}
)cpp";

struct WidthCase {
    int bits;                            // ap_uint<bits>: lanes of 8 bits
    std::vector<std::string> words;      // as the dump file holds them
    std::vector<std::string> expected;   // each word's bits, zero-padded lowercase hex
};

std::vector<WidthCase> width_cases() {
    const std::string z57(57, '0'), z58(58, '0');
    return {
        {8, {"0b", "0d", "f", "00", "ff"}, {"0b", "0d", "0f", "00", "ff"}},
        {24, {"0bf9c8", "0d0001", "f", "00", "ffffff"}, {"0bf9c8", "0d0001", "00000f", "000000", "ffffff"}},
        {72,
         {"0b0123456789abcdef", "0d0000000000000001", "f", "00", std::string(18, 'f')},
         {"0b0123456789abcdef", "0d0000000000000001", "00000000000000000f", std::string(18, '0'), std::string(18, 'f')}},
        {256,
         {"0bf9c8" + z57 + "1", "0d0001" + z58, "f", "00", std::string(64, 'f')},
         {"0bf9c8" + z57 + "1", "0d0001" + z58, std::string(63, '0') + "f", std::string(64, '0'), std::string(64, 'f')}},
    };
}

std::vector<std::string> canonical_words(const std::string& path, int bits) {
    const auto s = hls4pc::fx::read_hex_dump(path, bits / 8, 8);
    std::vector<std::string> v;
    for (std::size_t i = 0; i < s.size(); ++i) v.push_back(hls4pc::fx::format_hex_word(s, i));
    return v;
}

}  // namespace

TEST_CASE("docs/crosscheck.md read_dump/write_dump: compiled with the vendored ap_types, zero-padded 0b/0d words read right",
          "[crosscheck][docs]") {
    const fs::path vendor = fs::path(testsupport::shared_dir()) / "vendor";
    if (!fs::exists(vendor / "ap_types" / "include" / "ap_int.h") || !fs::exists(vendor / "SHA256SUMS")) {
        WARN("skipped: " << vendor.string() << "/ap_types or its SHA256SUMS is absent (../shared/vendor; set HLS4PC_SHARED_DIR)");
        return;
    }
    if (shell("g++ --version >/dev/null 2>&1") != 0 || shell("sha256sum --version >/dev/null 2>&1") != 0) {
        WARN("skipped: needs g++ and sha256sum on PATH");
        return;
    }
    testsupport::ScratchDir dir("read-dump-snippet");
    testsupport::verify_vendor("ap_types", dir.path);

    const auto blocks = cpp_blocks_with(slurp(std::string(HLS4PC_SOURCE_DIR) + "/docs/crosscheck.md"), "read_dump(");
    REQUIRE(blocks.size() == 1);
    std::ofstream(dir.file("dump_snippet.hpp")) << blocks[0];
    std::ofstream(dir.file("hls_stream.h")) << kHlsStream;
    std::ofstream(dir.file("harness.cpp")) << kHarness;
    const std::string compile = "g++ -std=c++14 -fno-strict-aliasing -O2 -I" + quoted(vendor / "ap_types" / "include") +
                                " -I" + quoted(dir.path) + " " + quoted(dir.path / "harness.cpp") + " -o " +
                                quoted(dir.path / "harness") + " > " + quoted(dir.path / "compile.log") + " 2>&1";
    {
        const int rc = shell(compile);
        INFO(compile << "\n" << slurp(dir.file("compile.log")));
        REQUIRE(rc == 0);
    }

    const auto cases = width_cases();
    for (const auto& c : cases) {
        std::ofstream out(dir.file("w" + std::to_string(c.bits) + ".hex"));
        for (const auto& w : c.words) out << w << "\n";
    }
    const int rc = shell(quoted(dir.path / "harness") + " " + quoted(dir.path) + " > " + quoted(dir.path / "run.log") + " 2>&1");
    const std::string log = slurp(dir.file("run.log"));
    INFO("harness output:\n" << log);
    REQUIRE(rc == 0);
    CHECK(log.find("seems to have base") == std::string::npos);  // no word was taken for a base prefix
    for (const auto& c : cases) {
        const std::string base = dir.file("w" + std::to_string(c.bits));
        INFO("ap_uint<" << c.bits << ">");
        // The expectation is what the simulator's reader makes of the same file.
        REQUIRE(canonical_words(base + ".hex", c.bits) == c.expected);
        CHECK(lines_of(base + ".bits") == c.expected);
        CHECK(canonical_words(base + ".out", c.bits) == c.expected);
    }
}
