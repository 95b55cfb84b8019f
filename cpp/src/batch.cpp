#include "asmkin/batch.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/detail/check.hpp"
#include "asmkin/detail/parallel.hpp"
#include "asmkin/detail/vector_trig.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif
#if defined(__linux__) || defined(__APPLE__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace asmkin {

namespace {

void require_limits(Limits limits) {
    detail::require_enum(limits, Limits::raise, Limits::ignore, "limits", "raise (0), nan (1) or ignore (2)");
}

std::string suffix(std::size_t i, std::size_t n) { return n > 1 ? "[" + std::to_string(i) + "]" : ""; }

JointAngles joints_at(const JointArrays& q, std::size_t i) {
    return {q.theta_r[i], q.phi[i], q.psi ? q.psi[i] : 0.0, q.theta_f[i]};
}

RearPose pose_at(const double* rear_pose, std::size_t i) {
    if (!rear_pose) return {};
    const double* p = rear_pose + 6 * i;
    return {p[0], p[1], p[2], p[3], p[4], p[5]};
}

// Checks element i of n; throws, naming it, for the first value that fails.
void validate_element(const Mechanism& m, const JointArrays& q, const double* rear_pose, const double* points,
                      std::size_t i, std::size_t n, Limits limits) {
    static const char* const pose_names[6] = {"x1", "y1", "z1", "psi1", "theta1", "phi1"};
    const JointAngles qi = joints_at(q, i);
    const bool finite =
        std::isfinite(qi.theta_r) && std::isfinite(qi.phi) && std::isfinite(qi.psi) && std::isfinite(qi.theta_f);
    if (!finite || (limits == Limits::raise && !m.within_limits(qi))) m.require_within_limits(qi, suffix(i, n));
    for (int k = 0; rear_pose && k < 6; ++k) {
        // x1, y1, z1 are positions (bounded, as T_0_1 asks); psi1, theta1, phi1 angles.
        const std::string name = std::string("rear_pose") + suffix(i, n) + "." + pose_names[k];
        if (k < 3) {
            detail::require_coordinate(rear_pose[6 * i + k], name);
        } else {
            detail::require_finite(rear_pose[6 * i + k], name);
        }
    }
    for (int k = 0; points && k < 3; ++k) {
        detail::require_coordinate(points[3 * i + k], "point" + suffix(i, n) + "[" + std::to_string(k) + "]");
    }
}

// The arrays a call reads and writes, and its enum arguments: a null array of n > 0 values would be
// dereferenced, and an enum value cast from an int outside the enum would be taken for one of its values.
// `theta_r`, `phi` and `theta_f` are required; psi, rear_pose and points may be null (ψ = 0, the zero
// pose, O5).
void check_call(const JointArrays& q, std::size_t n, const void* out, const char* out_name, Limits limits) {
    require_limits(limits);
    detail::require_array(q.theta_r, n, "theta_r");
    detail::require_array(q.phi, n, "phi");
    detail::require_array(q.theta_f, n, "theta_f");
    detail::require_array(out, n, out_name);
}

// Checks every element before any output is written, so a failure leaves no partial result.
void validate(const Mechanism& m, const JointArrays& q, const double* rear_pose, const double* points, std::size_t n,
              Limits limits) {
    for (std::size_t i = 0; i < n; ++i) validate_element(m, q, rear_pose, points, i, n, limits);
}

using RowMajor4d = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

void store(const Eigen::Matrix4d& T, double* out) { RowMajor4d::Map(out) = T; }

// ---- The kinematic kernels: forward_batch and points_batch ----------------------------------------
//
// A batch runs in blocks of `block` configurations (docs/performance.md). Each block is checked (finite,
// within the limits; branch-free, so that it vectorises), then the sines and cosines of every joint (and
// of the rear pose angles) go into small stack arrays through detail::sincos (vectorised, see
// vector_trig.hpp), then the closed form of eqs. (1)-(6) runs over the block from those arrays into
// per-component arrays, which are interleaved into the row-major output (with non-temporal stores for
// large outputs). Every element's result depends on its own inputs only (a block's tail is padded, not
// computed by another code path), so the output is the same bit for bit whatever the block or thread
// partition. The loops are compiled for baseline x86-64, AVX2 and AVX-512, the build for the CPU chosen
// once per process.

constexpr std::size_t block = detail::batch_block;

// Joint bounds in effect: the ranges with Limits::raise, ±DBL_MAX (finite) with ignore (run_masked serves
// Limits::nan).
struct Bounds {
    double lo[4];
    double hi[4];
};

Bounds bounds_of(const Mechanism& m, Limits limits) {
    constexpr double big = std::numeric_limits<double>::max();
    if (limits != Limits::raise) return {{-big, -big, -big, -big}, {big, big, big, big}};
    const JointRanges& r = m.joint_ranges();
    return {{r.rear_pitch.lo, r.steer.lo, m.roll_limits().lo, r.front_pitch.lo},
            {r.rear_pitch.hi, r.steer.hi, m.roll_limits().hi, r.front_pitch.hi}};
}

enum class Kind {
    rear,     // points_batch without a pose: ¹T₅ p (p = 0 without points)
    world,    // points_batch with a pose: ⁰T₁ ¹T₅ p
    forward,  // forward_batch: ⁰T₅ (¹T₅ without a pose)
};

struct Job {
    Kind kind;
    JointArrays q;
    const double* pose;    // n×6 or nullptr
    const double* points;  // n×3 or nullptr
    double* out;
    std::size_t stride;  // doubles from one element's output to the next: 3, 16, or 80 for frames_batch
    ChainLengths L;
    Bounds bounds;
    bool stream = false;  // non-temporal stores (AVX2 path): set by execute() for large outputs
};

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ASMKIN_X86 1
bool use_avx2() {
    static const bool yes = __builtin_cpu_supports("avx2");
    return yes;
}
#else
#define ASMKIN_X86 0
#endif

// 64-bit flags, so that the checks vectorise (AVX2 compares doubles into 64-bit lanes).
using Flag = std::uint64_t;
inline Flag in(double x, double lo, double hi) { return Flag{x >= lo} & Flag{x <= hi}; }
inline Flag finite(double x) { return Flag{std::abs(x) <= std::numeric_limits<double>::max()}; }
inline Flag coordinate(double x) { return Flag{std::abs(x) <= detail::max_coordinate}; }

// Whether every element of [i0, i1) passes (branch-free, so that it vectorises).
__attribute__((always_inline)) inline bool block_ok_impl(const Job& job, std::size_t i0, std::size_t i1) {
    const Bounds& b = job.bounds;
    const double* tr = job.q.theta_r;
    const double* ph = job.q.phi;
    const double* tf = job.q.theta_f;
    Flag ok = 1;
    for (std::size_t i = i0; i < i1; ++i) {
        ok &= in(tr[i], b.lo[0], b.hi[0]) & in(ph[i], b.lo[1], b.hi[1]) & in(tf[i], b.lo[3], b.hi[3]);
    }
    if (const double* ps = job.q.psi) {
        for (std::size_t i = i0; i < i1; ++i) ok &= in(ps[i], b.lo[2], b.hi[2]);
    }
    if (const double* x = job.pose) {
        for (std::size_t i = i0; i < i1; ++i) {
            const double* xi = x + 6 * i;
            ok &= coordinate(xi[0]) & coordinate(xi[1]) & coordinate(xi[2]) & finite(xi[3]) & finite(xi[4]) &
                  finite(xi[5]);
        }
    }
    if (const double* p = job.points) {
        for (std::size_t i = 3 * i0; i < 3 * i1; ++i) ok &= coordinate(p[i]);
    }
    return ok != 0;
}

// The first element of [i0, i1) that fails, or i1.
__attribute__((always_inline)) inline std::size_t first_bad(const Job& job, std::size_t i0, std::size_t i1) {
    if (block_ok_impl(job, i0, i1)) return i1;
    for (std::size_t i = i0; i < i1; ++i) {
        if (!block_ok_impl(job, i, i + 1)) return i;
    }
    return i1;
}

// Per-block sines and cosines: joints θr, φ, ψ, θf, then the pose angles ψ1, θ1, φ1.
struct BlockTrig {
    alignas(64) double s[7][block];
    alignas(64) double c[7][block];
};

void block_trig(const Job& job, std::size_t i0, std::size_t nb, BlockTrig& t) {
    detail::sincos(job.q.theta_r + i0, nb, t.s[0], t.c[0]);
    detail::sincos(job.q.phi + i0, nb, t.s[1], t.c[1]);
    if (job.q.psi) {
        detail::sincos(job.q.psi + i0, nb, t.s[2], t.c[2]);
    } else {
        std::fill(t.s[2], t.s[2] + nb, 0.0);  // sin 0, cos 0 exactly, as std::sin/std::cos give
        std::fill(t.c[2], t.c[2] + nb, 1.0);
    }
    detail::sincos(job.q.theta_f + i0, nb, t.s[3], t.c[3]);
    if (job.pose) {
        alignas(64) double a[block];
        for (int k = 0; k < 3; ++k) {
            const double* p = job.pose + 6 * i0 + 3 + k;
            for (std::size_t j = 0; j < nb; ++j) a[j] = p[6 * j];
            detail::sincos(a, nb, t.s[4 + k], t.c[4 + k]);
        }
    }
}

// The block's results, one array per output component (structure of arrays), so that the closed form
// vectorises across configurations; `interleave` then writes them out row-major.
struct BlockOut {
    alignas(64) double v[12][block];
};

// The closed forms over one block. Expressions follow chain.cpp (point_in_rear) and transforms.cpp
// (T_0_1); see docs/performance.md.
template <Kind kind, bool has_points, bool has_pose>
__attribute__((always_inline)) inline void block_closed_form(const Job& job, std::size_t i0, std::size_t nb,
                                                             const BlockTrig& t, BlockOut& o) {
    const double l1 = job.L.l1, l2 = job.L.l2, l3 = job.L.l3, l4 = job.L.l4;
    // Offsets only into arrays that are there: null + offset is undefined (UBSan, fuzz_mechanism).
    const double* P = has_points ? job.points + 3 * i0 : nullptr;
    const double* X = has_pose ? job.pose + 6 * i0 : nullptr;
    for (std::size_t j = 0; j < nb; ++j) {
        const double sr = t.s[0][j], cr = t.c[0][j], sf = t.s[1][j], cf = t.c[1][j];
        const double sp = t.s[2][j], cp = t.c[2][j], st = t.s[3][j], ct = t.c[3][j];
        // ⁰T₁ (eq. (1)): rotation a and translation x1, y1, z1 (as T_0_1 in transforms.cpp).
        double a00 = 1, a01 = 0, a02 = 0, a10 = 0, a11 = 1, a12 = 0, a20 = 0, a21 = 0, a22 = 1;
        double x1 = 0, y1 = 0, z1 = 0;
        if constexpr (has_pose) {
            const double sp1 = t.s[4][j], cp1 = t.c[4][j], st1 = t.s[5][j], ct1 = t.c[5][j];
            const double sf1 = t.s[6][j], cf1 = t.c[6][j];
            a00 = cf1 * ct1, a01 = cf1 * st1 * sp1 - sf1 * cp1, a02 = cf1 * st1 * cp1 + sf1 * sp1;
            a10 = sf1 * ct1, a11 = sf1 * st1 * sp1 + cf1 * cp1, a12 = sf1 * st1 * cp1 - cf1 * sp1;
            a20 = -st1, a21 = ct1 * sp1, a22 = ct1 * cp1;
            x1 = X[6 * j], y1 = X[6 * j + 1], z1 = X[6 * j + 2];
        }
        // ¹T₅ p, eqs. (5), (4), (3), (2) applied from the right (chain.cpp, point_in_rear).
        double px, py, pz;
        if constexpr (has_points) {
            const double qx = P[3 * j], qy = P[3 * j + 1], qz = P[3 * j + 2];
            const double x4 = ct * (qx + l4) + st * qz, y4 = qy, z4 = -st * (qx + l4) + ct * qz;
            const double x3 = l3 + x4, y3 = cp * y4 - sp * z4, z3 = sp * y4 + cp * z4;
            const double x2 = l2 + cf * x3 - sf * y3, y2 = sf * x3 + cf * y3, z2 = z3;
            px = l1 + cr * x2 + sr * z2, py = y2, pz = -sr * x2 + cr * z2;
        } else {  // p = 0: O5
            const double x4 = ct * l4, z4 = -st * l4;
            const double x3 = l3 + x4, y3 = -(sp * z4), z3 = cp * z4;
            const double x2 = l2 + cf * x3 - sf * y3, y2 = sf * x3 + cf * y3, z2 = z3;
            px = l1 + cr * x2 + sr * z2, py = y2, pz = -sr * x2 + cr * z2;
        }
        if constexpr (kind == Kind::rear) {
            o.v[0][j] = px, o.v[1][j] = py, o.v[2][j] = pz;
        } else if constexpr (kind == Kind::world) {
            o.v[0][j] = a00 * px + a01 * py + a02 * pz + x1;
            o.v[1][j] = a10 * px + a11 * py + a12 * pz + y1;
            o.v[2][j] = a20 * px + a21 * py + a22 * pz + z1;
        } else {
            // The rotation of ¹T₅ = Rot(y, θr) Rot(z, φ) Rot(x, ψ) Rot(y, θf), by columns.
            const double u0 = cf * ct - sf * (sp * st), u1 = sf * ct + cf * (sp * st), u2 = -(cp * st);
            const double v0 = -(sf * cp), v1 = cf * cp, v2 = sp;
            const double w0 = cf * st + sf * (sp * ct), w1 = sf * st - cf * (sp * ct), w2 = cp * ct;
            const double r00 = cr * u0 + sr * u2, r10 = u1, r20 = -sr * u0 + cr * u2;
            const double r01 = cr * v0 + sr * v2, r11 = v1, r21 = -sr * v0 + cr * v2;
            const double r02 = cr * w0 + sr * w2, r12 = w1, r22 = -sr * w0 + cr * w2;
            // Row-major order of the top three rows of the 4×4.
            if constexpr (has_pose) {
                o.v[0][j] = a00 * r00 + a01 * r10 + a02 * r20;
                o.v[1][j] = a00 * r01 + a01 * r11 + a02 * r21;
                o.v[2][j] = a00 * r02 + a01 * r12 + a02 * r22;
                o.v[3][j] = a00 * px + a01 * py + a02 * pz + x1;
                o.v[4][j] = a10 * r00 + a11 * r10 + a12 * r20;
                o.v[5][j] = a10 * r01 + a11 * r11 + a12 * r21;
                o.v[6][j] = a10 * r02 + a11 * r12 + a12 * r22;
                o.v[7][j] = a10 * px + a11 * py + a12 * pz + y1;
                o.v[8][j] = a20 * r00 + a21 * r10 + a22 * r20;
                o.v[9][j] = a20 * r01 + a21 * r11 + a22 * r21;
                o.v[10][j] = a20 * r02 + a21 * r12 + a22 * r22;
                o.v[11][j] = a20 * px + a21 * py + a22 * pz + z1;
            } else {
                o.v[0][j] = r00, o.v[1][j] = r01, o.v[2][j] = r02, o.v[3][j] = px;
                o.v[4][j] = r10, o.v[5][j] = r11, o.v[6][j] = r12, o.v[7][j] = py;
                o.v[8][j] = r20, o.v[9][j] = r21, o.v[10][j] = r22, o.v[11][j] = pz;
            }
        }
    }
}

// Writes a block's results row-major: points (x, y, z) or 4×4 transforms, `stride` doubles apart.
template <Kind kind>
__attribute__((always_inline)) inline void interleave(const BlockOut& o, std::size_t j0, std::size_t nb, double* out,
                                                      std::size_t stride) {
    if constexpr (kind == Kind::forward) {
        for (std::size_t j = j0; j < nb; ++j) {
            double* T = out + stride * j;
            for (int k = 0; k < 12; ++k) T[k] = o.v[k][j];
            T[12] = 0.0, T[13] = 0.0, T[14] = 0.0, T[15] = 1.0;
        }
    } else {
        for (std::size_t j = j0; j < nb; ++j) {
            out[3 * j] = o.v[0][j], out[3 * j + 1] = o.v[1][j], out[3 * j + 2] = o.v[2][j];
        }
    }
}

#if ASMKIN_X86
// The 4×4 transforms of four configurations at a time: each row of the 4×4 is a 4×4 transpose of the
// block's columns (values are only moved, so the bits are those of interleave()). `stream`: as two
// 16-byte non-temporal stores a row (the output is 16-byte aligned then).
template <bool stream>
__attribute__((target("avx2"), always_inline)) inline void put(double* p, __m256d v) {
    if constexpr (stream) {
        _mm_stream_pd(p, _mm256_castpd256_pd128(v));
        _mm_stream_pd(p + 2, _mm256_extractf128_pd(v, 1));
    } else {
        _mm256_storeu_pd(p, v);
    }
}

template <bool stream>
__attribute__((target("avx2"))) void interleave_forward_avx2(const BlockOut& o, std::size_t nb, double* out,
                                                             std::size_t stride) {
    const __m256d last = _mm256_set_pd(1.0, 0.0, 0.0, 0.0);
    std::size_t j = 0;
    for (; j + 4 <= nb; j += 4) {
        double* T = out + stride * j;
        for (std::size_t r = 0; r < 3; ++r) {
            const __m256d a = _mm256_load_pd(o.v[4 * r] + j), b = _mm256_load_pd(o.v[4 * r + 1] + j);
            const __m256d c = _mm256_load_pd(o.v[4 * r + 2] + j), d = _mm256_load_pd(o.v[4 * r + 3] + j);
            const __m256d t0 = _mm256_unpacklo_pd(a, b), t1 = _mm256_unpackhi_pd(a, b);
            const __m256d t2 = _mm256_unpacklo_pd(c, d), t3 = _mm256_unpackhi_pd(c, d);
            put<stream>(T + 4 * r, _mm256_permute2f128_pd(t0, t2, 0x20));
            put<stream>(T + stride + 4 * r, _mm256_permute2f128_pd(t1, t3, 0x20));
            put<stream>(T + 2 * stride + 4 * r, _mm256_permute2f128_pd(t0, t2, 0x31));
            put<stream>(T + 3 * stride + 4 * r, _mm256_permute2f128_pd(t1, t3, 0x31));
        }
        for (int e = 0; e < 4; ++e) put<stream>(T + e * stride + 12, last);
    }
    interleave<Kind::forward>(o, j, nb, out, stride);
}

// Points (x, y, z) two configurations at a time as three 16-byte non-temporal stores (the output is
// 16-byte aligned, so every even configuration starts on a 16-byte boundary).
__attribute__((target("avx2"))) void interleave_points_stream(const BlockOut& o, std::size_t nb, double* out) {
    std::size_t j = 0;
    for (; j + 2 <= nb; j += 2) {
        const __m128d x = _mm_load_pd(o.v[0] + j), y = _mm_load_pd(o.v[1] + j), z = _mm_load_pd(o.v[2] + j);
        _mm_stream_pd(out + 3 * j, _mm_unpacklo_pd(x, y));
        _mm_stream_pd(out + 3 * j + 2, _mm_shuffle_pd(z, x, 2));
        _mm_stream_pd(out + 3 * j + 4, _mm_unpackhi_pd(y, z));
    }
    interleave<Kind::rear>(o, j, nb, out, 3);
}
#endif

// Checks, then computes, block by block over [i0, i1); returns the first bad element (having written
// the blocks before it) or i1.
template <bool avx2, Kind kind, bool has_points, bool has_pose>
__attribute__((always_inline)) inline std::size_t run_blocks(const Job& job, std::size_t i0, std::size_t i1) {
    BlockTrig t;
    BlockOut o;
    for (std::size_t b0 = i0; b0 < i1; b0 += block) {
        const std::size_t nb = std::min(block, i1 - b0);
        const std::size_t bad = first_bad(job, b0, b0 + nb);
        if (bad < b0 + nb) return bad;
        block_trig(job, b0, nb, t);
        block_closed_form<kind, has_points, has_pose>(job, b0, nb, t, o);
        double* out = job.out + job.stride * b0;
#if ASMKIN_X86
        if constexpr (avx2) {
            if constexpr (kind == Kind::forward) {
                job.stream ? interleave_forward_avx2<true>(o, nb, out, job.stride)
                           : interleave_forward_avx2<false>(o, nb, out, job.stride);
                continue;
            } else if (job.stream) {
                interleave_points_stream(o, nb, out);
                continue;
            }
        }
#endif
        interleave<kind>(o, 0, nb, out, job.stride);
    }
    return i1;
}

template <bool avx2, bool has_points, bool has_pose>
__attribute__((always_inline)) inline std::size_t run_kind(const Job& job, std::size_t i0, std::size_t i1) {
    switch (job.kind) {
        case Kind::rear: return run_blocks<avx2, Kind::rear, has_points, false>(job, i0, i1);
        case Kind::world: return run_blocks<avx2, Kind::world, has_points, true>(job, i0, i1);
        case Kind::forward: break;
    }
    return run_blocks<avx2, Kind::forward, false, has_pose>(job, i0, i1);
}

template <bool avx2>
__attribute__((always_inline)) inline std::size_t run_any(const Job& job, std::size_t i0, std::size_t i1) {
    if (job.points) {
        return job.pose ? run_kind<avx2, true, true>(job, i0, i1) : run_kind<avx2, true, false>(job, i0, i1);
    }
    return job.pose ? run_kind<avx2, false, true>(job, i0, i1) : run_kind<avx2, false, false>(job, i0, i1);
}

std::size_t run_baseline(const Job& job, std::size_t i0, std::size_t i1) { return run_any<false>(job, i0, i1); }

#if ASMKIN_X86
__attribute__((target("avx2"))) std::size_t run_avx2(const Job& job, std::size_t i0, std::size_t i1) {
    const std::size_t r = run_any<true>(job, i0, i1);
    if (job.stream) _mm_sfence();  // the non-temporal stores are visible before the thread reports
    return r;
}

// The same loops with 8-lane vectors (about 15% faster than AVX2 where the CPU has AVX-512).
#if defined(__clang__)
#define ASMKIN_TARGET_AVX512 __attribute__((target("avx512f,avx512dq")))
#else
#define ASMKIN_TARGET_AVX512 __attribute__((target("avx512f,avx512dq,prefer-vector-width=512")))
#endif
ASMKIN_TARGET_AVX512 std::size_t run_avx512(const Job& job, std::size_t i0, std::size_t i1) {
    const std::size_t r = run_any<true>(job, i0, i1);
    if (job.stream) _mm_sfence();
    return r;
}

// The loops' build for this CPU, chosen once: AVX-512 only when sincos runs on AVX-512 too (so that
// ASMKIN_SIMD=avx2 keeps the whole kernel on AVX2).
std::size_t run(const Job& job, std::size_t i0, std::size_t i1) {
    static const int level = detail::simd_backend() == detail::SimdBackend::avx512 && __builtin_cpu_supports("avx512dq")
                                 ? 2
                             : use_avx2() ? 1
                                          : 0;
    return level == 2 ? run_avx512(job, i0, i1) : level == 1 ? run_avx2(job, i0, i1) : run_baseline(job, i0, i1);
}
#else
std::size_t run(const Job& job, std::size_t i0, std::size_t i1) { return run_baseline(job, i0, i1); }
#endif

// Runs the kernel on the threads and throws for the first bad element. The check is fused into the
// kernel (each block is checked just before it is computed, so the inputs are read from memory once):
// on an error the blocks before the bad element may have been written.
void execute(const Mechanism& m, Job job, std::size_t n, Limits limits, unsigned threads) {
    if (n == 0) return;
    const std::size_t bytes = n * job.stride * sizeof(double);
    job.stream = bytes >= detail::stream_bytes && reinterpret_cast<std::uintptr_t>(job.out) % 16 == 0 &&
                 detail::resident(job.out, bytes);
    // `threads` contiguous chunks of whole blocks; each reports the first bad element of its chunk, and a
    // chunk past a bad element already found is skipped.
    const unsigned count = detail::batch_threads(n, threads);
    const std::size_t per = count <= 1 ? n : ((n + count - 1) / count + block - 1) / block * block;
    std::atomic<std::size_t> bad{n};
    detail::parallel_for(n, count, per, [&](std::size_t, std::size_t i0, std::size_t i1) {
        if (i0 > bad.load()) return;
        const std::size_t r = run(job, i0, i1);  // the chunk's first bad element, or i1
        for (std::size_t b = bad.load(); r < i1 && r < b && !bad.compare_exchange_weak(b, r);) {
        }
    });
    if (const std::size_t first = bad.load(); first < n) {
        validate_element(m, job.q, job.pose, job.points, first, n, limits);  // throws, naming element `first`
        throw std::logic_error("batch: element " + std::to_string(first) + " failed a check but passes validate()");
    }
}

// Limits::nan for a batch of n configurations, `stride` doubles of output each: `run` gets the joints with
// every configuration outside the limits (a non-finite angle is outside) put at neutral 0 and runs with
// Limits::ignore (so the rear poses and points are still checked); those configurations' outputs become NaN.
// The others keep their own inputs, so their bits are those of Limits::raise (a result depends on its own
// inputs only). Costs a copy of the joints.
template <class Run>
void run_masked(const Mechanism& m, const JointArrays& q, std::size_t n, double* out, std::size_t stride, Run run) {
    std::vector<double> joints(4 * n);
    std::vector<unsigned char> outside(n);
    double *tr = joints.data(), *ph = tr + n, *ps = ph + n, *tf = ps + n;
    for (std::size_t i = 0; i < n; ++i) {
        const JointAngles qi = joints_at(q, i);
        outside[i] = m.within_limits(qi) ? 0 : 1;
        const JointAngles use = outside[i] ? JointAngles{} : qi;
        tr[i] = use.theta_r, ph[i] = use.phi, ps[i] = use.psi, tf[i] = use.theta_f;
    }
    run(JointArrays{tr, ph, q.psi ? ps : nullptr, tf});
    for (std::size_t i = 0; i < n; ++i) {
        if (outside[i]) std::fill(out + stride * i, out + stride * (i + 1), std::numeric_limits<double>::quiet_NaN());
    }
}

}  // namespace

