#include "trace/vcd_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.hpp"

#ifndef HLS4PC_VERSION
#error "HLS4PC_VERSION: CMakeLists.txt sets it on this file (the project version)"
#endif

namespace hls4pc::trace {

namespace {

std::string vcd_id(std::size_t n) {  // printable ASCII 33..126, shortest first
    std::string id;
    do {
        id += (char)(33 + n % 94);
        n /= 94;
    } while (n);
    return id;
}

// An IEEE 1364 simple identifier: letters, digits, '_' (and '$', not used), not starting
// with a digit. GTKWave would read '.' as a scope separator and "[3]" as a bit select.
std::string sanitize(const std::string& s) {
    std::string out = s.empty() ? "_" : s;
    for (char& c : out)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
    if (out[0] >= '0' && out[0] <= '9') out = "_" + out;
    return out;
}

int trailing_zeros(std::uint64_t v) {  // decimal
    int n = 0;
    while (v && v % 10 == 0) {
        v /= 10;
        ++n;
    }
    return n;
}

std::uint64_t pow10(int e) {
    std::uint64_t p = 1;
    while (e-- > 0) p *= 10;
    return p;
}

// 10^e fs as an IEEE 1364 timescale: 1, 10 or 100 of fs, ps, ns, us, ms, s.
std::string timescale_text(int e) {
    static const char* units[] = {"fs", "ps", "ns", "us", "ms", "s"};
    return std::to_string(pow10(e % 3)) + " " + units[e / 3];
}

std::string fs_text(std::uint64_t fs) {  // e.g. "10 ns", "3.333333 ns"
    std::ostringstream o;
    o.precision(12);
    if (fs % 1000000 == 0) o << fs / 1000000 << " ns";
    else o << (double)fs / 1e6 << " ns";
    return o.str();
}

// Appends text to a buffer flushed to the stream every MB: a clocked trace has hundreds of
// millions of lines.
class Out {
public:
    explicit Out(std::ostream& o) : o_(o) { buf_.reserve(kFlush + 4096); }
    ~Out() { flush(); }
    Out& operator<<(const std::string& s) {
        buf_ += s;
        return check();
    }
    Out& operator<<(const char* s) {
        buf_ += s;
        return check();
    }
    Out& operator<<(char c) {
        buf_ += c;
        return check();
    }
    Out& number(std::uint64_t v) {
        char tmp[24];
        const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        buf_.append(tmp, r.ptr);
        return check();
    }
    Out& binary(std::uint64_t v) {  // shortest binary digits, "0" for 0 (IEEE 1364 left-extends with 0)
        int b = 63;
        while (b > 0 && !((v >> b) & 1)) --b;
        for (; b >= 0; --b) buf_ += ((v >> b) & 1) ? '1' : '0';
        return check();
    }
    void flush() {
        o_.write(buf_.data(), (std::streamsize)buf_.size());
        buf_.clear();
    }

private:
    static constexpr std::size_t kFlush = 1 << 20;
    Out& check() {
        if (buf_.size() >= kFlush) flush();
        return *this;
    }
    std::ostream& o_;
    std::string buf_;
};

}  // namespace

std::string VcdWriter::version() { return std::string("hls4pc-sim ") + HLS4PC_VERSION; }

VcdWriter::VcdWriter(double clock_mhz, bool with_clock) : with_clock_(with_clock), created_(std::time(nullptr)) {
    if (!(clock_mhz > 0) || !std::isfinite(clock_mhz) || clock_mhz > 5e8)
        throw std::invalid_argument("VcdWriter: clock_mhz must be in (0, 5e8], not " + std::to_string(clock_mhz));
    const double exact_fs = 1e9 / clock_mhz;
    const std::uint64_t period_fs = (std::uint64_t)std::llround(exact_fs);
    int e = trailing_zeros(period_fs);
    if (with_clock_) e = std::min(e, trailing_zeros(period_fs / 2));
    e = std::min(e, 17);  // 100 s, the largest timescale
    const std::uint64_t unit_fs = pow10(e);
    timescale_ = timescale_text(e);
    units_per_cycle_ = period_fs / unit_fs;
    half_units_ = (period_fs / 2) / unit_fs;

    std::ostringstream c;
    c.precision(12);
    c << "clock " << clock_mhz << " MHz, period " << fs_text(period_fs)
      << (std::fabs(exact_fs - (double)period_fs) > 1e-3 ? " (rounded to a fs)" : "") << ": ";
    if (units_per_cycle_ == 1) c << "one time unit (" << timescale_ << ") is one clock cycle";
    else c << "one clock cycle is " << units_per_cycle_ << " time units of " << timescale_ << ", cycle n starts at #"
           << units_per_cycle_ << "*n";
    if (with_clock_)
        c << "; clk rises at each cycle's start, where the other variables change, and falls " << half_units_
          << " units later";
    else c << "; no clk variable (written without a clock: it would add two value changes a cycle)";
    comments_.push_back(c.str());
}

int VcdWriter::add_var(const std::string& scope, const std::string& name, int bits, std::uint64_t initial) {
    if (!changes_.empty()) throw std::logic_error("VcdWriter: variables must be added before the first change");
    if (bits < 1 || bits > 64) throw std::logic_error("VcdWriter: " + name + ": bits must be 1..64");
    if (bits < 64 && (initial >> bits)) throw std::logic_error("VcdWriter: " + name + ": initial value too wide");
    const std::string s = sanitize(scope);
    std::string n = sanitize(name);
    if (s == "pipeline" && n == "clk" && with_clock_) n += "_";
    for (int k = 2;; ++k) {
        bool taken = false;
        for (const Var& v : vars_) taken = taken || (v.scope == s && v.name == n);
        if (!taken) break;
        n = sanitize(name) + "_" + std::to_string(k);
    }
    vars_.push_back(Var{s, n, vcd_id(vars_.size() + (with_clock_ ? 1 : 0)), bits, initial, initial, 0});
    return (int)vars_.size() - 1;
}

void VcdWriter::comment(const std::string& text) {
    if (text.find("$end") != std::string::npos) throw std::logic_error("VcdWriter: a comment cannot hold $end");
    comments_.push_back(text);
}

void VcdWriter::change(std::uint64_t cycle, int var, std::uint64_t value) {
    Var& v = vars_.at((std::size_t)var);
    if (v.bits < 64 && (value >> v.bits))
        throw std::logic_error("VcdWriter: " + v.name + ": value " + std::to_string(value) + " does not fit " +
                               std::to_string(v.bits) + " bits");
    if (cycle < v.last_cycle || cycle < end_cycle_)
        throw std::logic_error("VcdWriter: " + v.name + ": time went backwards");
    if (v.last == value) return;
    v.last = value;
    v.last_cycle = cycle;
    in_order_ = in_order_ && cycle >= max_cycle_;
    max_cycle_ = std::max(max_cycle_, cycle);
    changes_.push_back(Change{cycle, var, value});
}

void VcdWriter::end(std::uint64_t cycle) {
    if (cycle < max_cycle_ || cycle < end_cycle_) throw std::logic_error("VcdWriter: the end is before a change");
    end_cycle_ = cycle;
}

void VcdWriter::write(std::ostream& os) const {
    if (!in_order_) {
        std::stable_sort(changes_.begin(), changes_.end(),
                         [](const Change& a, const Change& b) { return a.cycle < b.cycle; });
        in_order_ = true;
    }
    const std::vector<Change>& all = changes_;
    Out o(os);
    char date[64];
    std::tm tm{};
    gmtime_r(&created_, &tm);
    std::strftime(date, sizeof date, "%B %d, %Y %H:%M:%S UTC", &tm);
    o << "$date " << date << " $end\n";
    o << "$version " << version() << " $end\n";
    for (const auto& c : comments_) o << "$comment " << c << " $end\n";
    o << "$timescale " << timescale_ << " $end\n";
    const std::string clk_id = "!";  // with_clock_: the first identifier
    o << "$scope module pipeline $end\n";
    if (with_clock_) o << "$var wire 1 " << clk_id << " clk $end\n";
    std::vector<std::string> scopes;  // in order of first use
    for (const Var& v : vars_) {
        bool seen = false;
        for (const auto& s : scopes) seen = seen || s == v.scope;
        if (!seen) scopes.push_back(v.scope);
    }
    for (const auto& s : scopes) {
        if (s != "pipeline") o << "$scope module " << s << " $end\n";
        for (const Var& v : vars_)
            if (v.scope == s) {
                o << "$var wire " << std::to_string(v.bits) << " " << v.id << " " << v.name << " $end\n";
            }
        if (s != "pipeline") o << "$upscope $end\n";
    }
    o << "$upscope $end\n$enddefinitions $end\n";

    auto value = [&](const Var& v, std::uint64_t x) {
        if (v.bits == 1) o << (char)('0' + (int)x) << v.id << '\n';
        else {
            o << 'b';
            o.binary(x);
            o << ' ' << v.id << '\n';
        }
    };
    auto stamp = [&](std::uint64_t units) {
        o << '#';
        o.number(units);
        o << '\n';
    };
    const std::uint64_t U = units_per_cycle_, H = half_units_;

    // #0: every variable's value at time 0 (the last change at cycle 0, or its initial).
    std::vector<std::uint64_t> shown(vars_.size());
    for (std::size_t k = 0; k < vars_.size(); ++k) shown[k] = vars_[k].initial;
    std::size_t i = 0;
    for (; i < all.size() && all[i].cycle == 0; ++i) shown[(std::size_t)all[i].var] = all[i].value;
    o << "#0\n$dumpvars\n";
    if (with_clock_) o << '1' << clk_id << '\n';
    for (std::size_t k = 0; k < vars_.size(); ++k) value(vars_[k], shown[k]);
    o << "$end\n";

    // The clock: falling edge of cycle `fall` next; rising edges of cycles <= fall done.
    std::uint64_t fall = 0;
    auto clock_until = [&](std::uint64_t c) {  // edges before c*U
        for (; fall < c; ++fall) {
            stamp(fall * U + H);
            o << '0' << clk_id << '\n';
            if (fall + 1 < c) {
                stamp((fall + 1) * U);
                o << '1' << clk_id << '\n';
            }
        }
    };

    // Then one timestamp a cycle that has changes: each variable's last value at that
    // cycle, where it differs from the value shown.
    std::vector<std::size_t> slot(vars_.size(), SIZE_MAX);
    std::vector<int> touched;
    std::vector<std::uint64_t> pending;
    std::uint64_t last_stamp = 0;  // units of the last timestamp written (#0 above)
    while (i < all.size()) {
        const std::uint64_t c = all[i].cycle;
        touched.clear();
        pending.clear();
        for (; i < all.size() && all[i].cycle == c; ++i) {
            const std::size_t var = (std::size_t)all[i].var;
            if (slot[var] == SIZE_MAX) {
                slot[var] = touched.size();
                touched.push_back((int)var);
                pending.push_back(all[i].value);
            } else pending[slot[var]] = all[i].value;
        }
        bool any = with_clock_;
        for (std::size_t k = 0; k < touched.size(); ++k) any = any || pending[k] != shown[(std::size_t)touched[k]];
        if (with_clock_) clock_until(c);
        if (any) {
            stamp(c * U);
            last_stamp = c * U;
            if (with_clock_) o << '1' << clk_id << '\n';
        }
        for (std::size_t k = 0; k < touched.size(); ++k) {
            const std::size_t var = (std::size_t)touched[k];
            slot[var] = SIZE_MAX;
            if (pending[k] == shown[var]) continue;
            shown[var] = pending[k];
            value(vars_[var], pending[k]);
        }
    }
    if (with_clock_) clock_until(end_cycle_);
    if (end_cycle_ * U > last_stamp) {
        stamp(end_cycle_ * U);
        if (with_clock_) o << '1' << clk_id << '\n';
    }
    o.flush();
}

std::string VcdWriter::text() const {
    std::ostringstream o;
    write(o);
    return o.str();
}

void VcdWriter::write(const std::string& path) const {
    write_file_atomically(path, [this](std::ostream& o) { write(o); });
}

}  // namespace hls4pc::trace
