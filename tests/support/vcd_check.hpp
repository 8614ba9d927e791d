// An independent VCD reader for the tests (IEEE 1364-2005 section 18), written from the
// standard, not from sim/trace: strict mode checks every rule hls4pc-sim's traces promise
// (docs/pipeline.md, "--vcd") and lists each violation; lenient mode reads what other
// writers emit (fst2vcd: "10ns", zero-padded vectors, repeated values) for comparisons.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <time.h>  // strptime, timegm
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/scratch.hpp"

namespace testsupport::vcd {

struct Var {
    std::string type, id, path;  // path: scopes and reference joined by '.'
    int size = 0;
    // Every change, (time, value), starting with the value at time 0; lenient reading drops
    // repeats, so two traces of the same waveforms have the same lists.
    std::vector<std::pair<std::uint64_t, std::uint64_t>> changes;
    std::uint64_t at(std::uint64_t t) const {  // the value at time t
        const auto it = std::upper_bound(changes.begin(), changes.end(), t,
                                         [](std::uint64_t x, const auto& c) { return x < c.first; });
        return it == changes.begin() ? 0 : std::prev(it)->second;
    }
};

struct Trace {
    std::string date, version, timescale;  // texts as written (timescale normalized: "10 ns")
    std::vector<std::string> comments;     // the header's
    std::time_t date_utc = 0;              // $date parsed (strict), 0 when it does not parse
    std::vector<Var> vars;
    std::vector<std::uint64_t> times;      // every timestamp, in order
    const Var* find(const std::string& path) const {
        for (const Var& v : vars)
            if (v.path == path) return &v;
        return nullptr;
    }
};

namespace detail {

inline bool is_identifier(const std::string& s) {  // IEEE 1364 simple identifier
    if (s.empty() || !(std::isalpha((unsigned char)s[0]) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum((unsigned char)c) || c == '_' || c == '$')) return false;
    return true;
}

inline bool is_id_code(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < 33 || c > 126) return false;
    return true;
}

inline bool all_digits(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

}  // namespace detail

// Reads `text`; every rule broken goes to `errors` (strict: all the rules below; lenient:
// only what makes the file unreadable).
inline Trace parse(const std::string& text, std::vector<std::string>& errors, bool strict) {
    using namespace detail;
    Trace t;
    std::istringstream in(text);
    std::vector<std::string> tok;
    {
        std::string w;
        while (in >> w) tok.push_back(w);
    }
    std::size_t p = 0;
    auto err = [&](const std::string& e) {
        if (errors.size() < 50) errors.push_back(e);
    };
    auto block = [&](const std::string& kw) {  // the words up to $end
        std::vector<std::string> words;
        while (p < tok.size() && tok[p] != "$end") words.push_back(tok[p++]);
        if (p == tok.size()) err(kw + " without $end");
        else ++p;
        return words;
    };
    auto join = [](const std::vector<std::string>& w) {
        std::string s;
        for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
        return s;
    };

    // Declarations.
    std::vector<std::string> scope;
    std::map<std::string, std::vector<int>> by_id;
    std::set<std::string> paths;
    int dates = 0, versions = 0, timescales = 0;
    bool enddefs = false;
    while (p < tok.size() && !enddefs) {
        const std::string kw = tok[p++];
        if (kw == "$comment") t.comments.push_back(join(block(kw)));
        else if (kw == "$date") {
            ++dates;
            t.date = join(block(kw));
            std::tm tm{};
            const char* end = strptime(t.date.c_str(), "%B %d, %Y %H:%M:%S UTC", &tm);
            if (end && *end == 0) t.date_utc = timegm(&tm);
            else if (strict) err("$date '" + t.date + "' is not a date as 'December 18, 2026 03:18:51 UTC'");
        } else if (kw == "$version") {
            ++versions;
            t.version = join(block(kw));
        } else if (kw == "$timescale") {
            ++timescales;
            const auto w = block(kw);
            std::string num, unit;
            if (w.size() == 2) num = w[0], unit = w[1];
            else if (w.size() == 1) {
                std::size_t k = 0;
                while (k < w[0].size() && std::isdigit((unsigned char)w[0][k])) ++k;
                num = w[0].substr(0, k), unit = w[0].substr(k);
                if (strict) err("$timescale '" + w[0] + "': number and unit not separated");
            }
            const std::set<std::string> units{"s", "ms", "us", "ns", "ps", "fs"};
            if (!(num == "1" || num == "10" || num == "100") || !units.count(unit))
                err("$timescale '" + join(w) + "' is not 1, 10 or 100 of s, ms, us, ns, ps, fs");
            t.timescale = num + " " + unit;
        } else if (kw == "$scope") {
            const auto w = block(kw);
            const std::set<std::string> types{"module", "task", "function", "begin", "fork"};
            if (w.size() != 2 || !types.count(w[0]) || !is_identifier(w[1])) err("$scope '" + join(w) + "'");
            scope.push_back(w.size() == 2 ? w[1] : "?");
        } else if (kw == "$upscope") {
            if (!block(kw).empty()) err("$upscope with words");
            if (scope.empty()) err("$upscope without $scope");
            else scope.pop_back();
        } else if (kw == "$var") {
            const auto w = block(kw);
            const std::set<std::string> types{"event", "integer", "parameter", "real", "realtime", "reg", "supply0",
                                              "supply1", "time", "tri", "triand", "trior", "trireg", "tri0", "tri1",
                                              "wand", "wire", "wor"};
            if (w.size() < 4 || (strict && w.size() != 4)) {
                err("$var '" + join(w) + "': not 'type size id reference'");
                continue;
            }
            Var v;
            v.type = w[0];
            v.id = w[2];
            if (!types.count(v.type)) err("$var type '" + v.type + "'");
            if (!all_digits(w[1]) || w[1].size() > 2 || std::stoi(w[1]) < 1 || std::stoi(w[1]) > 64)
                err("$var size '" + w[1] + "'");
            else v.size = std::stoi(w[1]);
            if (!is_id_code(v.id)) err("$var identifier code '" + v.id + "'");
            if (strict && !is_identifier(w[3])) err("$var reference '" + w[3] + "' is not a simple identifier");
            if (scope.empty()) err("$var outside a $scope");
            for (const auto& s : scope) v.path += s + ".";
            v.path += w[3];
            if (!paths.insert(v.path).second) err("two variables named " + v.path);
            if (strict && by_id.count(v.id)) err("identifier code '" + v.id + "' shared");
            by_id[v.id].push_back((int)t.vars.size());
            t.vars.push_back(v);
        } else if (kw == "$enddefinitions") {
            if (!block(kw).empty()) err("$enddefinitions with words");
            enddefs = true;
        } else err("unknown declaration '" + kw + "'");
    }
    if (!enddefs) err("no $enddefinitions");
    if (!scope.empty()) err("$scope without $upscope");
    if (strict && (dates != 1 || versions != 1 || timescales != 1))
        err("$date, $version, $timescale: each once (" + std::to_string(dates) + ", " + std::to_string(versions) +
            ", " + std::to_string(timescales) + ")");
    if (t.vars.empty()) err("no variables");

    // Value changes.
    std::vector<std::uint64_t> current(t.vars.size(), 0);
    std::vector<bool> known(t.vars.size(), false);
    std::vector<std::uint64_t> stamp(t.vars.size(), ~0ull);  // time of each variable's last change
    bool have_time = false, in_dumpvars = false, had_dumpvars = false;
    std::uint64_t now = 0;
    auto set_value = [&](const std::string& id, const std::string& digits) {
        const auto it = by_id.find(id);
        if (it == by_id.end()) {
            err("value for undeclared identifier '" + id + "'");
            return;
        }
        if (!have_time) {
            err("value before the first timestamp");
            return;
        }
        for (int vi : it->second) {
            Var& v = t.vars[(std::size_t)vi];
            std::uint64_t x = 0;
            bool ok = !digits.empty() && (int)digits.size() <= (strict ? v.size : 64);
            for (char c : digits) {
                if (c != '0' && c != '1') ok = false;
                x = (x << 1) | (std::uint64_t)(c == '1');
            }
            if (!ok) {
                err(v.path + ": value '" + digits + "' at #" + std::to_string(now) + " is not 1.." +
                    std::to_string(v.size) + " binary digits of 0/1");
                continue;
            }
            if (v.size < 64 && (x >> v.size)) err(v.path + ": value too wide");
            if (stamp[(std::size_t)vi] == now && known[(std::size_t)vi]) {
                if (strict) err(v.path + ": two values at #" + std::to_string(now));
                // the last one wins
                if (!v.changes.empty() && v.changes.back().first == now) v.changes.pop_back();
                known[(std::size_t)vi] = !v.changes.empty();
                current[(std::size_t)vi] = v.changes.empty() ? 0 : v.changes.back().second;
            }
            stamp[(std::size_t)vi] = now;
            if (known[(std::size_t)vi] && current[(std::size_t)vi] == x) {
                if (strict && !in_dumpvars)
                    err(v.path + ": a change at #" + std::to_string(now) + " to the value it has");
                continue;
            }
            known[(std::size_t)vi] = true;
            current[(std::size_t)vi] = x;
            v.changes.emplace_back(now, x);
        }
    };
    while (p < tok.size()) {
        const std::string w = tok[p++];
        if (w[0] == '#') {
            const std::string n = w.substr(1);
            if (!all_digits(n)) {
                err("timestamp '" + w + "'");
                continue;
            }
            const std::uint64_t tt = std::stoull(n);
            if (in_dumpvars) err("timestamp inside $dumpvars");
            if (!have_time && strict && tt != 0) err("the first timestamp is #" + n + ", not #0");
            if (have_time && (tt < now || (strict && tt == now)))
                err("timestamp #" + n + " after #" + std::to_string(now) + ": times must increase");
            have_time = true;
            now = tt;
            t.times.push_back(tt);
        } else if (w == "$dumpvars" || w == "$dumpall" || w == "$dumpon" || w == "$dumpoff") {
            if (strict && (w != "$dumpvars" || had_dumpvars || now != 0 || t.times.size() != 1))
                err(w + " at #" + std::to_string(now) + ": only one $dumpvars, at #0");
            if (!have_time) err(w + " before #0");
            in_dumpvars = true;
            had_dumpvars = had_dumpvars || w == "$dumpvars";
        } else if (w == "$end") {
            if (!in_dumpvars) err("$end without $dumpvars");
            in_dumpvars = false;
            if (strict && now == 0)
                for (std::size_t i = 0; i < t.vars.size(); ++i)
                    if (!known[i]) err(t.vars[i].path + ": no value in $dumpvars");
        } else if (w == "$comment") {
            block(w);
        } else if (w[0] == 'b' || w[0] == 'B') {
            if (p == tok.size()) {
                err("vector value without identifier");
                break;
            }
            set_value(tok[p++], w.substr(1));
        } else if (w[0] == '0' || w[0] == '1') {
            const auto it = by_id.find(w.substr(1));
            if (strict && it != by_id.end() && t.vars[(std::size_t)it->second[0]].size != 1)
                err("scalar value for the " + std::to_string(t.vars[(std::size_t)it->second[0]].size) +
                    "-bit " + t.vars[(std::size_t)it->second[0]].path);
            set_value(w.substr(1), w.substr(0, 1));
        } else err("unexpected '" + w + "' at #" + std::to_string(now) + " (x, z and real values are not written)");
    }
    if (in_dumpvars) err("$dumpvars without $end");
    if (strict && !had_dumpvars) err("no $dumpvars");
    for (std::size_t i = 0; i < t.vars.size(); ++i)
        if (!known[i] || t.vars[i].changes.empty() || t.vars[i].changes[0].first != 0)
            err(t.vars[i].path + ": no value at #0");
    return t;
}

// The clock rules: a 1-bit `path` that is 1 at #0 and toggles at k*period and
// k*period+high (rising, falling) with no edge missing up to the trace's last time, which
// is a rising edge; every other variable changes only at rising edges. "" when it holds.
inline std::string check_clock(const Trace& t, const std::string& path) {
    const Var* clk = t.find(path);
    if (!clk) return "no " + path;
    if (clk->size != 1) return path + " is not 1 bit wide";
    const auto& c = clk->changes;
    if (c.size() < 3 || c[0] != std::make_pair<std::uint64_t, std::uint64_t>(0, 1))
        return path + ": not 1 at #0 with edges after";
    const std::uint64_t high = c[1].first, period = c[2].first;
    if (!(0 < high && high < period)) return path + ": edges at #" + std::to_string(high) + ", #" + std::to_string(period);
    for (std::size_t k = 0; k < c.size(); ++k) {
        const std::uint64_t want = (k / 2) * period + (k % 2 ? high : 0);
        if (c[k].first != want || c[k].second != (k % 2 ? 0u : 1u))
            return path + ": edge " + std::to_string(k) + " at #" + std::to_string(c[k].first) + " value " +
                   std::to_string(c[k].second) + ", expected #" + std::to_string(want);
    }
    if (c.back().second != 1 || c.back().first != t.times.back())
        return path + ": the trace does not end on a rising edge";
    for (const Var& v : t.vars)
        for (const auto& [time, value] : v.changes)
            if (&v != clk && time % period) return v.path + " changes at #" + std::to_string(time) + ", between edges";
    return "";
}

// The strict rules beside the syntax: the generator's $version, and a $date within
// `max_age_s` before now.
inline std::vector<std::string> check_header(const Trace& t, const std::string& version, long max_age_s) {
    std::vector<std::string> e;
    if (t.version != version) e.push_back("$version '" + t.version + "', expected '" + version + "'");
    const long age = (long)(std::time(nullptr) - t.date_utc);
    if (t.date_utc == 0 || age < -5 || age > max_age_s) e.push_back("$date '" + t.date + "' is not the time of the run");
    return e;
}

// Two traces of the same waveforms: the same timescale, variables (path, size) and
// changes of every variable, and so the same values at `samples` times spread over the
// longer trace. Each difference, at most 20.
inline std::vector<std::string> compare(const Trace& a, const Trace& b, int samples = 1000) {
    std::vector<std::string> d;
    auto add = [&](const std::string& s) {
        if (d.size() < 20) d.push_back(s);
    };
    if (a.timescale != b.timescale) add("timescale '" + a.timescale + "' vs '" + b.timescale + "'");
    if (a.vars.size() != b.vars.size())
        add(std::to_string(a.vars.size()) + " vs " + std::to_string(b.vars.size()) + " variables");
    const std::uint64_t last = std::max(a.times.empty() ? 0 : a.times.back(), b.times.empty() ? 0 : b.times.back());
    for (const Var& va : a.vars) {
        const Var* vb = b.find(va.path);
        if (!vb) {
            add(va.path + ": missing from the second trace");
            continue;
        }
        if (va.size != vb->size) add(va.path + ": " + std::to_string(va.size) + " vs " + std::to_string(vb->size) + " bits");
        if (va.changes != vb->changes)
            add(va.path + ": " + std::to_string(va.changes.size()) + " vs " + std::to_string(vb->changes.size()) +
                " changes, or different ones");
        for (int k = 0; k <= samples; ++k) {
            const std::uint64_t time = last * (std::uint64_t)k / (std::uint64_t)samples;  // 0 .. last
            if (va.at(time) != vb->at(time)) {
                add(va.path + " at #" + std::to_string(time) + ": " + std::to_string(va.at(time)) + " vs " +
                    std::to_string(vb->at(time)));
                break;
            }
        }
    }
    for (const Var& vb : b.vars)
        if (!a.find(vb.path)) add(vb.path + ": only in the second trace");
    return d;
}

// GTKWave's own reader and writer (Debian's gtkwave package): `vcd` to FST with vcd2fst,
// and back to VCD text with fst2vcd. has_gtkwave_tools(): both on PATH.
inline bool has_gtkwave_tools() {
    return std::system("command -v vcd2fst >/dev/null 2>&1 && command -v fst2vcd >/dev/null 2>&1") == 0;
}
inline std::string read_file(const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return "";
    std::string s;
    char buf[1 << 16];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
    return s;
}
// The read-back text; "" and `log` filled when a tool fails.
inline std::string fst_round_trip(const std::string& vcd, const std::string& work_prefix, std::string& log) {
    const std::string fst = work_prefix + ".fst", back = work_prefix + ".back.vcd", out = work_prefix + ".log";
    const std::string cmd = "vcd2fst " + shell_word(vcd) + " " + shell_word(fst) + " >" + shell_word(out) +
                            " 2>&1 && fst2vcd -o " + shell_word(back) + " " + shell_word(fst) + " >>" +
                            shell_word(out) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    log = read_file(out);
    if (rc != 0) {
        log = "'" + cmd + "' failed (" + std::to_string(rc) + "): " + log;
        return "";
    }
    return read_file(back);
}

inline std::string errors_text(const std::vector<std::string>& errors) {
    std::string s;
    for (const auto& e : errors) s += e + "\n";
    return s;
}

}  // namespace testsupport::vcd
