// hls4pc-sim: the command-line front end. Results go to stdout, logs and errors to stderr.
// Exit codes: 0 ok, 1 a comparison found differences, 2 bad input, 3 internal error.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "app/command.hpp"
#include "util/did_you_mean.hpp"
#include "util/error.hpp"
#include "util/interrupt_cleanup.hpp"

// libsystemc (linked for the timed pipeline) references sc_main; the CLI has its own main.
extern "C" int sc_main(int, char**) { return 0; }

namespace {

// CLI11 reports a misspelt option as "The following arguments were not expected"; name the
// first unknown `--option` of the command line and the option it is likely a typo of.
std::string unknown_option_message(const CLI::App& app, int argc, char** argv) {
    const CLI::App* sub = nullptr;
    std::vector<std::string> known;
    auto add_names = [&known](const CLI::App* a) {
        for (const CLI::Option* opt : a->get_options()) {
            for (const auto& l : opt->get_lnames()) known.push_back("--" + l);
            for (const auto& s : opt->get_snames()) known.push_back("-" + s);
        }
    };
    add_names(&app);
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (!sub && !a.empty() && a[0] != '-') {
            for (const CLI::App* c : app.get_subcommands([](const CLI::App*) { return true; }))
                if (c->get_name() == a) sub = c;
            if (sub) add_names(sub);
            continue;
        }
        if (a.rfind("--", 0) != 0 || a.size() < 3) continue;
        a = a.substr(0, a.find('='));
        if (std::find(known.begin(), known.end(), a) != known.end()) continue;
        const std::string where = sub ? "hls4pc-sim " + sub->get_name() : std::string("hls4pc-sim");
        return where + ": unknown option '" + a + "'" + hls4pc::did_you_mean(a, known) + " (see '" + where +
               " --help')";
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) {
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);  // stdout is for results
    hls4pc::install_interrupt_cleanup();  // before any worker thread
    auto logger = spdlog::stderr_color_mt("hls4pc");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("[%l] %v");

    CLI::App app{"hls4pc-sim: a bit-accurate, cycle-approximate simulator of the HLS4PC accelerator"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("hls4pc-sim ") + HLS4PC_VERSION);
    // Global options after the subcommand too (`estimate --log-level warn`).
    app.fallthrough();
    std::string log_level = "info";
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
    hls4pc::app::CommandRun run;
    for (auto add : hls4pc::app::kCommands) add(app, run);
    // A misspelt command would otherwise be reported as "A subcommand is required".
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--log-level") {
            ++i;
            continue;
        }
        if (!a.empty() && a[0] == '-') continue;
        std::string names;
        bool known = false;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
            names += (names.empty() ? "" : ", ") + sub->get_name();
            known = known || sub->get_name() == a;
        }
        if (!known) {
            std::cerr << "hls4pc-sim: unknown command '" << a << "', expected one of " << names
                      << " (see --help)\n";
            return 2;
        }
        break;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ExtrasError& e) {
        const std::string m = unknown_option_message(app, argc, argv);
        if (m.empty()) app.exit(e);
        else std::cerr << m << "\n";
        return 2;
    } catch (const CLI::ParseError& e) {
        app.exit(e);  // prints the message (and usage) to stderr
        return 2;
    }
    spdlog::set_level(spdlog::level::from_str(log_level));
    try {
        return run ? run() : 2;
    } catch (const hls4pc::InputError& e) {
        spdlog::error("{}", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        spdlog::critical("internal error: out of memory (an input too large for this machine?)");
        return 3;
    } catch (const std::exception& e) {
        spdlog::critical("internal error: {}", e.what());
        return 3;
    } catch (...) {
        spdlog::critical("internal error: an unknown exception");
        return 3;
    }
}
