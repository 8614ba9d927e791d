// `hls4pc-sim crosscheck`: two dumps of one stream, word by word and lane by lane.
#include <iostream>

#include "app/command.hpp"
#include "check/stream_compare.hpp"
#include "fixed/format.hpp"
#include "fixed/hex_dump.hpp"
#include "report/crosscheck_report.hpp"

namespace hls4pc::app {

namespace {
struct CrosscheckOptions {
    std::string expected, actual, format;
    int lanes = 1;
    bool json = false;
    std::size_t show = 10;
};

int run_crosscheck(const CrosscheckOptions& o) {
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
}  // namespace

void add_crosscheck_command(CLI::App& parent, CommandRun& run) {
    auto opts = std::make_shared<CrosscheckOptions>();
    CLI::App* cmd = parent.add_subcommand(
        "crosscheck", "compare two stream dumps bit by bit (exit 0 identical, 1 different, 2 bad input)");
    cmd->add_option("--expected", opts->expected, "dump from the golden model (hex, one word a line)")
        ->required();
    cmd->add_option("--actual", opts->actual, "dump from the implementation under test")->required();
    cmd->add_option("--lanes", opts->lanes, "lanes per word")->required()->check(CLI::Range(1, 1 << 16));
    cmd->add_option("--format", opts->format, "lane format, e.g. 'ap_fixed<8,1,AP_RND_ZERO,AP_WRAP>'")
        ->required();
    cmd->add_option("--show", opts->show, "how many mismatches to list")->check(CLI::Range(0, 1000000));
    cmd->add_flag("--json", opts->json, "print the comparison as JSON");
    cmd->callback([&run, opts] { run = [opts] { return run_crosscheck(*opts); }; });
}

}  // namespace hls4pc::app
