// The schema of a section of hw_config/resource_model.yaml: per coefficient its key, the
// member it fills, its range, what it means and which resource `calibrate` fits it for.
// One schema drives the loader (every key required, unknown keys refused, ranges checked),
// `calibrate` (what it fits, how it names it) and `info` / docs/stages (what it means).
#pragma once

#include <any>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace hls4pc::resources {

// The resource whose fit a coefficient takes part in (calibrate fits LUT and FF per kind;
// BRAM and DSP are structural).
enum class FitTarget { None, Lut, Ff };
const char* to_string(FitTarget t);

struct CoefficientField {
    std::string key;
    std::string doc;
    double lo = 0, hi = 1e12;            // numbers only
    std::vector<std::string> choices;    // non-empty: a text coefficient, one of these
    FitTarget fit = FitTarget::None;
    std::function<double&(void*)> number;     // numbers: the member in the section's struct
    std::function<std::string&(void*)> text;  // choices: likewise
};

// A section: the fields of one coefficient struct. Stage kinds' sections live in
// ResourceModel::stages (by kind name) as std::any holding the struct; `make` gives the
// struct's default for that.
struct CoefficientSection {
    std::string name;
    std::vector<CoefficientField> fields;
    std::function<std::any()> make;
    std::function<void*(std::any&)> data;  // the struct inside an any that `make` made
    const CoefficientField* find(const std::string& key) const;
};

// Builds a section for struct T: schema<T>("relu").number("base_lut", &T::base_lut, ...).
template <class T>
class SectionSchema {
public:
    explicit SectionSchema(std::string name) {
        s_.name = std::move(name);
        s_.make = [] { return std::any(T{}); };
        s_.data = [](std::any& a) -> void* { return std::any_cast<T>(&a); };
    }
    SectionSchema& number(std::string key, double T::*member, std::string doc, FitTarget fit = FitTarget::None,
                          double lo = 0, double hi = 1e12) {
        CoefficientField f;
        f.key = std::move(key);
        f.doc = std::move(doc);
        f.lo = lo;
        f.hi = hi;
        f.fit = fit;
        f.number = [member](void* p) -> double& { return static_cast<T*>(p)->*member; };
        s_.fields.push_back(std::move(f));
        return *this;
    }
    SectionSchema& choice(std::string key, std::string T::*member, std::vector<std::string> choices, std::string doc) {
        CoefficientField f;
        f.key = std::move(key);
        f.doc = std::move(doc);
        f.choices = std::move(choices);
        f.text = [member](void* p) -> std::string& { return static_cast<T*>(p)->*member; };
        s_.fields.push_back(std::move(f));
        return *this;
    }
    operator CoefficientSection() const { return s_; }  // NOLINT: a builder's result

private:
    CoefficientSection s_;
};

}  // namespace hls4pc::resources
