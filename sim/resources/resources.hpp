// FPGA resources (LUT, FF, BRAM18, LUTRAM, DSP) and the data the resource models read: the
// coefficients (hw_config/resource_model.yaml) and the device table (hw_config/devices.yaml).
// Every coefficient lives in the data file — the structs below only give them names; the
// loaders require every field and reject unknown ones. docs/resources.md explains each model.
#pragma once

#include <any>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hls4pc::resources {

// One bill of resources. `lut` counts every LUT, those used as memory included (Vivado's
// "Slice LUTs"); `lutram` is the part of `lut` used as distributed RAM or shift registers
// ("LUT as Memory"), which must also fit the device's LUTRAM-capable (SLICEM) LUTs.
// `bram18` in RAMB18 units: a RAMB36 tile holds two, so BRAM36 = ceil(bram18 / 2) (bram36()).
struct Resources {
    double lut = 0, ff = 0, bram18 = 0, lutram = 0, dsp = 0;
    // The five quantities in one order, for code that treats them alike (budgets,
    // utilisation, over-budget lists): r[i] is the field kFields[i], named kNames[i].
    static constexpr std::size_t kCount = 5;
    static constexpr std::array<double Resources::*, kCount> kFields{&Resources::lut, &Resources::ff, &Resources::bram18,
                                                                     &Resources::lutram, &Resources::dsp};
    static constexpr std::array<const char*, kCount> kNames{"lut", "ff", "bram18", "lutram", "dsp"};
    double operator[](std::size_t i) const { return this->*kFields[i]; }
    double& operator[](std::size_t i) { return this->*kFields[i]; }
    Resources& operator+=(const Resources& o);
    double bram36() const { return std::ceil(std::ceil(bram18 - 1e-9) / 2); }
};
Resources operator+(Resources a, const Resources& b);
Resources operator*(double k, Resources r);

struct Device {
    std::string name;    // "zc706"
    std::string part;    // "xc7z045"
    std::string board;   // "ZC706 Evaluation Kit (xc7z045ffg900-2)"
    std::string source;  // where the figures come from (data sheet, table)
    double lut = 0, ff = 0, bram18 = 0, lutram = 0, dsp = 0;
    double uram = 0;     // listed for UltraScale+ parts; no model uses it
    std::string file;    // the device table it came from (error messages)
    Resources capacity() const { return Resources{lut, ff, bram18, lutram, dsp}; }
};

// ---- coefficients (one struct per section of resource_model.yaml; the stage kinds' own in
// resources/stage_coefficients.hpp) ----------------------------------------------------------

// Memories: distributed RAM granularity and the ram_style "auto" rule.
struct MemoryCoeffs {
    double lutram_depth = 0;           // words one LUT column holds (RAM64X1: 64)
    double lutram_luts_per_bit = 0;    // LUTs per bit of width per lutram_depth words
    double auto_lutram_max_depth = 0;  // "auto": LUTRAM at or below this depth, else BRAM
    // Arrays partitioned `complete` (registers) and indexed by a variable: a multiplexer per
    // read and a write mux and enable decoder per register (register_array_resources).
    double mux_lut_per_input = 0;      // LUTs a bit per input of a wide mux (UG474: 16:1 in 4 LUT6 + F7/F8)
    double decode_bits_per_lut = 1;    // index bits one LUT of a write-enable decoder compares
};

// A multiplier of a x b bits in LUTs, s = a + b:
//   k_ceil * s * ceil(s / ceil_bits) + k_sum * s + k_prod * a * b + k_const
// (FINN's MVAU estimator: k_ceil 2, ceil_bits 6, k_sum -1). In DSPs: tiles of
// dsp_a_bits x dsp_b_bits (DSP48E1: 25 x 18), the cheaper orientation.
struct MultiplierCoeffs {
    double k_ceil = 0, ceil_bits = 1, k_sum = 0, k_prod = 0, k_const = 0;
    double dsp_a_bits = 25, dsp_b_bits = 18;
};

// HLS's FIFO binding (Vitis HLS config_storage fifo -impl autosrl): a shift register when
// depth <= auto_srl_max_depth or depth * width <= auto_srl_max_bits, else a memory, which the
// memory rule (MemoryCoeffs, "auto") puts in LUTRAM or BRAM.
struct FifoCoeffs {
    double auto_srl_max_depth = 0;   // SRL at or below this depth (UG1399: 2)
    double auto_srl_max_bits = 0;    // ... or at or below this many bits, depth x width (UG1399: 1024)
    double srl_depth = 0;            // words a shift-register LUT holds (SRLC32E: 32)
    double ctrl_lut_per_addr_bit = 0;
    double ctrl_ff_per_addr_bit = 0;
    double output_ff_per_bit = 0;    // the output register
    double base_lut = 0, base_ff = 0;
};

