#include "io/vcd_reader.hpp"

#include "io/vcd_scanner.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "util/error.hpp"

namespace hls4pc::io {


// ---- VcdValue

std::string VcdValue::to_string() const {
    std::string s(static_cast<std::size_t>(width), '0');
    for (int i = 0; i < width; ++i) {
        const bool b = (bits[std::size_t(i) >> 6] >> (i & 63)) & 1;
        s[std::size_t(width - 1 - i)] = bit_unknown(i) ? (b ? 'z' : 'x') : (b ? '1' : '0');
    }
    return s;
}

// ---- the header

VcdReader::VcdReader(std::string path) : path_(std::move(path)) {
    using namespace vcd_detail;
    Scanner sc(path_, 0, 1);
    std::vector<std::string> scopes;
    std::vector<Token> args;
    std::string_view tok;
    std::uint64_t where;
    // The tokens of the section at `where` up to its $end; returns the line it opens on.
    auto section = [&](const std::string& keyword) {
        const std::size_t line = sc.line_at(where);
        args.clear();
        std::uint64_t at;
        for (;;) {
            if (!sc.next(tok, at))
                sc.fail_eof("end of file inside " + keyword + " (opened at line " + std::to_string(line) + "), expected $end");
            if (tok == "$end") return line;
            args.push_back({std::string(tok), sc.line_at(at)});
        }
    };
    auto joined = [&](const char* sep) {
        std::string s;
        for (const auto& a : args) s += (s.empty() ? "" : sep) + a.text;
        return s;
    };
    bool ended = false;
    while (!ended && sc.next(tok, where)) {
        const std::string kw(tok);
        if (kw == "$enddefinitions") {
            section(kw);
            ended = true;
        } else if (kw == "$scope") {
            const std::size_t line = section(kw);
            if (args.size() < 2)
                sc.fail_line(line, "expected $scope <type> <name> $end, got " + std::to_string(args.size()) + " token(s)");
            scopes.push_back(args[1].text);
        } else if (kw == "$upscope") {
            const std::size_t line = section(kw);
            if (scopes.empty()) sc.fail_line(line, "$upscope without an open $scope (unbalanced $upscope)");
            scopes.pop_back();
        } else if (kw == "$var") {
            VcdVar v;
            v.line = section(kw);
            if (args.size() < 4)
                sc.fail_line(v.line, "expected $var <type> <size> <id> <reference> [range] $end, got " +
                                         std::to_string(args.size()) + " token(s) before $end");
            const std::string& size = args[1].text;
            const auto [end, ec] = std::from_chars(size.data(), size.data() + size.size(), v.width);
            if (ec != std::errc() || end != size.data() + size.size() || v.width < 1 || v.width > kMaxWidth)
                sc.fail_line(args[1].line, "$var size '" + shorten(size) + "' is not a number from 1 to " + std::to_string(kMaxWidth));
            v.type = args[0].text;
            v.id = args[2].text;
            std::string ref = args[3].text;
            if (const auto b = ref.find('['); b != std::string::npos && b != 0) {  // "data[7:0]"
                v.range = ref.substr(b);
                ref.resize(b);
            }
            for (std::size_t i = 4; i < args.size(); ++i) v.range += args[i].text;
            for (const auto& s : scopes) v.name += s + ".";
            v.name += ref;
            // An alias is one signal under two names: a second width (or a real beside a
            // vector) would make one value two.
            if (const int known = lookup_id(v.id); known >= 0) {
                const IdInfo& first = ids_[static_cast<std::size_t>(known)];
                const VcdVar& fv = vars_[first.var];
                if (first.width != v.width || first.real != is_real_type(v.type))
                    sc.fail_line(v.line, "$var '" + shorten(v.name) + "' (" + v.type + ", " + std::to_string(v.width) +
                                             " bits) shares id '" + shorten(v.id) + "' with '" + shorten(fv.name) + "' (" +
                                             fv.type + ", " + std::to_string(fv.width) + " bits, line " +
                                             std::to_string(fv.line) + "), expected one width for one id");
            }
            var_id_.push_back(add_id(v.id, v.width, is_real_type(v.type), vars_.size()));
            by_name_[v.name].push_back(vars_.size());
            vars_.push_back(std::move(v));
        } else if (kw == "$timescale" || kw == "$date" || kw == "$version") {
            section(kw);
            (kw == "$timescale" ? timescale_ : kw == "$date" ? date_ : version_) = joined(kw == "$timescale" ? "" : " ");
        } else if (kw == "$dumpvars" || kw == "$dumpall" || kw == "$dumpon" || kw == "$dumpoff" || kw == "$end") {
            sc.fail(where, "got " + kw + " in the header, expected $enddefinitions $end before it");
        } else if (kw[0] == '$') {
            section(kw);  // $comment, and extensions such as $attrbegin: skipped
        } else {
            sc.fail(where, "got '" + shorten(kw) + "' in the header, expected a $keyword ($var, $scope, $upscope, "
                           "$timescale, $comment, ..., $enddefinitions)");
        }
    }
    if (!ended) sc.fail_eof("end of file in the header, expected $enddefinitions $end");
    body_offset_ = sc.abs(sc.p_);
    body_line_ = sc.line_at(body_offset_);
}

int VcdReader::add_id(const std::string& id, int width, bool real, std::size_t var) {
    if (const int known = lookup_id(id); known >= 0) return known;  // an alias
    const int index = static_cast<int>(ids_.size());
    ids_.push_back({width, real, -1, var});
    const std::uint64_t key = vcd_detail::pack_code(id);
    if (key == 0) {
        long_ids_.emplace(id, index);
        return index;
    }
    auto place = [this](std::pair<std::uint64_t, int> e) {
        std::size_t s = (e.first * 0x9E3779B97F4A7C15ull) >> code_shift_;  // Fibonacci hashing
        while (codes_[s].first != 0) s = (s + 1) & (codes_.size() - 1);
        codes_[s] = e;
    };
    if (2 * (ids_.size() + 1) > codes_.size()) {  // keep the table at most half full
        auto old = std::move(codes_);
        codes_.assign(std::max<std::size_t>(64, old.size() * 2), {0, -1});
        code_shift_ = 64 - __builtin_ctzll(codes_.size());
        for (const auto& e : old)
            if (e.first != 0) place(e);
    }
    place({key, index});
    return index;
}

int VcdReader::lookup_id(std::string_view id) const {
    const std::uint64_t key = vcd_detail::pack_code(id);
    if (key == 0) {
        if (long_ids_.empty()) return -1;
        const auto it = long_ids_.find(std::string(id));
        return it == long_ids_.end() ? -1 : it->second;
    }
    if (codes_.empty()) return -1;
    for (std::size_t s = (key * 0x9E3779B97F4A7C15ull) >> code_shift_;; s = (s + 1) & (codes_.size() - 1)) {
        if (codes_[s].first == key) return codes_[s].second;
        if (codes_[s].first == 0) return -1;
    }
}

std::optional<std::size_t> VcdReader::find(std::string_view name) const {
    std::string_view base = name;
    std::string range;
    const std::size_t dot = name.rfind('.');
    const std::size_t b = name.find('[', dot == std::string_view::npos ? 0 : dot);
    if (b != std::string_view::npos && b != 0 && name.back() == ']') {
        base = name.substr(0, b);
        while (!base.empty() && base.back() == ' ') base.remove_suffix(1);
        for (char c : name.substr(b))
            if (c != ' ') range += c;
    }
    const auto it = by_name_.find(std::string(base));
    if (it == by_name_.end()) return std::nullopt;
    for (std::size_t v : it->second)
        if (!range.empty() && vars_[v].range == range) return v;
    return it->second.front();
}

int VcdReader::watch(std::size_t var) {
    const VcdVar& v = vars_.at(var);
    IdInfo& info = ids_[static_cast<std::size_t>(var_id_[var])];
    if (info.real || vcd_detail::is_real_type(v.type))
        throw InputError(path_ + ":" + std::to_string(v.line) + ": cannot watch '" + v.name + "', a " + v.type +
                         " var: expected a bit-vector var (wire, reg, integer, ...)");
    if (info.watch < 0) {
        info.watch = static_cast<int>(watches_.size());
        Watch w;
        w.value.width = info.width;
        const std::size_t limbs = (static_cast<std::size_t>(info.width) + 63) / 64;
        w.value.bits.assign(limbs, 0);
        w.value.unknown.assign(limbs, ~0ull);  // x until the first change
        if (info.width % 64 != 0) w.value.unknown.back() = (1ull << (info.width % 64)) - 1;
        watches_.push_back(std::move(w));
    }
    watches_[static_cast<std::size_t>(info.watch)].handles.push_back(handles_);
    return handles_++;
}

// ---- the body

namespace vcd_detail {

class Body {
public:
    Body(VcdReader& r, Scanner& sc, VcdVisitor& v) : r_(r), sc_(sc), v_(v) {}

