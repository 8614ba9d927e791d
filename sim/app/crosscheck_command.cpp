// `hls4pc-sim crosscheck`: two dumps of one stream, word by word and lane by lane; or two
// dump directories (`run --dump-dir` against an HLS/RTL testbench's), stream by stream.
#include <iostream>

#include "app/command.hpp"
#include "check/dump_compare.hpp"
#include "check/stream_compare.hpp"
#include "fixed/format.hpp"
#include "fixed/hex_dump.hpp"
#include "report/crosscheck_report.hpp"
#include "util/error.hpp"

namespace hls4pc::app {

namespace {
struct CrosscheckOptions {
    std::string expected, actual, format;
    std::string expected_dir, actual_dir;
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
    cmd->add_flag("--require-all", opts->require_all, "directories: a stream missing on the actual side is a failure");
    cmd->add_option("--show", opts->show, "how many mismatches to list per stream")
        ->check(CLI::Range(0, 1000000))
        ->capture_default_str();
    cmd->add_flag("--json", opts->json, "print the comparison as JSON");
    cmd->callback([&run, opts] {
        run = [opts] {
            const bool dirs = !opts->expected_dir.empty() || !opts->actual_dir.empty();
            return dirs ? run_directory_crosscheck(*opts) : run_stream_crosscheck(*opts);
        };
    });
}

}  // namespace hls4pc::app
