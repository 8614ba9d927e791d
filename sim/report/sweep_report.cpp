#include "report/sweep_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "report/resources_report.hpp"
#include "report/svg_plot.hpp"
#include "report/text_layout.hpp"
#include "util/error.hpp"

namespace hls4pc::report {

namespace {

// Resources rounded to 0.01 (the models' fractional LUTs are not worth 17 digits), then the
// shortest text that reads back as that double; rates and fractions to `digits` significant
// digits. The same text on every machine (to_chars and printf round correctly).
std::string sig(double v, int digits) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}

std::string csv_field(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    if (s.find_first_of(",\"") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s) {
        if (c == '"') o += '"';
        o += c;
    }
    return o + "\"";
}

const char* yes_no(bool b) { return b ? "yes" : "no"; }

}  // namespace

std::vector<std::string> sweep_csv_header(const dse::ParameterSpace& space, bool timed) {
    std::vector<std::string> h{"config", "configs"};
    h.insert(h.end(), space.columns.begin(), space.columns.end());
    for (const char* c : {"cycles_per_frame", "samples_per_second", "latency_cycles", "bottleneck", "lut", "ff",
                          "bram18", "lutram", "dsp", "lut_util", "ff_util", "bram18_util", "lutram_util", "dsp_util",
                          "fits", "fits_safe"})
        h.push_back(c);
    if (timed)
        for (const char* c : {"timed_cycles_per_frame", "timed_samples_per_second", "timed_latency_cycles"})
            h.push_back(c);
    h.push_back("status");
    h.push_back("reason");
    return h;
}

void write_sweep_csv(std::ostream& out, const dse::ParameterSpace& space, std::size_t configs,
                     const std::vector<dse::SweepRow>& rows, bool timed) {
    const auto header = sweep_csv_header(space, timed);
    for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << csv_field(header[i]);
    out << "\n";
    std::string line;
    for (const auto& r : rows) {
        line.clear();
        line += std::to_string(r.config) + "," + std::to_string(configs);
        for (const auto& v : r.values) line += "," + csv_field(v);
        const bool have = r.ok || !r.bottleneck.empty();  // analytic figures present
        auto add = [&](const std::string& s) { line += "," + s; };
        if (have) {
            add(std::to_string(r.cycles_per_frame));
            add(sig(r.samples_per_second, 10));
            add(std::to_string(r.latency_cycles));
            add(csv_field(r.bottleneck));
            for (std::size_t i = 0; i < resources::Resources::kCount; ++i)
                add(std::to_string(whole(r.res[i], i == 2)));  // whole counts, BRAM18 rounded up
            for (auto f : resources::Resources::kFields) add(sig(r.util.*f, 6));
            add(yes_no(r.fits));
            add(yes_no(r.fits_safe));
        } else {
            line += std::string(16, ',');
        }
        if (timed) {
            if (r.timed) {
                add(sig(r.timed_cycles_per_frame, 12));
                add(sig(r.timed_samples_per_second, 10));
                add(std::to_string(r.timed_latency_cycles));
            } else {
                line += ",,,";
            }
        }
        add(r.ok ? "ok" : "invalid");
        add(csv_field(r.reason));
        out << line << "\n";
    }
}

nlohmann::json sweep_json(const dse::ParameterSpace& space, std::size_t configs, const std::string& shard,
                          const std::vector<dse::SweepRow>& rows, bool timed) {
    nlohmann::json j;
    j["configs"] = configs;
    j["shard"] = shard;
    j["parameters"] = space.columns;
    j["timed"] = timed;
    auto& out = j["rows"] = nlohmann::json::array();
    for (const auto& r : rows) {
        nlohmann::json o;
        o["config"] = r.config;
        nlohmann::json p = nlohmann::json::object();
        for (std::size_t c = 0; c < space.columns.size(); ++c)
            if (!r.values[c].empty()) p[space.columns[c]] = r.values[c];
        o["parameters"] = p;
        o["status"] = r.ok ? "ok" : "invalid";
        o["reason"] = r.reason;
        if (r.ok || !r.bottleneck.empty()) {
            o["cycles_per_frame"] = r.cycles_per_frame;
            o["samples_per_second"] = r.samples_per_second;
            o["latency_cycles"] = r.latency_cycles;
            o["bottleneck"] = r.bottleneck;
            o["resources"] = counts_json(r.res);
            o["utilisation"] = fractions_json(r.util);
            o["fits"] = r.fits;
            o["fits_safe"] = r.fits_safe;
        }
        if (r.timed)
            o["timed"] = {{"cycles_per_frame", count_json(r.timed_cycles_per_frame)},  // a mean: whole or not
                          {"samples_per_second", r.timed_samples_per_second},
                          {"latency_cycles", r.timed_latency_cycles}};
        out.push_back(std::move(o));
    }
    return j;
}

std::vector<std::string> split_csv_line(const std::string& line) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
            else if (c == '"') quoted = false;
            else f.back() += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            f.emplace_back();
        } else {
            f.back() += c;
        }
    }
    return f;
}

