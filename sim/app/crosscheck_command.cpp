// `hls4pc-sim crosscheck`: two dumps of one stream, word by word and lane by lane; two
// dump directories (`run --dump-dir` against an HLS/RTL testbench's), stream by stream; or
// an RTL trace (VCD) against a dump directory, in bits and cycles.
#include <cmath>
#include <iostream>
#include <optional>

#include "app/command.hpp"
#include "check/dump_compare.hpp"
#include "check/rtl_crosscheck.hpp"
#include "check/stream_compare.hpp"
#include "fixed/format.hpp"
#include "fixed/hex_dump.hpp"
#include "report/crosscheck_report.hpp"
#include "report/rtl_crosscheck_report.hpp"
#include "util/error.hpp"
#include "util/progress_bar.hpp"
#include "util/staged_directory.hpp"

namespace hls4pc::app {

namespace {
struct CrosscheckOptions {
    std::string expected, actual, format;
    std::string expected_dir, actual_dir;
    std::string rtl_vcd, map, clock, write_dump;
    double cycle_tolerance = -1;  // percent; < 0: cycles never fail the check
    int lanes = 0;
    bool json = false;
    bool require_all = false;
    std::size_t show = 10;
};

int run_stream_crosscheck(const CrosscheckOptions& o) {
    if (o.expected.empty() || o.actual.empty() || o.lanes == 0 || o.format.empty())
        throw InputError("crosscheck of one stream needs --expected, --actual, --lanes and --format "
                         "(or --expected-dir and --actual-dir for dump directories)");
    const fx::Format f = fx::Format::parse(o.format);
    const fx::PackedStream e = fx::read_hex_dump(o.expected, o.lanes, f.width, true);
    const fx::PackedStream a = fx::read_hex_dump(o.actual, o.lanes, f.width, true);
    const check::StreamComparison c = check::compare_streams(e, a, o.show);
    if (o.json)
        std::cout << report::stream_comparison_json(c, f, o.lanes).dump(2) << "\n";
    else
        report::print_stream_comparison(std::cout, c, f, o.lanes);
    return c.identical() ? 0 : 1;
}

int run_directory_crosscheck(const CrosscheckOptions& o) {
    if (o.expected_dir.empty() || o.actual_dir.empty())
        throw InputError("crosscheck of dump directories needs both --expected-dir and --actual-dir");
    if (!o.expected.empty() || !o.actual.empty() || o.lanes || !o.format.empty())
        throw InputError("--expected-dir/--actual-dir compare whole directories (lanes and formats from the "
                         "manifest); drop --expected/--actual/--lanes/--format");
    const check::DumpComparison c = check::compare_dump_directories(o.expected_dir, o.actual_dir, o.show);
    if (o.json)
        std::cout << report::dump_comparison_json(c).dump(2) << "\n";
    else
        report::print_dump_comparison(std::cout, c);
    if (!c.identical()) return 1;
    return o.require_all && c.count(check::StreamStatus::Missing) ? 1 : 0;
}
int run_rtl_crosscheck(const CrosscheckOptions& o) {
    if (o.map.empty() || o.expected_dir.empty())
        throw InputError("crosscheck --rtl-vcd needs --map (which signals carry which stream) and --expected-dir "
                         "(the simulator's dump directory)");
    if (!o.actual_dir.empty() || !o.expected.empty() || !o.actual.empty() || o.lanes || !o.format.empty())
        throw InputError("--rtl-vcd compares a trace with --expected-dir; drop --actual-dir/--expected/--actual/"
                         "--lanes/--format");
    // Checked before minutes of reading: a bad output directory fails first.
    std::optional<StagedDirectory> out;
    if (!o.write_dump.empty()) out.emplace(o.write_dump, check::kDumpManifest, "--write-dump");
    std::optional<ProgressBar> bar;
    const check::RtlCrosscheck c = check::crosscheck_rtl_trace(
        o.rtl_vcd, o.map, o.expected_dir, o.clock, o.show, out.has_value(), [&](std::uint64_t done, std::uint64_t total) {
            if (!bar) bar.emplace("reading " + o.rtl_vcd, (std::size_t)(total >> 20), "MiB");
            bar->update((std::size_t)(done >> 20));
        });
    if (bar) bar->finish();
    if (out) {
        check::write_rtl_dump(*out, c.trace, c.bits.expected);
        out->commit();
    }
    if (o.json)
        std::cout << report::rtl_crosscheck_json(c).dump(2) << "\n";
    else
        report::print_rtl_crosscheck(std::cout, c);
    if (!c.identical()) return 1;
    int status = 0;
    if (o.cycle_tolerance >= 0)
        for (const auto& s : c.stages)
            if (!s.measure.empty() && s.model && *s.model > 0 &&
                std::abs(s.measured - (double)*s.model) > o.cycle_tolerance / 100.0 * (double)*s.model) {
                if (!o.json) std::cout << "CYCLES: " << s.stage << " beyond --cycle-tolerance " << o.cycle_tolerance << "%\n";
                status = 1;
            }
    return status;
}
}  // namespace

void add_crosscheck_command(CLI::App& parent, CommandRun& run) {
    auto opts = std::make_shared<CrosscheckOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "crosscheck",
        "compare stream dumps bit by bit: two files, or two dump directories (exit 0 identical, 1 different, 2 bad input)");
    // Two modes, each with its own required options: CLI11 cannot mark them REQUIRED, the
    // help text says so.
    cmd->add_option("--expected", opts->expected,
                    "dump of one stream from the golden model (hex, one word a line); one-stream mode: required");
    cmd->add_option("--actual", opts->actual,
                    "dump of the same stream from the implementation under test; one-stream mode: required");
    cmd->add_option("--lanes", opts->lanes, "lanes per word; one-stream mode: required")->check(CLI::Range(1, 1 << 16));
    cmd->add_option("--format", opts->format,
                    "lane format, e.g. 'ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>'; one-stream mode: required");
    cmd->add_option("--expected-dir", opts->expected_dir,
                    "dump directory of the simulator (run --dump-dir); directory mode: required");
    cmd->add_option("--actual-dir", opts->actual_dir,
                    "dump directory of the implementation under test, laid out as the expected one; directory "
                    "mode: required");
    cmd->add_option("--rtl-vcd", opts->rtl_vcd,
                    "a VCD of an RTL run (Vivado/Vitis cosim, Verilator, Icarus): its AXI-stream transactions compared "
                    "with --expected-dir in bits and cycles; needs --map (docs/crosscheck.md)");
    cmd->add_option("--map", opts->map,
                    "RTL mode: YAML naming the clock and, per stream of the dump, its TDATA/TVALID/TREADY signals");
    cmd->add_option("--clock", opts->clock, "RTL mode: the clock's full name, instead of the map's");
    cmd->add_option("--write-dump", opts->write_dump,
                    "RTL mode: write the trace's transactions as a dump directory (with a .cycles file beside each "
                    "stream)");
    cmd->add_option("--cycle-tolerance", opts->cycle_tolerance,
                    "RTL mode: exit 1 when a stage's measured cycles a frame differ from its model by more than PCT "
                    "percent (default: cycles are reported, never fail)")
        ->check(CLI::Range(0.0, 1e6));
    cmd->add_flag("--require-all", opts->require_all,
                  "directories: a stream missing on the actual side is a failure");
    cmd->add_option("--show", opts->show, "how many mismatches to list per stream")
        ->check(CLI::Range(0, 1000000))
        ->capture_default_str();
    cmd->add_flag("--json", opts->json, "print the comparison as JSON");
    cmd->callback([&run, opts] {
        run = [opts] {
            if (!opts->rtl_vcd.empty()) return run_rtl_crosscheck(*opts);
            if (!opts->map.empty() || !opts->clock.empty() || !opts->write_dump.empty() || opts->cycle_tolerance >= 0)
                throw InputError("--map, --clock, --write-dump and --cycle-tolerance belong to --rtl-vcd");
            const bool dirs = !opts->expected_dir.empty() || !opts->actual_dir.empty();
            return dirs ? run_directory_crosscheck(*opts) : run_stream_crosscheck(*opts);
        };
    });
}

}  // namespace hls4pc::app
