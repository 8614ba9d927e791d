// Peak memory of runs whose length the user chooses (docs/robustness.md, "Memory"): a dump
// of N frames holds the frames in flight, not N of them. The 10,000-cloud accuracy bound is
// bench-memory's (it takes minutes).
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/scratch.hpp"
#include "support/spawn_cli.hpp"

namespace {

// One frame's values as the run holds them: int64 a lane, every stream of the manifest.
long frame_values_kib(const std::string& dump_dir) {
    std::ifstream in(dump_dir + "/manifest.json");
    const auto m = nlohmann::json::parse(in);
    std::uint64_t bytes = 0;
    for (const auto& s : m["streams"]) bytes += s["words"].get<std::uint64_t>() * s["lanes"].get<std::uint64_t>() * 8;
    return (long)(bytes / 1024);
}

}  // namespace

TEST_CASE("run --dump-dir streams to disk: its peak memory does not grow with --frames", "[app][memory]") {
    testsupport::ScratchDir dir("memory-dump");
    const std::string err = (dir.path / "err.txt").string();
    auto peak = [&](int frames) {
        const std::string out = (dir.path / ("dump" + std::to_string(frames))).string();
        const auto r = testsupport::run_cli_peak({"run", "--frames", std::to_string(frames), "--limit", std::to_string(frames),
                                                 "--no-fifo-search", "--no-float", "--dump-dir", out},
                                                err);
        REQUIRE(r.exit_code == 0);
        return r.peak_rss_kib;
    };
    const long one = peak(1), four = peak(4);
    const long frame = frame_values_kib((dir.path / "dump1").string());
    INFO("peak RSS: 1 frame " << one << " KiB, 4 frames " << four << " KiB; a frame's values " << frame << " KiB");
    REQUIRE(frame > 10 * 1024);  // the default model's streams: tens of MiB a frame
    // Holding every frame to the end would add three frames' values (and their copies).
    CHECK(four - one < frame / 2);
}
