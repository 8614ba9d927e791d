// The bad-input corpus (docs/robustness.md): every tests/bad_inputs/*.json file is a table of
// cases, each a set of input files made here, a command line of the CLI, the exit code it must
// give (2 unless said otherwise) and the substrings its error message must contain (the file,
// the field, the value, what was expected). Every case also checks that the process neither
// crashed nor hung (a watchdog kills it after `timeout` seconds) and that no output file or
// temporary is left behind.
//
// A case (all keys but "name" and "args"/"command" optional):
//   "name":    what is wrong
//   "files":   {"rel/path": "text" | {"text": T, "repeat": N} | {"hex": "89484446..."} |
//               {"copy": "repo/relative/file", "replace": [["from", "to"], ...]} |
//               any other JSON value (written as JSON)}
//   "h5":      {"rel/path.h5": [object, ...] | {"template": T, "drop": [paths], "objects": [...]}},
//              objects: {"dataset": "/a/b", "dtype": "f4|f8|i1|u1|i2|i4|i8|u8", "shape": [..] | "scalar"
//              | "null", "values": [..] (cycled; "nan", "inf", "-inf" allowed), "unwritten": true,
//              "chunk": [..]}, {"group": "/g"}, {"attr": "name", "on": "/path", "value": "text" | number,
//              "count": N (N variable-length strings)}, {"softlink": "/x", "target": "/y"};
//              templates are the file's top-level "h5_templates": {T: [object, ...]}
//   "derive":  {"rel/path": {"from": "rel/path", "truncate": N, "patch": [[offset, "hexbytes"], ...]}}
//   "setup":   a shell command run in the case directory first (e.g. numpy writing an .npz)
//   "args":    the CLI's arguments (shell words), or "command": a whole shell command
//   "exit":    expected exit code (2)
//   "stderr":  substrings the error output must contain
//   "absent":  files that must not exist afterwards (outputs of a failed run)
//   "requires": "python" (skipped with a message when /usr/bin/python3 with numpy is missing)
//   "timeout": seconds before the watchdog kills the process (60)
// Placeholders in files, args, command and setup: {dir} the case directory, {src} the source
// tree, {sim} the hls4pc-sim binary, {python} /usr/bin/python3.
#include <catch2/catch.hpp>

#include <H5Cpp.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "support/run_cli.hpp"
#include "support/scratch.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kPython = "/usr/bin/python3";

fs::path corpus_dir() { return fs::path(HLS4PC_SOURCE_DIR) / "tests" / "bad_inputs"; }

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

std::string expand(const std::string& s, const fs::path& dir) {
    std::string r = replace_all(s, "{dir}", dir.string());
    r = replace_all(r, "{src}", HLS4PC_SOURCE_DIR);
    r = replace_all(r, "{sim}", testsupport::sim_exe());
    return replace_all(r, "{python}", kPython);
}

int exit_status(int status) {
    if (status == -1) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool python_available() {
    static const bool ok = fs::exists(kPython) &&
                           exit_status(std::system((kPython + " -c 'import numpy, h5py' >/dev/null 2>&1").c_str())) == 0;
    return ok;
}

std::string from_hex(const std::string& hex) {
    std::string out;
    for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out += (char)std::stoi(hex.substr(i, 2), nullptr, 16);
    return out;
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << bytes;
}

// --- HDF5 files from their JSON description --------------------------------------------

hid_t h5_type(const std::string& t) {
    if (t == "f4") return H5T_NATIVE_FLOAT;
    if (t == "f8") return H5T_NATIVE_DOUBLE;
    if (t == "i1") return H5T_NATIVE_INT8;
    if (t == "u1") return H5T_NATIVE_UINT8;
    if (t == "i2") return H5T_NATIVE_INT16;
    if (t == "i4") return H5T_NATIVE_INT32;
    if (t == "i8") return H5T_NATIVE_INT64;
    if (t == "u8") return H5T_NATIVE_UINT64;
    FAIL("bad_inputs: unknown dtype '" << t << "'");
    return -1;
}

double json_number(const json& v) {
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
        FAIL("bad_inputs: not a number: " << s);
    }
    return v.get<double>();
}

std::string object_key(const json& o) {
    for (const char* k : {"dataset", "group", "softlink"})
        if (o.contains(k)) return o[k].get<std::string>();
    if (o.contains("attr")) return o.value("on", std::string("/")) + "@" + o["attr"].get<std::string>();
    return "";
}

