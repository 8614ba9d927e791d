// calibrate: reports -> stages -> non-negative least squares per kind (calibrate.hpp,
// docs/calibrate.md).
#include "resources/calibrate.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "graph/stage_kind.hpp"
#include "io/hls_report.hpp"
#include "io/yaml_config.hpp"
#include "resources/resource_model_of.hpp"
#include "util/ascii.hpp"
#include "util/error.hpp"

namespace hls4pc::resources {

namespace fs = std::filesystem;

std::string coefficient_text(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

namespace {

// ---- coefficients by name (each kind's schema, resources/<kind>.cpp) --------------------------

struct Coefficient {
    std::string path;  // "section.key"
    std::function<double&(ResourceModel&)> ref;
};

FitTarget target_of(const std::string& resource) { return resource == "lut" ? FitTarget::Lut : FitTarget::Ff; }

// The coefficients a kind's `resource` fit moves, in the schema's order (the priority
// order of the separability test).
std::vector<Coefficient> coefficients_for(const std::string& kind, const std::string& resource) {
    const CoefficientSection section = graph::stage_kind(kind).resources->coefficients();
    std::vector<Coefficient> out;
    for (const auto& f : section.fields) {
        if (f.fit != target_of(resource)) continue;
        auto number = f.number;
        auto data = section.data;
        const std::string name = section.name;
        out.push_back({name + "." + f.key, [number, data, name](ResourceModel& m) -> double& {
                           return number(data(m.stages.at(name)));
                       }});
    }
    return out;
}

std::vector<std::string> kinds() {
    std::vector<std::string> k;
    for (const auto* d : graph::all_stage_kinds()) k.push_back(d->name);
    return k;
}

double pick(const Resources& r, const std::string& resource) { return resource == "lut" ? r.lut : r.ff; }

// ---- parameters ----------------------------------------------------------------------------

// The kind a module name starts with (its name or an alias: the library's function names);
// "" if none.
std::string kind_from_name(const std::string& name) {
    const std::string n = ascii_lower(name);
    for (const auto* d : graph::all_stage_kinds()) {
        std::vector<std::string> prefixes = d->aliases;
        prefixes.push_back(d->name);
        for (const auto& p : prefixes)
            if (n.rfind(p, 0) == 0) return d->name;
    }
    return "";
}

// Short keys of the naming convention (`mvau_pe4_simd8_cin64_cout64`).
std::string canonical_key(const std::string& k) {
    static const std::map<std::string, std::string> alias = {
        {"cin", "in_channels"},  {"cout", "out_channels"}, {"ch", "channels"},    {"c", "channels"},
        {"inl", "in_lanes"},     {"outl", "out_lanes"},    {"w", "window"},       {"b", "bits"},
        {"n", "points"},         {"g", "groups"},          {"k", "neighbours"},   {"x", "pes"},
        {"d", "channels"},       {"top", "top"},           {"classes", "classes"}, {"acc", "acc_bits"},
        {"wi", "input_bits"},    {"ww", "weight_bits"},    {"wo", "output_bits"},
    };
    auto it = alias.find(k);
    return it == alias.end() ? k : it->second;
}

// The module's parameters as one line ("pe 4, simd 8"), after the kind read them.
std::string summary_of(io::ConfigNode& n) {
    std::string s;
    for (const auto& k : n.keys())
        if (k != "kind") s += (s.empty() ? "" : ", ") + k + " " + n.text(k);
    return s;
}

// The sidecar of a report: "csynth.xml" -> "params.yaml" at the end of its name.
std::string sidecar_of(const std::string& report) {
    const fs::path p(report);
    std::string n = p.filename().string();
    n = n.substr(0, n.size() - std::string("csynth.xml").size()) + "params.yaml";
    return (p.parent_path() / n).string();
}

// ---- least squares -------------------------------------------------------------------------

// Lawson-Hanson non-negative least squares: min |A x - b|, x >= 0.
Eigen::VectorXd nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    const int n = (int)A.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(n, false);
    const double tol = 1e-12 * std::max(1.0, A.norm() * b.norm());
    for (int outer = 0; outer < 4 * n + 4; ++outer) {
        Eigen::VectorXd w = A.transpose() * (b - A * x);
        int t = -1;
        double best = tol;
        for (int j = 0; j < n; ++j)
            if (!passive[j] && w[j] > best) {
                best = w[j];
                t = j;
            }
        if (t < 0) break;
        passive[t] = true;
        for (int inner = 0; inner < 4 * n + 4; ++inner) {
            std::vector<int> P;
            for (int j = 0; j < n; ++j)
                if (passive[j]) P.push_back(j);
            Eigen::MatrixXd Ap(A.rows(), (int)P.size());
            for (std::size_t k = 0; k < P.size(); ++k) Ap.col((int)k) = A.col(P[k]);
            const Eigen::VectorXd sp = Ap.colPivHouseholderQr().solve(b);
            Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
            for (std::size_t k = 0; k < P.size(); ++k) s[P[k]] = sp[(int)k];
            bool all_pos = true;
            for (int j : P) all_pos = all_pos && s[j] > 0;
            if (all_pos) {
                x = s;
                break;
            }
            double alpha = 1;
            for (int j : P)
                if (s[j] <= 0) alpha = std::min(alpha, x[j] / (x[j] - s[j]));
            x = x + alpha * (s - x);
            for (int j : P)
                if (x[j] <= 1e-14) {
                    x[j] = 0;
                    passive[j] = false;
                }
        }
    }
    return x;
}

struct Fitted {
    CalibrationFit fit;
    std::vector<double> values;  // new values, aligned to the coefficient list
};

Fitted fit_group(const std::string& kind, const std::string& resource, const std::vector<const CalibrationModule*>& mods,
                 const ResourceModel& m) {
    const auto coefs = coefficients_for(kind, resource);
    const std::size_t k = coefs.size(), n = mods.size();
    const auto& model = resource_model_of(kind);
    Fitted out;
    out.fit.kind = kind;
    out.fit.resource = resource;
    out.fit.reports = n;
    std::vector<double> current(k);
    for (std::size_t j = 0; j < k; ++j) current[j] = coefs[j].ref(const_cast<ResourceModel&>(m));
    // Features from the model itself: offset = all fitted coefficients 0, column j = c_j 1.
    Eigen::MatrixXd A(n, k);
    Eigen::VectorXd off(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        ResourceModel z = m;
        for (const auto& c : coefs) c.ref(z) = 0;
        off[(int)i] = pick(model.estimate(mods[i]->node, z), resource);
        for (std::size_t j = 0; j < k; ++j) {
            ResourceModel u = z;
            coefs[j].ref(u) = 1;
            A((int)i, (int)j) = pick(model.estimate(mods[i]->node, u), resource) - off[(int)i];
        }
        y[(int)i] = pick(mods[i]->measured, resource);
        // The model must be affine in these coefficients (a design invariant of the table).
        double lin = off[(int)i];
        for (std::size_t j = 0; j < k; ++j) lin += current[j] * A((int)i, (int)j);
        const double actual = pick(model.estimate(mods[i]->node, m), resource);
        if (std::fabs(lin - actual) > 1e-6 * std::max(1.0, std::fabs(actual)))
            throw std::logic_error("calibrate: the " + kind + " " + resource + " model is not affine in its fitted " +
                                   "coefficients (" + std::to_string(lin) + " vs " + std::to_string(actual) + ")");
    }
    // Columns the reports separate, in priority order (Gram-Schmidt on the column norms).
    std::vector<int> keep;
    std::vector<Eigen::VectorXd> basis;
    for (std::size_t j = 0; j < k; ++j) {
        Eigen::VectorXd v = A.col((int)j);
        const double norm = v.norm();
        if (norm <= 0 || keep.size() >= n) continue;
        for (const auto& q : basis) v -= q.dot(v) * q;
        if (v.norm() > 1e-8 * norm) {
            keep.push_back((int)j);
            basis.push_back(v / v.norm());
        }
    }
    out.values = current;
    Eigen::VectorXd rhs = y - off;
    for (std::size_t j = 0; j < k; ++j)
        if (std::find(keep.begin(), keep.end(), (int)j) == keep.end()) rhs -= current[j] * A.col((int)j);
    if (!keep.empty()) {
        Eigen::MatrixXd Ak(n, keep.size());
        Eigen::VectorXd scale(keep.size());
        for (std::size_t q = 0; q < keep.size(); ++q) {
            scale[(int)q] = A.col(keep[q]).norm();
            Ak.col((int)q) = A.col(keep[q]) / scale[(int)q];
        }
        const Eigen::VectorXd x = nnls(Ak, rhs);
        for (std::size_t q = 0; q < keep.size(); ++q) out.values[keep[q]] = x[(int)q] / scale[(int)q];
    }
    std::string kept;
    for (std::size_t j = 0; j < k; ++j) {
        FittedCoefficient c;
        c.path = coefs[j].path;
        c.before = current[j];
        c.fitted = std::find(keep.begin(), keep.end(), (int)j) != keep.end();
        // As written: 6 significant digits.
        c.after = c.fitted ? std::stod(coefficient_text(out.values[j])) : current[j];
        out.values[j] = c.after;
        if (!c.fitted) kept += (kept.empty() ? "" : ", ") + c.path.substr(c.path.find('.') + 1);
        out.fit.coefficients.push_back(c);
    }
    out.fit.note = std::to_string(n) + " report" + (n == 1 ? "" : "s") + ", " + std::to_string(keep.size()) + " of " +
                   std::to_string(k) + " coefficients fitted" +
                   (kept.empty() ? std::string() : "; kept " + kept + " (not separable in these reports)");
    return out;
}

}  // namespace

CsynthReport read_csynth(const std::string& path) {
    const io::HlsModuleReport top = io::read_csynth_modules(path).front();
    CsynthReport r;
    r.file = path;
    r.top = top.module;
    r.part = top.part;
    auto need = [&](const std::optional<double>& v, const char* name) {
        if (!v)
            throw InputError(path + ": AreaEstimates/Resources has no <" + name +
                             "> (calibrate needs LUT, FF and BRAM_18K; not a csynth report?)");
        return *v;
    };
    r.lut = need(top.lut, "LUT");
    r.ff = need(top.ff, "FF");
    r.bram18 = need(top.bram18, "BRAM_18K");
    r.dsp = top.dsp.value_or(0);
    return r;
}

std::vector<std::string> stage_kinds() { return kinds(); }

graph::StageNode calibration_stage(const std::string& kind, io::ConfigNode& p, std::string* summary) {
    if (p.has("kind")) (void)p.text("kind");
    const graph::StageKindDescriptor& descriptor = graph::stage_kind(kind);
    graph::StageNode node = descriptor.calibration_stage(p);
    p.reject_unknown_keys();
    for (const auto& key : p.keys_read())
        if (key != "kind" && !graph::documents(descriptor.calibration_params, key))
            throw std::logic_error("stage kind '" + kind + "': calibrate reads parameter '" + key +
                                   "', which its descriptor does not document");
    if (summary) *summary = summary_of(p);
    return node;
}

std::vector<CalibrationModule> csynth_modules(const std::string& dir, std::vector<std::string>& skipped) {
    std::vector<CalibrationModule> out;
    std::vector<std::string> files;
    try {
        files = io::find_csynth_reports(dir);
    } catch (const InputError& e) {
        throw InputError(std::string("--csynth ") + e.what());
    }
    if (files.empty()) throw InputError("--csynth " + dir + ": no csynth.xml or *_csynth.xml reports in it");
    for (const auto& file : files) {
        const CsynthReport rep = read_csynth(file);
        CalibrationModule mod;
        mod.file = file;
        mod.name = rep.top.empty() ? fs::path(file).filename().string() : rep.top;
        mod.measured = Resources{rep.lut, rep.ff, rep.bram18, 0, rep.dsp};
        // Naming convention first (the sidecar overrides it): <kind>[_<key><integer>]*.
        YAML::Node tokens(YAML::NodeType::Map);
        const std::string top = ascii_lower(rep.top);
        std::string kind = kind_from_name(top);
        std::string where = file + ": module name '" + rep.top + "'";
        if (!kind.empty()) {
            std::stringstream ss(top);
            std::string tok;
            bool first = true;
            while (std::getline(ss, tok, '_')) {
                if (first) {
                    first = false;
                    continue;
                }
                std::size_t d = 0;
                while (d < tok.size() && std::isalpha((unsigned char)tok[d])) ++d;
                if (d == 0 || d == tok.size()) continue;
                bool digits = true;
                for (std::size_t i = d; i < tok.size(); ++i) digits = digits && std::isdigit((unsigned char)tok[i]);
                if (digits) tokens[canonical_key(tok.substr(0, d))] = tok.substr(d);
            }
            mod.source = "module name";
        }
        YAML::Node params = tokens;
        const std::string side = sidecar_of(file);
        if (fs::exists(side)) {
            io::ConfigNode n = io::ConfigNode::load(side);  // the file's own checks (size, duplicate keys, ...)
            if (n.has("kind")) kind = n.choice("kind", "", kinds());
            if (kind.empty())
                throw InputError(side + ": field 'kind': missing, and the module name '" + rep.top +
                                 "' names no stage kind");
            // Name tokens the sidecar does not restate stay (the sidecar wins).
            params = YAML::LoadFile(side);
            if (!params.IsMap()) params = YAML::Node(YAML::NodeType::Map);
            for (const auto& t : tokens)
                if (!params[t.first.as<std::string>()]) params[t.first.as<std::string>()] = t.second;
            where = side;
            mod.source = side;
        }
        if (kind.empty()) {
            skipped.push_back(file + ": no " + fs::path(side).filename().string() + " beside it and the module name '" +
                              rep.top + "' names no stage kind (docs/calibrate.md)");
            continue;
        }
        io::ConfigNode p(params, where, "");
        mod.kind = kind;
        mod.node = calibration_stage(kind, p, &mod.params);
        mod.node.name = mod.name;
        out.push_back(std::move(mod));
    }
    return out;
}

CalibrationResult fit_modules(std::vector<CalibrationModule> modules, std::vector<std::string> skipped,
                              const ResourceModel& model) {
    if (modules.empty()) throw std::logic_error("calibrate: fit_modules without modules");
    CalibrationResult r;
    r.before = model;
    r.modules = std::move(modules);
    r.skipped = std::move(skipped);
    ResourceModel after = model;
    for (const auto& kind : kinds()) {
        std::vector<const CalibrationModule*> mods;
        for (const auto& m : r.modules)
            if (m.kind == kind) mods.push_back(&m);
        if (mods.empty()) continue;
        for (const char* resource : {"lut", "ff"}) {
            Fitted f = fit_group(kind, resource, mods, model);
            const auto coefs = coefficients_for(kind, resource);
            for (std::size_t j = 0; j < coefs.size(); ++j) coefs[j].ref(after) = f.values[j];
            r.fits.push_back(std::move(f.fit));
        }
    }
    r.after = after;
    for (auto& m : r.modules) {
        m.before = resource_model_of(m.kind).estimate(m.node, model);
        m.after = resource_model_of(m.kind).estimate(m.node, after);
    }
    return r;
}

CalibrationResult calibrate(const std::string& dir, const ResourceModel& model) {
    std::vector<std::string> skipped;
    auto modules = csynth_modules(dir, skipped);
    if (modules.empty()) {
        std::string why;
        for (const auto& s : skipped) why += "\n  " + s;
        throw InputError("--csynth " + dir + ": no report could be mapped to a stage kind:" + why);
    }
    return fit_modules(std::move(modules), std::move(skipped), model);
}

std::vector<KindError> per_kind_errors(const CalibrationResult& r) {
    std::vector<KindError> out;
    for (const auto& kind : kinds())
        for (std::size_t q = 0; q < Resources::kCount; ++q) {
            KindError e;
            e.kind = kind;
            e.resource = Resources::kNames[q];
            e.fitted = e.resource == "lut" || e.resource == "ff";
            double sb = 0, sa = 0;
            for (const auto& m : r.modules) {
                if (m.kind != kind || !m.known[q]) continue;
                const double meas = m.measured[q];
                if (meas <= 0) {
                    ++e.zero;
                    if (m.after[q] >= 0.5) ++e.zero_but_modelled;
                    continue;
                }
                const double b = (m.before[q] - meas) / meas, a = (m.after[q] - meas) / meas;
                sb += b * b;
                sa += a * a;
                ++e.n;
            }
            if (e.n == 0 && e.zero == 0) continue;
            if (e.n > 0) {
                e.before = std::sqrt(sb / (double)e.n);
                e.after = std::sqrt(sa / (double)e.n);
            }
            out.push_back(e);
        }
    return out;
}

std::string update_model_text(const std::string& text, const std::string& file, const CalibrationResult& r) {
    std::vector<std::string> lines;
    {
        std::stringstream ss(text);
        for (std::string l; std::getline(ss, l);) lines.push_back(l);
    }
    for (const auto& fit : r.fits)
        for (const auto& c : fit.coefficients) {
            if (!c.fitted || coefficient_text(c.after) == coefficient_text(c.before)) continue;
            const std::string section = c.path.substr(0, c.path.find('.'));
            const std::string key = c.path.substr(c.path.find('.') + 1);
            auto header = [&](const std::string& l) {
                if (l.rfind(section + ":", 0) != 0) return false;
                const std::size_t rest = l.find_first_not_of(" \t", section.size() + 1);
                return rest == std::string::npos || l[rest] == '#';
            };
            bool in = false, done = false;
            for (auto& l : lines) {
                const bool top_level = !l.empty() && !std::isspace((unsigned char)l[0]) && l[0] != '#';
                if (top_level) {
                    if (in) break;
                    in = header(l);
                    continue;
                }
                if (!in) continue;
                const std::size_t a = l.find_first_not_of(" \t");
                if (a == std::string::npos || l.compare(a, key.size() + 1, key + ":") != 0) continue;
                std::size_t v = l.find_first_not_of(" \t", a + key.size() + 1);
                if (v == std::string::npos || l[v] == '#') continue;
                std::size_t e = v;
                while (e < l.size() && !std::isspace((unsigned char)l[e]) && l[e] != '#') ++e;
                std::string repl = coefficient_text(c.after);
                // Keep the comment column where the old value was wider.
                const std::size_t old_len = e - v;
                std::string tail = l.substr(e);
                if (repl.size() < old_len && !tail.empty() && tail.find('#') != std::string::npos)
                    tail = std::string(old_len - repl.size(), ' ') + tail;
                else if (repl.size() > old_len && tail.size() > 1 && tail[0] == ' ') {
                    std::size_t spaces = tail.find_first_not_of(' ');
                    if (spaces == std::string::npos) spaces = tail.size();
                    const std::size_t drop = std::min(spaces - 1, repl.size() - old_len);
                    tail = tail.substr(drop);
                }
                l = l.substr(0, v) + repl + tail;
                done = true;
                break;
            }
            if (!done)
                throw InputError(file + ": cannot find '" + key + ":' under a block-style '" + section +
                                 ":' section to update (calibrate rewrites values in place)");
        }
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

}  // namespace hls4pc::resources
