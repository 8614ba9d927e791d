// The include graph of sim/ against the layer order documented in docs/architecture.md
// (its ```layers block): a folder includes only its own files and folders on lower lines,
// and every folder of sim/ is listed. The checker runs on the real tree and, so that it is
// known to fail when it should, on a small made-up tree with known violations.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch.hpp"

namespace fs = std::filesystem;

namespace {

// Folder -> rank (its non-empty line in the block, 0 = lowest; reported as "layer rank+1").
// A missing block or a folder listed twice is a violation too.
struct LayerOrder {
    std::map<std::string, int> rank;
    std::vector<std::string> problems;
};

LayerOrder read_layer_order(const fs::path& doc) {
    LayerOrder order;
    std::ifstream in(doc);
    if (!in) {
        order.problems.push_back(doc.string() + ": cannot open");
        return order;
    }
    std::string line;
    int line_no = 0, rank = 0;
    bool inside = false, found = false;
    while (std::getline(in, line)) {
        ++line_no;
        if (!inside) {
            if (line == "```layers") inside = found = true;
            continue;
        }
        if (line.rfind("```", 0) == 0) break;
        std::istringstream words(line);
        std::string folder;
        bool any = false;
        while (words >> folder) {
            any = true;
            if (!order.rank.emplace(folder, rank).second)
                order.problems.push_back(doc.string() + ":" + std::to_string(line_no) + ": folder '" + folder +
                                         "' listed twice in the layers block");
        }
        if (any) ++rank;
    }
    if (!found) order.problems.push_back(doc.string() + ": no ```layers block (the layer order, lowest first)");
    return order;
}

// Every violation of the layer order in `root`/sim, as "file:line: message".
std::vector<std::string> layering_violations(const fs::path& root) {
    const LayerOrder order = read_layer_order(root / "docs" / "architecture.md");
    std::vector<std::string> out = order.problems;
    const fs::path sim = root / "sim";
    auto rank_text = [&](const std::string& folder) {
        return folder + " (layer " + std::to_string(order.rank.at(folder) + 1) + ")";
    };
    for (const auto& e : fs::directory_iterator(sim))
        if (e.is_directory() && !order.rank.count(e.path().filename().string()))
            out.push_back("sim/" + e.path().filename().string() +
                          "/: a folder the layers block of docs/architecture.md does not list");

    const std::regex include_line(R"(^\s*#\s*include\s*"([^"]+)\")");
    for (const auto& e : fs::recursive_directory_iterator(sim)) {
        const std::string ext = e.path().extension().string();
        if (!e.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
        const fs::path rel = e.path().lexically_relative(sim);
        const std::string folder = rel.begin()->string();
        if (!order.rank.count(folder)) continue;  // reported above
        std::ifstream in(e.path());
        std::string line;
        int line_no = 0;
        std::smatch m;
        while (std::getline(in, line)) {
            ++line_no;
            if (!std::regex_search(line, m, include_line)) continue;
            const std::string target = m[1].str();
            const auto slash = target.find('/');
            if (slash == std::string::npos) continue;  // beside the including file: its own folder
            const std::string to = target.substr(0, slash);
            if (to == folder) continue;
            const std::string where = "sim/" + rel.generic_string() + ":" + std::to_string(line_no) + ": #include \"" +
                                      target + "\": ";
            if (!order.rank.count(to))
                out.push_back(where + "folder '" + to + "' is not in the layers block of docs/architecture.md");
            else if (order.rank.at(to) >= order.rank.at(folder))
                out.push_back(where + rank_text(folder) + " may include only lower layers, not " + rank_text(to));
        }
    }
    return out;
}

void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

}  // namespace

TEST_CASE("sim/ includes only folders below it in docs/architecture.md's layer order", "[architecture]") {
    const auto violations = layering_violations(HLS4PC_SOURCE_DIR);
    for (const auto& v : violations) UNSCOPED_INFO(v);
    CHECK(violations.empty());
}

TEST_CASE("the layering check finds upward, peer and undocumented includes", "[architecture]") {
    testsupport::ScratchDir dir("layering");
    write(dir.path / "docs/architecture.md", "# x\n```layers\nlow\nmid peer\nhigh absent\n```\n");
    write(dir.path / "sim/low/a.hpp", "#include \"low/b.hpp\"\n#include \"b.hpp\"\n#include <mid/not_ours.hpp>\n");
    write(dir.path / "sim/mid/a.cpp", "#include \"low/a.hpp\"\n#include \"peer/a.hpp\"\n");
    write(dir.path / "sim/peer/a.hpp", "// #include \"high/a.hpp\" in a comment is not an include\n");
    write(dir.path / "sim/high/sub/a.cpp", "#include \"mid/a.hpp\"\n  #  include \"stray/a.hpp\"\n");
    write(dir.path / "sim/low/c.cpp", "\n#include \"high/sub/a.hpp\"\n");
    write(dir.path / "sim/stray/a.hpp", "");
    const auto v = layering_violations(dir.path);
    for (const auto& s : v) UNSCOPED_INFO(s);
    REQUIRE(v.size() == 4);  // `absent` is listed and missing: allowed
    auto has = [&](const std::string& text) {
        for (const auto& s : v)
            if (s.find(text) != std::string::npos) return true;
        return false;
    };
    CHECK(has("sim/stray/: a folder the layers block of docs/architecture.md does not list"));
    CHECK(has("sim/mid/a.cpp:2: #include \"peer/a.hpp\": mid (layer 2) may include only lower layers, not peer "
              "(layer 2)"));
    CHECK(has("sim/high/sub/a.cpp:2: #include \"stray/a.hpp\": folder 'stray' is not in the layers block"));
    CHECK(has("sim/low/c.cpp:2: #include \"high/sub/a.hpp\": low (layer 1) may include only lower layers, not "
              "high (layer 3)"));
}