namespace detail {

bool resident(void* p, std::size_t bytes) {
#if defined(__linux__) || defined(__APPLE__)
    static const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    // Page starts by pointer arithmetic from p, not from an integer (which would lose p's provenance).
    auto* const base = static_cast<char*>(p);
    for (const std::size_t offset : {std::size_t{0}, bytes / 2, bytes - 1}) {
        char* const at = base + offset;
#if defined(__APPLE__)
        char in_core = 0;
#else
        unsigned char in_core = 0;
#endif
        char* const start = at - reinterpret_cast<std::uintptr_t>(at) % page;
        if (mincore(start, page, &in_core) != 0 || !(in_core & 1)) return false;
    }
    return true;
#else
    (void)p, (void)bytes;
    return true;
#endif
}

unsigned batch_threads(std::size_t n, unsigned requested) {
    const unsigned t = resolve_threads(requested);
    const std::size_t most = std::max<std::size_t>(1, n / batch_min_per_thread);
    return static_cast<unsigned>(std::min<std::size_t>(t, most));
}

void forward_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* T_0_5,
                   Limits limits, unsigned threads) {
    check_call(q, n, T_0_5, "T_0_5", limits);
    // The kernel with a policy other than nan, which run_masked maps onto ignore (a lambda, not a second
    // call of forward_batch: clang-tidy's misc-no-recursion).
    const auto run = [&](const JointArrays& joints, Limits policy) {
        execute(m, Job{Kind::forward, joints, rear_pose, nullptr, T_0_5, 16, m.chain(), bounds_of(m, policy)}, n,
                policy, threads);
    };
    if (limits == Limits::nan) {
        return run_masked(m, q, n, T_0_5, 16, [&](const JointArrays& inside) { run(inside, Limits::ignore); });
    }
    run(q, limits);
}

