// `hls4pc-sim stage` for the arithmetic kinds, end to end: dumps written here, the CLI run
// as a user would, its output dump compared with the sc_fixed golden models.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "fixed/hex_dump.hpp"
#include "golden/elementwise_golden.hpp"
#include "golden/mvau_golden.hpp"
#include "kernels/kernel_common.hpp"
#include "support/dump_edit.hpp"
#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using namespace hls4pc;
using testsupport::run_cli;
using testsupport::write_json;
using Dir = testsupport::ScratchDir;
using testsupport::read_dump;

namespace {

std::vector<std::int64_t> random_raws(std::mt19937_64& rng, std::size_t n, const fx::Format& f) {
    std::vector<std::int64_t> v(n);
    const std::uint64_t span = (std::uint64_t)f.max_raw() - (std::uint64_t)f.min_raw() + 1;
    for (auto& x : v) x = f.min_raw() + (std::int64_t)(rng() % span);
    return v;
}

void write_dump(const std::string& path, const std::vector<std::int64_t>& values, int lanes, const fx::Format& f) {
    fx::write_hex_dump(path, kernels::pack(values, lanes, f));
}

void put_format(nlohmann::json& j, const std::string& prefix, const fx::Format& f) {
    j[prefix + "Precision"] = f.width;
    j[prefix + "IntPrecision"] = f.int_bits;
    j[prefix + "Quant"] = std::string(fx::to_string(f.quant));
    j[prefix + "Overflow"] = std::string(fx::to_string(f.overflow));
}

// The MVAU test configuration: rounding Mul (fewer fractional bits than the product) and a
// narrow accumulator that wraps, so that order and modes matter.
struct MvauCase {
    int cin = 8, cout = 6, pe = 3, simd = 4, dim = 5, frames = 2;
    fx::Format input = fx::Format::parse("ap_fixed<6,2,AP_RND_ZERO,AP_WRAP>");
    fx::Format weight = fx::Format::parse("ap_fixed<5,1,AP_RND_ZERO,AP_WRAP>");
    fx::Format bias = fx::Format::parse("ap_fixed<6,3,AP_RND_ZERO,AP_WRAP>");
    fx::Format mul = fx::Format::parse("ap_fixed<7,3,AP_RND_ZERO,AP_WRAP>");
    fx::Format acc = fx::Format::parse("ap_fixed<8,4,AP_RND_CONV,AP_WRAP>");
    fx::Format output = fx::Format::parse("ap_fixed<6,3,AP_RND,AP_SAT>");
    int nf() const { return cout / pe; }
    int sf() const { return cin / simd; }
    golden::MvauSpec spec(bool fc) const {
        return {fc, cin, cout, pe, simd, golden::fmt_of(input), golden::fmt_of(weight), golden::fmt_of(bias),
                golden::fmt_of(mul), golden::fmt_of(acc), golden::fmt_of(output)};
    }
    nlohmann::json params_conv() const {
        nlohmann::json j = {{"KernelDim", 1}, {"IFMChannels", cin}, {"IFMDim", dim}, {"Stride", 1},
                            {"Padding", 0},   {"OFMChannels", cout}, {"OFMDim", dim}, {"PECount", pe},
                            {"SIMDWidth", simd}};
        add_formats(j);
        return j;
    }
    nlohmann::json params_fc() const {
        nlohmann::json j = {{"Inputs", cin}, {"Neurons", cout}, {"PECount", pe}, {"SIMDWidth", simd}};
        add_formats(j);
        return j;
    }
    void add_formats(nlohmann::json& j) const {
        put_format(j, "Input", input);
        put_format(j, "Weights", weight);
        put_format(j, "Bias", bias);
        put_format(j, "Mul", mul);
        put_format(j, "Acc", acc);
        put_format(j, "Output", output);
    }
    // The spec's memory order, written out here: weight (o, c) at [pe][simd][nf*SF + sf].
    std::vector<std::int64_t> weight_memory(const std::vector<std::int64_t>& matrix) const {
        std::vector<std::int64_t> mem((std::size_t)cin * cout);
        for (int o = 0; o < cout; ++o)
            for (int c = 0; c < cin; ++c) {
                const int p = o % pe, n = o / pe, s = c / simd, l = c % simd;
                mem[((std::size_t)p * simd + l) * (nf() * sf()) + (std::size_t)n * sf() + s] = matrix[(std::size_t)o * cin + c];
            }
        return mem;
    }
    std::vector<std::int64_t> bias_memory(const std::vector<std::int64_t>& b) const {
        std::vector<std::int64_t> mem((std::size_t)cout);
        for (int o = 0; o < cout; ++o) mem[(std::size_t)(o % pe) * nf() + o / pe] = b[(std::size_t)o];
        return mem;
    }
};

}  // namespace

