// The VCD reader on hand-written traces: full names through nested scopes, ranges attached
// or apart, aliases, vectors of thousands of bits bit by bit, left extension, x and z,
// the $dump sections, time order; traces bigger than the read buffer (tokens across its
// boundary, one token longer than it); each broken file an InputError naming file:line.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "io/vcd_reader.hpp"
#include "util/error.hpp"

namespace vcd_reader_test {

using hls4pc::io::VcdReader;
using hls4pc::io::VcdValue;

// A fresh directory per instance (pid and a counter: tests may run in parallel processes).
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        static std::atomic<int> counter{0};
        path = std::filesystem::temp_directory_path() /
               ("hls4pc-vcd-reader-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const {
        const std::string p = (path / name).string();
        std::ofstream(p, std::ios::binary) << text;
        return p;
    }
};

struct Event {
    char kind;  // 't' time, 'c' change, 'o' dump_off
    std::uint64_t time;
    int handle;
    std::string value;  // MSB first; for 'o': "1" off, "0" on
    bool operator==(const Event& o) const {
        return kind == o.kind && time == o.time && handle == o.handle && value == o.value;
    }
};

std::ostream& operator<<(std::ostream& os, const Event& e) {
    return os << e.kind << "@" << e.time << " h" << e.handle << " " << e.value;
}

struct Recorder : hls4pc::io::VcdVisitor {
    std::uint64_t now = 0;
    std::vector<Event> events;
    std::vector<VcdValue> values;  // the changes' values, whole
    void time(std::uint64_t t) override {
        now = t;
        events.push_back({'t', t, -1, ""});
    }
    void change(int handle, const VcdValue& v) override {
        events.push_back({'c', now, handle, v.to_string()});
        values.push_back(v);
    }
    void dump_off(bool off) override { events.push_back({'o', now, -1, off ? "1" : "0"}); }
    std::vector<Event> changes() const {
        std::vector<Event> c;
        for (const auto& e : events)
            if (e.kind == 'c') c.push_back(e);
        return c;
    }
};

Event chg(std::uint64_t t, int h, const std::string& v) { return {'c', t, h, v}; }

const char* const kSmallHeader =
    "$date today $end\n"                       // 1
    "$timescale 1ps $end\n"                    // 2
    "$scope module tb $end\n"                  // 3
    "$var wire 1 ! clk $end\n"                 // 4
    "$var wire 8 \" data [7:0] $end\n"         // 5
    "$upscope $end\n"                          // 6
    "$enddefinitions $end\n";                  // 7

// A bit pattern no shift or reversal maps onto itself.
bool pattern(int i) { return (i * 7 + 3) % 5 == 0 || i % 11 == 0; }

}  // namespace vcd_reader_test

using namespace vcd_reader_test;
using Catch::Contains;

