#include "svp/golden/params.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace svp {
namespace param {

std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string hex(uint64_t v, int digits) {
    char b[32];
    std::snprintf(b, sizeof b, "0x%0*llX", std::clamp(digits, 0, 16), (unsigned long long)v);
    return b;
}

double to_number(const std::string& t) {
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) return double(std::strtoull(t.c_str(), nullptr, 16));
    return std::strtod(t.c_str(), nullptr);
}

}  // namespace param

static double parse_checked(const std::string& t, const std::string& what) {
    if (t.empty()) throw Error(what + ": empty value");
    char* end = nullptr;
    double v;
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
        if (t.size() > 18) throw Error(what + ": '" + t + "' is not a number");
        v = double(std::strtoull(t.c_str() + 2, &end, 16));
        if (end == t.c_str() + 2) throw Error(what + ": '" + t + "' is not a number");
    } else {
        v = std::strtod(t.c_str(), &end);
    }
    if (*end != '\0' || !std::isfinite(v)) throw Error(what + ": '" + t + "' is not a number");
    return v;
}

std::string check_value(const KeySpec& k, const std::string& value, const std::string& origin) {
    const std::string what = origin + ": " + k.key;
    switch (k.kind) {
        case KeySpec::Int: {
            const double n = parse_checked(value, what);
            if (n != std::floor(n)) throw Error(what + " = " + value + " must be a whole number");
            if (n < k.min || n > k.max)
                throw Error(what + " = " + value + " is out of range [" + std::to_string(int64_t(k.min)) + ", " +
                            std::to_string(int64_t(k.max)) + "]");
            if (!k.choices.empty()) {
                bool ok = false;
                std::string all;
                for (const auto& c : k.choices) {
                    ok |= param::to_number(c) == n;
                    all += (all.empty() ? "" : ", ") + c;
                }
                if (!ok) throw Error(what + " = " + value + " is not one of " + all);
            }
            return value;
        }
        case KeySpec::Real: {
            const double n = parse_checked(value, what);
            if (n < k.min || n > k.max) {
                char b[64];
                std::snprintf(b, sizeof b, " is out of range [%g, %g]", k.min, k.max);
                throw Error(what + " = " + value + b);
            }
            return value;
        }
        case KeySpec::Flag:
            if (value == "true" || value == "1" || value == "yes" || value == "on") return "true";
            if (value == "false" || value == "0" || value == "no" || value == "off") return "false";
            throw Error(what + " = " + value + " must be true or false");
        case KeySpec::Text:
            if (k.normalise) {
                try {
                    return k.normalise(value);
                } catch (const Error& e) {
                    throw Error(origin + ": " + e.what());
                }
            }
            if (!k.choices.empty()) {
                std::string all;
                for (const auto& c : k.choices) {
                    if (c == value) return value;
                    all += (all.empty() ? "" : ", ") + c;
                }
                throw Error(what + " = '" + value + "' is not one of " + all);
            }
            return value;
    }
    return value;
}

}  // namespace svp
