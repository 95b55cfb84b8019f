#include "asmkin/detail/vector_trig.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

// The vector paths need GCC or Clang on x86-64 (target attributes, __builtin_cpu_supports).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ASMKIN_VECTOR_TRIG 1
#include <immintrin.h>
#else
#define ASMKIN_VECTOR_TRIG 0
#endif

namespace asmkin::detail {

namespace {

void sincos_scalar(const double* x, std::size_t n, double* s, double* c) {
    for (std::size_t i = 0; i < n; ++i) s[i] = std::sin(x[i]);
    for (std::size_t i = 0; i < n; ++i) c[i] = std::cos(x[i]);
}

#if ASMKIN_VECTOR_TRIG

// The kernels of FDLIBM (as in musl's __sin.c and __cos.c, "Developed at SunPro ... Permission to use,
// copy, modify, and distribute this software is freely granted, provided that this notice is
// preserved"): on |r| <= pi/4, sin r = r + r^3 (S1 + r^2 (S2 + ...)) and cos r = w + ((1 - w) - hz +
// r^2 cr) with hz = r^2/2, w = 1 - hz, both within 1 ulp of the exact value.
constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                 S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                 C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
// pi/2 = P1 + P2 + P3 to 159 bits, for the reduction x = n pi/2 + r (Cody and Waite, with FMA).
constexpr double P1 = 0x1.921fb54442d18p+0, P2 = 0x1.1a62633145c07p-54, P3 = -0x1.f1976b7ed8fbcp-110;
constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
// |x| at most this: no reduction (n = 0 exactly, so r = x and the result is the full path's, bit for bit).
constexpr double no_reduction = 0.78;
// |x| above this, or not finite: std::sin / std::cos for that lane (the reduction above loses accuracy
// for |n| beyond ~2^20; joint angles never come near).
constexpr double fast_limit = 1e5;
// |x| below this: sin x = x, correctly rounded, and the sign of -0 kept.
constexpr double tiny = 0x1p-27;

// The polynomials above for 4 lanes (AVX2 + FMA) and 8 lanes (AVX-512F), written once: the same operations in
// the same order, so that the two backends give the same bits. P is the intrinsics' prefix, _mm256 or _mm512,
// and ROUND its round-to-integer. NAME(r, s, c) evaluates them at r; NAME##_reduced(v, s, c) at the r of
// v = k pi/2 + r, and returns k.
// NOLINTBEGIN(bugprone-macro-parentheses): V is a type, as in `V& s`
#define ASMKIN_POLY(NAME, TARGET, V, P, ROUND)                                                                     \
    __attribute__((target(TARGET), always_inline)) inline void NAME(V r, V& s, V& c) {                             \
        const V z = P##_mul_pd(r, r), w = P##_mul_pd(z, z);                                                        \
        V a = P##_fmadd_pd(z, P##_set1_pd(S4), P##_set1_pd(S3));                                                   \
        a = P##_fmadd_pd(z, a, P##_set1_pd(S2));                                                                   \
        const V b = P##_fmadd_pd(z, P##_set1_pd(S6), P##_set1_pd(S5));                                             \
        a = P##_fmadd_pd(P##_mul_pd(z, w), b, a);                                                                  \
        a = P##_fmadd_pd(z, a, P##_set1_pd(S1));                                                                   \
        s = P##_fmadd_pd(P##_mul_pd(z, r), a, r);                                                                  \
        V p = P##_fmadd_pd(z, P##_set1_pd(C3), P##_set1_pd(C2));                                                   \
        p = P##_fmadd_pd(z, p, P##_set1_pd(C1));                                                                   \
        V q = P##_fmadd_pd(z, P##_set1_pd(C6), P##_set1_pd(C5));                                                   \
        q = P##_fmadd_pd(z, q, P##_set1_pd(C4));                                                                   \
        const V cr = P##_fmadd_pd(P##_mul_pd(w, w), q, P##_mul_pd(z, p));                                          \
        const V one = P##_set1_pd(1.0);                                                                            \
        const V hz = P##_mul_pd(P##_set1_pd(0.5), z);                                                              \
        const V ww = P##_sub_pd(one, hz);                                                                          \
        c = P##_add_pd(ww, P##_fmadd_pd(z, cr, P##_sub_pd(P##_sub_pd(one, ww), hz)));                              \
    }                                                                                                              \
    __attribute__((target(TARGET), always_inline)) inline V NAME##_reduced(V v, V& s, V& c) {                      \
        const V k = ROUND(P##_mul_pd(v, P##_set1_pd(two_over_pi)), _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC); \
        V r = P##_fnmadd_pd(k, P##_set1_pd(P1), v);                                                                \
        r = P##_fnmadd_pd(k, P##_set1_pd(P2), r);                                                                  \
        r = P##_fnmadd_pd(k, P##_set1_pd(P3), r);                                                                  \
        NAME(r, s, c);                                                                                             \
        return k;                                                                                                  \
    }
// NOLINTEND(bugprone-macro-parentheses)

ASMKIN_POLY(poly4, "avx2,fma", __m256d, _mm256, _mm256_round_pd)

// Four values at xi into si, ci.
__attribute__((target("avx2,fma"), always_inline)) inline void vector4(const double* xi, double* si, double* ci) {
    const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
    const __m256d v = _mm256_loadu_pd(xi);
    const __m256d av = _mm256_and_pd(v, abs_mask);
    __m256d so, co;
    if (_mm256_movemask_pd(_mm256_cmp_pd(av, _mm256_set1_pd(no_reduction), _CMP_LE_OQ)) == 0xf) {
        poly4(v, so, co);
    } else {
        __m256d ps, pc;
        const __m256d k = poly4_reduced(v, ps, pc);
        // Quadrant q = k mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s).
        const __m256i q = _mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(k));
        const __m256d odd =
            _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(q, _mm256_set1_epi64x(1)), _mm256_set1_epi64x(1)));
        const __m256i two = _mm256_set1_epi64x(2);
        const __m256d sin_sign = _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_and_si256(q, two), 62));
        const __m256d cos_sign = _mm256_castsi256_pd(
            _mm256_slli_epi64(_mm256_and_si256(_mm256_add_epi64(q, _mm256_set1_epi64x(1)), two), 62));
        so = _mm256_xor_pd(_mm256_blendv_pd(ps, pc, odd), sin_sign);
        co = _mm256_xor_pd(_mm256_blendv_pd(pc, ps, odd), cos_sign);
    }
    so = _mm256_blendv_pd(so, v, _mm256_cmp_pd(av, _mm256_set1_pd(tiny), _CMP_LT_OQ));
    _mm256_storeu_pd(si, so);
    _mm256_storeu_pd(ci, co);
    const int slow = _mm256_movemask_pd(_mm256_cmp_pd(av, _mm256_set1_pd(fast_limit), _CMP_NLE_UQ));
    for (int lane = 0; slow && lane < 4; ++lane) {
        if (slow >> lane & 1) si[lane] = std::sin(xi[lane]), ci[lane] = std::cos(xi[lane]);
    }
}

