#include "io/weights_file.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "fixed/quantize.hpp"
#include "io/hdf5_errors.hpp"
#include "util/file_stamp.hpp"
#include "util/error.hpp"
#include "util/interrupt_cleanup.hpp"

namespace hls4pc::io {

namespace {

constexpr const char* kSchema = "hls4pc-weights/1";

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
    throw InputError(file + ": " + where + ": " + what);
}

std::string read_string_attr(const H5::H5Object& obj, const std::string& name, const std::string& file,
                             const std::string& where) {
    if (!obj.attrExists(name)) fail(file, where, "missing attribute '" + name + "'");
    H5::Attribute a = obj.openAttribute(name);
    if (a.getTypeClass() != H5T_STRING) fail(file, where, "attribute '" + name + "' is not a string");
    // One string, not an array of them (HDF5's C++ read of a variable-length string array
    // into one std::string would write past its buffer).
    if (a.getSpace().getSimpleExtentNpoints() != 1)
        fail(file, where, "attribute '" + name + "' holds " + std::to_string(a.getSpace().getSimpleExtentNpoints()) +
                              " strings, expected one");
    std::string s;
    a.read(a.getStrType(), s);
    return s;
}

std::optional<std::string> optional_string_attr(const H5::H5Object& obj, const std::string& name,
                                                const std::string& file, const std::string& where) {
    if (!obj.attrExists(name)) return std::nullopt;
    return read_string_attr(obj, name, file, where);
}

fx::Format parse_format(const std::string& text, const std::string& file, const std::string& where) {
    try {
        return fx::Format::parse(text);
    } catch (const InputError& e) {
        fail(file, where, e.what());
    }
}

std::string dims_text(const std::vector<hsize_t>& d) {
    std::string s = "[";
    for (std::size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + std::to_string(d[i]);
    return s + "]";
}

std::vector<hsize_t> dims_of(const H5::DataSet& d) {
    H5::DataSpace s = d.getSpace();
    if (!s.isSimple()) return {};
    const int n = s.getSimpleExtentNdims();
    std::vector<hsize_t> dims((std::size_t)std::max(n, 0));
    if (!dims.empty()) s.getSimpleExtentDims(dims.data());
    return dims;
}

// Whether a dataset was declared but never written (it would read as its fill value).
bool never_written(const H5::DataSet& d) {
    H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
    if (H5Dget_space_status(d.getId(), &status) < 0) return false;
    return status == H5D_SPACE_STATUS_NOT_ALLOCATED;
}

// Elements of a dataset of these dims, checked against kMaxWeightsPerDataset before
// anything is allocated.
std::size_t checked_elements(const std::vector<hsize_t>& dims, const std::string& file, const std::string& where) {
    unsigned long long n = 1;
    for (auto x : dims) {
        if (x > kMaxWeightsPerDataset || (n *= x) > kMaxWeightsPerDataset)
            fail(file, where, "shape " + dims_text(dims) + " is more than " + std::to_string(kMaxWeightsPerDataset) +
                                  " values, expected a layer's weights");
    }
    return (std::size_t)n;
}

// Opens `name` in `g`, an InputError unless it is a dataset.
H5::DataSet open_dataset(const H5::Group& g, const std::string& name, const std::string& file, const std::string& where) {
    if (!g.nameExists(name)) fail(file, where + "/" + name, "missing dataset");
    if (g.childObjType(name) != H5O_TYPE_DATASET) fail(file, where + "/" + name, "is not a dataset (a group?)");
    return g.openDataSet(name);
}

// Opens `name` in `g`, an InputError unless it is a group.
H5::Group open_group(const H5::Group& g, const std::string& name, const std::string& file, const std::string& where) {
    if (g.childObjType(name) != H5O_TYPE_GROUP) fail(file, where, "is not a group, expected one group a layer or stage");
    return g.openGroup(name);
}

std::vector<std::int64_t> read_ints(const H5::Group& g, const std::string& name, const std::vector<hsize_t>& shape,
                                    const std::string& file, const std::string& where) {
    H5::DataSet d = open_dataset(g, name, file, where);
    if (d.getTypeClass() != H5T_INTEGER) fail(file, where + "/" + name, "expected an integer dataset (raws)");
    const auto dims = dims_of(d);
    if (dims != shape)
        fail(file, where + "/" + name, "shape " + dims_text(dims) + ", expected " + dims_text(shape));
    const std::size_t n = checked_elements(dims, file, where + "/" + name);
    if (n > 0 && never_written(d))
        fail(file, where + "/" + name, "shape " + dims_text(dims) + " but no stored values (declared, never written)");
    std::vector<std::int64_t> v(n);
    if (n > 0) d.read(v.data(), H5::PredType::NATIVE_INT64);
    return v;
}

std::vector<float> read_floats(const H5::Group& g, const std::string& name, const std::vector<hsize_t>& shape,
                               const std::string& file, const std::string& where, bool values = true) {
    H5::DataSet d = open_dataset(g, name, file, where);
    if (d.getTypeClass() != H5T_FLOAT) fail(file, where + "/" + name, "expected a float dataset");
    const auto dims = dims_of(d);
    if (!shape.empty() && dims != shape)
        fail(file, where + "/" + name, "shape " + dims_text(dims) + ", expected " + dims_text(shape));
    if (shape.empty() && dims.size() != 1)
        fail(file, where + "/" + name, "shape " + dims_text(dims) + ", expected one dimension [D]");
    const std::size_t n = checked_elements(dims, file, where + "/" + name);
    if (!values) return {};
    if (n > 0 && never_written(d))
        fail(file, where + "/" + name, "shape " + dims_text(dims) + " but no stored values (declared, never written)");
    std::vector<float> v(n);
    if (n > 0) d.read(v.data(), H5::PredType::NATIVE_FLOAT);
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) fail(file, where + "/" + name, "element " + std::to_string(i) + " is not finite");
    return v;
}

void check_raws(const std::vector<std::int64_t>& raws, const fx::Format& f, const std::string& file,
                const std::string& where) {
    const std::int64_t lo = f.is_signed ? -(std::int64_t)(1ULL << (f.width - 1)) : 0;
    const std::int64_t hi = f.is_signed ? (std::int64_t)((1ULL << (f.width - 1)) - 1) : (std::int64_t)((1ULL << f.width) - 1);
    for (std::size_t i = 0; i < raws.size(); ++i)
        if (raws[i] < lo || raws[i] > hi)
            fail(file, where, "raw " + std::to_string(raws[i]) + " at element " + std::to_string(i) + " is outside " +
                                  f.str() + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

}  // namespace

static WeightsFile load_weights_file_once(const std::string& path, const WeightsReadOptions& options);

WeightsFile load_weights_file(const std::string& path, const WeightsReadOptions& options) {
    silence_hdf5();
    if (!std::filesystem::exists(path)) throw InputError(path + ": no such weights file");
    return read_unchanged(path, "weights file", [&] { return load_weights_file_once(path, options); });
}

static WeightsFile load_weights_file_once(const std::string& path, const WeightsReadOptions& options) {
    WeightsFile w;
    w.file = path;
    try {
        if (!H5::H5File::isHdf5(path)) throw InputError(path + ": not an HDF5 file (expected a weights file, docs/weights-format.md)");
        H5::H5File f(path, H5F_ACC_RDONLY);
        H5::Group root = f.openGroup("/");
        const std::string schema = read_string_attr(root, "schema", path, "/");
        if (schema != kSchema) fail(path, "/", "attribute 'schema' is '" + schema + "', expected '" + kSchema + "'");
        w.model = read_string_attr(root, "model", path, "/");
        w.source = optional_string_attr(root, "source", path, "/").value_or("");
        if (auto pf = optional_string_attr(root, "point_format", path, "/"))
            w.point_format = parse_format(*pf, path, "attribute 'point_format'");
        if (!root.nameExists("layers")) fail(path, "/layers", "missing group");
        H5::Group layers = open_group(root, "layers", path, "/layers");
        for (hsize_t i = 0; i < layers.getNumObjs(); ++i) {
            const std::string name = layers.getObjnameByIdx(i);
            const std::string where = "/layers/" + name;
            H5::Group g = open_group(layers, name, path, where);
            LayerWeights l;
            l.weight_format = parse_format(read_string_attr(g, "weight_format", path, where), path,
                                           where + " attribute 'weight_format'");
            l.bias_format = parse_format(read_string_attr(g, "bias_format", path, where), path,
                                         where + " attribute 'bias_format'");
            auto opt = [&](const char* a) -> std::optional<fx::Format> {
                if (auto s = optional_string_attr(g, a, path, where)) return parse_format(*s, path, where + " attribute '" + a + "'");
                return std::nullopt;
            };
            l.input_format = opt("input_format");
            l.mul_format = opt("mul_format");
            l.acc_format = opt("acc_format");
            l.output_format = opt("output_format");
            const auto wd = dims_of(open_dataset(g, "weight", path, where));
            if (wd.size() != 2) fail(path, where + "/weight", "shape " + dims_text(wd) + ", expected [C_out, C_in]");
            checked_elements(wd, path, where + "/weight");
            l.out_channels = (int)wd[0];
            l.in_channels = (int)wd[1];
            l.weight = read_ints(g, "weight", wd, path, where);
            l.bias = read_ints(g, "bias", {wd[0]}, path, where);
            check_raws(l.weight, l.weight_format, path, where + "/weight");
            check_raws(l.bias, l.bias_format, path, where + "/bias");
            if (g.nameExists("weight_float"))
                l.weight_float = read_floats(g, "weight_float", wd, path, where, options.floats);
            if (g.nameExists("bias_float"))
                l.bias_float = read_floats(g, "bias_float", {wd[0]}, path, where, options.floats);
            w.layers[name] = std::move(l);
        }
        if (root.nameExists("geo")) {
            H5::Group geo = open_group(root, "geo", path, "/geo");
            for (hsize_t i = 0; i < geo.getNumObjs(); ++i) {
                const std::string name = geo.getObjnameByIdx(i);
                H5::Group g = open_group(geo, name, path, "/geo/" + name);
                GeoAffine a;
                for (const char* d : {"alpha", "beta"})
                    if (!g.nameExists(d)) fail(path, "/geo/" + name + "/" + d, "missing dataset");
                a.alpha = read_floats(g, "alpha", {}, path, "/geo/" + name);
                a.beta = read_floats(g, "beta", {}, path, "/geo/" + name);
                if (a.alpha.size() != a.beta.size())
                    fail(path, "/geo/" + name, "alpha and beta differ in size");
                w.geo[name] = std::move(a);
            }
        }
    } catch (const H5::Exception& e) {
        throw InputError(path + ": cannot read the weights file (" + hdf5_detail(e) + ")");
    }
    return w;
}

void write_weights_file(const std::string& path, const WeightsFile& w) {
    silence_hdf5();
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    const InterruptCleanup cleanup(tmp);
    try {
        H5::H5File f(tmp, H5F_ACC_TRUNC);
        H5::Group root = f.openGroup("/");
        auto attr = [](H5::H5Object& o, const std::string& name, const std::string& value) {
            H5::StrType t(H5::PredType::C_S1, value.size() ? value.size() : 1);
            o.createAttribute(name, t, H5::DataSpace(H5S_SCALAR)).write(t, value);
        };
        attr(root, "schema", kSchema);
        attr(root, "model", w.model);
        attr(root, "source", w.source);
        if (w.point_format) attr(root, "point_format", w.point_format->str());
        H5::Group layers = f.createGroup("/layers");
        for (const auto& [name, l] : w.layers) {
            H5::Group g = layers.createGroup(name);
            attr(g, "weight_format", l.weight_format.str());
            attr(g, "bias_format", l.bias_format.str());
            if (l.input_format) attr(g, "input_format", l.input_format->str());
            if (l.mul_format) attr(g, "mul_format", l.mul_format->str());
            if (l.acc_format) attr(g, "acc_format", l.acc_format->str());
            if (l.output_format) attr(g, "output_format", l.output_format->str());
            const hsize_t wd[2] = {(hsize_t)l.out_channels, (hsize_t)l.in_channels};
            const hsize_t bd[1] = {(hsize_t)l.out_channels};
            g.createDataSet("weight", H5::PredType::NATIVE_INT64, H5::DataSpace(2, wd))
                .write(l.weight.data(), H5::PredType::NATIVE_INT64);
            g.createDataSet("bias", H5::PredType::NATIVE_INT64, H5::DataSpace(1, bd))
                .write(l.bias.data(), H5::PredType::NATIVE_INT64);
            if (!l.weight_float.empty())
                g.createDataSet("weight_float", H5::PredType::NATIVE_FLOAT, H5::DataSpace(2, wd))
                    .write(l.weight_float.data(), H5::PredType::NATIVE_FLOAT);
            if (!l.bias_float.empty())
                g.createDataSet("bias_float", H5::PredType::NATIVE_FLOAT, H5::DataSpace(1, bd))
                    .write(l.bias_float.data(), H5::PredType::NATIVE_FLOAT);
        }
        if (!w.geo.empty()) {
            H5::Group geo = f.createGroup("/geo");
            for (const auto& [name, a] : w.geo) {
                H5::Group g = geo.createGroup(name);
                const hsize_t d[1] = {(hsize_t)a.alpha.size()};
                g.createDataSet("alpha", H5::PredType::NATIVE_FLOAT, H5::DataSpace(1, d))
                    .write(a.alpha.data(), H5::PredType::NATIVE_FLOAT);
                g.createDataSet("beta", H5::PredType::NATIVE_FLOAT, H5::DataSpace(1, d))
                    .write(a.beta.data(), H5::PredType::NATIVE_FLOAT);
            }
        }
        f.close();
    } catch (const H5::Exception& e) {
        std::filesystem::remove(tmp);
        throw InputError(path + ": cannot write the weights file (" + hdf5_detail(e) + ")");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp);
        throw InputError(path + ": cannot write the weights file (" + ec.message() + ")");
    }
}

}  // namespace hls4pc::io
