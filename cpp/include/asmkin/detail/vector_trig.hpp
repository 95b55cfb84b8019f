#pragma once
// Sines and cosines of arrays of doubles, vectorised where the CPU allows, for the batch kernels
// (batch.cpp). Not part of the public API.
//
// Why this route (docs/performance.md): a batch needs eight sin/cos values per configuration, and with
// scalar libm (~4.5 ns a sin+cos pair here) they are most of its cost. The vector backends evaluate
// FDLIBM's sin and cos kernels (the polynomials of musl's __sin.c/__cos.c, within 1 ulp on [-pi/4,
// pi/4]) on 4 (AVX2 + FMA) or 8 (AVX-512F) lanes, sine and cosine from one range reduction
// (x = k pi/2 + r, pi/2 in three parts, with FMA); a vector whose lanes all lie within |x| <= 0.78,
// as joint angles do, skips the reduction (k = 0 there, so the bits are the same either way). Lanes
// with |x| > 1e5 or not finite take std::sin/std::cos. tests/cpp/test_vector_trig.cpp checks every
// backend against libm: within 1 ulp, the same bits on AVX2 and AVX-512.
// The loops are compiled with __attribute__((target(...))) and chosen at run time with
// __builtin_cpu_supports, so one binary (a wheel built for baseline x86-64) runs on every x86-64 CPU;
// without AVX2, or on another architecture or compiler, it falls back to scalar std::sin/std::cos.
// Alternatives measured (docs/performance.md): glibc's libmvec (_ZGVdN4v_sin/_ZGVdN4v_cos,
// _ZGVeN8v_sin/_ZGVeN8v_cos, looked up with dlopen) computes sine and cosine in two calls with two
// reductions: 1.9 (AVX2) and 1.4 (AVX-512) ns a pair against 0.55-0.75 here, 3-4 ulp from libm, and
// only with glibc >= 2.22. `#pragma omp simd` reaches the same libmvec entry points but only for the
// instruction set the whole file is compiled for (no run-time choice), and GCC fuses sin and cos of one
// argument into sincos, which has no vector form. SLEEF or xsimd would be a new build dependency.

#include <cstddef>

namespace asmkin::detail {

enum class SimdBackend {
    scalar,  // std::sin / std::cos
    avx2,    // 4 lanes, AVX2 + FMA
    avx512,  // 8 lanes, AVX-512F
};

// "scalar", "avx2", "avx512".
const char* to_string(SimdBackend backend);

// Whether this build and this CPU can run `backend` (scalar: always).
bool simd_available(SimdBackend backend);

// The backend sincos() uses, chosen once at the first call: the widest available one, unless the
// environment variable ASMKIN_SIMD names another ("scalar", "avx2", "avx512"); a backend that is not
// available falls back to the widest one that is.
SimdBackend simd_backend();

// s[i] = sin(x[i]) and c[i] = cos(x[i]) for i < n, with simd_backend(). Each result depends on x[i]
// alone, never on n or on where x[i] sits in the array (a tail shorter than a vector is padded and run
// through the same vector code), so a batch gives the same bits however it is split into blocks or
// threads. s and c may not overlap x or each other.
void sincos(const double* x, std::size_t n, double* s, double* c);

// The same with a given backend; throws std::invalid_argument if it is not available.
void sincos(SimdBackend backend, const double* x, std::size_t n, double* s, double* c);

}  // namespace asmkin::detail
