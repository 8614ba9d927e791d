// Loaders of hw_config/resource_model.yaml and hw_config/devices.yaml. Every coefficient is
// required (the data file is the only place it lives) and every unknown field is refused.
#include <algorithm>
#include <cctype>
#include <iomanip>
#include <sstream>
#include <limits>

#include "graph/stage_kind.hpp"
#include "io/yaml_config.hpp"
#include "resources/resource_model_of.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"

namespace hls4pc::resources {

namespace {

constexpr double kBig = 1e12;

// A bound as a person writes it ("1", "0.5", "1e+12"), not std::to_string's "1.000000".
std::string bound_text(double v) {
    std::ostringstream o;
    o << std::setprecision(15) << v;
    return o.str();
}

double req(io::ConfigNode& n, const std::string& key, double lo = 0, double hi = kBig) {
    if (!n.has(key)) {
        std::string range = "a number in [" + bound_text(lo) + ", " + bound_text(hi) + "]";
        throw InputError(n.where(key) + ": missing (required, " + range + ")");
    }
    return n.number(key, 0, lo, hi);
}

std::string req_choice(io::ConfigNode& n, const std::string& key, const std::vector<std::string>& choices) {
    if (!n.has(key)) {
        std::string list;
        for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
        throw InputError(n.where(key) + ": missing (required, one of " + list + ")");
    }
    return n.choice(key, choices.front(), choices);
}

// Reads a section by its schema into `target` (the section's struct): every field required,
// unknown fields refused.
void read_section(io::ConfigNode& root, const CoefficientSection& section, void* target) {
    io::ConfigNode n = root.child(section.name);
    for (const auto& f : section.fields) {
        if (!f.choices.empty()) f.text(target) = req_choice(n, f.key, f.choices);
        else f.number(target) = req(n, f.key, f.lo, f.hi);
    }
    n.reject_unknown_keys();
}

// The sections every model has besides the stage kinds' own, each with the member of
// ResourceModel it fills.
struct SharedSection {
    CoefficientSection schema;
    void* (*target)(ResourceModel&);
};

const std::vector<SharedSection>& shared_sections() {
    static const std::vector<SharedSection> s = {
        {SectionSchema<MemoryCoeffs>("memory")
            .number("lutram_depth", &MemoryCoeffs::lutram_depth, "words a LUT column holds", FitTarget::None, 1, 1 << 20)
            .number("lutram_luts_per_bit", &MemoryCoeffs::lutram_luts_per_bit, "LUTs a bit of width per column",
                    FitTarget::None, 0, 64)
            .number("auto_lutram_max_depth", &MemoryCoeffs::auto_lutram_max_depth,
                    "ram_style auto: LUTRAM at or below this depth, else BRAM", FitTarget::None, 0, 1 << 30)
            .number("mux_lut_per_input", &MemoryCoeffs::mux_lut_per_input,
                    "register arrays: LUTs a bit per input of a read or write mux", FitTarget::None, 0, 64)
            .number("decode_bits_per_lut", &MemoryCoeffs::decode_bits_per_lut,
                    "register arrays: index bits a LUT of a write-enable decoder compares", FitTarget::None, 1, 64),
         [](ResourceModel& m) -> void* { return &m.memory; }},
        {SectionSchema<MultiplierCoeffs>("multiplier")
            .number("k_ceil", &MultiplierCoeffs::k_ceil, "LUT multiplier: k_ceil * s * ceil(s / ceil_bits)",
                    FitTarget::None, -kBig, kBig)
            .number("ceil_bits", &MultiplierCoeffs::ceil_bits, "LUT multiplier: inputs a LUT takes", FitTarget::None,
                    1, 1024)
            .number("k_sum", &MultiplierCoeffs::k_sum, "LUT multiplier: k_sum * s", FitTarget::None, -kBig, kBig)
            .number("k_prod", &MultiplierCoeffs::k_prod, "LUT multiplier: k_prod * a * b", FitTarget::None, -kBig, kBig)
            .number("k_const", &MultiplierCoeffs::k_const, "LUT multiplier: a constant", FitTarget::None, -kBig, kBig)
            .number("dsp_a_bits", &MultiplierCoeffs::dsp_a_bits, "DSP multiplier port A width", FitTarget::None, 1, 128)
            .number("dsp_b_bits", &MultiplierCoeffs::dsp_b_bits, "DSP multiplier port B width", FitTarget::None, 1, 128),
         [](ResourceModel& m) -> void* { return &m.multiplier; }},
        {SectionSchema<FifoCoeffs>("fifo")
            .number("auto_srl_max_depth", &FifoCoeffs::auto_srl_max_depth,
                    "a shift register (SRL) at or below this depth (words)", FitTarget::None, 0, 1 << 30)
            .number("auto_srl_max_bits", &FifoCoeffs::auto_srl_max_bits,
                    "... or at or below this many bits (depth x width); a memory above both", FitTarget::None, 0, 1e12)
            .number("srl_depth", &FifoCoeffs::srl_depth, "words a shift-register LUT holds", FitTarget::None, 1, 1 << 20)
            .number("ctrl_lut_per_addr_bit", &FifoCoeffs::ctrl_lut_per_addr_bit, "control LUTs an address bit")
            .number("ctrl_ff_per_addr_bit", &FifoCoeffs::ctrl_ff_per_addr_bit, "control FFs an address bit")
            .number("output_ff_per_bit", &FifoCoeffs::output_ff_per_bit, "FFs a bit of the output register")
            .number("base_lut", &FifoCoeffs::base_lut, "LUTs a FIFO")
            .number("base_ff", &FifoCoeffs::base_ff, "FFs a FIFO"),
         [](ResourceModel& m) -> void* { return &m.fifo; }},
        {SectionSchema<BandCoeffs>("band")
            .number("lut_low", &BandCoeffs::lut_low, "lowest measured / model LUT ratio", FitTarget::None, 0, 100)
            .number("lut_high", &BandCoeffs::lut_high, "highest measured / model LUT ratio", FitTarget::None, 0, 100)
            .number("ff_low", &BandCoeffs::ff_low, "lowest measured / model FF ratio", FitTarget::None, 0, 100)
            .number("ff_high", &BandCoeffs::ff_high, "highest measured / model FF ratio", FitTarget::None, 0, 100)
            .number("bram18_low", &BandCoeffs::bram18_low, "lowest measured / model BRAM18 ratio", FitTarget::None, 0, 100)
            .number("bram18_high", &BandCoeffs::bram18_high, "highest measured / model BRAM18 ratio", FitTarget::None, 0,
                    100)
            .number("lutram_low", &BandCoeffs::lutram_low, "lowest measured / model LUTRAM ratio", FitTarget::None, 0, 100)
            .number("lutram_high", &BandCoeffs::lutram_high, "highest measured / model LUTRAM ratio", FitTarget::None, 0,
                    100)
            .number("dsp_low", &BandCoeffs::dsp_low, "lowest measured / model DSP ratio", FitTarget::None, 0, 100)
            .number("dsp_high", &BandCoeffs::dsp_high, "highest measured / model DSP ratio", FitTarget::None, 0, 100),
         [](ResourceModel& m) -> void* { return &m.band; }},
        {SectionSchema<Resources>("shell")
            .number("lut", &Resources::lut, "LUTs of the shell (AXI DMA, interconnect, PS glue)")
            .number("ff", &Resources::ff, "FFs of the shell")
            .number("bram18", &Resources::bram18, "RAMB18s of the shell")
            .number("lutram", &Resources::lutram, "LUTs as memory of the shell")
            .number("dsp", &Resources::dsp, "DSPs of the shell"),
         [](ResourceModel& m) -> void* { return &m.shell; }},
    };
    return s;
}

}  // namespace

ResourceModel load_resource_model(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    ResourceModel m;
    m.file = path;
    m.name = root.text("name");
    m.safe_fraction = req(root, "safe_fraction", 0.01, 1.0);
    for (const auto& section : shared_sections()) read_section(root, section.schema, section.target(m));
    if (m.shell.lutram > m.shell.lut)
        throw InputError(root.child("shell").where("lutram") + ": " + std::to_string(m.shell.lutram) +
                         " LUTs as memory, more than the shell's " + std::to_string(m.shell.lut) + " LUTs");
    const Resources low = m.band.low(), high = m.band.high();
    for (std::size_t i = 0; i < Resources::kCount; ++i)
        if (low[i] > high[i])
            throw InputError(root.child("band").where(std::string(Resources::kNames[i]) + "_low") + ": " +
                             std::to_string(low[i]) + " is above " + Resources::kNames[i] + "_high " +
                             std::to_string(high[i]) + "; expected low <= high");
    for (const graph::StageKindDescriptor* kind : graph::all_stage_kinds()) {
        const CoefficientSection section = kind->resources->coefficients();
        std::any& data = m.stages[section.name] = section.make();
        read_section(root, section, section.data(data));
    }
    root.reject_unknown_keys();
    return m;
}

std::vector<Device> load_devices(const std::string& path) {
    io::ConfigNode root = io::ConfigNode::load(path);
    std::vector<Device> out;
    auto list = root.child("devices");
    for (auto& n : list.items()) {
        Device d;
        d.file = path;
        d.name = n.text("name");
        d.part = n.text("part");
        d.board = n.text("board");
        d.source = n.text("source");
        d.lut = req(n, "lut", 1);
        d.ff = req(n, "ff", 1);
        d.bram18 = req(n, "bram18");
        d.lutram = req(n, "lutram");
        d.dsp = req(n, "dsp");
        d.uram = n.number("uram", 0, 0, kBig);
        n.reject_unknown_keys();
        if (d.lutram > d.lut)
            throw InputError(n.where("lutram") + ": " + std::to_string((long long)d.lutram) +
                             " LUTRAM-capable LUTs, more than the device's " + std::to_string((long long)d.lut));
        for (const auto& o : out)
            if (ascii_lower(o.name) == ascii_lower(d.name) || ascii_lower(o.part) == ascii_lower(d.part))
                throw InputError(n.where("name") + ": device '" + d.name + "' (" + d.part +
                                 ") listed twice (also '" + o.name + "', " + o.part + ")");
        out.push_back(std::move(d));
    }
    if (out.empty()) throw InputError(list.where() + ": no devices listed");
    root.reject_unknown_keys();
    return out;
}

const Device& find_device(const std::vector<Device>& devices, const std::string& name) {
    const std::string q = ascii_lower(name);
    for (const auto& d : devices)
        if (ascii_lower(d.name) == q || ascii_lower(d.part) == q) return d;
    // A full part number (package, speed grade) matches the longest device part it starts with.
    const Device* best = nullptr;
    for (const auto& d : devices)
        if (!d.part.empty() && q.rfind(ascii_lower(d.part), 0) == 0 && (!best || d.part.size() > best->part.size()))
            best = &d;
    if (best) return *best;
    std::string known;
    for (const auto& d : devices) known += (known.empty() ? "" : ", ") + d.name + " (" + d.part + ")";
    const std::string table = devices.empty() || devices.front().file.empty() ? "the device table" : devices.front().file;
    throw InputError("device '" + name + "': not in " + table + "; known devices: " + known);
}

std::string default_resource_model_path() { return std::string(HLS4PC_SOURCE_DIR) + "/hw_config/resource_model.yaml"; }
std::string default_devices_path() { return std::string(HLS4PC_SOURCE_DIR) + "/hw_config/devices.yaml"; }

}  // namespace hls4pc::resources
