// The dump of frame 0 of the bundled default run (PointMLP-Lite, the bundled weights, the
// first test cloud of data/procedural40), pinned stream by stream: an arithmetic,
// sampling or packing change that alters any bit of any stream fails here, naming the
// stream. The hashes are FNV-1a 64 of each dump file's bytes, in
// tests/crosscheck/frame0_dump_hashes.txt. After a change that is meant to alter bits,
// regenerate them with HLS4PC_UPDATE_GOLDEN=1 and say why in the commit (docs/testing.md).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace {

std::uint64_t fnv1a64(const std::string& bytes) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex64(std::uint64_t v) {
    std::ostringstream s;
    s << std::hex;
    s.width(16);
    s.fill('0');
    s << v;
    return s.str();
}

const std::string kTable = std::string(HLS4PC_SOURCE_DIR) + "/tests/crosscheck/frame0_dump_hashes.txt";

}  // namespace

TEST_CASE("frame 0 of the bundled default run: every stream's dump is pinned", "[crosscheck][golden]") {
    testsupport::ScratchDir dir("frame0-hash");
    const std::string out = dir.file("dump");
    const auto r = testsupport::run_cli("run --limit 1 --frames 1 --no-float --no-fifo-search --dump-dir " + out);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto m = nlohmann::json::parse(testsupport::slurp(out + "/manifest.json"));
    CHECK(m["source"] == "systemc");
    std::map<std::string, std::string> got;
    for (const auto& s : m["streams"]) {
        const std::string f = s["file"];
        got[f] = hex64(fnv1a64(testsupport::slurp(out + "/0/" + f)));
    }
    if (std::getenv("HLS4PC_UPDATE_GOLDEN")) {
        std::ofstream t(kTable);
        for (const auto& [f, h] : got) t << f << " " << h << "\n";
        WARN("rewrote " << kTable);
        return;
    }
    std::map<std::string, std::string> pinned;
    std::ifstream in(kTable);
    REQUIRE(in);
    for (std::string f, h; in >> f >> h;) pinned[f] = h;
    REQUIRE(pinned.size() > 90);
    for (const auto& [f, h] : pinned) {
        INFO(f);
        REQUIRE(got.count(f) == 1);
        CHECK(got[f] == h);
    }
    CHECK(got.size() == pinned.size());
}