// The object list of one file spec, templates applied.
std::vector<json> h5_objects(const json& spec, const json& templates) {
    if (spec.is_array()) return spec.get<std::vector<json>>();
    std::vector<json> objs = templates.at(spec.at("template").get<std::string>()).get<std::vector<json>>();
    std::set<std::string> drop;
    for (const auto& d : spec.value("drop", json::array())) drop.insert(d.get<std::string>());
    std::vector<json> extra = spec.value("objects", json::array()).get<std::vector<json>>();
    for (const auto& e : extra) drop.insert(object_key(e));
    std::vector<json> out;
    for (const auto& o : objs)
        if (!drop.count(object_key(o))) out.push_back(o);
    out.insert(out.end(), extra.begin(), extra.end());
    return out;
}

void write_h5(const fs::path& path, const std::vector<json>& objects) {
    fs::create_directories(path.parent_path());
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    for (const auto& o : objects) {
        INFO("object " << o.dump());
        if (o.contains("group")) {
            const hid_t g = H5Gcreate2(file, o["group"].get<std::string>().c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
            REQUIRE(g >= 0);
            H5Gclose(g);
        } else if (o.contains("softlink")) {
            REQUIRE(H5Lcreate_soft(o["target"].get<std::string>().c_str(), file,
                                   o["softlink"].get<std::string>().c_str(), lcpl, H5P_DEFAULT) >= 0);
        } else if (o.contains("dataset")) {
            const std::string dtype = o.value("dtype", std::string("f4"));
            const hid_t type = h5_type(dtype);
            hid_t space;
            std::vector<hsize_t> dims;
            if (o.contains("shape") && o["shape"].is_string()) {
                space = H5Screate(o["shape"] == "null" ? H5S_NULL : H5S_SCALAR);
            } else {
                dims = o.at("shape").get<std::vector<hsize_t>>();
                space = H5Screate_simple((int)dims.size(), dims.data(), nullptr);
            }
            const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
            if (o.contains("chunk")) {
                const auto chunk = o["chunk"].get<std::vector<hsize_t>>();
                H5Pset_chunk(dcpl, (int)chunk.size(), chunk.data());
            }
            if (o.value("unwritten", false)) H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
            const hid_t ds = H5Dcreate2(file, o["dataset"].get<std::string>().c_str(), type, space, lcpl, dcpl, H5P_DEFAULT);
            REQUIRE(ds >= 0);
            if (!o.value("unwritten", false) && !(o.contains("shape") && o["shape"] == "null")) {
                std::size_t n = 1;
                for (auto d : dims) n *= (std::size_t)d;
                const json values = o.value("values", json::array({0.125, -0.25, 0.5, 0.75, -0.875, 0.0}));
                std::vector<double> buf(n);
                for (std::size_t i = 0; i < n; ++i) buf[i] = json_number(values[i % values.size()]);
                REQUIRE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0);
            }
            H5Dclose(ds);
            H5Pclose(dcpl);
            H5Sclose(space);
        } else if (o.contains("attr")) {
            const std::string on = o.value("on", std::string("/"));
            const hid_t obj = H5Oopen(file, on.c_str(), H5P_DEFAULT);
            REQUIRE(obj >= 0);
            const json& v = o.at("value");
            if (v.is_string()) {
                const std::string text = v.get<std::string>();
                if (o.contains("count")) {  // an array of variable-length strings
                    const hsize_t n = o["count"].get<hsize_t>();
                    const hid_t t = H5Tcopy(H5T_C_S1);
                    H5Tset_size(t, H5T_VARIABLE);
                    const hid_t sp = H5Screate_simple(1, &n, nullptr);
                    const hid_t a = H5Acreate2(obj, o["attr"].get<std::string>().c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT);
                    std::vector<const char*> ptrs((std::size_t)n, text.c_str());
                    H5Awrite(a, t, ptrs.data());
                    H5Aclose(a);
                    H5Sclose(sp);
                    H5Tclose(t);
                } else {
                    const hid_t t = H5Tcopy(H5T_C_S1);
                    H5Tset_size(t, text.empty() ? 1 : text.size());
                    const hid_t sp = H5Screate(H5S_SCALAR);
                    const hid_t a = H5Acreate2(obj, o["attr"].get<std::string>().c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT);
                    H5Awrite(a, t, text.c_str());
                    H5Aclose(a);
                    H5Sclose(sp);
                    H5Tclose(t);
                }
            } else {
                const double x = json_number(v);
                const hid_t sp = H5Screate(H5S_SCALAR);
                const hid_t a = H5Acreate2(obj, o["attr"].get<std::string>().c_str(), H5T_NATIVE_DOUBLE, sp,
                                           H5P_DEFAULT, H5P_DEFAULT);
                H5Awrite(a, H5T_NATIVE_DOUBLE, &x);
                H5Aclose(a);
                H5Sclose(sp);
            }
            H5Oclose(obj);
        } else {
            FAIL("bad_inputs: object without dataset/group/attr/softlink: " << o.dump());
        }
    }
    H5Pclose(lcpl);
    H5Fclose(file);
}