TEST_CASE("vcd reader: nested scopes, full names, ranges and find", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("names.vcd",
                                       "$date\n  Mon Jan  1 $end\n$version Verilator 5 $end\n"
                                       "$timescale\n 1\n ps\n$end\n"
                                       "$scope module tb $end\n"
                                       " $var wire 1 ! clk $end\n"
                                       " $scope module dut $end\n"
                                       "  $var wire 8 # out_tdata [7:0] $end\n"
                                       "  $var reg 4 $ nibble[3:0] $end\n"
                                       "  $scope begin blk $end $var integer 32 % count [31:0] $end $upscope $end\n"
                                       "  $var real 64 & gain $end\n"
                                       " $upscope $end\n"
                                       " $var wire 1 ( bus [0] $end\n"
                                       " $var wire 1 ) bus [1] $end\n"
                                       "$upscope $end\n"
                                       "$var wire 1 * top_level $end\n"
                                       "$enddefinitions $end\n");
    VcdReader r(path);
    CHECK(r.path() == path);
    CHECK(r.timescale() == "1ps");
    CHECK(r.version() == "Verilator 5");
    const auto& v = r.vars();
    REQUIRE(v.size() == 8);
    CHECK(v[0].name == "tb.clk");
    CHECK(v[0].range.empty());
    CHECK(v[0].line == 9);
    CHECK(v[1].name == "tb.dut.out_tdata");
    CHECK(v[1].range == "[7:0]");
    CHECK(v[1].width == 8);
    CHECK(v[1].id == "#");
    CHECK(v[1].type == "wire");
    CHECK(v[2].name == "tb.dut.nibble");
    CHECK(v[2].range == "[3:0]");  // attached to the reference
    CHECK(v[2].type == "reg");
    CHECK(v[3].name == "tb.dut.blk.count");
    CHECK(v[3].width == 32);
    CHECK(v[3].line == 13);
    CHECK(v[4].type == "real");
    CHECK(v[7].name == "top_level");

    CHECK(r.find("tb.dut.out_tdata") == 1u);
    CHECK(r.find("tb.dut.out_tdata[7:0]") == 1u);
    CHECK(r.find("tb.dut.nibble[3:0]") == 2u);
    CHECK(r.find("tb.dut.blk.count") == 3u);
    CHECK(r.find("tb.bus[1]") == 6u);  // bit-blasted: the range picks the bit's var
    CHECK(r.find("tb.bus[0]") == 5u);
    CHECK(r.find("tb.bus") == 5u);
    CHECK(r.find("tb.bus [1]") == 6u);
    CHECK(r.find("top_level") == 7u);
    CHECK_FALSE(r.find("tb.out_tdata"));
    CHECK_FALSE(r.find("dut.out_tdata"));
    CHECK_FALSE(r.find("tb.dut"));
}

TEST_CASE("vcd reader: aliases deliver each change to every handle watching the id", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("alias.vcd",
                                       "$scope module top $end $var wire 1 ! clk $end\n"
                                       "$scope module sub $end $var wire 1 ! clk_in $end $var wire 2 \" q $end $upscope $end\n"
                                       "$upscope $end $enddefinitions $end\n"
                                       "#0\n0!\nb10 \"\n#5\n1!\n#10\n0!\n");
    SECTION("both watched") {
        VcdReader r(path);
        const int a = r.watch(*r.find("top.clk"));
        const int b = r.watch(*r.find("top.sub.clk_in"));
        CHECK(a == 0);
        CHECK(b == 1);
        Recorder rec;
        r.read(rec);
        CHECK(rec.changes() == std::vector<Event>{chg(0, 0, "0"), chg(0, 1, "0"), chg(5, 0, "1"), chg(5, 1, "1"),
                                                  chg(10, 0, "0"), chg(10, 1, "0")});
    }
    SECTION("one watched") {
        VcdReader r(path);
        const int q = r.watch(*r.find("top.sub.q"));
        const int b = r.watch(*r.find("top.sub.clk_in"));
        Recorder rec;
        r.read(rec);
        CHECK(rec.changes() == std::vector<Event>{chg(0, b, "0"), chg(0, q, "10"), chg(5, b, "1"), chg(10, b, "0")});
        // read() again streams the body again
        Recorder again;
        r.read(again);
        CHECK(again.events == rec.events);
    }
}