    void run() {
        for (const char* p = sc_.p_; sc_.skip_space(p, sc_.p_); p = sc_.p_) {
            switch (*(p = sc_.p_)) {
                case '0': case '1': case 'x': case 'X': case 'z': case 'Z': scalar(p); break;
                case 'b': case 'B': vector(p); break;
                case 'r': case 'R': case 's': case 'S': skipped(p); break;
                case '#': time(p); break;
                case '$': keyword(p); break;
                default: bad_token(p);
            }
        }
        if (section_)
            sc_.fail_eof("end of file inside " + std::string(section_) + " (opened at line " +
                         std::to_string(section_line_) + "), expected $end");
    }

private:
    using IdInfo = VcdReader::IdInfo;

    // The id code at `id` (after the value at `start`, kept): its IdInfo; `e` its end.
    const IdInfo& id_info(const char*& start, const char*& id, const char*& e) {
        const std::ptrdiff_t off = id - start;
        e = sc_.span(start, id);
        id = start + off;
        const std::string_view code(id, static_cast<std::size_t>(e - id));
        const int i = r_.lookup_id(code);
        if (i < 0)
            sc_.fail(sc_.abs(id), "unknown identifier code '" + shorten(code) + "' in a value change, expected one declared by a $var");
        return r_.ids_[static_cast<std::size_t>(i)];
    }
    // The id code after the value [start, q) and whitespace.
    const IdInfo& id_after(const char*& start, const char* q, const char*& id, const char*& e) {
        if (!sc_.skip_space(start, q))
            sc_.fail(sc_.abs(start), "end of file after the value '" + shorten(token(start)) + "', expected its identifier code");
        id = q;
        return id_info(start, id, e);
    }
    std::string_view token(const char* start) const {
        const char* e = start;
        while (e != sc_.end_ && kClass[uc(*e)] != kSpace) ++e;
        return std::string_view(start, static_cast<std::size_t>(e - start));
    }
    void deliver(int watch) {
        const VcdReader::Watch& w = r_.watches_[static_cast<std::size_t>(watch)];
        for (int h : w.handles) v_.change(h, w.value);
    }

