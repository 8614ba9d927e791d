#include "fixed/format.hpp"

#include <cctype>
#include <cmath>
#include <vector>

#include "util/error.hpp"

namespace hls4pc::fx {

namespace {

constexpr std::string_view kQuantNames[] = {"AP_TRN",         "AP_TRN_ZERO", "AP_RND",
                                            "AP_RND_ZERO",    "AP_RND_MIN_INF", "AP_RND_INF",
                                            "AP_RND_CONV"};
constexpr std::string_view kOverflowNames[] = {"AP_WRAP", "AP_SAT", "AP_SAT_ZERO", "AP_SAT_SYM",
                                               "AP_WRAP_SM"};

std::string upper_with_prefix(std::string_view text) {
    std::string s;
    for (char c : text) s += (char)std::toupper((unsigned char)c);
    if (s.rfind("AP_", 0) != 0) s = "AP_" + s;
    return s;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace((unsigned char)s.front())) s.remove_prefix(1);
    while (!s.empty() && std::isspace((unsigned char)s.back())) s.remove_suffix(1);
    return s;
}

[[noreturn]] void bad_format(std::string_view text, const std::string& why) {
    throw InputError("fixed-point format '" + std::string(text) + "': " + why);
}

int parse_int(std::string_view whole, std::string_view field, const char* what) {
    field = trim(field);
    if (field.empty()) bad_format(whole, std::string("missing ") + what);
    std::size_t i = 0;
    bool neg = false;
    if (field[0] == '-' || field[0] == '+') {
        neg = field[0] == '-';
        i = 1;
    }
    if (i == field.size()) bad_format(whole, std::string(what) + " '" + std::string(field) + "' is not an integer");
    long long v = 0;
    for (; i < field.size(); ++i) {
        if (!std::isdigit((unsigned char)field[i]))
            bad_format(whole, std::string(what) + " '" + std::string(field) + "' is not an integer");
        v = v * 10 + (field[i] - '0');
        if (v > 100000) bad_format(whole, std::string(what) + " '" + std::string(field) + "' is out of range");
    }
    return (int)(neg ? -v : v);
}

}  // namespace

std::string_view to_string(Quant q) { return kQuantNames[(int)q]; }
std::string_view to_string(Overflow o) { return kOverflowNames[(int)o]; }

Quant parse_quant(std::string_view text) {
    const std::string s = upper_with_prefix(trim(text));
    for (int i = 0; i < 7; ++i)
        if (s == kQuantNames[i]) return (Quant)i;
    throw_bad_value("quantization mode", std::string(text),
                    "one of AP_TRN, AP_TRN_ZERO, AP_RND, AP_RND_ZERO, AP_RND_MIN_INF, AP_RND_INF, AP_RND_CONV");
}

Overflow parse_overflow(std::string_view text) {
    const std::string s = upper_with_prefix(trim(text));
    for (int i = 0; i < 5; ++i)
        if (s == kOverflowNames[i]) return (Overflow)i;
    throw_bad_value("overflow mode", std::string(text),
                    "one of AP_WRAP, AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP_SM");
}

double Format::to_double(std::int64_t raw) const { return std::ldexp((double)raw, -frac_bits()); }

Format Format::make(int width, int int_bits, bool is_signed, Quant q, Overflow o) {
    const int max_w = is_signed ? 64 : 63;
    const std::string spelled = std::string(is_signed ? "ap_fixed<" : "ap_ufixed<") +
                                std::to_string(width) + "," + std::to_string(int_bits) + ">";
    if (width < 1 || width > max_w)
        bad_format(spelled, "width " + std::to_string(width) + " is out of range, expected 1.." +
                                std::to_string(max_w) + (is_signed ? "" : " for unsigned formats"));
    if (int_bits < -1024 || int_bits > 1024)
        bad_format(spelled, "integer bits " + std::to_string(int_bits) + " are out of range, expected -1024..1024");
    if (!is_signed && o == Overflow::WRAP_SM)
        bad_format(spelled, "AP_WRAP_SM is not defined for unsigned formats (SystemC rejects it too)");
    Format f;
    f.width = width;
    f.int_bits = int_bits;
    f.is_signed = is_signed;
    f.quant = q;
    f.overflow = o;
    return f;
}

Format Format::parse(std::string_view text) {
    const std::string_view t = trim(text);
    const std::size_t lt = t.find('<');
    if (lt == std::string_view::npos || t.back() != '>')
        bad_format(text, "expected ap_fixed<W,I[,Q[,O]]>, ap_ufixed<W,I[,Q[,O]]>, ap_int<W> or ap_uint<W>");
    const std::string_view kind = trim(t.substr(0, lt));
    std::vector<std::string_view> args;
    std::string_view inner = t.substr(lt + 1, t.size() - lt - 2);
    if (inner.find_first_of("<>") != std::string_view::npos) bad_format(text, "unbalanced '<' or '>'");
    while (true) {
        const std::size_t comma = inner.find(',');
        args.push_back(trim(inner.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        inner.remove_prefix(comma + 1);
    }
    const bool integer = kind == "ap_int" || kind == "ap_uint";
    const bool fixed = kind == "ap_fixed" || kind == "ap_ufixed";
    if (!integer && !fixed)
        bad_format(text, "unknown type '" + std::string(kind) + "', expected ap_fixed, ap_ufixed, ap_int or ap_uint");
    const bool is_signed = kind == "ap_fixed" || kind == "ap_int";
    Format f;
    if (integer) {
        if (args.size() != 1) bad_format(text, std::string(kind) + " takes exactly one parameter <W>");
        const int w = parse_int(text, args[0], "width");
        f = make(w, w, is_signed);
        f.is_integer_type = true;
        return f;
    }
    if (args.size() < 2) bad_format(text, std::string(kind) + " needs at least <W,I>");
    if (args.size() > 5) bad_format(text, "too many parameters, expected <W,I[,Q[,O[,N]]]>");
    const int w = parse_int(text, args[0], "width");
    const int i = parse_int(text, args[1], "integer bits");
    Quant q = Quant::TRN;
    Overflow o = Overflow::WRAP;
    try {
        if (args.size() >= 3) q = parse_quant(args[2]);
        if (args.size() >= 4) o = parse_overflow(args[3]);
    } catch (const InputError& e) {
        bad_format(text, e.what());
    }
    if (args.size() == 5 && parse_int(text, args[4], "saturation bits") != 0)
        bad_format(text, "saturation bits N other than 0 are not supported");
    try {
        f = make(w, i, is_signed, q, o);
    } catch (const InputError& e) {
        // make() names the canonical spelling; the user's own text is more useful here.
        const std::string msg = e.what();
        bad_format(text, msg.substr(msg.find(": ") + 2));
    }
    f.spelled_modes = (int)std::min<std::size_t>(args.size() - 2, 2);
    return f;
}

std::string Format::str() const {
    if (is_integer_type && int_bits == width && quant == Quant::TRN && overflow == Overflow::WRAP)
        return std::string(is_signed ? "ap_int<" : "ap_uint<") + std::to_string(width) + ">";
    std::string s = std::string(is_signed ? "ap_fixed<" : "ap_ufixed<") + std::to_string(width) +
                    "," + std::to_string(int_bits);
    int modes = spelled_modes;
    if (overflow != Overflow::WRAP) modes = 2;
    else if (quant != Quant::TRN) modes = std::max(modes, 1);
    if (modes >= 1) s += "," + std::string(to_string(quant));
    if (modes >= 2) s += "," + std::string(to_string(overflow));
    return s + ">";
}

}  // namespace hls4pc::fx
