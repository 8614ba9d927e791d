// `hls4pc-sim info [KIND]`: the stage kinds, and for one kind its parameters, ports,
// counters, latency loops, resource coefficients and `stage` variants, printed from its
// descriptor (like sst-info). `--markdown` prints docs/stages/<kind>.md's generated
// section; `--write-docs DIR` rewrites that section of every DIR/<kind>.md.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/command.hpp"
#include "graph/builder.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "graph/stage_kind.hpp"
#include "resources/resources.hpp"
#include "stages/kind_info.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace hls4pc::app {

namespace {

struct InfoOptions {
    std::string kind;
    bool markdown = false;
    std::string write_docs;
};

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot be read");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int write_docs(const std::string& dir) {
    if (!std::filesystem::is_directory(dir)) throw InputError("--write-docs " + dir + ": not a directory");
    for (const auto* k : graph::all_stage_kinds()) {
        const std::string path = (std::filesystem::path(dir) / (k->name + ".md")).string();
        const std::string page = std::filesystem::exists(path) ? read_text(path) : "# " + k->name + "\n";
        const std::string updated = stages::with_generated_section(page, *k);
        if (updated == page) continue;
        write_file_atomically(path, [&](std::ostream& o) { o << updated; });
        std::cout << "updated " << path << "\n";
    }
    return 0;
}

int run_info(const InfoOptions& o) {
    if (!o.write_docs.empty()) return write_docs(o.write_docs);
    if (o.kind.empty()) {
        std::cout << stages::kinds_table();
        return 0;
    }
    const auto* d = graph::find_stage_kind(o.kind);
    if (!d) throw_bad_value("info KIND", o.kind, "one of " + graph::stage_kind_names() + graph::stage_kind_hint(o.kind));
    if (o.markdown) {
        std::cout << stages::kind_info_markdown(*d);
        return 0;
    }
    // An example stage of this kind from the default configuration, with the coefficients
    // in force: what the descriptor's models make of a real stage.
    const resources::ResourceModel model = resources::load_resource_model(resources::default_resource_model_path());
    if (const auto s = stages::example_stage(d->name)) {
        std::cout << stages::kind_info_text(*d, &model, &*s);
        return 0;
    }
    std::cout << stages::kind_info_text(*d, &model, nullptr);
    return 0;
}

}  // namespace

void add_info_command(CLI::App& parent, CommandRun& run) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* cmd = parent.add_subcommand("info", "the stage kinds; for one kind its parameters, ports, counters, models");
    cmd->add_option("kind", o->kind, "a stage kind (none: list them)");
    cmd->add_flag("--markdown", o->markdown, "print the kind's generated docs/stages section");
    cmd->add_option("--write-docs", o->write_docs, "rewrite the generated section of every DIR/<kind>.md");
    cmd->callback([o, &run] {
        run = [o] { return run_info(*o); };
    });
}

}  // namespace hls4pc::app