// How far a real implementation may lie from the model: per resource the lowest and highest
// measured / model ratio the evidence shows (docs/resources.md, "Uncertainty"). The band of
// an estimate x is [low * x, high * x].
struct BandCoeffs {
    double lut_low = 1, lut_high = 1, ff_low = 1, ff_high = 1, bram18_low = 1, bram18_high = 1;
    double lutram_low = 1, lutram_high = 1, dsp_low = 1, dsp_high = 1;
    Resources low() const { return Resources{lut_low, ff_low, bram18_low, lutram_low, dsp_low}; }
    Resources high() const { return Resources{lut_high, ff_high, bram18_high, lutram_high, dsp_high}; }
};

struct ResourceModel {
    std::string file;
    std::string name;
    double safe_fraction = 0.8;
    BandCoeffs band;
    MemoryCoeffs memory;
    MultiplierCoeffs multiplier;
    FifoCoeffs fifo;
    Resources shell;  // AXI DMA, interconnect, Zynq PS glue: fixed
    // Each stage kind's coefficients by kind name: the struct its resource model's schema
    // fills (resources/stage_coefficients.hpp for the built-in kinds).
    std::map<std::string, std::any> stages;

    // A kind's coefficients; std::logic_error when absent or of another type.
    template <class T>
    const T& stage(const std::string& kind) const {
        auto it = stages.find(kind);
        const T* p = it == stages.end() ? nullptr : std::any_cast<T>(&it->second);
        if (!p) throw std::logic_error("resource model '" + name + "': no coefficients for stage kind '" + kind + "'");
        return *p;
    }
    // The same for writing; a default-constructed struct when absent (models set in code).
    template <class T>
    T& stage(const std::string& kind) {
        auto& a = stages[kind];
        if (!a.has_value()) a = T{};
        return std::any_cast<T&>(a);
    }
};

// Loaders: every field required, unknown fields refused; errors name the file and field.
ResourceModel load_resource_model(const std::string& path);
std::vector<Device> load_devices(const std::string& path);
// By name or part, case-insensitive; a full part number with package and speed grade
// ("xc7z045ffg900-2") matches its device. Throws InputError listing the known devices.
const Device& find_device(const std::vector<Device>& devices, const std::string& name);

std::string default_resource_model_path();  // HLS4PC_SOURCE_DIR/hw_config/resource_model.yaml
std::string default_devices_path();         // HLS4PC_SOURCE_DIR/hw_config/devices.yaml

// ---- memory primitives ---------------------------------------------------------------------

// RAMB18 primitives for a memory of `depth` words of `width_bits` (simple dual port, one
// read and one write a cycle). The RAMB18 aspect ratios (UG473, 7-series; the same in
// UltraScale+ RAMB18E2): 16Kx1, 8Kx2, 4Kx4, 2Kx9, 1Kx18, 512x36. For each ratio w x d the
// memory needs ceil(width/w) * ceil(depth/d) primitives; the cheapest ratio wins (a memory
// is tiled with one ratio, as FINN's estimator and Vivado's inference do). 0 when width or
// depth is 0.
std::uint64_t bram18_for(std::uint64_t width_bits, std::uint64_t depth);

// LUTs of a distributed RAM of depth x width (memory.lutram_depth words a LUT column).
double lutram_luts(const MemoryCoeffs& m, std::uint64_t width_bits, std::uint64_t depth);

// An array of `entries` words of `width_bits` partitioned `complete` (one register a word)
// and indexed by a variable: entries x width FFs; a (entries:1) mux a bit for each of
// `read_sites` concurrent reads; for each register a (write_sites:1) data mux a bit (its
// clock enable holds) and an enable decoder a write site. `note` says what was counted.
Resources register_array_resources(const MemoryCoeffs& m, std::uint64_t width_bits, std::uint64_t entries,
                                   std::uint64_t read_sites, std::uint64_t write_sites, std::string* note = nullptr);
// LUTs of an n:1 mux of one bit (0 for n <= 1).
double mux_luts(const MemoryCoeffs& m, std::uint64_t inputs);

// A memory as the ram_style asks: "block" -> BRAM, "distributed" -> LUTRAM, "auto" ->
// LUTRAM at or below memory.auto_lutram_max_depth, else BRAM. `banks` identical copies.
// Returns its resources; `note` (when given) says what was chosen and why.
Resources memory_resources(const MemoryCoeffs& m, const std::string& ram_style, std::uint64_t width_bits,
                           std::uint64_t depth, std::uint64_t banks = 1, std::string* note = nullptr);

// A multiplier of a x b bits: LUTs (LUT implementation) and DSP tiles (DSP implementation).
double multiplier_luts(const MultiplierCoeffs& c, int a_bits, int b_bits);
double multiplier_dsps(const MultiplierCoeffs& c, int a_bits, int b_bits);

int ceil_log2(std::uint64_t x);  // bits to address x words (0 for x <= 1)

// Counts as every report prints and writes them: whole numbers (BRAM rounded up to whole
// blocks), "305,426" with thousands separators in text.
long long whole_count(double v, bool bram = false);
std::string count_text(double v, bool bram = false);

}  // namespace hls4pc::resources
