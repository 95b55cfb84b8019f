#pragma once
// Argument checks shared by the core. Every failure names the argument, its value and what is allowed,
// so that Python users see the same message through pybind11's exception translation.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace asmkin::detail {

// The one text of a number in messages ("0.15", "1e+301", "nan", "-inf"): the shortest that reads back
// as `value`, or with `digits` > 0, rounded to that many significant digits (as printf's %.<digits>g).
inline std::string format(double value, int digits = 0) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    std::array<char, 32> buffer{};
    char* const end = buffer.data() + buffer.size();
    const auto result = digits > 0 ? std::to_chars(buffer.data(), end, value, std::chars_format::general, digits)
                                   : std::to_chars(buffer.data(), end, value);
    return std::string(buffer.data(), result.ptr);
}

// "name" for a scalar, "name[i]" for element i of a batch of n > 1.
inline std::string element_name(const char* name, std::size_t index, std::size_t count) {
    if (count <= 1) return name;
    return std::string(name) + "[" + std::to_string(index) + "]";
}

// The entry of an enum value in a table written in the enum's order (its name, or what it maps to); a value
// outside the enum (a cast integer) throws "<argument>: unknown value <int>".
template <typename Value, typename Enum, std::size_t N>
Value enum_lookup(const std::array<Value, N>& table, Enum value, const char* argument) {
    const int index = static_cast<int>(value);
    if (index < 0 || static_cast<std::size_t>(index) >= N) {
        throw std::invalid_argument(std::string(argument) + ": unknown value " + std::to_string(index));
    }
    return table[static_cast<std::size_t>(index)];
}

// The checks take the name as a view: a literal costs nothing on the way through (the scalar calls run them
// on every argument), and the text is built only for the message.
inline void require_finite(double value, std::string_view name) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument(std::string(name) + " = " + format(value) + ": must be finite");
    }
}

inline void require_positive(double value, std::string_view name) {
    if (!(std::isfinite(value) && value > 0.0)) {
        throw std::invalid_argument(std::string(name) + " = " + format(value) + ": must be positive and finite");
    }
}

// The largest link length, position or point coordinate [m] the chain takes. Its transforms (eqs. (1)–(6))
// add a few such terms; near DBL_MAX the sum would overflow to ±inf, and inf·0 in a 4×4 product to NaN.
inline constexpr double max_coordinate = 1e300;

// A finite position coordinate [m] within ±max_coordinate.
inline void require_coordinate(double value, std::string_view name) {
    require_finite(value, name);
    if (!(std::abs(value) <= max_coordinate)) {
        throw std::invalid_argument(std::string(name) + " = " + format(value) + ": must lie within +-1e300 m");
    }
}

// A positive, finite length [m] of at most max_coordinate.
inline void require_length(double value, std::string_view name) {
    require_positive(value, name);
    if (!(value <= max_coordinate)) {
        throw std::invalid_argument(std::string(name) + " = " + format(value) + ": must be at most 1e300 m");
    }
}

// The fields {name, value} of one value type, each checked by `check` (require_finite, require_length ...)
// and named "Type.field" in its message, or "field" where `type` is empty: one list per type's validate().
template <class Check>
void require_fields(Check check, std::string_view type, std::initializer_list<std::pair<const char*, double>> fields) {
    for (const auto& [field, value] : fields) {
        check(value, type.empty() ? std::string(field) : std::string(type) + "." + field);
    }
}

// An enum argument cast from an int outside its enumerators [first, last] (C++ does not stop
// static_cast<Mode>(7)): the value would otherwise fall through a switch or an ==, and be taken silently
// for one of the enumerators. `allowed` lists them, "enforce (0) or ignore (1)".
template <class Enum>
void require_enum(Enum value, Enum first, Enum last, const char* name, const char* allowed) {
    const auto v = static_cast<long long>(value);
    if (v < static_cast<long long>(first) || v > static_cast<long long>(last)) {
        throw std::invalid_argument(std::string(name) + " = " + std::to_string(v) + ": unknown value; allowed " +
                                    allowed);
    }
}

// A pointer to n > 0 values that is null: the caller forgot an array.
inline void require_array(const void* pointer, std::size_t n, const char* name) {
    if (pointer == nullptr && n > 0) {
        throw std::invalid_argument(std::string(name) + ": null pointer for " + std::to_string(n) +
                                    " values; pass an array of n values");
    }
}

// A length [m] above which a dimension is likelier millimetres than a vehicle's metres (issue 13): the Python
// bindings warn (asmkin.AsmkinUnitWarning) when a geometry value enters with one; the C++ types accept it.
inline constexpr double plausible_length = 10.0;

// The advice every message on a likely unit mistake ends with.
inline constexpr const char* metres_advice = "asmkin uses metres: did you pass mm?";

// An allowed interval, to 12 significant digits: the bounds are derived (0.150 + 0.053 is
// 0.20299999999999999 in binary), and the reader wants "0.203".
inline std::string interval(double lo, double hi) { return "[" + format(lo, 12) + ", " + format(hi, 12) + "]"; }

// A finite angle [rad] within [lo, hi], the joint range or roll limits `what` ("steer range"): otherwise
// std::domain_error "phi = 0.9: outside the steer range [-0.42, 0.42] rad", with " (degrees? use
// numpy.radians)" appended when the angle lies more than π outside, which no radian value near a joint does.
inline void require_angle_in(double value, double lo, double hi, std::string_view name, std::string_view what) {
    require_finite(value, name);
    if (!(value >= lo && value <= hi)) {
        constexpr double pi = 3.14159265358979323846;
        const bool degrees = value < lo - pi || value > hi + pi;
        throw std::domain_error(std::string(name) + " = " + format(value) + ": outside the " + std::string(what) + " " +
                                interval(lo, hi) + " rad" + (degrees ? " (degrees? use numpy.radians)" : ""));
    }
}

}  // namespace asmkin::detail