TEST_CASE("vcd reader: 4096- and 5000-bit vectors, bit by bit", "[io][vcd]") {
    std::string v4096, v5000;
    for (int i = 4095; i >= 0; --i) v4096 += pattern(i) ? '1' : '0';
    // 5000 bits, with x and z among them (the 8-digit fast path meets groups it must not take)
    for (int i = 4999; i >= 0; --i) v5000 += i % 97 == 5 ? 'x' : i % 89 == 1 ? 'Z' : pattern(i) ? '1' : '0';
    TempDir dir;
    const std::string path = dir.write("wide.vcd",
                                       "$scope module t $end $var wire 4096 ! a [4095:0] $end\n"
                                       "$var wire 5000 \" b [4999:0] $end $upscope $end $enddefinitions $end\n"
                                       "#1\nb" + v4096 + " !\nb" + v5000 + " \"\n#2\nb1" + std::string(4094, '0') + "1 !\n");
    VcdReader r(path);
    r.watch(0);
    r.watch(1);
    Recorder rec;
    r.read(rec);
    REQUIRE(rec.values.size() == 3);
    const VcdValue& a = rec.values[0];
    REQUIRE(a.width == 4096);
    CHECK(a.is_known());
    int mismatches = 0;
    for (int i = 0; i < 4096; ++i) mismatches += a.bit(i) != pattern(i) || a.bit_unknown(i);
    CHECK(mismatches == 0);
    CHECK(a.to_string() == v4096);
    const VcdValue& b = rec.values[1];
    REQUIRE(b.width == 5000);
    CHECK_FALSE(b.is_known());
    mismatches = 0;
    for (int i = 0; i < 5000; ++i) {
        const bool x = i % 97 == 5, z = !x && i % 89 == 1;
        mismatches += b.bit_unknown(i) != (x || z) || b.bit_z(i) != z || b.bit(i) != (!x && !z && pattern(i));
    }
    CHECK(mismatches == 0);
    CHECK(b.bits.size() == 79);
    CHECK(b.bits.back() >> (5000 % 64) == 0);  // nothing above the width
    const VcdValue& c = rec.values[2];
    CHECK((c.bit(0) && c.bit(4095) && !c.bit(1) && !c.bit(4094)));
    CHECK(c.low64() == 1);
}

TEST_CASE("vcd reader: short vector values are left-extended with 0, x or z", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("ext.vcd",
                                       "$scope module t $end $var wire 8 ! v [7:0] $end $var wire 70 \" w $end\n"
                                       "$var wire 1 # s $end $upscope $end $enddefinitions $end\n"
                                       "b101 !\nbx1 !\nBz0 !\nb0 !\nb1 !\n1!\nz!\nb11111111 !\n"
                                       "bz \"\nbX0 \"\nb10 \"\nb1 #\nbx #\nb0001 #\nb000000000101 !\n");
    VcdReader r(path);
    r.watch(0);
    r.watch(1);
    r.watch(2);
    Recorder rec;
    r.read(rec);
    CHECK(rec.changes() ==
          std::vector<Event>{chg(0, 0, "00000101"), chg(0, 0, "xxxxxxx1"), chg(0, 0, "zzzzzzz0"), chg(0, 0, "00000000"),
                             chg(0, 0, "00000001"), chg(0, 0, "00000001"), chg(0, 0, "zzzzzzzz"), chg(0, 0, "11111111"),
                             chg(0, 1, std::string(70, 'z')), chg(0, 1, std::string(69, 'x') + "0"),
                             chg(0, 1, std::string(68, '0') + "10"), chg(0, 2, "1"), chg(0, 2, "x"),
                             // leading zeros beyond the width are no bits (GTKWave reads them so)
                             chg(0, 2, "1"), chg(0, 0, "00000101")});
    REQUIRE(rec.values.size() == 15);
    CHECK(rec.values[8].unknown == std::vector<std::uint64_t>{~0ull, 0x3F});
    CHECK(rec.values[8].bits == std::vector<std::uint64_t>{~0ull, 0x3F});
}

TEST_CASE("vcd reader: x and z in scalars and vectors set the unknown mask", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("xz.vcd",
                                       "$var wire 1 ! s $end $var wire 5 \" v $end $enddefinitions $end\n"
                                       "x!\nX!\nz!\nZ!\n0!\n1!\nb1x0z1 \"\n");
    VcdReader r(path);
    r.watch(0);
    r.watch(1);
    Recorder rec;
    r.read(rec);
    REQUIRE(rec.values.size() == 7);
    for (int k : {0, 1}) {
        CHECK(rec.values[k].bit_unknown(0));
        CHECK_FALSE(rec.values[k].bit_z(0));
        CHECK_FALSE(rec.values[k].bit(0));
        CHECK(rec.values[k].bits[0] == 0);
    }
    for (int k : {2, 3}) {
        CHECK(rec.values[k].bit_z(0));
        CHECK(rec.values[k].bits[0] == 1);  // z: bits 1 where unknown
        CHECK_FALSE(rec.values[k].is_known());
    }
    CHECK((rec.values[4].is_known() && !rec.values[4].bit(0)));
    CHECK((rec.values[5].is_known() && rec.values[5].bit(0)));
    const VcdValue& v = rec.values[6];
    CHECK(v.to_string() == "1x0z1");
    CHECK(v.unknown[0] == 0b01010);
    CHECK(v.bits[0] == 0b10011);
    CHECK(v.low64() == 0b10001);
}