    // 0!  1!  x!  z!
    void scalar(const char* p) {
        const char* start = p;
        if (start + 1 == sc_.end_) sc_.more(start);  // at EOF start[1] is the NUL sentinel
        if (kClass[uc(start[1])] != kTokenChar)
            sc_.fail(sc_.abs(start), std::string("value '") + *start +
                                         "' without its identifier code, expected <value><id> with no space between");
        const char *id = start + 1, *e;
        const IdInfo& info = id_info(start, id, e);
        if (info.watch >= 0 && !info.real) {
            VcdValue& v = r_.watches_[static_cast<std::size_t>(info.watch)].value;
            if (v.width == 1) {
                const auto d = kDigit[uc(*start)];
                v.bits[0] = d == kOne || d == kZ;
                v.unknown[0] = d == kX || d == kZ;
            } else {
                decode(v, start, 1);
            }
            deliver(info.watch);
        }
        sc_.p_ = e;
    }

    // b0101 !
    void vector(const char* p) {
        const char* start = p;
        const char* q = p + 1;
        for (std::uint64_t w; q + 8 <= sc_.end_ && (std::memcpy(&w, q, 8), binary8(w));) q += 8;
        sc_.scan(start, q, [](unsigned c) { return kDigit[c] != kBad; });
        const std::size_t n = static_cast<std::size_t>(q - start - 1);
        if (q != sc_.end_ && kClass[uc(*q)] != kSpace)
            sc_.fail(sc_.abs(start), "invalid value character '" + printable(*q) + "' in '" + shorten(token(start)) +
                                         "', expected b followed by 0, 1, x or z digits");
        if (n == 0) sc_.fail(sc_.abs(start), "empty vector value 'b', expected b<digits> <id>");
        const char *id, *e;
        const IdInfo& info = id_after(start, q, id, e);
        if (!info.real) {
            // Leading zeros beyond the width change nothing (GTKWave reads them too); other
            // extra digits are a value the var cannot hold.
            const char* digits = start + 1;
            std::size_t n_used = n;
            while (n_used > static_cast<std::size_t>(info.width) && *digits == '0') ++digits, --n_used;
            if (n_used > static_cast<std::size_t>(info.width))
                sc_.fail(sc_.abs(start), "the value '" + shorten(std::string_view(start, n + 1)) + "' has " + std::to_string(n) +
                                             " bits, more than the width " + std::to_string(info.width) + " of '" +
                                             r_.vars_[info.var].name + "' (id '" + r_.vars_[info.var].id + "')");
            if (info.watch >= 0) {
                decode(r_.watches_[static_cast<std::size_t>(info.watch)].value, digits, n_used);
                deliver(info.watch);
            }
        }
        sc_.p_ = e;
    }

