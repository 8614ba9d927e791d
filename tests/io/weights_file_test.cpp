// The weights file: a round trip keeps every raw, format and float; every broken file is
// an error naming the file and the dataset or attribute; the builder takes a file's raws
// and formats and refuses one that does not fit the model, naming the first layer.
#include <catch2/catch.hpp>

#include <H5Cpp.h>

#include <cmath>
#include <fstream>

#include "accuracy/evaluation.hpp"
#include "graph/builder.hpp"
#include "io/weights_file.hpp"
#include "pipeline/pipeline_fixtures.hpp"
#include "util/error.hpp"

using namespace hls4pc;
using Catch::Matchers::Contains;
using testsupport::ScratchDir;

namespace {

io::WeightsFile small_file() {
    io::WeightsFile w;
    w.model = "m";
    w.source = "test";
    w.point_format = fx::Format::parse("ap_fixed<8,1,AP_RND_CONV,AP_SAT>");
    io::LayerWeights l;
    l.out_channels = 2;
    l.in_channels = 3;
    l.weight = {1, -2, 3, 127, -128, 0};
    l.bias = {5, -6};
    l.weight_format = fx::Format::parse("ap_fixed<8,1>");
    l.bias_format = fx::Format::parse("ap_fixed<16,4,AP_RND_CONV,AP_SAT>");
    l.output_format = fx::Format::parse("ap_fixed<8,3>");
    l.weight_float = {0.1f, -0.2f, 0.3f, 0.99f, -1.f, 0.f};
    l.bias_float = {0.5f, -0.25f};
    w.layers["embed"] = l;
    w.geo["s1"] = {{1.f, 2.f}, {0.f, -1.f}};
    return w;
}

std::string load_error(const std::string& path) {
    try {
        io::load_weights_file(path);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

// Rewrites one dataset or attribute of a valid file.
void edit(const std::string& path, const std::function<void(H5::H5File&)>& f) {
    H5::H5File file(path, H5F_ACC_RDWR);
    f(file);
}

}  // namespace

TEST_CASE("weights file: a round trip keeps raws, formats and floats", "[io][weights]") {
    ScratchDir dir("weights-roundtrip");
    const auto w = small_file();
    io::write_weights_file(dir.file("w.h5"), w);
    const auto r = io::load_weights_file(dir.file("w.h5"));
    CHECK(r.model == "m");
    CHECK(r.point_format->str() == w.point_format->str());
    const auto& l = r.layers.at("embed");
    CHECK(l.weight == w.layers.at("embed").weight);
    CHECK(l.bias == w.layers.at("embed").bias);
    CHECK(l.weight_format.str() == "ap_fixed<8,1>");
    CHECK(l.bias_format.str() == "ap_fixed<16,4,AP_RND_CONV,AP_SAT>");
    CHECK(l.output_format->str() == "ap_fixed<8,3>");
    CHECK_FALSE(l.input_format);
    CHECK(l.weight_float == w.layers.at("embed").weight_float);
    CHECK(r.geo.at("s1").alpha == std::vector<float>{1.f, 2.f});
    CHECK_FALSE(std::filesystem::exists(dir.file("w.h5.tmp." + std::to_string(::getpid()))));
}

TEST_CASE("weights file: without floats, the raws alone; float arrays still checked for shape", "[io][weights]") {
    ScratchDir dir("weights-nofloats");
    const auto w = small_file();
    io::write_weights_file(dir.file("w.h5"), w);
    io::WeightsReadOptions raws_only;
    raws_only.floats = false;
    const auto r = io::load_weights_file(dir.file("w.h5"), raws_only);
    const auto& l = r.layers.at("embed");
    CHECK(l.weight == w.layers.at("embed").weight);
    CHECK(l.bias == w.layers.at("embed").bias);
    CHECK(l.weight_float.empty());
    CHECK(l.bias_float.empty());
    // A float array of the wrong shape is an error either way (only its values are not read).
    const std::string bad = dir.file("shape.h5");
    std::filesystem::copy_file(dir.file("w.h5"), bad);
    {
        H5::H5File f(bad, H5F_ACC_RDWR);
        f.unlink("/layers/embed/bias_float");
        const float v[3] = {1.f, 2.f, 3.f};
        const hsize_t d[1] = {3};
        f.createDataSet("/layers/embed/bias_float", H5::PredType::NATIVE_FLOAT, H5::DataSpace(1, d))
            .write(v, H5::PredType::NATIVE_FLOAT);
    }
    std::string error = "(no error)";
    try {
        io::load_weights_file(bad, raws_only);
    } catch (const InputError& e) {
        error = e.what();
    }
    CHECK_THAT(error, Contains("/layers/embed/bias_float") && Contains("shape"));
}

TEST_CASE("weights file: broken files are errors naming file and dataset", "[io][weights]") {
    ScratchDir dir("weights-bad");
    const std::string good = dir.file("good.h5");
    io::write_weights_file(good, small_file());
    auto copy = [&](const std::string& name) {
        std::filesystem::copy_file(good, dir.file(name));
        return dir.file(name);
    };
    CHECK_THAT(load_error(dir.file("missing.h5")), Contains("missing.h5") && Contains("no such"));
    std::ofstream(dir.file("text.h5")) << "not hdf5\n";
    CHECK_THAT(load_error(dir.file("text.h5")), Contains("text.h5") && Contains("not an HDF5 file"));
    {
        const std::string p = copy("truncated.h5");
        std::filesystem::resize_file(p, 600);
        CHECK_THAT(load_error(p), Contains("truncated.h5"));
    }
    {
        const std::string p = copy("schema.h5");
        edit(p, [](H5::H5File& f) {
            H5::Group root = f.openGroup("/");
            root.removeAttr("schema");
            H5::StrType t(H5::PredType::C_S1, 5);
            root.createAttribute("schema", t, H5::DataSpace(H5S_SCALAR)).write(t, std::string("other"));
        });
        CHECK_THAT(load_error(p), Contains("schema.h5") && Contains("'other'") && Contains("hls4pc-weights/1"));
    }
    {
        const std::string p = copy("nobias.h5");
        edit(p, [](H5::H5File& f) { f.unlink("/layers/embed/bias"); });
        CHECK_THAT(load_error(p), Contains("/layers/embed/bias") && Contains("missing dataset"));
    }
    {
        const std::string p = copy("range.h5");
        edit(p, [](H5::H5File& f) {
            f.unlink("/layers/embed/weight");
            const std::int64_t v[6] = {1, 2, 3, 4, 5, 300};
            const hsize_t d[2] = {2, 3};
            f.createDataSet("/layers/embed/weight", H5::PredType::NATIVE_INT64, H5::DataSpace(2, d))
                .write(v, H5::PredType::NATIVE_INT64);
        });
        CHECK_THAT(load_error(p), Contains("/layers/embed/weight") && Contains("300") && Contains("ap_fixed<8,1>"));
    }
    {
        const std::string p = copy("shape.h5");
        edit(p, [](H5::H5File& f) {
            f.unlink("/layers/embed/bias");
            const std::int64_t v[3] = {1, 2, 3};
            const hsize_t d[1] = {3};
            f.createDataSet("/layers/embed/bias", H5::PredType::NATIVE_INT64, H5::DataSpace(1, d))
                .write(v, H5::PredType::NATIVE_INT64);
        });
        CHECK_THAT(load_error(p), Contains("/layers/embed/bias") && Contains("[3]") && Contains("[2]"));
    }
    {
        const std::string p = copy("nan.h5");
        edit(p, [](H5::H5File& f) {
            f.unlink("/layers/embed/bias_float");
            const float v[2] = {1.f, std::nanf("")};
            const hsize_t d[1] = {2};
            f.createDataSet("/layers/embed/bias_float", H5::PredType::NATIVE_FLOAT, H5::DataSpace(1, d))
                .write(v, H5::PredType::NATIVE_FLOAT);
        });
        CHECK_THAT(load_error(p), Contains("/layers/embed/bias_float") && Contains("not finite"));
    }
    {
        const std::string p = copy("format.h5");
        edit(p, [](H5::H5File& f) {
            H5::Group g = f.openGroup("/layers/embed");
            g.removeAttr("weight_format");
            H5::StrType t(H5::PredType::C_S1, 12);
            g.createAttribute("weight_format", t, H5::DataSpace(H5S_SCALAR)).write(t, std::string("ap_fixd<8,1>"));
        });
        CHECK_THAT(load_error(p), Contains("/layers/embed") && Contains("weight_format") && Contains("ap_fixd"));
    }
}

TEST_CASE("builder: a weights file's raws and formats are used, misfits are named", "[io][weights][pipeline]") {
    ScratchDir dir("weights-builder");
    const auto model = graph::load_model_spec(testsupport::write_text(dir, "model.yaml", testsupport::tiny_model_yaml()));
    const auto hw = graph::load_hw_spec(testsupport::write_text(dir, "hw.yaml", testsupport::tiny_hw_yaml()));
    graph::BuildOptions random;
    random.seed = 3;
    const graph::Graph g = graph::build_graph(model, hw, random);
    // The graph's own weights as a file, with one layer's output format changed.
    io::WeightsFile w = accuracy::dequantized_weights(g);
    w.file = dir.file("w.h5");
    w.layers.at("fc1").output_format = fx::Format::parse("ap_fixed<8,5,AP_RND_CONV,AP_SAT>");
    graph::BuildOptions from_file;
    from_file.weights_file = &w;
    const graph::Graph h = graph::build_graph(model, hw, from_file);
    for (const auto& s : g.stages)  // by name: h has fc1.requant after fc1
        if (s.weights) CHECK(s.weights->weight_mem == h.stages[h.stage_index(s.name)].weights->weight_mem);
    CHECK(h.weights_source == w.file);
    // The library's FCMac cannot round to even and saturate: fc1 emits its accumulator and
    // fc1.requant converts into the file's output format (library: requant, the default).
    const auto& fc1 = std::get<kernels::MvauConfig>(h.stages[h.stage_index("fc1")].config);
    CHECK(fc1.output.width == fc1.acc.width);
    const auto& rq = std::get<kernels::RequantConfig>(h.stages[h.stage_index("fc1.requant")].config);
    CHECK(rq.output.str() == "ap_fixed<8,5,AP_RND_CONV,AP_SAT>");
    // The ReLU after it carries that format on to the next layer's input.
    CHECK(std::get<kernels::ReluConfig>(h.stages[h.stage_index("fc1.relu")].config).output.str() == rq.output.str());
    CHECK(std::get<kernels::MvauConfig>(h.stages[h.stage_index("fc2")].config).input.str() == rq.output.str());

    auto error = [&](io::WeightsFile bad) {
        graph::BuildOptions b;
        b.weights_file = &bad;
        try {
            graph::build_graph(model, hw, b);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    {
        auto bad = w;
        bad.layers.erase("s1.pre0.net1");
        CHECK_THAT(error(bad), Contains("w.h5") && Contains("no weights for layer 's1.pre0.net1'"));
    }
    {
        auto bad = w;
        bad.layers["s9.transfer"] = bad.layers.at("fc1");
        CHECK_THAT(error(bad), Contains("/layers/s9.transfer") && Contains("no layer of that name"));
    }
    {
        auto bad = w;
        auto& l = bad.layers.at("s1.transfer");
        l.in_channels = 8;
        l.weight.resize((std::size_t)l.out_channels * 8);
        CHECK_THAT(error(bad), Contains("/layers/s1.transfer/weight") && Contains("[16, 8]") && Contains("[16, 16]"));
    }
    {
        // fc2 reads fc1's output: an input format other than fc1's output cannot be.
        auto bad = w;
        bad.layers.at("fc2").input_format = fx::Format::parse("ap_fixed<8,2>");
        CHECK_THAT(error(bad), Contains("/layers/fc2 input_format ap_fixed<8,2>") && Contains("differs"));
    }
    {
        auto hw2 = graph::load_hw_spec(testsupport::write_text(
            dir, "hw2.yaml",
            testsupport::tiny_hw_yaml("  fc1: {pe: 2, simd: 1, formats: {output: \"ap_fixed<8,4>\"}}\n")));
        graph::BuildOptions b;
        b.weights_file = &w;
        try {
            graph::build_graph(model, hw2, b);
            FAIL("built");
        } catch (const InputError& e) {
            CHECK_THAT(std::string(e.what()), Contains("fc1") && Contains("disagrees") && Contains("ap_fixed<8,5"));
        }
    }
}
