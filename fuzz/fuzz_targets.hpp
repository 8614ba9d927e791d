// The bodies of the fuzz targets (docs/robustness.md), header-only so that the libFuzzer
// binaries (fuzz/fuzz_*.cpp, clang) and the test suite's replay of the seed corpora and the
// regression inputs (tests/bad_inputs/fuzz_replay_test.cpp, g++) run the same code.
//
// Each target feeds one input to a reader. The only acceptable failure is an InputError (a
// clear message, exit 2 in the CLI); anything else escaping — another exception, a crash, a
// sanitizer report, a broken round trip — is a finding: the target aborts.
#pragma once

#include <H5Cpp.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fixed/format.hpp"
#include "fixed/hex_dump.hpp"
#include "graph/hw_spec.hpp"
#include "graph/model_spec.hpp"
#include "io/dataset.hpp"
#include "io/hdf5_errors.hpp"
#include "io/hls_report.hpp"
#include "io/utilization_report.hpp"
#include "io/vcd_reader.hpp"
#include "io/yaml_config.hpp"
#include "util/error.hpp"

namespace hls4pc::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
    std::fflush(stderr);
    std::abort();
}

// Runs `f`; an InputError is fine, any other exception is a finding.
template <class F>
void expect_only_input_errors(const char* target, F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        if (std::strlen(e.what()) == 0) finding(std::string(target) + ": an InputError without a message");
    } catch (const std::exception& e) {
        finding(std::string(target) + ": exception other than InputError: " + e.what());
    } catch (...) {
        finding(std::string(target) + ": a non-std exception");
    }
}

// Bytes consumed from the front of the input: small integers that steer a structured target.
class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
    std::uint8_t byte() {
        if (!n_) return 0;
        --n_;
        return *p_++;
    }
    std::uint32_t u32() { return (std::uint32_t)byte() | (std::uint32_t)byte() << 8 | (std::uint32_t)byte() << 16 | (std::uint32_t)byte() << 24; }
    std::uint32_t below(std::uint32_t n) { return n ? u32() % n : 0; }
    bool flag() { return byte() & 1; }
    std::size_t left() const { return n_; }
    const std::uint8_t* rest() const { return p_; }

private:
    const std::uint8_t* p_;
    std::size_t n_;
};

// --- hex dumps ------------------------------------------------------------------------------
// Byte 0 picks the lanes (1..32), byte 1 the lane bits (1..64, sometimes out of range), the
// rest is the dump text. A parsed dump must survive write -> parse unchanged.
inline int hex_dump_target(const std::uint8_t* data, std::size_t size) {
    ByteReader r(data, size);
    const int lanes = 1 + r.byte() % 32;
    const std::uint8_t b = r.byte();
    const int lane_bits = b >= 250 ? (int)b - 252 : 1 + b % 64;  // 250..255 -> -2..3: bad and edge widths
    const std::string text((const char*)r.rest(), r.left());
    expect_only_input_errors("hex_dump", [&] {
        std::istringstream in(text);
        const fx::PackedStream s = fx::parse_hex_dump(in, "fuzz.hex", lanes, lane_bits, (b & 1) != 0);
        std::ostringstream out;
        fx::write_hex_dump(out, s);
        std::istringstream again(out.str());
        const fx::PackedStream t = fx::parse_hex_dump(again, "rewritten.hex", lanes, lane_bits, true);
        if (!(s == t)) finding("hex_dump: write -> parse changed the stream");
        for (std::size_t w = 0; w < s.size(); ++w)
            for (int l = 0; l < lanes; ++l) (void)s.lane(w, l, true);
    });
    return 0;
}

// --- format strings -------------------------------------------------------------------------
// The whole input is the format text. A parsed format must print to a spelling that parses
// back to the same format, and print the same again.
inline int format_target(const std::uint8_t* data, std::size_t size) {
    const std::string text((const char*)data, size);
    expect_only_input_errors("format", [&] {
        const fx::Format f = fx::Format::parse(text);
        const std::string spelled = f.str();
        fx::Format g;
        try {
            g = fx::Format::parse(spelled);
        } catch (const InputError& e) {
            finding("format: '" + text + "' parsed, but its spelling '" + spelled + "' does not: " + e.what());
        }
        if (g != f) finding("format: '" + text + "' -> '" + spelled + "' parses to another format");
        if (g.str() != spelled) finding("format: spelling not stable: '" + spelled + "' -> '" + g.str() + "'");
        (void)f.to_double(f.max_raw());
        (void)f.to_double(f.min_raw());
        if (!f.contains(f.max_raw()) || !f.contains(f.min_raw())) finding("format: range inconsistent: " + spelled);
    });
    for (const char* mode : {"quant", "overflow"}) {
        expect_only_input_errors("format", [&] {
            if (mode[0] == 'q') (void)fx::parse_quant(text);
            else (void)fx::parse_overflow(text);
        });
    }
    return 0;
}