namespace {
std::string parameters_text(const std::vector<std::string>& columns, const std::vector<std::string>& values) {
    std::string t;
    for (std::size_t c = 0; c < columns.size() && c < values.size(); ++c)
        if (!values[c].empty()) t += (t.empty() ? "" : " ") + columns[c] + "=" + values[c];
    return t.empty() ? "the base config" : t;
}
}  // namespace

std::vector<ParetoPoint> pareto_points(const std::vector<dse::SweepRow>& rows, const std::vector<std::string>& columns) {
    std::vector<ParetoPoint> p;
    for (const auto& r : rows)
        if (r.ok)
            p.push_back({r.config, r.samples_per_second, r.res.lut, r.res.bram18, r.util.lut, r.util.bram18, r.fits,
                         parameters_text(columns, r.values)});
    return p;
}

namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start < text.size()) {
        auto nl = text.find('\n', start);
        if (nl == std::string::npos) nl = text.size();
        std::string l = text.substr(start, nl - start);
        if (!l.empty() && l.back() == '\r') l.pop_back();
        out.push_back(std::move(l));
        start = nl + 1;
    }
    return out;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name, const std::string& file) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(file + ": no column '" + name + "' (not a sweep CSV?)");
    return (std::size_t)(it - header.begin());
}

std::size_t parse_index(const std::string& s, const std::string& where) {
    std::size_t v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
        throw_bad_value(where, s, "a config index (a non-negative integer)");
    return v;
}

}  // namespace

std::vector<ParetoPoint> pareto_points_from_csv(const std::string& csv_text, const std::string& file) {
    const auto lines = lines_of(csv_text);
    if (lines.empty()) throw InputError(file + ": empty (expected a sweep CSV)");
    const auto header = split_csv_line(lines[0]);
    const std::size_t ci = column(header, "config", file), si = column(header, "samples_per_second", file),
                      li = column(header, "lut", file), bi = column(header, "bram18", file),
                      fi = column(header, "fits", file), st = column(header, "status", file),
                      lu = column(header, "lut_util", file), bu = column(header, "bram18_util", file),
                      first_param = column(header, "configs", file) + 1,
                      end_param = column(header, "cycles_per_frame", file);
    const std::vector<std::string> params(header.begin() + (long)first_param,
                                          header.begin() + (long)std::max(first_param, end_param));
    std::vector<ParetoPoint> p;
    for (std::size_t n = 1; n < lines.size(); ++n) {
        if (lines[n].empty()) continue;
        const auto f = split_csv_line(lines[n]);
        if (f.size() != header.size())
            throw InputError(file + ":" + std::to_string(n + 1) + ": " + std::to_string(f.size()) + " fields, the header has " +
                             std::to_string(header.size()));
        if (f[st] != "ok") continue;
        const std::vector<std::string> values(f.begin() + (long)first_param,
                                              f.begin() + (long)std::max(first_param, end_param));
        p.push_back({parse_index(f[ci], file + ":" + std::to_string(n + 1)), std::atof(f[si].c_str()),
                     std::atof(f[li].c_str()), std::atof(f[bi].c_str()), std::atof(f[lu].c_str()),
                     std::atof(f[bu].c_str()), f[fi] == "yes", parameters_text(params, values)});
    }
    return p;
}