void points_batch(const Mechanism& m, const JointArrays& q, const double* points_5, const double* rear_pose,
                  std::size_t n, double* out, Limits limits, unsigned threads) {
    check_call(q, n, out, "out", limits);
    const Kind kind = rear_pose ? Kind::world : Kind::rear;
    const auto run = [&](const JointArrays& joints, Limits policy) {  // as in forward_batch
        execute(m, Job{kind, joints, rear_pose, points_5, out, 3, m.chain(), bounds_of(m, policy)}, n, policy, threads);
    };
    if (limits == Limits::nan) {
        return run_masked(m, q, n, out, 3, [&](const JointArrays& inside) { run(inside, Limits::ignore); });
    }
    run(q, limits);
}

}  // namespace detail

void forward_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* T_0_5,
                   Limits limits) {
    detail::forward_batch(m, q, rear_pose, n, T_0_5, limits, 0);
}

void points_batch(const Mechanism& m, const JointArrays& q, const double* points_5, const double* rear_pose,
                  std::size_t n, double* out, Limits limits) {
    detail::points_batch(m, q, points_5, rear_pose, n, out, limits, 0);
}

void frames_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* frames,
                  Limits limits) {
    check_call(q, n, frames, "frames", limits);
    const auto run = [&](const JointArrays& joints, Limits policy) {  // as in forward_batch
        validate(m, joints, rear_pose, nullptr, n, policy);
        for (std::size_t i = 0; i < n; ++i) {
            const auto T = asmkin::frames(m.chain(), joints_at(joints, i), pose_at(rear_pose, i));
            for (std::size_t k = 0; k + 1 < T.size(); ++k) store(T[k], frames + 16 * (5 * i + k));
        }
        // ⁰T₅ from the kernel of forward_batch, so that frames(...)[..., 4] is forward(...) bit for bit.
        execute(m, Job{Kind::forward, joints, rear_pose, nullptr, frames + 64, 80, m.chain(), bounds_of(m, policy)}, n,
                policy, 0);
    };
    if (limits == Limits::nan) {
        return run_masked(m, q, n, frames, 80, [&](const JointArrays& inside) { run(inside, Limits::ignore); });
    }
    run(q, limits);
}