// All of x through KERNEL, W values at a time; the tail through the same code, padded with zeros.
#define ASMKIN_SINCOS(NAME, TARGET, W, KERNEL)                                                        \
    __attribute__((target(TARGET))) void NAME(const double* x, std::size_t n, double* s, double* c) { \
        std::size_t i = 0;                                                                            \
        for (; i + (W) <= n; i += (W)) KERNEL(x + i, s + i, c + i);                                   \
        if (i < n) {                                                                                  \
            alignas(8 * (W)) double in[W] = {}, so[W], co[W];                                         \
            std::memcpy(in, x + i, (n - i) * sizeof(double));                                         \
            KERNEL(in, so, co);                                                                       \
            std::memcpy(s + i, so, (n - i) * sizeof(double));                                         \
            std::memcpy(c + i, co, (n - i) * sizeof(double));                                         \
        }                                                                                             \
    }

ASMKIN_SINCOS(sincos_avx2, "avx2,fma", 4, vector4)

// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on _mm512_undefined_* (GCC bug 105593).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

ASMKIN_POLY(poly8, "avx512f", __m512d, _mm512, _mm512_roundscale_pd)
#undef ASMKIN_POLY

// Eight values at xi into si, ci.
__attribute__((target("avx512f"), always_inline)) inline void vector8(const double* xi, double* si, double* ci) {
    const __m512d v = _mm512_loadu_pd(xi);
    const __m512d av = _mm512_abs_pd(v);
    __m512d so, co;
    if (_mm512_cmp_pd_mask(av, _mm512_set1_pd(no_reduction), _CMP_LE_OQ) == 0xff) {
        poly8(v, so, co);
    } else {
        __m512d ps, pc;
        const __m512d k = poly8_reduced(v, ps, pc);
        const __m512i q = _mm512_cvtepi32_epi64(_mm512_cvtpd_epi32(k));
        const __mmask8 odd = _mm512_test_epi64_mask(q, _mm512_set1_epi64(1));
        const __m512i two = _mm512_set1_epi64(2);
        const __m512i sin_sign = _mm512_slli_epi64(_mm512_and_si512(q, two), 62);
        const __m512i cos_sign =
            _mm512_slli_epi64(_mm512_and_si512(_mm512_add_epi64(q, _mm512_set1_epi64(1)), two), 62);
        so = _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(_mm512_mask_blend_pd(odd, ps, pc)), sin_sign));
        co = _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(_mm512_mask_blend_pd(odd, pc, ps)), cos_sign));
    }
    so = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(av, _mm512_set1_pd(tiny), _CMP_LT_OQ), so, v);
    _mm512_storeu_pd(si, so);
    _mm512_storeu_pd(ci, co);
    const unsigned slow = _mm512_cmp_pd_mask(av, _mm512_set1_pd(fast_limit), _CMP_NLE_UQ);
    for (int lane = 0; slow && lane < 8; ++lane) {
        if (slow >> lane & 1u) si[lane] = std::sin(xi[lane]), ci[lane] = std::cos(xi[lane]);
    }
}