TEST_CASE("stage CLI: mvau (old name mvau-conv), mvau --variant mac and --variant fc match the golden MVAU", "[app][stage][mvau]") {
    Dir d("stage-mvau");
    MvauCase m;
    std::mt19937_64 rng(11);
    const auto matrix = random_raws(rng, (std::size_t)m.cin * m.cout, m.weight);
    const auto bias = random_raws(rng, (std::size_t)m.cout, m.bias);
    const std::size_t pixels = (std::size_t)m.dim * m.frames;
    const auto in = random_raws(rng, pixels * m.cin, m.input);
    write_dump(d.file("w.hex"), m.weight_memory(matrix), 1, m.weight);
    write_dump(d.file("b.hex"), m.bias_memory(bias), 1, m.bias);
    write_dump(d.file("in.hex"), in, m.simd, m.input);
    write_json(d.file("conv.json"), m.params_conv());
    write_json(d.file("fc.json"), m.params_fc());

    // The replicated stream the conv buffer emits: each pixel's input once per neuron fold.
    std::vector<std::int64_t> replicated;
    for (std::size_t p = 0; p < pixels; ++p)
        for (int n = 0; n < m.nf(); ++n)
            replicated.insert(replicated.end(), in.begin() + (std::ptrdiff_t)(p * m.cin),
                              in.begin() + (std::ptrdiff_t)((p + 1) * m.cin));
    const golden::MvauResult conv = golden::mvau(m.spec(false), matrix, bias, replicated);

    const std::string mem = " --weights " + d.file("w.hex") + " --bias " + d.file("b.hex");
    auto r = run_cli("stage mvau-conv --params " + d.file("conv.json") + " --in " + d.file("in.hex") + mem +
                     " --out " + d.file("out.hex"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("2 frame(s)"));
    CHECK(read_dump(d.file("out.hex"), m.pe, m.output) == conv.out);
    CHECK_THAT(r.out, Catch::Contains("overflows in acc: " + std::to_string(conv.acc)));

    write_dump(d.file("rep.hex"), replicated, m.simd, m.input);
    r = run_cli("stage mvau --variant mac --params " + d.file("conv.json") + " --in " + d.file("rep.hex") + mem + " --out " +
                d.file("mac.hex"));
    REQUIRE(r.exit_code == 0);
    CHECK(read_dump(d.file("mac.hex"), m.pe, m.output) == conv.out);

    // FC: each vector is read once; the golden MAC sees it once per neuron fold.
    const golden::MvauResult fc_ref = golden::mvau(m.spec(true), matrix, bias, replicated);
    r = run_cli("stage mvau --variant fc --params " + d.file("fc.json") + " --in " + d.file("in.hex") + mem + " --out " +
                d.file("fc.hex"));
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("10 frame(s)"));  // one vector a frame
    CHECK(read_dump(d.file("fc.hex"), m.pe, m.output) == fc_ref.out);
}