// --- one case ------------------------------------------------------------------------------

void make_files(const json& c, const json& templates, const fs::path& dir) {
    // (Each table in a named local: items() of a temporary would refer to a destroyed object.)
    const json files = c.value("files", json::object()), h5 = c.value("h5", json::object()),
               derive = c.value("derive", json::object());
    for (const auto& [rel, v] : files.items()) {
        const fs::path p = dir / rel;
        if (v.is_string())
            write_bytes(p, expand(v.get<std::string>(), dir));
        else if (v.is_object() && v.contains("text")) {
            std::string text;
            const std::string piece = expand(v["text"].get<std::string>(), dir);
            for (long long i = 0; i < v.value("repeat", 1LL); ++i) text += piece;
            write_bytes(p, text);
        } else if (v.is_object() && v.contains("copy")) {
            std::ifstream src(fs::path(HLS4PC_SOURCE_DIR) / v["copy"].get<std::string>(), std::ios::binary);
            REQUIRE(src);
            std::string text((std::istreambuf_iterator<char>(src)), {});
            for (const auto& r : v.value("replace", json::array())) {
                const std::string from = r[0].get<std::string>();
                INFO("copy " << v["copy"] << ": replace '" << from << "'");
                REQUIRE(text.find(from) != std::string::npos);
                text = replace_all(text, from, expand(r[1].get<std::string>(), dir));
            }
            write_bytes(p, text);
        } else if (v.is_object() && v.contains("hex"))
            write_bytes(p, from_hex(v["hex"].get<std::string>()));
        else
            write_bytes(p, v.dump(2));
    }
    for (const auto& [rel, spec] : h5.items()) write_h5(dir / rel, h5_objects(spec, templates));
    for (const auto& [rel, d] : derive.items()) {
        std::ifstream in(dir / d.at("from").get<std::string>(), std::ios::binary);
        std::string bytes;
        bytes.assign(std::istreambuf_iterator<char>(in), {});
        if (d.contains("truncate")) bytes.resize(std::min(bytes.size(), d["truncate"].get<std::size_t>()));
        for (const auto& patch : d.value("patch", json::array())) {
            const std::size_t at = patch[0].get<std::size_t>();
            const std::string b = from_hex(patch[1].get<std::string>());
            REQUIRE(at + b.size() <= bytes.size());
            bytes.replace(at, b.size(), b);
        }
        write_bytes(dir / rel, bytes);
    }
}

struct Outcome {
    int exit_code = -1;
    std::string err, out;
};

Outcome run_case_command(const std::string& command, const fs::path& dir, int timeout_s) {
    const fs::path out = dir / ".case.out", err = dir / ".case.err";
    // The watchdog: a hang is killed and reported as exit 137 (128 + SIGKILL).
    const std::string cmd = "cd '" + dir.string() + "' && timeout -s KILL " + std::to_string(timeout_s) + " " + command +
                            " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
    Outcome o;
    o.exit_code = exit_status(std::system(cmd.c_str()));
    o.out = testsupport::slurp(out.string());
    o.err = testsupport::slurp(err.string());
    fs::remove(out);
    fs::remove(err);
    return o;
}

