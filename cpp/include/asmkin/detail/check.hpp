#pragma once
// Argument checks shared by the core. Every failure names the argument, its value and what is allowed,
// so that Python users see the same message through pybind11's exception translation.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace asmkin::detail {

// Shortest round-trip text for a double ("0.15", "nan", "-inf").
inline std::string format(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

// "name" for a scalar, "name[i]" for element i of a batch of n > 1.
inline std::string element_name(const char* name, std::size_t index, std::size_t count) {
    if (count <= 1) return name;
    return std::string(name) + "[" + std::to_string(index) + "]";
}

inline void require_finite(double value, const std::string& name) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(name + " = " + format(value) + ": must be finite");
    }
}

inline void require_positive(double value, const std::string& name) {
    if (!(std::isfinite(value) && value > 0.0)) {
        throw std::invalid_argument(name + " = " + format(value) + ": must be positive and finite");
    }
}

// An allowed interval, to 12 significant digits: the bounds are derived (0.150 + 0.053 is
// 0.20299999999999999 in binary), and the reader wants "0.203".
inline std::string interval(double lo, double hi) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "[%.12g, %.12g]", lo, hi);
    return buffer;
}

}  // namespace asmkin::detail
