// libFuzzer target: the vectorised sin/cos of the batch kernels (detail/vector_trig.hpp) against libm, on
// arbitrary doubles (docs/reliability.md). The input is read as up to 64 doubles, bit for bit; every
// available backend (scalar, AVX2, AVX-512) must give, for each lane:
// - |x| ≤ 1e5 and finite (the vector path): within 1 ulp of std::sin / std::cos;
// - otherwise (std::sin / std::cos for that lane): the same bits as libm (NaN for NaN and ±inf);
// - the same bits whatever the array's length and the lane's position (checked against a call on that
//   lane alone), and the same bits on AVX2 and AVX-512.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "asmkin/detail/vector_trig.hpp"

using asmkin::detail::SimdBackend;

namespace {

[[noreturn]] void fail(const char* backend, const char* what, double x, double got, double want) {
    std::fprintf(stderr, "fuzz_vector_trig: %s %s(%a) = %a, libm %a\n", backend, what, x, got, want);
    __builtin_trap();
}

// Ulps between two finite doubles, through their ordered bit patterns (0.0 and -0.0 are 0 apart).
std::uint64_t ulp_distance(double a, double b) {
    auto key = [](double v) {
        std::int64_t i;
        std::memcpy(&i, &v, sizeof(i));
        return i < 0 ? std::numeric_limits<std::int64_t>::min() - i : i;
    };
    const std::int64_t ka = key(a), kb = key(b);
    return ka > kb ? static_cast<std::uint64_t>(ka) - static_cast<std::uint64_t>(kb)
                   : static_cast<std::uint64_t>(kb) - static_cast<std::uint64_t>(ka);
}

// The same result: the same bits (equal, and zeros of the same sign), or NaN both (the sign and payload of a
// NaN are not compared).
bool same_value(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

// A NaN on either side takes the bit-for-bit branch, which passes only NaN against NaN.
void compare(const char* backend, const char* what, double x, double got, double want) {
    const bool vector_path = std::isfinite(x) && std::abs(x) <= 1e5 && !std::isnan(got) && !std::isnan(want);
    if (vector_path ? ulp_distance(got, want) > 1 : !same_value(got, want)) fail(backend, what, x, got, want);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::size_t n = std::min<std::size_t>(size / sizeof(double), 64);
    if (n == 0) return 0;
    std::vector<double> x(n), s(n), c(n), s_avx2, c_avx2;
    std::memcpy(x.data(), data, n * sizeof(double));
    for (SimdBackend b : {SimdBackend::scalar, SimdBackend::avx2, SimdBackend::avx512}) {
        if (!asmkin::detail::simd_available(b)) continue;
        const char* name = asmkin::detail::to_string(b);
        asmkin::detail::sincos(b, x.data(), n, s.data(), c.data());
        for (std::size_t i = 0; i < n; ++i) {
            compare(name, "sin", x[i], s[i], std::sin(x[i]));
            compare(name, "cos", x[i], c[i], std::cos(x[i]));
            double s1, c1;
            asmkin::detail::sincos(b, &x[i], 1, &s1, &c1);
            if (!same_value(s1, s[i])) fail(name, "sin alone", x[i], s1, s[i]);
            if (!same_value(c1, c[i])) fail(name, "cos alone", x[i], c1, c[i]);
        }
        if (b == SimdBackend::avx2) {
            s_avx2 = s;
            c_avx2 = c;
        } else if (b == SimdBackend::avx512 && !s_avx2.empty()) {
            for (std::size_t i = 0; i < n; ++i) {
                if (!same_value(s[i], s_avx2[i])) fail(name, "sin vs avx2", x[i], s[i], s_avx2[i]);
                if (!same_value(c[i], c_avx2[i])) fail(name, "cos vs avx2", x[i], c[i], c_avx2[i]);
            }
        }
    }
    return 0;
}