// --- YAML/JSON configs ----------------------------------------------------------------------
// Byte 0 picks the reader: the generic ConfigNode walk, the model topology or the hardware
// config (both read from a file, as the CLI does). The rest is the file's text.
inline void walk_config(io::ConfigNode n, int depth) {
    if (depth > 64) return;
    for (const auto& k : n.keys()) {
        // Every accessor on every key: each must give a value or an InputError.
        expect_only_input_errors("config", [&] { (void)n.integer(k, 0, -1000, 1000); });
        expect_only_input_errors("config", [&] { (void)n.number(k, 0.0, -1e9, 1e9); });
        expect_only_input_errors("config", [&] { (void)n.boolean(k, false); });
        expect_only_input_errors("config", [&] { (void)n.text(k, ""); });
        expect_only_input_errors("config", [&] { (void)n.format(k, fx::Format{}); });
        expect_only_input_errors("config", [&] { (void)n.integers(k, -5, 5); });
        expect_only_input_errors("config", [&] { (void)n.choice(k, "a", {"a", "b"}); });
        expect_only_input_errors("config", [&] {
            auto c = n.optional_child(k);
            if (!c) return;
            try {
                for (auto& item : c->items()) {
                    expect_only_input_errors("config", [&] { (void)item.scalar_text(); });
                    expect_only_input_errors("config", [&] { walk_config(item, depth + 1); });
                }
            } catch (const InputError&) {
                walk_config(*c, depth + 1);
            }
        });
    }
    expect_only_input_errors("config", [&] { n.reject_unknown_keys(); });
}

inline std::string fuzz_scratch_file(const char* name) {
    static const std::filesystem::path dir = [] {
        static std::filesystem::path d = std::filesystem::temp_directory_path() / ("hls4pc-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(d, ec);
        });
        return d;
    }();
    return (dir / name).string();
}

inline int config_target(const std::uint8_t* data, std::size_t size) {
    ByteReader r(data, size);
    const int which = r.byte() % 3;
    const std::string text((const char*)r.rest(), r.left());
    if (which == 0) {
        expect_only_input_errors("config", [&] { walk_config(io::ConfigNode::parse(text, "fuzz.yaml"), 0); });
        return 0;
    }
    const std::string path = fuzz_scratch_file("fuzz.yaml");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out << text;
    }
    expect_only_input_errors("config", [&] {
        if (which == 1) (void)graph::load_model_spec(path);
        else (void)graph::load_hw_spec(path);
    });
    return 0;
}