TEST_CASE("vcd reader: $dumpvars, $dumpoff, $dumpon and $dumpall deliver their values", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("dump.vcd",
                                       std::string(kSmallHeader) +
                                           "$comment a body comment\n with #5 and 1! inside $end\n"
                                           "#0\n$dumpvars\n0!\nb00000011 \"\n$end\n"
                                           "#10\n1!\n$dumpoff\nx!\nbx \"\n$end\n"
                                           "#20\n$dumpon 0! b1010 \" $end\n"
                                           "#30\n$dumpall 1! b1 \" $end\n");
    VcdReader r(path);
    const int clk = r.watch(0), data = r.watch(1);
    Recorder rec;
    r.read(rec);
    CHECK(rec.events == std::vector<Event>{{'t', 0, -1, ""},
                                           chg(0, clk, "0"),
                                           chg(0, data, "00000011"),
                                           {'t', 10, -1, ""},
                                           chg(10, clk, "1"),
                                           {'o', 10, -1, "1"},
                                           chg(10, clk, "x"),
                                           chg(10, data, "xxxxxxxx"),
                                           {'t', 20, -1, ""},
                                           {'o', 20, -1, "0"},
                                           chg(20, clk, "0"),
                                           chg(20, data, "00001010"),
                                           {'t', 30, -1, ""},
                                           chg(30, clk, "1"),
                                           chg(30, data, "00000001")});
}

TEST_CASE("vcd reader: time order, time 0 before the first #t, tokens over lines", "[io][vcd]") {
    TempDir dir;
    // CRLF line ends, keywords and their tokens spread over lines, a vector change to a 1-bit var
    const std::string path = dir.write("time.vcd",
                                       "$scope\r\nmodule\r\ntb $end\r\n$var\r\nwire 1\r\n!\r\nclk\r\n$end $var wire 8 \" d\r\n[7:0]\r\n$end\r\n"
                                       "$upscope $end $enddefinitions\r\n$end\r\n"
                                       "1!\r\nb1 \"\r\n#3\r\n0!\r\n#3\r\nb1\r\n!\r\n#18446744073709551615\r\nb0 !");
    VcdReader r(path);
    CHECK(r.vars()[1].range == "[7:0]");
    const int clk = r.watch(0), d = r.watch(1);
    Recorder rec;
    std::vector<std::uint64_t> progress;
    r.read(rec, [&](std::uint64_t bytes, std::uint64_t total) {
        CHECK(total == std::filesystem::file_size(path));
        progress.push_back(bytes);
    });
    CHECK(rec.events == std::vector<Event>{chg(0, clk, "1"), chg(0, d, "00000001"), {'t', 3, -1, ""}, chg(3, clk, "0"),
                                           {'t', 3, -1, ""}, chg(3, clk, "1"), {'t', 18446744073709551615ull, -1, ""},
                                           chg(18446744073709551615ull, clk, "0")});
    REQUIRE(progress.size() >= 2);
    CHECK(progress.back() == std::filesystem::file_size(path));
}

TEST_CASE("vcd reader: real changes are checked and skipped, real vars cannot be watched", "[io][vcd]") {
    TempDir dir;
    const std::string path = dir.write("real.vcd",
                                       "$var real 64 ! gain $end $var wire 1 \" s $end $enddefinitions $end\n"
                                       "r1.5 !\nR-2e-3 !\n1\"\nr0 !\n0\"\n");
    VcdReader r(path);
    CHECK_THROWS_AS(r.watch(0), hls4pc::InputError);
    CHECK_THROWS_WITH(r.watch(0), Contains("real.vcd:1") && Contains("'gain'"));
    const int s = r.watch(1);
    Recorder rec;
    r.read(rec);
    CHECK(rec.events == std::vector<Event>{chg(0, s, "1"), chg(0, s, "0")});
}