void cylinder_lengths_batch(const Mechanism& m, const double* theta_r, const double* phi, const double* theta_f,
                            std::size_t n, double* steer_right, double* steer_left, double* rear_pitch,
                            double* front_pitch, Limits limits) {
    const JointArrays q{theta_r, phi, nullptr, theta_f};
    check_call(q, n, steer_right, "steer_right", limits);
    detail::require_array(steer_left, n, "steer_left");
    detail::require_array(rear_pitch, n, "rear_pitch");
    detail::require_array(front_pitch, n, "front_pitch");
    if (limits != Limits::nan) validate(m, q, nullptr, nullptr, n, limits);
    const CylinderLinkage& right = m.linkage(Cylinder::steer_right);
    const CylinderLinkage& left = m.linkage(Cylinder::steer_left);
    const CylinderLinkage& rear = m.linkage(Cylinder::rear_pitch);
    const CylinderLinkage& front = m.linkage(Cylinder::front_pitch);
    const JointRanges& r = m.joint_ranges();
    const bool mask = limits == Limits::nan;
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        // Limits::nan: each length is masked by its own joint only (docs/errors.md).
        const bool steer_in = !mask || r.steer.contains(phi[i]);
        steer_right[i] = steer_in ? right.length(phi[i]) : nan;
        steer_left[i] = steer_in ? left.length(phi[i]) : nan;
        rear_pitch[i] = !mask || r.rear_pitch.contains(theta_r[i]) ? rear.length(theta_r[i]) : nan;
        front_pitch[i] = !mask || r.front_pitch.contains(theta_f[i]) ? front.length(theta_f[i]) : nan;
    }
}

