#pragma once
// Typed parameters declared once, next to the fields they set (after VCML's
// property<>: a key, its default, its range and its meaning live in one
// place). A block's config struct carries a table of its fields; the
// platform's key registry, `stereo-vp keys`, the defaults and the parsing of
// the platform file and --set are all built from these tables, and the
// models read plain struct fields (no look-up by key string).
//
//     struct DdrTiming {
//         double mt_per_s = 1066;  // the default, here only
//         static const ParamTable<DdrTiming>& params();  // key, range, meaning of each field
//     };
//     ... param::real("ddr.mt_s", &DdrTiming::mt_per_s, 100, 4000, "transfers per second / 1e6") ...
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>
#include "svp/golden/error.h"

namespace svp {

struct KeySpec {
    std::string key;
    enum Kind { Int, Real, Text, Flag } kind;
    std::string fallback;  // the default
    double min = 0, max = 0;           // Int / Real
    std::vector<std::string> choices;  // Text: allowed values; Int: allowed values (empty = the range)
    std::string help;
    // Text values that have more than one spelling (a set written in any
    // order): returns the canonical text, or throws svp::Error with a message
    // that starts with the key. check_value stores what it returns.
    std::function<std::string(const std::string&)> normalise;
};

// Checks `value` against the spec; returns it normalised (flags true/false).
// Throws svp::Error "<origin>: <key> = <value> ..." naming what is wrong.
std::string check_value(const KeySpec& k, const std::string& value, const std::string& origin);

template <typename S>
struct ParamField {
    KeySpec spec;
    std::function<void(S&, const std::string&)> set;  // from checked text
};

template <typename S>
class ParamTable {
  public:
    ParamTable(std::vector<ParamField<S>> fields) : fields_(std::move(fields)) {}
    const std::vector<ParamField<S>>& fields() const { return fields_; }
    // Every field at its default.
    void defaults(S& s) const {
        for (const auto& f : fields_) f.set(s, f.spec.fallback);
    }
    // Every field from `value_of(key)` (text already checked by the registry).
    template <typename ValueOf>
    void apply(S& s, ValueOf&& value_of) const {
        for (const auto& f : fields_) f.set(s, value_of(f.spec.key));
    }
    std::vector<KeySpec> specs() const {
        std::vector<KeySpec> out;
        for (const auto& f : fields_) out.push_back(f.spec);
        return out;
    }

  private:
    std::vector<ParamField<S>> fields_;
};

namespace param {

// The default of every field is its struct's own member initializer (read
// from a value-initialised S): written once, where the field is declared.
std::string fmt(double v);
// "0x" and upper-case hex digits, at least `digits` of them (8: an AXI address as Vivado's
// address editor writes it); the one hex() of the project's messages and key values
std::string hex(uint64_t v, int digits = 0);
double to_number(const std::string& text);  // decimal, 0x hex, exponent (checked text)

template <typename S, typename T>
ParamField<S> integer(const char* key, T S::*m, double min, double max, const char* help, std::vector<std::string> choices = {}) {
    return {{key, KeySpec::Int, std::to_string(int64_t(S{}.*m)), min, max, std::move(choices), help, {}},
            [m](S& s, const std::string& t) { s.*m = T(to_number(t)); }};
}
// An address or a stride: an integer shown in hex.
template <typename S, typename T>
ParamField<S> address(const char* key, T S::*m, double min, double max, const char* help) {
    return {{key, KeySpec::Int, hex(uint64_t(S{}.*m)), min, max, {}, help, {}},
            [m](S& s, const std::string& t) { s.*m = T(to_number(t)); }};
}
template <typename S>
ParamField<S> real(const char* key, double S::*m, double min, double max, const char* help) {
    return {{key, KeySpec::Real, fmt(S{}.*m), min, max, {}, help, {}}, [m](S& s, const std::string& t) { s.*m = to_number(t); }};
}
template <typename S>
ParamField<S> flag(const char* key, bool S::*m, const char* help) {
    return {{key, KeySpec::Flag, S{}.*m ? "true" : "false", 0, 0, {}, help, {}}, [m](S& s, const std::string& t) { s.*m = t == "true"; }};
}
template <typename S>
ParamField<S> text(const char* key, std::string S::*m, std::vector<std::string> choices, const char* help) {
    return {{key, KeySpec::Text, S{}.*m, 0, 0, std::move(choices), help, {}}, [m](S& s, const std::string& t) { s.*m = t; }};
}
// A named choice kept as an enum or a bool: `names` lists the values in the
// order of their meaning, `to`/`from` convert.
template <typename S, typename T>
ParamField<S> choice(const char* key, T S::*m, std::vector<std::string> names, std::function<T(const std::string&)> to,
                     std::function<std::string(T)> from, const char* help) {
    return {{key, KeySpec::Text, from(S{}.*m), 0, 0, std::move(names), help, {}},
            [m, to](S& s, const std::string& t) { s.*m = to(t); }};
}

// A value kept in another form than its text (a bit set): `to` parses the
// text (throwing svp::Error that names the key), `from` prints the canonical
// text, which is what the registry stores and reports show.
template <typename S, typename T>
ParamField<S> canonical(const char* key, T S::*m, std::function<T(const std::string&)> to,
                        std::function<std::string(T)> from, const char* help) {
    KeySpec k{key, KeySpec::Text, from(S{}.*m), 0, 0, {}, help, {}};
    k.normalise = [to, from](const std::string& t) { return from(to(t)); };
    return {k, [m, to](S& s, const std::string& t) { s.*m = to(t); }};
}

// A field reached through an accessor (nested structs, arrays): `get(s)`
// returns a reference to it. Kind from its type; addresses shown in hex.
template <typename S, typename Get>
ParamField<S> via(const char* key, Get get, double min, double max, const char* help, std::vector<std::string> choices = {},
                  bool hex_default = false) {
    S d{};
    using T = std::decay_t<decltype(get(d))>;
    KeySpec k{key, KeySpec::Int, "", min, max, std::move(choices), help, {}};
    if constexpr (std::is_same_v<T, bool>) {
        k.kind = KeySpec::Flag;
        k.fallback = get(d) ? "true" : "false";
        return {k, [get](S& s, const std::string& t) { get(s) = t == "true"; }};
    } else if constexpr (std::is_same_v<T, std::string>) {
        k.kind = KeySpec::Text;
        k.fallback = get(d);
        return {k, [get](S& s, const std::string& t) { get(s) = t; }};
    } else if constexpr (std::is_floating_point_v<T>) {
        k.kind = KeySpec::Real;
        k.fallback = fmt(get(d));
        return {k, [get](S& s, const std::string& t) { get(s) = to_number(t); }};
    } else {
        k.fallback = hex_default ? hex(uint64_t(get(d))) : std::to_string(int64_t(get(d)));
        return {k, [get](S& s, const std::string& t) { get(s) = T(to_number(t)); }};
    }
}

}  // namespace param
}  // namespace svp