TEST_CASE("vcd reader: traces longer than the read buffer, and a token longer than it", "[io][vcd]") {
    // ~6 MiB of changes of many widths, so tokens cross the 2 MiB buffer's boundary at
    // every kind of place; then a 3-million-bit value (3 MB, one token).
    std::string body;
    std::vector<std::string> expected;
    std::uint64_t seed = 1;
    auto next = [&] { return seed = seed * 6364136223846793005ull + 1442695040888963407ull; };
    for (std::uint64_t t = 0; body.size() < (6u << 20); ++t) {
        body += "#" + std::to_string(t) + "\n";
        const int n = 1 + static_cast<int>(next() >> 58);  // 1..64 digits of the 64-bit var
        std::string v;
        for (int i = 0; i < n; ++i) v += "01xz"[(next() >> 40) % (t % 4 == 0 ? 4 : 2)];
        body += "b" + v + " \"\n" + ((t & 1) ? "1!\n" : "0!\n");
        std::string full = std::string(64 - n, v[0] == '1' ? '0' : v[0]) + v;
        expected.push_back(full);
        expected.push_back((t & 1) ? "1" : "0");
    }
    std::string huge(3000000, '0');
    for (std::size_t i = 0; i < huge.size(); i += 1000) huge[i] = '1';
    body += "#999999999\nb" + huge + " #\n";
    TempDir dir;
    const std::string path = dir.write("long.vcd",
                                       "$var wire 1 ! clk $end $var wire 64 \" d $end $var wire 3000000 # h $end\n"
                                       "$var wire 1 $ unwatched $end $enddefinitions $end\n" + body);
    VcdReader r(path);
    r.watch(1);
    r.watch(0);
    r.watch(2);
    struct Check : hls4pc::io::VcdVisitor {
        const std::vector<std::string>* expected;
        std::size_t n = 0, mismatches = 0, times = 0;
        VcdValue last_huge;
        void time(std::uint64_t) override { ++times; }
        void change(int h, const VcdValue& v) override {
            if (h == 2) {
                last_huge = v;
                return;
            }
            if (n >= expected->size() || v.to_string() != (*expected)[n]) ++mismatches;
            ++n;
        }
    } check;
    check.expected = &expected;
    std::vector<std::uint64_t> progress;
    r.read(check, [&](std::uint64_t bytes, std::uint64_t) { progress.push_back(bytes); });
    CHECK(check.n == expected.size());
    CHECK(check.mismatches == 0);
    CHECK(check.times == expected.size() / 2 + 1);
    REQUIRE(check.last_huge.width == 3000000);
    int wrong = 0;
    for (int i = 0; i < 3000000; ++i) wrong += check.last_huge.bit(i) != ((3000000 - 1 - i) % 1000 == 0);
    CHECK(wrong == 0);
    CHECK(progress.size() >= 3);
    CHECK(std::is_sorted(progress.begin(), progress.end()));
}

TEST_CASE("vcd reader: line numbers stay right far past the read buffer", "[io][vcd]") {
    // 1.2 million lines (~4.8 MB, two buffer refills) before the broken one
    std::string body;
    for (int i = 0; i < 600000; ++i) body += "#" + std::to_string(i) + "\n1!\n";
    TempDir dir;
    const std::string path = dir.write("far.vcd", std::string(kSmallHeader) + body + "b1 \"\nb1 %\n");
    VcdReader r(path);
    Recorder rec;
    // header 7 lines, 1,200,000 body lines, the good vector change, then the unknown id
    CHECK_THROWS_WITH(r.read(rec), Contains("far.vcd:1200009:") && Contains("'%'"));
    CHECK(rec.events.size() == 600000);
}

