// The data files: the bundled model and device table load; a misspelt, missing or
// out-of-range field is an error naming the file and the field; devices are found by name
// or part, case-insensitively, and an unknown one names the known devices.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "pipeline/pipeline_fixtures.hpp"
#include "resources/resources.hpp"
#include "resources/stage_coefficients.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using namespace hls4pc::resources;
using testsupport::ScratchDir;

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}

std::string model_error(const std::string& text) {
    ScratchDir dir("resource-model");
    const std::string path = testsupport::write_text(dir, "model.yaml", text);
    try {
        load_resource_model(path);
    } catch (const InputError& e) {
        const std::string msg = e.what();
        CHECK(msg.find(path) != std::string::npos);  // names the file
        return msg;
    }
    return "(no error)";
}

std::string devices_error(const std::string& text) {
    ScratchDir dir("devices");
    const std::string path = testsupport::write_text(dir, "devices.yaml", text);
    try {
        load_devices(path);
    } catch (const InputError& e) {
        const std::string msg = e.what();
        CHECK(msg.find(path) != std::string::npos);
        return msg;
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("resources: the bundled resource model and device table load", "[resources][data]") {
    const ResourceModel m = load_resource_model(default_resource_model_path());
    CHECK(!m.name.empty());
    CHECK(m.safe_fraction == Approx(0.8));
    CHECK(m.fifo.auto_srl_max_bits == 1024);
    CHECK(m.memory.lutram_depth == 64);
    CHECK(m.stage<resources::GrouperCoeffs>("grouper").ram_style == "auto");
    CHECK(m.shell.lut > 0);

    const auto devices = load_devices(default_devices_path());
    const Device& z = find_device(devices, "xc7z045");
    CHECK(z.name == "zc706");
    CHECK(z.lut == 218600);
    CHECK(z.ff == 437200);
    CHECK(z.bram18 == 1090);
    CHECK(z.lutram == 70400);
    CHECK(z.dsp == 900);
    CHECK(z.source.find("DS190") != std::string::npos);
    for (const char* name : {"zcu102", "zcu104", "ultra96v2"}) {
        const Device& d = find_device(devices, name);
        CHECK(d.lut > 0);
        CHECK(d.ff == 2 * d.lut);  // Zynq UltraScale+ CLBs: two flip-flops a LUT
        CHECK(d.bram18 > 0);
        CHECK(d.lutram < d.lut);
        CHECK(d.source.find("DS891") != std::string::npos);
    }
    CHECK(find_device(devices, "xczu9eg").bram18 == 1824);
    CHECK(find_device(devices, "xczu7ev").dsp == 1728);
    CHECK(find_device(devices, "xczu3eg").lut == 70560);
}

TEST_CASE("resources: find_device: name or part, any case, full part numbers", "[resources][data]") {
    const auto devices = load_devices(default_devices_path());
    CHECK(find_device(devices, "ZC706").part == "xc7z045");
    CHECK(find_device(devices, "XC7Z045").name == "zc706");
    CHECK(find_device(devices, "xc7z045ffg900-2").name == "zc706");
    CHECK(find_device(devices, "xczu3eg-sbva484-1-e").name == "ultra96v2");
    CHECK(find_device(devices, "Ultra96V2").part == "xczu3eg");
    try {
        find_device(devices, "vc707");
        FAIL("no error");
    } catch (const InputError& e) {
        const std::string msg = e.what();
        CHECK(msg.find("vc707") != std::string::npos);
        CHECK(msg.find(default_devices_path()) != std::string::npos);
        for (const char* known : {"zc706 (xc7z045)", "zcu102 (xczu9eg)", "zcu104 (xczu7ev)", "ultra96v2 (xczu3eg)"})
            CHECK(msg.find(known) != std::string::npos);
    }
}

TEST_CASE("resources: resource model errors name the file and the field", "[resources][data]") {
    const std::string text = read_text(default_resource_model_path());
    REQUIRE(model_error(text) == "(no error)");

    // A misspelt coefficient: the one expected is missing.
    std::string msg = model_error(replaced(text, "  lut_scale: 1.1", "  lut_scael: 1.1"));
    CHECK(msg.find("mvau.lut_scale") != std::string::npos);
    CHECK(msg.find("missing") != std::string::npos);
    // An extra one.
    msg = model_error(replaced(text, "  lut_scale: 1.1", "  lut_scale: 1.1\n  bogus: 3"));
    CHECK(msg.find("mvau.bogus") != std::string::npos);
    CHECK(msg.find("unknown field") != std::string::npos);
    // A missing coefficient.
    msg = model_error(replaced(text, "  auto_srl_max_bits: 1024", ""));
    CHECK(msg.find("fifo.auto_srl_max_bits") != std::string::npos);
    CHECK(msg.find("missing") != std::string::npos);
    // Out of range / not a number.
    msg = model_error(replaced(text, "safe_fraction: 0.8", "safe_fraction: 2"));
    CHECK(msg.find("safe_fraction") != std::string::npos);
    CHECK(msg.find("'2'") != std::string::npos);
    msg = model_error(replaced(text, "  base_lut: 300", "  base_lut: lots"));
    CHECK(msg.find("mvau.base_lut") != std::string::npos);
    CHECK(msg.find("lots") != std::string::npos);
    // A choice.
    msg = model_error(replaced(text, "  ram_style: auto            # its arrays", "  ram_style: carry           # its arrays"));
    CHECK(msg.find("grouper.ram_style") != std::string::npos);
    CHECK(msg.find("block, distributed, auto") != std::string::npos);
    // A band whose low end is above its high end.
    msg = model_error(replaced(text, "  lut_low: 0.8", "  lut_low: 1.5"));
    CHECK(msg.find("band.lut_low") != std::string::npos);
    CHECK(msg.find("expected low <= high") != std::string::npos);
    // An unknown section.
    msg = model_error(text + "\nurs: {base_lut: 1}\n");
    CHECK(msg.find("'urs'") != std::string::npos);
}

TEST_CASE("resources: device table errors name the file and the field", "[resources][data]") {
    const std::string text = read_text(default_devices_path());
    REQUIRE(devices_error(text) == "(no error)");
    std::string msg = devices_error(replaced(text, "    dsp: 900\n", "    dsp: 900\n    dsp48: 900\n"));
    CHECK(msg.find("devices[0].dsp48") != std::string::npos);
    msg = devices_error(replaced(text, "    lut: 218600\n", ""));
    CHECK(msg.find("devices[0].lut") != std::string::npos);
    CHECK(msg.find("missing") != std::string::npos);
    msg = devices_error(replaced(text, "    lutram: 70400", "    lutram: 300000"));
    CHECK(msg.find("devices[0].lutram") != std::string::npos);
    msg = devices_error(replaced(text, "name: zcu104", "name: ZC706"));
    CHECK(msg.find("listed twice") != std::string::npos);
}