TEST_CASE("stage CLI: relu, maxpool, maxpool-window, add, dwc match their references", "[app][stage]") {
    Dir d("stage-elementwise");
    std::mt19937_64 rng(12);
    const int ch = 8, simd = 4, dim = 6, frames = 3;
    const fx::Format fin = fx::Format::parse("ap_fixed<8,3>");
    const fx::Format fout = fx::Format::parse("ap_fixed<6,2,AP_RND_INF,AP_SAT>");
    const auto in = random_raws(rng, (std::size_t)ch * dim * frames, fin);
    const auto in2 = random_raws(rng, in.size(), fin);
    write_dump(d.file("in.hex"), in, simd, fin);
    write_dump(d.file("in2.hex"), in2, simd, fin);
    nlohmann::json base = {{"IFMChannels", ch}, {"IFMDim", dim}, {"SIMDWidth", simd}};
    put_format(base, "Input", fin);
    put_format(base, "Output", fout);

    write_json(d.file("relu.json"), base);
    auto r = run_cli("stage relu --params " + d.file("relu.json") + " --in " + d.file("in.hex") + " --out " +
                     d.file("relu.hex"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(read_dump(d.file("relu.hex"), simd, fout) ==
          golden::relu(in, golden::fmt_of(fin), golden::fmt_of(fout)).out);

    for (int k : {2, 3}) {
        nlohmann::json j = base;
        j.update({{"KernelDim", k}, {"Stride", k}, {"Padding", 0}, {"OFMChannels", ch}, {"OFMDim", dim / k}});
        write_json(d.file("pool.json"), j);
        const std::string kind = k == 2 ? "maxpool" : "maxpool-window";
        r = run_cli("stage " + kind + " --params " + d.file("pool.json") + " --in " + d.file("in.hex") + " --out " +
                    d.file("pool.hex"));
        REQUIRE(r.exit_code == 0);
        std::vector<std::int64_t> want;
        for (int f = 0; f < frames; ++f) {
            const std::vector<std::int64_t> frame(in.begin() + f * ch * dim, in.begin() + (f + 1) * ch * dim);
            const auto part = k == 2 ? golden::maxpool_pairwise(frame, ch, golden::fmt_of(fin), golden::fmt_of(fout))
                                     : golden::maxpool_windowed(frame, ch, k, golden::fmt_of(fin), golden::fmt_of(fout));
            want.insert(want.end(), part.out.begin(), part.out.end());
        }
        CHECK(read_dump(d.file("pool.hex"), simd, fout) == want);
    }

    nlohmann::json add = {{"IFMChannels", ch}, {"IFMDim", dim}, {"SIMDWidth", simd}};
    put_format(add, "In1", fin);
    put_format(add, "In2", fin);
    put_format(add, "Output", fout);
    write_json(d.file("add.json"), add);
    r = run_cli("stage add --params " + d.file("add.json") + " --in " + d.file("in.hex") + " --in2 " +
                d.file("in2.hex") + " --out " + d.file("add.hex"));
    REQUIRE(r.exit_code == 0);
    CHECK(read_dump(d.file("add.hex"), simd, fout) ==
          golden::add(in, golden::fmt_of(fin), in2, golden::fmt_of(fin), golden::fmt_of(fout)).out);

    nlohmann::json dwc = {{"IFMChannels", ch}, {"IFMDim", dim}, {"InWidth", 4 * 8}, {"OutWidth", 2 * 8}};
    put_format(dwc, "Input", fin);
    write_json(d.file("dwc.json"), dwc);
    r = run_cli("stage dwc --params " + d.file("dwc.json") + " --in " + d.file("in.hex") + " --out " + d.file("dwc.hex"));
    REQUIRE(r.exit_code == 0);
    const fx::PackedStream narrow = fx::read_hex_dump(d.file("dwc.hex"), 2, 8);
    CHECK(narrow.size() == in.size() / 2);
    CHECK(kernels::unpack(narrow, fin) == in);  // same values in order, two lanes a word
}

TEST_CASE("stage CLI: bad parameters and streams are errors naming key or file", "[app][stage][bad_input]") {
    Dir d("stage-errors");
    const fx::Format f = fx::Format::parse("ap_fixed<8,1>");
    std::vector<std::int64_t> in(8 * 5, 1);
    write_dump(d.file("in.hex"), in, 4, f);
    write_dump(d.file("odd.hex"), std::vector<std::int64_t>(8 * 5 - 4, 1), 4, f);
    nlohmann::json relu = {{"IFMChannels", 8}, {"IFMDim", 5}, {"SIMDWidth", 4}, {"InputPrecision", 8},
                           {"InputIntPrecision", 1}, {"OutputPrecision", 8}, {"OutputIntPrecision", 1}};
    const auto run_relu = [&](const nlohmann::json& j, const std::string& input = "in.hex") {
        write_json(d.file("p.json"), j);
        return run_cli("stage relu --params " + d.file("p.json") + " --in " + d.file(input) + " --out " + d.file("o.hex"));
    };
    auto r = run_relu(relu);
    REQUIRE(r.exit_code == 0);
    std::filesystem::remove(d.file("o.hex"));

    struct Bad {
        nlohmann::json params;
        std::string input, message;
    };
    std::vector<Bad> bad;
    {
        auto j = relu;
        j["SIMDWidht"] = 4;
        bad.push_back({j, "in.hex", "unknown key(s) 'SIMDWidht'"});
    }
    {
        auto j = relu;
        j.erase("IFMDim");
        bad.push_back({j, "in.hex", "missing key 'IFMDim'"});
    }
    {
        auto j = relu;
        j["SIMDWidth"] = 3;
        bad.push_back({j, "in.hex", "key 'SIMDWidth': got '3', expected a positive divisor of IFMChannels (8)"});
    }
    {
        auto j = relu;
        j["IFMDim"] = "five";
        bad.push_back({j, "in.hex", "key 'IFMDim': got '\"five\"', expected an integer"});
    }
    {
        auto j = relu;
        j["OutputQuant"] = "AP_ROUND";
        bad.push_back({j, "in.hex", "key 'OutputQuant'"});
    }
    {
        auto j = relu;
        j["InputPrecision"] = 0;
        bad.push_back({j, "in.hex", "'InputPrecision'/'InputIntPrecision'"});
    }
    bad.push_back({relu, "odd.hex", "odd.hex: 9 words is not a whole number of frames of 10 words"});
    for (const auto& b : bad) {
        INFO(b.params.dump() << " / " << b.message);
        r = run_relu(b.params, b.input);
        CHECK(r.exit_code == 2);
        CHECK_THAT(r.err, Catch::Contains(b.message));
        CHECK_FALSE(std::filesystem::exists(d.file("o.hex")));
    }

    r = run_cli("stage no-such-kind --params " + d.file("p.json") + " --in x --out y");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("no-such-kind") && Catch::Contains("label_select") && Catch::Contains("stage --list"));

    MvauCase m;
    write_json(d.file("conv.json"), m.params_conv());
    r = run_cli("stage mvau-conv --params " + d.file("conv.json") + " --in " + d.file("in.hex") + " --out " + d.file("o.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("--weights is required"));

    write_dump(d.file("w.hex"), std::vector<std::int64_t>(47, 0), 1, m.weight);
    write_dump(d.file("b.hex"), std::vector<std::int64_t>(6, 0), 1, m.bias);
    write_dump(d.file("min.hex"), std::vector<std::int64_t>((std::size_t)m.cin * m.dim, 0), m.simd, m.input);
    r = run_cli("stage mvau-conv --params " + d.file("conv.json") + " --in " + d.file("min.hex") + " --weights " +
                d.file("w.hex") + " --bias " + d.file("b.hex") + " --out " + d.file("o.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("w.hex: 47 weights, expected 48"));

    auto j = m.params_conv();
    j["KernelDim"] = 3;
    write_json(d.file("k3.json"), j);
    r = run_cli("stage mvau-conv --params " + d.file("k3.json") + " --in " + d.file("min.hex") + " --weights " +
                d.file("w.hex") + " --bias " + d.file("b.hex") + " --out " + d.file("o.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("key 'KernelDim': got '3'"));
    CHECK_FALSE(std::filesystem::exists(d.file("o.hex")));

    std::ofstream(d.file("broken.json")) << "{\"IFMDim\": 5,";
    r = run_cli("stage relu --params " + d.file("broken.json") + " --in " + d.file("in.hex") + " --out " + d.file("o.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("broken.json: not valid JSON"));
}

TEST_CASE("stage CLI: KIND --variant, old names as aliases, split, and bad variants", "[app][stage]") {
    Dir d("stage-variants");
    const fx::Format f = fx::Format::parse("ap_fixed<8,3,AP_RND_ZERO,AP_WRAP>");
    std::mt19937_64 rng(5);
    const auto in = random_raws(rng, 4 * 8, f);
    write_dump(d.file("in.hex"), in, 4, f);
    nlohmann::json p = {{"IFMChannels", 8}, {"IFMDim", 4}, {"SIMDWidth", 4}};
    put_format(p, "Input", f);
    write_json(d.file("split.json"), p);
    auto r = run_cli("stage split --params " + d.file("split.json") + " --in " + d.file("in.hex") + " --out " +
                     d.file("a.hex") + " --out2 " + d.file("b.hex"));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(read_dump(d.file("a.hex"), 4, f) == in);
    CHECK(read_dump(d.file("b.hex"), 4, f) == in);

    // maxpool --variant window = the old maxpool-window, bit for bit.
    nlohmann::json pool = {{"KernelDim", 2}, {"IFMChannels", 8}, {"IFMDim", 4}, {"Stride", 2}, {"Padding", 0},
                           {"OFMChannels", 8}, {"OFMDim", 2}, {"SIMDWidth", 4}};
    put_format(pool, "Input", f);
    put_format(pool, "Output", f);
    write_json(d.file("pool.json"), pool);
    r = run_cli("stage maxpool --variant window --params " + d.file("pool.json") + " --in " + d.file("in.hex") +
                " --out " + d.file("new.hex"));
    REQUIRE(r.exit_code == 0);
    r = run_cli("stage maxpool-window --params " + d.file("pool.json") + " --in " + d.file("in.hex") + " --out " +
                d.file("old.hex"));
    REQUIRE(r.exit_code == 0);
    CHECK(testsupport::slurp(d.file("new.hex")) == testsupport::slurp(d.file("old.hex")));

    r = run_cli("stage maxpool --variant diagonal --params " + d.file("pool.json") + " --in " + d.file("in.hex") +
                " --out " + d.file("x.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("diagonal") && Catch::Contains("pairwise, window"));
    r = run_cli("stage maxpool-window --variant window --params " + d.file("pool.json") + " --in " + d.file("in.hex") +
                " --out " + d.file("x.hex"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("maxpool --variant window"));
    CHECK_FALSE(std::filesystem::exists(d.file("x.hex")));
}
