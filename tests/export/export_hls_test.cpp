// `hls4pc-sim export-hls` on the bundled defaults: the memories read back equal the weights
// file, the C headers hold every entry where spec section 3 puts it (checked by parsing the
// text, not with the exporter's code), config.h carries the folding and the cycles, and a
// failed export leaves nothing behind.
#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "export/hls_export.hpp"
#include "io/weights_file.hpp"
#include "kernels/mvau.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

using testsupport::run_cli;
using testsupport::ScratchDir;
using Catch::Matchers::Contains;

namespace {

const std::string kWeights = std::string(HLS4PC_SOURCE_DIR) + "/data/procedural40/pointmlp_lite_w8a8.h5";

std::map<std::string, long long> defines(const std::string& header) {
    std::map<std::string, long long> d;
    const std::regex re(R"(#define\s+(\w+)\s+(-?\d+)\b)");
    for (std::sregex_iterator it(header.begin(), header.end(), re), end; it != end; ++it)
        d[(*it)[1]] = std::stoll((*it)[2]);
    return d;
}

// The hex literals of one array initialiser: from "<name>[" to the closing "};".
std::vector<unsigned long long> array_entries(const std::string& header, const std::string& name) {
    const auto start = header.find(name + "[");
    REQUIRE(start != std::string::npos);
    const auto end = header.find("};", start);
    const std::string body = header.substr(header.find('=', start), end - header.find('=', start));
    std::vector<unsigned long long> v;
    const std::regex re(R"(0x([0-9a-f]+),)");
    for (std::sregex_iterator it(body.begin(), body.end(), re), e; it != e; ++it)
        v.push_back(std::stoull((*it)[1], nullptr, 16));
    return v;
}

}  // namespace

TEST_CASE("export-hls round trip: memories, headers and config.h of the bundled weights", "[export][app]") {
    ScratchDir dir("export-hls");
    const std::string out = dir.file("hls");
    auto r = run_cli("export-hls --out " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto w = hls4pc::io::load_weights_file(kWeights);

    // Read back (the library's reader): the same raws and formats as the weights file.
    const auto layers = hls4pc::hls::read_hls_export(out);
    REQUIRE(layers.size() == w.layers.size());
    for (const auto& l : layers) {
        INFO(l.layer);
        REQUIRE(w.layers.count(l.layer) == 1);
        const auto& ref = w.layers.at(l.layer);
        CHECK(l.config.out_channels == ref.out_channels);
        CHECK(l.config.in_channels == ref.in_channels);
        CHECK(l.config.weight == ref.weight_format);
        CHECK(l.config.bias == ref.bias_format);
        CHECK(hls4pc::kernels::mvau_weight_matrix(l.config, l.memories) == ref.weight);
        CHECK(hls4pc::kernels::mvau_bias_vector(l.config, l.memories) == ref.bias);
    }

    // The C headers, parsed as text: entry [pe][simd][tile] is weight (o, c) with
    // o = tile / SF * PE + pe and c = tile % SF * SIMD + simd.
    const std::string config = testsupport::slurp(out + "/config.h");
    const auto d = defines(config);
    const std::string all = testsupport::slurp(out + "/weights.h");
    for (const auto& [name, ref] : w.layers) {
        INFO(name);
        const std::string id = hls4pc::hls::c_identifier(name), m = hls4pc::hls::macro_prefix(name);
        CHECK_THAT(all, Contains("#include \"" + id + "_params.h\""));
        const std::string header = testsupport::slurp(out + "/" + id + "_params.h");
        const long long pe = d.at(m + "_PE"), simd = d.at(m + "_SIMD"), wmem = d.at(m + "_WMEM"),
                        tmem = d.at(m + "_TMEM");
        CHECK(d.at(m + "_IFM_CH") == ref.in_channels);
        CHECK(d.at(m + "_OFM_CH") == ref.out_channels);
        CHECK(d.at(m + "_WEIGHT_BITS") == ref.weight_format.width);
        CHECK(d.at(m + "_WEIGHT_INT") == ref.weight_format.int_bits);
        CHECK(d.at(m + "_CYCLES") > 0);
        const long long sf = ref.in_channels / simd;
        CHECK(wmem == (ref.out_channels / pe) * sf);
        CHECK(tmem == ref.out_channels / pe);
        const auto we = array_entries(header, id + "_weights");
        REQUIRE((long long)we.size() == pe * simd * wmem);
        const unsigned long long wmask = (1ull << ref.weight_format.width) - 1;
        std::size_t wrong = 0;
        for (long long p = 0; p < pe; ++p)
            for (long long s = 0; s < simd; ++s)
                for (long long t = 0; t < wmem; ++t) {
                    const long long o = t / sf * pe + p, c = t % sf * simd + s;
                    wrong += we[(std::size_t)((p * simd + s) * wmem + t)] !=
                             ((unsigned long long)ref.weight[(std::size_t)(o * ref.in_channels + c)] & wmask);
                }
        CHECK(wrong == 0);
        const auto be = array_entries(header, id + "_bias");
        REQUIRE((long long)be.size() == pe * tmem);
        const unsigned long long bmask = (1ull << ref.bias_format.width) - 1;
        for (long long o = 0; o < ref.out_channels; ++o)
            CHECK(be[(std::size_t)((o % pe) * tmem + o / pe)] == ((unsigned long long)ref.bias[(std::size_t)o] & bmask));
    }

    // The expected cycles are the estimate's.
    r = run_cli("estimate --report " + dir.file("e.json"));
    REQUIRE(r.exit_code == 0);
    const auto e = nlohmann::json::parse(testsupport::slurp(dir.file("e.json")));
    CHECK(d.at("HLS4PC_EXPECTED_CYCLES_PER_FRAME") == e["throughput"]["cycles_per_frame"].get<long long>());
    CHECK_THAT(config, Contains("#define S1_GROUP_NPOINT") && Contains("#define S1_GROUP_LFSR_TAPS"));
    CHECK(d.at("S1_GROUP_K") == 16);
    CHECK(d.at("S1_GROUP_DIST_PE") == 4);
    CHECK(d.at("HLS4PC_POINTS") == 512);

    // Exporting again over our own export replaces it whole.
    std::ofstream(out + "/stale.txt") << "from before\n";
    r = run_cli("export-hls --out " + out + " --weights " + kWeights);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(std::filesystem::exists(out + "/stale.txt"));
    CHECK(hls4pc::hls::read_hls_export(out).size() == w.layers.size());
}

TEST_CASE("export-hls refuses a foreign directory and leaves nothing half-written", "[export][app]") {
    ScratchDir dir("export-hls-bad");
    const std::string foreign = dir.file("mine");
    std::filesystem::create_directories(foreign);
    std::ofstream(foreign + "/notes.txt") << "keep me\n";
    auto r = run_cli("export-hls --out " + foreign);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(foreign) && Contains("not empty"));
    CHECK(testsupport::slurp(foreign + "/notes.txt") == "keep me\n");

    // The builder refuses Elite on this hardware config after the output was staged.
    const std::string out = dir.file("elite");
    r = run_cli("export-hls --out " + out + " --model " + std::string(HLS4PC_SOURCE_DIR) + "/models/pointmlp_elite.yaml");
    CHECK(r.exit_code == 2);
    CHECK_FALSE(std::filesystem::exists(out));
    for (const auto& e : std::filesystem::directory_iterator(dir.path))
        CHECK(e.path().filename().string().find(".partial.") == std::string::npos);

    r = run_cli("export-hls --out " + out + " --weights " + dir.file("nope.h5"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("nope.h5"));
    CHECK_FALSE(std::filesystem::exists(out));
}
