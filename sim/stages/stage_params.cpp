#include "stages/stage_params.hpp"

#include <filesystem>
#include <fstream>

#include "util/did_you_mean.hpp"
#include "util/error.hpp"

namespace hls4pc::stages {

StageParams StageParams::load(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, expected a JSON parameter file");
    if (std::filesystem::file_size(path, ec) > (1u << 20) && !ec)
        throw InputError(path + ": " + std::to_string(std::filesystem::file_size(path, ec)) +
                         " bytes, expected a JSON parameter file of at most 1 MiB");
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open the parameter file");
    nlohmann::json j;
    // nlohmann keeps the last of two equal keys silently: note them while parsing.
    std::set<std::string> keys;
    std::string twice;
    const auto note_keys = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        if (event == nlohmann::json::parse_event_t::key && depth == 1 && parsed.is_string() &&
            !keys.insert(parsed.get<std::string>()).second && twice.empty())
            twice = parsed.get<std::string>();
        return true;
    };
    try {
        j = nlohmann::json::parse(in, note_keys);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    if (!twice.empty()) throw InputError(path + ": key '" + twice + "' given twice, expected each key once");
    if (!j.is_object()) throw InputError(path + ": expected a JSON object of parameter names and values");
    return StageParams(std::move(j), path);
}

StageParams::StageParams(nlohmann::json object, std::string file) : object_(std::move(object)), file_(std::move(file)) {}

const nlohmann::json* StageParams::find(const std::string& key) {
    read_.insert(key);
    auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
}

void StageParams::fail(const std::string& key, const std::string& value, const std::string& expected) const {
    throw_bad_value(file_ + ": key '" + key + "'", value, expected);
}

int StageParams::integer(const std::string& key) {
    const nlohmann::json* v = find(key);
    if (!v) throw InputError(file_ + ": missing key '" + key + "' (an integer)");
    if (!v->is_number_integer()) fail(key, v->dump(), "an integer");
    // Above INT64_MAX an unsigned value would wrap to a negative long long.
    if (v->is_number_unsigned() && v->get<unsigned long long>() > (1ull << 30))
        fail(key, v->dump(), "an integer of magnitude below 2^30");
    const long long x = v->get<long long>();
    if (x < -(1LL << 30) || x > (1LL << 30)) fail(key, v->dump(), "an integer of magnitude below 2^30");
    return (int)x;
}

int StageParams::integer(const std::string& key, int fallback) { return has(key) ? integer(key) : (find(key), fallback); }

bool StageParams::boolean(const std::string& key, bool fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    if (v->is_boolean()) return v->get<bool>();
    if (v->is_number_unsigned() && v->get<unsigned long long>() <= 1) return v->get<unsigned long long>() == 1;
    if (v->is_number_integer() && !v->is_number_unsigned() && (v->get<long long>() == 0 || v->get<long long>() == 1))
        return v->get<long long>() == 1;
    fail(key, v->dump(), "true/false (or 1/0)");
}

double StageParams::number(const std::string& key, double fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    if (!v->is_number()) fail(key, v->dump(), "a number");
    return v->get<double>();
}

std::string StageParams::text(const std::string& key, const std::string& fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    if (!v->is_string()) fail(key, v->dump(), "a string");
    return v->get<std::string>();
}

fx::Format StageParams::format(const std::string& prefix, fx::Quant q, fx::Overflow o, bool is_signed) {
    const int w = integer(prefix + "Precision");
    const int i = integer(prefix + "IntPrecision");
    fx::Format fallback;
    try {
        fallback = fx::Format::make(w, i, boolean(prefix + "Signed", is_signed), q, o);
    } catch (const InputError& e) {
        throw InputError(file_ + ": keys '" + prefix + "Precision'/'" + prefix + "IntPrecision': " + e.what());
    }
    return format_or(prefix, fallback);
}

fx::Format StageParams::format_or(const std::string& prefix, const fx::Format& fallback) {
    const int w = integer(prefix + "Precision", fallback.width);
    const int i = integer(prefix + "IntPrecision", fallback.int_bits);
    const bool s = boolean(prefix + "Signed", fallback.is_signed);
    fx::Quant q = fallback.quant;
    fx::Overflow o = fallback.overflow;
    try {
        if (has(prefix + "Quant")) q = fx::parse_quant(text(prefix + "Quant", ""));
    } catch (const InputError& e) {
        fail(prefix + "Quant", text(prefix + "Quant", ""), "a quantization mode: " + std::string(e.what()));
    }
    try {
        if (has(prefix + "Overflow")) o = fx::parse_overflow(text(prefix + "Overflow", ""));
    } catch (const InputError& e) {
        fail(prefix + "Overflow", text(prefix + "Overflow", ""), "an overflow mode: " + std::string(e.what()));
    }
    try {
        return fx::Format::make(w, i, s, q, o);
    } catch (const InputError& e) {
        throw InputError(file_ + ": keys '" + prefix + "Precision'/'" + prefix + "IntPrecision': " + e.what());
    }
}

fx::Format StageParams::format_text(const std::string& key, const fx::Format& fallback) {
    if (!has(key)) {
        find(key);
        return fallback;
    }
    const std::string t = text(key, "");
    try {
        return fx::Format::parse(t);
    } catch (const InputError& e) {
        fail(key, t, std::string("a fixed-point format: ") + e.what());
    }
}

void StageParams::reject_unknown_keys() const {
    std::string unknown, known;
    for (auto it = object_.begin(); it != object_.end(); ++it)
        if (!read_.count(it.key())) unknown += (unknown.empty() ? "'" : ", '") + it.key() + "'";
    if (unknown.empty()) return;
    for (const auto& k : read_) known += (known.empty() ? "" : ", ") + k;
    std::string hint;
    for (auto it = object_.begin(); it != object_.end() && hint.empty(); ++it) {
        if (read_.count(it.key())) continue;
        const std::string n = nearest_name(it.key(), std::vector<std::string>(read_.begin(), read_.end()));
        if (!n.empty()) hint = "; did you mean '" + n + "' for '" + it.key() + "'?";
    }
    throw InputError(file_ + ": unknown key(s) " + unknown + "; this kind takes: " + known + hint);
}

void StageParams::require_divides(const std::string& divisor_key, int divisor, const std::string& value_key,
                                  int value) const {
    if (divisor <= 0 || value % divisor != 0)
        fail(divisor_key, std::to_string(divisor),
             "a positive divisor of " + value_key + " (" + std::to_string(value) + ")");
}

}  // namespace hls4pc::stages
