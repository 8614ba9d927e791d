// The parameters of one `stage` run: a JSON object whose keys are the HLS library's
// template-parameter names (docs/stage-command.md). Every read records the key, so that
// keys nobody asked for are reported as unknown; every error names the file and the key.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "fixed/format.hpp"

namespace hls4pc::stages {

class StageParams {
public:
    static StageParams load(const std::string& path);
    StageParams(nlohmann::json object, std::string file);

    int integer(const std::string& key);                  // required
    int integer(const std::string& key, int fallback);    // optional
    bool boolean(const std::string& key, bool fallback);
    double number(const std::string& key, double fallback);
    std::string text(const std::string& key, const std::string& fallback);
    bool has(const std::string& key) const { return object_.contains(key); }

    // <prefix>Precision and <prefix>IntPrecision (the library's keys, required), plus our own
    // optional <prefix>Quant, <prefix>Overflow (mode names) and <prefix>Signed.
    fx::Format format(const std::string& prefix, fx::Quant q, fx::Overflow o, bool is_signed = true);
    // The same keys, all optional, falling back to `fallback` field by field.
    fx::Format format_or(const std::string& prefix, const fx::Format& fallback);
    // A format given as one string key, e.g. "DistanceFormat": "ap_fixed<32,22>".
    fx::Format format_text(const std::string& key, const fx::Format& fallback);

    // Throws when a key was never read: a misspelt key must not be silently ignored.
    void reject_unknown_keys() const;
    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& expected) const;
    // fail() unless `divisor` divides `value`.
    void require_divides(const std::string& divisor_key, int divisor, const std::string& value_key, int value) const;

    const std::string& file() const { return file_; }
    // Every key a kind asked for (given or not): what its descriptor must document.
    const std::set<std::string>& keys_read() const { return read_; }

private:
    const nlohmann::json* find(const std::string& key);
    nlohmann::json object_;
    std::string file_;
    std::set<std::string> read_;
};

}  // namespace hls4pc::stages