ASMKIN_SINCOS(sincos_avx512, "avx512f", 8, vector8)
#undef ASMKIN_SINCOS

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#endif  // ASMKIN_VECTOR_TRIG

SimdBackend choose() {
    SimdBackend best = SimdBackend::scalar;
    if (simd_available(SimdBackend::avx2)) best = SimdBackend::avx2;
    if (simd_available(SimdBackend::avx512)) best = SimdBackend::avx512;
    if (const char* env = std::getenv("ASMKIN_SIMD")) {
        for (SimdBackend b : {SimdBackend::scalar, SimdBackend::avx2, SimdBackend::avx512}) {
            if (std::strcmp(env, to_string(b)) == 0 && simd_available(b)) return b;
        }
    }
    return best;
}

}  // namespace

const char* to_string(SimdBackend backend) {
    switch (backend) {
        case SimdBackend::avx2: return "avx2";
        case SimdBackend::avx512: return "avx512";
        case SimdBackend::scalar: break;
    }
    return "scalar";
}

bool simd_available(SimdBackend backend) {
    switch (backend) {
        case SimdBackend::scalar: return true;
#if ASMKIN_VECTOR_TRIG
        case SimdBackend::avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case SimdBackend::avx512: return __builtin_cpu_supports("avx512f");
#else
        case SimdBackend::avx2:
        case SimdBackend::avx512: return false;
#endif
    }
    return false;
}

SimdBackend simd_backend() {
    static const SimdBackend chosen = choose();
    return chosen;
}

void sincos(SimdBackend backend, const double* x, std::size_t n, double* s, double* c) {
    if (!simd_available(backend)) {
        throw std::invalid_argument(std::string("SIMD backend ") + to_string(backend) + " is not available here");
    }
    switch (backend) {
#if ASMKIN_VECTOR_TRIG
        case SimdBackend::avx2: return sincos_avx2(x, n, s, c);
        case SimdBackend::avx512: return sincos_avx512(x, n, s, c);
#endif
        default: return sincos_scalar(x, n, s, c);
    }
}

void sincos(const double* x, std::size_t n, double* s, double* c) {
    switch (simd_backend()) {
#if ASMKIN_VECTOR_TRIG
        case SimdBackend::avx2: return sincos_avx2(x, n, s, c);
        case SimdBackend::avx512: return sincos_avx512(x, n, s, c);
#endif
        default: return sincos_scalar(x, n, s, c);
    }
}

}  // namespace asmkin::detail