TEST_CASE("vcd reader: broken files are errors naming the file and line", "[io][vcd]") {
    TempDir dir;
    auto read_all = [](const std::string& path) {
        VcdReader r(path);
        for (std::size_t i = 0; i < r.vars().size(); ++i) r.watch(i);
        Recorder rec;
        r.read(rec);
    };
    const std::string h = kSmallHeader;  // 7 lines
    SECTION("truncated header: end of file inside a $var") {
        const auto p = dir.write("t1.vcd", "$timescale 1ns $end\n$scope module tb $end\n$var wire 8 # data\n");
        CHECK_THROWS_WITH(VcdReader(p), Contains("t1.vcd:3:") && Contains("inside $var (opened at line 3)") && Contains("$end"));
    }
    SECTION("a header without $enddefinitions") {
        const auto p = dir.write("t2.vcd", "$scope module tb $end\n$var wire 1 ! clk $end\n$upscope $end\n");
        CHECK_THROWS_WITH(VcdReader(p), Contains("t2.vcd:3:") && Contains("expected $enddefinitions"));
    }
    SECTION("end of file inside $dumpvars") {
        const auto p = dir.write("t3.vcd", h + "#0\n$dumpvars\n0!\nb0 \"\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t3.vcd:11:") && Contains("inside $dumpvars (opened at line 9)"));
    }
    SECTION("an unknown identifier code") {
        const auto p = dir.write("t4.vcd", h + "#0\n1!\n1%\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t4.vcd:10:") && Contains("unknown identifier code '%'"));
        // also when nothing is watched
        Recorder rec;
        CHECK_THROWS_WITH(VcdReader(p).read(rec), Contains("t4.vcd:10:"));
    }
    SECTION("invalid value characters") {
        const auto p = dir.write("t5.vcd", h + "#0\n2!\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t5.vcd:9:") && Contains("invalid value character '2'"));
        const auto q = dir.write("t5b.vcd", h + "#0\n1!\nb01q1 \"\n");
        CHECK_THROWS_WITH(read_all(q), Contains("t5b.vcd:10:") && Contains("invalid value character 'q'"));
    }
    SECTION("a decreasing time") {
        const auto p = dir.write("t6.vcd", h + "#10\n1!\n#20\n0!\n#15\n1!\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t6.vcd:12:") && Contains("#15 is before the previous #20"));
    }
    SECTION("an alias of another width") {
        const auto p = dir.write("t7b.vcd", "$scope module tb $end\n$var wire 8 ! a $end\n$var wire 4 ! b $end\n"
                                             "$upscope $end\n$enddefinitions $end\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t7b.vcd:3:") && Contains("shares id '!' with 'tb.a'") &&
                                           Contains("expected one width for one id"));
    }
    SECTION("a vector longer than its var") {
        const auto p = dir.write("t7.vcd", h + "#0\nb101010101 \"\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t7.vcd:9:") && Contains("9 bits, more than the width 8") &&
                                           Contains("'tb.data'"));
    }
    SECTION("a vector value without its identifier code at the end") {
        const auto p = dir.write("t8.vcd", h + "#0\n1!\nb0101\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t8.vcd:10:") && Contains("expected its identifier code"));
    }
    SECTION("a scalar without its identifier code") {
        const auto p = dir.write("t8b.vcd", h + "#0\n1 !\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t8b.vcd:9:") && Contains("without its identifier code"));
    }
    SECTION("a $var with a size that is no number") {
        const auto p = dir.write("t9.vcd", "$scope module tb $end\n$var wire\n x8 ! clk $end\n");
        CHECK_THROWS_WITH(VcdReader(p), Contains("t9.vcd:3:") && Contains("size 'x8' is not a number"));
    }
    SECTION("an unbalanced $upscope") {
        const auto p = dir.write("t10.vcd", "$scope module tb $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n");
        CHECK_THROWS_WITH(VcdReader(p), Contains("t10.vcd:3:") && Contains("unbalanced $upscope"));
    }
    SECTION("a bad time") {
        const auto p = dir.write("t11.vcd", h + "#1\n#1x\n");
        CHECK_THROWS_WITH(read_all(p), Contains("t11.vcd:9:") && Contains("bad time '#1x'"));
    }
    SECTION("a missing file") {
        const std::string p = (dir.path / "nothing-here.vcd").string();
        CHECK_THROWS_AS(VcdReader(p), hls4pc::InputError);
        CHECK_THROWS_WITH(VcdReader(p), Contains(p) && Contains("cannot open"));
    }
}