// Runs every case of one corpus file; returns how many ran.
int run_corpus_file(const std::string& file_name) {
    const fs::path path = corpus_dir() / file_name;
    std::ifstream in(path);
    REQUIRE(in);
    const json corpus = json::parse(in);
    const json templates = corpus.value("h5_templates", json::object());
    const testsupport::ScratchDir scratch("bad-inputs-" + path.stem().string());
    int ran = 0, index = 0;
    for (const auto& c : corpus.at("cases")) {
        ++index;
        const std::string name = c.at("name").get<std::string>();
        INFO(file_name << " case " << index << ": " << name);
        if (c.value("requires", std::string()) == "python" && !python_available()) {
            WARN("skipped (needs " << kPython << " with numpy and h5py): " << name);
            continue;
        }
        const fs::path dir = scratch.path / ("case" + std::to_string(index));
        fs::create_directories(dir);
        make_files(c, templates, dir);
        if (c.contains("setup")) {
            const std::string setup = expand(c["setup"].get<std::string>(), dir);
            REQUIRE(exit_status(std::system(("cd '" + dir.string() + "' && " + setup).c_str())) == 0);
        }
        const std::string command = c.contains("command") ? expand(c["command"].get<std::string>(), dir)
                                                          : "'" + testsupport::sim_exe() + "' " +
                                                                expand(c.at("args").get<std::string>(), dir);
        INFO("command: " << command);
        std::set<std::string> before;
        for (const auto& e : fs::recursive_directory_iterator(dir)) before.insert(e.path().string());
        const Outcome o = run_case_command(command, dir, c.value("timeout", 60));
        INFO("stderr: " << o.err);
        INFO("stdout: " << o.out.substr(0, 2000));
        CHECK(o.exit_code < 128);  // no signal: no crash, no sanitizer abort, no hang
        CHECK(o.exit_code == c.value("exit", 2));
        for (const auto& s : c.value("stderr", json::array())) CHECK_THAT(o.err, Catch::Contains(expand(s.get<std::string>(), dir)));
        for (const auto& a : c.value("absent", json::array())) {
            INFO("output that must not exist: " << a.get<std::string>());
            CHECK_FALSE(fs::exists(dir / a.get<std::string>()));
        }
        // No temporary left behind by an atomic writer (<path>.tmp.<pid>, <path>.tmp<pid>).
        for (const auto& e : fs::recursive_directory_iterator(dir)) {
            if (before.count(e.path().string())) continue;
            INFO("file left behind: " << e.path().string());
            CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
        }
        ++ran;
    }
    return ran;
}

// The corpus files and the readers they exercise; a new file must be added here (checked below).
const std::vector<std::string> kCorpusFiles = {"hex_dump.json",  "format.json",       "config.json",
                                               "stage_params.json", "dataset.json",  "weights.json",
                                               "npz.json",       "command_line.json", "dump_dirs.json",
                                               "hls_reports.json", "measured_reports.json"};

}  // namespace

TEST_CASE("bad inputs: every corpus file is run by a test case", "[bad_inputs]") {
    std::set<std::string> listed(kCorpusFiles.begin(), kCorpusFiles.end()), found;
    for (const auto& e : fs::directory_iterator(corpus_dir()))
        if (e.path().extension() == ".json") found.insert(e.path().filename().string());
    CHECK(found == listed);
    std::size_t cases = 0;
    for (const auto& f : found) {
        std::ifstream in(corpus_dir() / f);
        cases += json::parse(in).at("cases").size();
    }
    CHECK(cases >= 40);
}

TEST_CASE("bad inputs: hex dumps", "[bad_inputs]") { CHECK(run_corpus_file("hex_dump.json") > 0); }
TEST_CASE("bad inputs: fixed-point format strings", "[bad_inputs]") { CHECK(run_corpus_file("format.json") > 0); }
TEST_CASE("bad inputs: YAML/JSON configs", "[bad_inputs]") { CHECK(run_corpus_file("config.json") > 0); }
TEST_CASE("bad inputs: stage parameters", "[bad_inputs]") { CHECK(run_corpus_file("stage_params.json") > 0); }
TEST_CASE("bad inputs: HDF5 data sets", "[bad_inputs]") { CHECK(run_corpus_file("dataset.json") > 0); }
TEST_CASE("bad inputs: HDF5 weights files", "[bad_inputs]") { CHECK(run_corpus_file("weights.json") > 0); }
TEST_CASE("bad inputs: npz import", "[bad_inputs]") { run_corpus_file("npz.json"); }
TEST_CASE("bad inputs: command-line values", "[bad_inputs]") { CHECK(run_corpus_file("command_line.json") > 0); }
TEST_CASE("bad inputs: dump directories and export outputs", "[bad_inputs]") { CHECK(run_corpus_file("dump_dirs.json") > 0); }
TEST_CASE("bad inputs: synthesis reports (calibrate --write-hw)", "[bad_inputs]") { CHECK(run_corpus_file("hls_reports.json") > 0); }
TEST_CASE("bad inputs: post-synthesis utilisation reports (calibrate --utilization, --finn-json)", "[bad_inputs]") {
    CHECK(run_corpus_file("measured_reports.json") > 0);
}