// --- HDF5 data sets, in memory --------------------------------------------------------------
// The input describes a file — which datasets exist, their types, ranks, dims (up to huge
// when never written), values (any float bits: NaN, Inf, denormals), a mask for the
// ScanObjectNN layout, and the reader's options — and the target builds it as an HDF5
// file image with the core driver (no disk), then reads it with load_dataset_image.
// HDF5's own parser is Debian's library (not instrumented); the raw-bytes mode that hands
// the input to HDF5 as a file image is off unless HLS4PC_FUZZ_RAW_HDF5=1 (docs/robustness.md).
namespace detail {

inline hid_t pick_type(ByteReader& r) {
    static const hid_t* types[] = {&H5T_NATIVE_FLOAT_g, &H5T_NATIVE_DOUBLE_g, &H5T_NATIVE_UINT8_g, &H5T_NATIVE_INT8_g,
                                   &H5T_NATIVE_INT16_g, &H5T_NATIVE_INT32_g,  &H5T_NATIVE_INT64_g, &H5T_NATIVE_UINT64_g,
                                   &H5T_NATIVE_LDOUBLE_g};
    return *types[r.below(sizeof types / sizeof types[0])];
}

// Creates one dataset `name` as steered by `r`; `natural` is the shape a valid file has.
inline void make_dataset(hid_t file, const char* name, ByteReader& r, const std::vector<hsize_t>& natural,
                         hid_t natural_type) {
    const std::uint8_t how = r.byte();
    if (how % 16 == 0) return;  // missing
    if (how % 16 == 1) {        // a group in its place
        const hid_t g = H5Gcreate2(file, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        if (g >= 0) H5Gclose(g);
        return;
    }
    std::vector<hsize_t> dims = natural;
    if (how & 0x10) {  // another rank and other dims
        dims.resize(r.below(5));
        for (auto& d : dims) d = r.below(9);
    }
    if (how & 0x20)
        for (auto& d : dims) d = (hsize_t)r.below(70) + (r.flag() ? 0 : d);
    const bool unwritten = (how & 0x40) != 0;
    if (unwritten && (how & 0x80))
        for (auto& d : dims) d = (hsize_t)1 << r.below(41);  // up to 2^40: declared, never stored
    const hid_t type = (how & 0x80) && !unwritten ? pick_type(r) : natural_type;
    hsize_t n = 1;
    constexpr hsize_t kHuge = (hsize_t)1 << 41;
    for (auto d : dims) n = d && n > kHuge / d ? kHuge : n * d;  // saturating
    if (!unwritten && n > 1 << 14) return;  // keep written files small: limits are tested unwritten
    const hid_t space = dims.empty() ? H5Screate(r.flag() ? H5S_SCALAR : H5S_NULL)
                                     : H5Screate_simple((int)dims.size(), dims.data(), nullptr);
    if (space < 0) return;
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (unwritten) H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
    const hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    if (ds >= 0) {
        if (!unwritten && n > 0 && H5Sget_simple_extent_type(space) == H5S_SIMPLE) {
            // Values: the fuzzer's bytes as floats (any bit pattern) or as small integers.
            std::vector<float> v((std::size_t)n);
            const bool as_bits = r.flag();
            for (auto& x : v) {
                if (as_bits) {
                    const std::uint32_t bits = r.u32();
                    std::memcpy(&x, &bits, sizeof x);
                } else {
                    x = (float)((int)r.byte() - 64) / 32.0f;
                }
            }
            H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
        }
        H5Dclose(ds);
    }
    H5Pclose(dcpl);
    H5Sclose(space);
}

inline std::vector<unsigned char> build_image(ByteReader& r, io::DatasetOptions& o) {
    o.points = 1 + (int)r.below(70);
    o.classes = (int)r.below(45);  // 0 is a bad option
    o.selection = r.byte() % 8 == 0 ? "bogus" : r.flag() ? "random" : "first";
    o.seed = r.u32();
    o.limit = r.below(5);
    const hsize_t B = r.below(6), P = (hsize_t)o.points + r.below(8) - 2;
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fapl_core(fapl, 1 << 16, 0);
    const hid_t file = H5Fcreate("fuzz-image.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    std::vector<unsigned char> image;
    if (file < 0) return image;
    make_dataset(file, "data", r, {B, P, 3}, H5T_NATIVE_FLOAT);
    make_dataset(file, "label", r, r.flag() ? std::vector<hsize_t>{B, 1} : std::vector<hsize_t>{B}, H5T_NATIVE_UINT8);
    if (r.byte() % 4 == 0) make_dataset(file, "mask", r, {B, P}, H5T_NATIVE_UINT8);
    if (r.byte() % 8 == 0) make_dataset(file, "normal", r, {B, P, 3}, H5T_NATIVE_FLOAT);
    H5Fflush(file, H5F_SCOPE_GLOBAL);
    const ssize_t size = H5Fget_file_image(file, nullptr, 0);
    if (size > 0) {
        image.resize((std::size_t)size);
        if (H5Fget_file_image(file, image.data(), image.size()) != size) image.clear();
    }
    H5Fclose(file);
    return image;
}

}  // namespace detail

inline int dataset_target(const std::uint8_t* data, std::size_t size) {
    io::silence_hdf5();
    ByteReader r(data, size);
    const std::uint8_t mode = r.byte();
    static const bool raw_allowed = [] {
        const char* e = std::getenv("HLS4PC_FUZZ_RAW_HDF5");
        return e && std::string(e) == "1";
    }();
    io::DatasetOptions o;
    std::vector<unsigned char> image;
    if (raw_allowed && mode % 4 == 0) {
        image.assign(r.rest(), r.rest() + r.left());  // the bytes are the file
    } else {
        image = detail::build_image(r, o);
        if (raw_allowed && mode % 4 == 1 && !image.empty()) {  // then damage it
            const std::size_t cut = r.below((std::uint32_t)image.size() + 1);
            image.resize(std::max<std::size_t>(cut, 8));
            for (int i = 0; i < 4 && r.left(); ++i) image[r.below((std::uint32_t)image.size())] ^= r.byte();
        }
    }
    if (image.empty()) return 0;
    expect_only_input_errors("dataset", [&] {
        const io::Dataset ds = io::load_dataset_image(image.data(), image.size(), "fuzz.h5", o);
        if (ds.clouds.size() != ds.labels.size()) finding("dataset: clouds and labels differ in number");
        for (const auto& c : ds.clouds)
            if (c.size() != (std::size_t)o.points * 3) finding("dataset: a cloud of the wrong size");
        for (int l : ds.labels)
            if (l < 0 || l >= o.classes) finding("dataset: a label outside [0, classes)");
    });
    return 0;
}

// --- tool reports ---------------------------------------------------------------------------
// Byte 0 picks the reader — a csynth.xml, a cosim report, a Vivado utilization report, FINN's
// post-synthesis resources JSON — and the rest is the file, written where the reader reads it
// (under the name the tools give it). A csynth.xml that reads must write back and read again.
inline int reports_target(const std::uint8_t* data, std::size_t size) {
    ByteReader r(data, size);
    const int which = r.byte() % 4;
    static const char* const names[] = {"csynth.xml", "top_cosim.rpt", "utilization_hier.rpt", "post_synth_resources.json"};
    const std::string path = fuzz_scratch_file(names[which]);
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write((const char*)r.rest(), (std::streamsize)r.left());
    }
    expect_only_input_errors("reports", [&] {
        switch (which) {
            case 0: {
                const auto modules = io::read_csynth_modules(path);
                if (modules.empty()) finding("reports: a csynth.xml read as no module at all");
                for (const auto layout : {io::ReportLayout::VivadoHls2019_2, io::ReportLayout::VitisHls2022_2}) {
                    std::string xml;
                    try {
                        xml = io::write_csynth_xml(modules.front(), layout);
                    } catch (const InputError&) {
                        continue;  // a loop name no XML element can carry: refused, as documented
                    }
                    const std::string again = fuzz_scratch_file("rewritten_csynth.xml");
                    {
                        std::ofstream out(again, std::ios::binary | std::ios::trunc);
                        out << xml;
                    }
                    try {
                        const auto back = io::read_csynth_modules(again);
                        const auto& a = modules.front();
                        const auto& b = back.front();
                        if (a.latency.min != b.latency.min || a.latency.max != b.latency.max ||
                            a.interval.min != b.interval.min || a.interval.max != b.interval.max)
                            finding("reports: csynth.xml write -> read changed the latency or interval");
                    } catch (const InputError& e) {
                        finding(std::string("reports: a csynth.xml we wrote does not read back: ") + e.what());
                    }
                }
                break;
            }
            case 1: (void)io::read_cosim(path); break;
            case 2: (void)io::read_utilization_report(path); break;
            default: (void)io::read_finn_post_synth(path); break;
        }
    });
    return 0;
}

// A VCD (crosscheck --rtl-vcd's input): only InputError; every value a watched signal is
// given has its declared width, and the body is read once to its end.
class VcdWidthCheck final : public io::VcdVisitor {
public:
    explicit VcdWidthCheck(std::vector<int> widths) : widths_(std::move(widths)) {}
    void time(std::uint64_t t) override {
        if (t < last_) finding("vcd: time went backwards without an InputError");
        last_ = t;
    }
    void change(int handle, const io::VcdValue& v) override {
        if (handle < 0 || (std::size_t)handle >= widths_.size()) finding("vcd: a change for a handle never watched");
        if (v.width != widths_[(std::size_t)handle]) finding("vcd: a value of another width than its var's");
        const std::size_t limbs = ((std::size_t)v.width + 63) / 64;
        if (v.bits.size() < limbs || v.unknown.size() < limbs) finding("vcd: a value with fewer limbs than its width");
    }

private:
    std::vector<int> widths_;
    std::uint64_t last_ = 0;
};

inline int vcd_target(const std::uint8_t* data, std::size_t size) {
    const std::string path = fuzz_scratch_file("trace.vcd");
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write((const char*)data, (std::streamsize)size);
    }
    expect_only_input_errors("vcd", [&] {
        io::VcdReader reader(path);
        std::vector<int> widths;
        for (std::size_t i = 0; i < reader.vars().size() && widths.size() < 64; ++i) {
            if (reader.vars()[i].type == "real") continue;
            const int h = reader.watch(i);
            if (h != (int)widths.size()) finding("vcd: watch handles out of order");
            widths.push_back(reader.vars()[i].width);
        }
        VcdWidthCheck check(std::move(widths));
        reader.read(check);
    });
    return 0;
}

}  // namespace hls4pc::fuzz