std::string pareto_svg(const std::vector<ParetoPoint>& points, const std::string& title) {
    constexpr std::size_t kLabelled = 40;  // more labels than this on a front are unreadable
    std::vector<std::size_t> labelled;     // indices into points, in first-seen order
    auto tooltip = [](const ParetoPoint& p) {
        return "#" + std::to_string(p.config) + ": " + p.parameters + " (" + rate_text(p.samples_per_second) +
               " samples/s, " + resources::count_text(p.lut) + " LUT, " +
               resources::count_text(p.bram18, true) + " BRAM18" + (p.fits ? "" : ", over the device") + ")";
    };
    auto panel = [&](const std::string& what, auto cost_of, auto util_of) {
        // The front among the configs that fit: a config over the device is no design point.
        std::vector<std::size_t> fitting;
        std::vector<double> cost, sps;
        double limit = 0;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const auto& p = points[i];
            if (util_of(p) > 0 && limit == 0) limit = cost_of(p) / util_of(p);
            if (!p.fits) continue;
            fitting.push_back(i);
            cost.push_back(cost_of(p)), sps.push_back(p.samples_per_second);
        }
        const auto front = dse::pareto_front(cost, sps);
        PlotSeries fits{"configs that fit (" + std::to_string(fitting.size()) + ")", {}, "#9e9e9e", false, 2.5};
        PlotSeries over{"over the device (" + std::to_string(points.size() - fitting.size()) + ")", {}, "#e57373",
                        false, 2.5};
        PlotSeries pf{"Pareto front of those that fit (" + std::to_string(front.size()) + ")", {}, "#1f77b4", true, 4};
        for (const auto& p : points)
            (p.fits ? fits : over).points.push_back({cost_of(p), p.samples_per_second, "", tooltip(p)});
        for (std::size_t f : front) {
            const std::size_t i = fitting[f];
            const bool label = front.size() <= kLabelled;
            pf.points.push_back({cost[f], sps[f], label ? "#" + std::to_string(points[i].config) : "", tooltip(points[i])});
            if (label && std::find(labelled.begin(), labelled.end(), i) == labelled.end()) labelled.push_back(i);
        }
        std::vector<PlotSeries> s{fits};
        if (!over.points.empty()) s.push_back(over);
        s.push_back(pf);
        std::vector<PlotLimit> limits;
        if (limit > 0) limits.push_back({limit, "device: " + resources::count_text(limit) + " " + what});
        return svg_plot(title + ": samples/s vs " + what, what, "samples per second", s, limits);
    };
    const std::string lut = panel("LUT", [](const ParetoPoint& p) { return p.lut; },
                                  [](const ParetoPoint& p) { return p.lut_util; });
    const std::string bram = panel("BRAM18", [](const ParetoPoint& p) { return p.bram18; },
                                   [](const ParetoPoint& p) { return p.bram18_util; });
    std::sort(labelled.begin(), labelled.end(),
              [&](std::size_t a, std::size_t b) { return points[a].config < points[b].config; });
    std::vector<std::string> notes;
    if (!labelled.empty()) notes.push_back("The configs on the fronts (hover over any point for its parameters):");
    for (std::size_t i : labelled) notes.push_back(tooltip(points[i]));
    return svg_side_by_side({lut, bram}, notes);
}

std::string merge_sweep_csvs(const std::vector<std::string>& texts, const std::vector<std::string>& names) {
    if (texts.empty()) throw InputError("sweep-merge: no CSV files given");
    std::string header;
    std::size_t configs = 0;
    bool have_configs = false;
    std::map<std::size_t, std::pair<std::string, std::string>> rows;  // config -> line, file
    for (std::size_t f = 0; f < texts.size(); ++f) {
        const std::string& name = names.at(f);
        const auto lines = lines_of(texts[f]);
        if (lines.empty() || lines[0].empty()) throw InputError(name + ": empty (expected a sweep CSV with a header)");
        const auto fields = split_csv_line(lines[0]);
        if (fields.size() < 2 || fields[0] != "config" || fields[1] != "configs")
            throw InputError(name + ": the header does not start with config,configs (not a sweep CSV?)");
        if (f == 0) {
            header = lines[0];
        } else if (lines[0] != header) {
            const auto first = split_csv_line(header);
            std::size_t i = 0;
            while (i < first.size() && i < fields.size() && first[i] == fields[i]) ++i;
            const std::string a = i < first.size() ? "'" + first[i] + "'" : "(none)";
            const std::string b = i < fields.size() ? "'" + fields[i] + "'" : "(none)";
            throw InputError(name + ": header differs from " + names[0] + "'s at column " + std::to_string(i + 1) +
                             ": " + b + " instead of " + a + " (shards of different sweeps?)");
        }
        for (std::size_t n = 1; n < lines.size(); ++n) {
            if (lines[n].empty()) continue;
            const std::string where = name + ":" + std::to_string(n + 1);
            const auto parts = split_csv_line(lines[n]);
            if (parts.size() < 2) throw InputError(where + ": not a sweep row");
            const std::size_t config = parse_index(parts[0], where + ": field 'config'");
            const std::size_t total = parse_index(parts[1], where + ": field 'configs'");
            if (!have_configs) configs = total, have_configs = true;
            else if (total != configs)
                throw InputError(where + ": a row of a sweep of " + std::to_string(total) + " configs, the others have " +
                                 std::to_string(configs) + " (shards of different sweeps?)");
            if (config >= configs)
                throw InputError(where + ": config " + std::to_string(config) + " out of range (the sweep has " +
                                 std::to_string(configs) + ")");
            auto [it, fresh] = rows.emplace(config, std::make_pair(lines[n], where));
            if (!fresh)
                throw InputError(where + ": config " + std::to_string(config) + " duplicates " + it->second.second +
                                 " (a shard given twice, or overlapping shards?)");
        }
    }
    if (rows.size() != configs) {
        std::string missing;
        std::size_t count = 0;
        for (std::size_t i = 0; i < configs; ++i)
            if (!rows.count(i)) {
                if (count < 10) missing += (count ? ", " : "") + std::to_string(i);
                ++count;
            }
        throw InputError("sweep-merge: " + std::to_string(count) + " of " + std::to_string(configs) +
                         " configs missing (" + missing + (count > 10 ? ", ..." : "") +
                         "): a shard's CSV not given, or a shard run that failed?");
    }
    std::string out = header + "\n";
    for (const auto& [i, r] : rows) out += r.first + "\n";
    return out;
}

}  // namespace hls4pc::report