void joint_angle_batch(const Mechanism& m, Cylinder cylinder, const double* lengths, std::size_t n, double* out,
                       Limits limits, const char* name) {
    detail::require_enum(cylinder, Cylinder::steer_right, Cylinder::front_pitch, "cylinder",
                         "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
    require_limits(limits);
    if (name == nullptr) throw std::invalid_argument("name: null pointer; pass the argument name for messages");
    detail::require_array(lengths, n, name);
    detail::require_array(out, n, "out");
    for (std::size_t i = 0; i < n; ++i) {
        // Only a failure pays for the message, under the caller's argument name and element index.
        if (limits == Limits::ignore) {
            try {
                out[i] = m.joint_angle(cylinder, lengths[i], Limits::ignore);
            } catch (const std::exception&) {
                m.joint_angle(cylinder, lengths[i], Limits::ignore, name + suffix(i, n));
                throw;
            }
            continue;
        }
        out[i] = m.joint_angle(cylinder, lengths[i], Limits::nan);
        if (std::isnan(out[i]) && limits == Limits::raise) {
            m.joint_angle(cylinder, lengths[i], Limits::raise, name + suffix(i, n));
        }
    }
}

void steer_angle_batch(const Mechanism& m, const double* steer_right, const double* steer_left, std::size_t n,
                       double* phi, Limits limits) {
    detail::require_array(phi, n, "phi");
    joint_angle_batch(m, Cylinder::steer_right, steer_right, n, phi, limits, "steer_right");
    std::vector<double> phi_left(n);
    joint_angle_batch(m, Cylinder::steer_left, steer_left, n, phi_left.data(), limits, "steer_left");
    const CylinderLinkage& left = m.linkage(Cylinder::steer_left);
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(phi[i]) || std::isnan(phi_left[i])) {
            phi[i] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        if (std::abs(left.length(phi[i]) - steer_left[i]) > 1e-9) {
            throw std::invalid_argument("steer_right" + suffix(i, n) + " = " + detail::format(steer_right[i]) +
                                        " and steer_left" + suffix(i, n) + " = " + detail::format(steer_left[i]) +
                                        " m describe different steer angles, phi = " + detail::format(phi[i]) +
                                        " and " + detail::format(phi_left[i]) + " rad");
        }
    }
}

}  // namespace asmkin