    // r1.5 !  (and GTKWave's s<text> !): checked, never delivered (such vars cannot be watched)
    void skipped(const char* p) {
        const char* start = p;
        const char* q = sc_.span(start, p + 1);
        if (*start == 'r' || *start == 'R') {
            const char* num = start + 1 + (start[1] == '+');
            double d;
            const auto [end, ec] = std::from_chars(num, q, d);
            if (num == q || end != q || ec == std::errc::invalid_argument)
                sc_.fail(sc_.abs(start), "invalid real value '" + shorten(token(start)) + "', expected r<number> <id>");
        }
        const char *id, *e;
        id_after(start, q, id, e);
        sc_.p_ = e;
    }

    void time(const char* p) {
        const char* start = p;
        const char* e = sc_.span(start, p + 1);
        std::uint64_t t = 0;
        const auto [end, ec] = std::from_chars(start + 1, e, t);
        const std::string_view tok(start, static_cast<std::size_t>(e - start));
        if (e == start + 1 || end != e || ec != std::errc())
            sc_.fail(sc_.abs(start), "bad time '" + shorten(tok) + "', expected #<integer up to 2^64-1>");
        if (t < last_time_)
            sc_.fail(sc_.abs(start), "time " + std::string(tok) + " is before the previous #" + std::to_string(last_time_) +
                                         ", expected times that do not decrease");
        last_time_ = t;
        sc_.p_ = e;
        v_.time(t);
    }

    void keyword(const char* p) {
        const char* start = p;
        const char* e = sc_.span(start, p + 1);
        const std::string kw(start, static_cast<std::size_t>(e - start));
        const std::uint64_t where = sc_.abs(start);
        sc_.p_ = e;
        for (const char* s : {"$dumpvars", "$dumpall", "$dumpoff", "$dumpon"}) {
            if (kw != s) continue;
            if (section_)
                sc_.fail(where, kw + " inside " + section_ + " (opened at line " + std::to_string(section_line_) +
                                    "), expected $end first");
            section_ = s;
            section_line_ = sc_.line_at(where);
            if (kw == "$dumpoff" || kw == "$dumpon") v_.dump_off(kw == "$dumpoff");
            return;
        }
        if (kw == "$end") {
            if (!section_) sc_.fail(where, "$end without an open $dumpvars, $dumpall, $dumpoff or $dumpon");
            section_ = nullptr;
            return;
        }
        if (kw == "$var" || kw == "$scope" || kw == "$upscope" || kw == "$enddefinitions" || kw == "$timescale")
            sc_.fail(where, "got " + kw + " after $enddefinitions, expected value changes, #<time> or $dump...");
        const std::size_t line = sc_.line_at(where);  // $comment, and unknown sections: skipped
        std::string_view tok;
        for (std::uint64_t at; tok != "$end";)
            if (!sc_.next(tok, at))
                sc_.fail_eof("end of file inside " + kw + " (opened at line " + std::to_string(line) + "), expected $end");
    }

    [[noreturn]] void bad_token(const char* p) {
        sc_.fail(sc_.abs(p), "invalid value character '" + printable(*p) + "' in '" + shorten(token(p)) +
                                 "', expected a value change (0, 1, x or z then the id; b<bits> <id>; r<real> <id>), "
                                 "#<time> or a $keyword");
    }

    VcdReader& r_;
    Scanner& sc_;
    VcdVisitor& v_;
    std::uint64_t last_time_ = 0;
    const char* section_ = nullptr;  // the open $dump... section
    std::size_t section_line_ = 0;
};

}  // namespace vcd_detail

void VcdReader::read(VcdVisitor& visitor, const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
    vcd_detail::Scanner sc(path_, body_offset_, body_line_);
    sc.progress = &progress;
    if (progress) progress(body_offset_, sc.size);
    vcd_detail::Body(*this, sc, visitor).run();
    if (progress) progress(sc.read_to, sc.size);
}

}  // namespace hls4pc::io
