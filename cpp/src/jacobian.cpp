#include "asmkin/jacobian.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/detail/check.hpp"
#include "asmkin/detail/parallel.hpp"
#include "asmkin/detail/vector_trig.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ASMKIN_X86 1
#include <immintrin.h>
#else
#define ASMKIN_X86 0
#endif

namespace asmkin {

namespace {

constexpr std::size_t block = detail::batch_block;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// Below this moment arm [m/rad] a cylinder cannot move its joint (transmission.hpp, joint_rate).
constexpr double dead_centre_arm = 1e-12;

std::string suffix(std::size_t i, std::size_t n) { return n > 1 ? "[" + std::to_string(i) + "]" : ""; }

JointAngles joints_at(const JointArrays& q, std::size_t i) {
    return {q.theta_r[i], q.phi[i], q.psi ? q.psi[i] : 0.0, q.theta_f[i]};
}

bool finite(const JointAngles& q) {
    return std::isfinite(q.theta_r) && std::isfinite(q.phi) && std::isfinite(q.psi) && std::isfinite(q.theta_f);
}

// The linkages whose moment arms dl/dθ turn the columns θr, φ, θf into per-metre columns.
struct Arms {
    const CylinderLinkage* rear;   // EF, eq. (22)
    const CylinderLinkage* steer;  // BC, eq. (11)
    const CylinderLinkage* front;  // CD, eq. (25)
};

struct Job {
    const Mechanism* m;
    JointArrays q;
    double* out;
    JacobianWrt wrt;
    Limits limits;
    Arms arms;
    bool stream = false;  // non-temporal stores: large outputs in mapped pages (detail::resident)
};

// Element i passes (raise: inside the limits; ignore: finite; nan: always, it is masked) and, with
// JacobianWrt::lengths, is off every dead centre; `mask` is set for a configuration Limits::nan masks.
bool element_ok(const Job& job, const JointAngles& qi, bool& mask) {
    mask = false;
    if (job.limits == Limits::nan) {
        mask = !job.m->within_limits(qi);
        if (mask) return true;
    } else if (job.limits == Limits::raise ? !job.m->within_limits(qi) : !finite(qi)) {
        return false;
    }
    if (job.wrt == JacobianWrt::angles) return true;
    return std::abs(job.arms.rear->moment_arm(qi.theta_r)) > dead_centre_arm &&
           std::abs(job.arms.steer->moment_arm(qi.phi)) > dead_centre_arm &&
           std::abs(job.arms.front->moment_arm(qi.theta_f)) > dead_centre_arm;
}

// Throws for element i of n, which failed element_ok, naming it.
[[noreturn]] void throw_for(const Job& job, std::size_t i, std::size_t n) {
    const JointAngles qi = joints_at(job.q, i);
    if (!finite(qi) || job.limits == Limits::raise) job.m->require_within_limits(qi, suffix(i, n));
    const struct {
        const char* name;
        double angle;
        const CylinderLinkage* linkage;
        const char* cylinder;
    } joints[3] = {{"theta_r", qi.theta_r, job.arms.rear, "rear_pitch"},
                   {"phi", qi.phi, job.arms.steer, "steer_right"},
                   {"theta_f", qi.theta_f, job.arms.front, "front_pitch"}};
    for (const auto& j : joints) {
        const double arm = j.linkage->moment_arm(j.angle);
        if (!(std::abs(arm) > dead_centre_arm)) {
            throw std::domain_error(std::string(j.name) + suffix(i, n) + " = " + detail::format(j.angle) +
                                    ": a dead centre of " + j.cylinder + " (dl/dtheta = " + detail::format(arm) +
                                    " m/rad); wrt='lengths' needs |dl/dtheta| > 1e-12 m/rad");
        }
    }
    throw std::logic_error("jacobian: element " + std::to_string(i) + " failed a check but passes them one by one");
}

// Joint bounds of the block check: the ranges and roll limits (raise, nan), ±DBL_MAX (ignore: finite).
struct Bounds {
    double lo[4];
    double hi[4];
};

Bounds bounds_of(const Mechanism& m, Limits limits) {
    constexpr double big = std::numeric_limits<double>::max();
    if (limits == Limits::ignore) return {{-big, -big, -big, -big}, {big, big, big, big}};
    const JointRanges& r = m.joint_ranges();
    return {{r.rear_pitch.lo, r.steer.lo, m.roll_limits().lo, r.front_pitch.lo},
            {r.rear_pitch.hi, r.steer.hi, m.roll_limits().hi, r.front_pitch.hi}};
}

// The coefficients of a linkage's l² = k0 + kc cos θ + ks sin θ (section 4), copied out of the Mechanism so
// that the loops over a block keep them in registers.
struct Coefficients {
    double k0, kc, ks;
};

// dθ/dl = 1 / (dl/dθ) of a linkage from the block's sines and cosines of θ into `k`: CylinderLinkage::
// moment_arm, dl/dθ = (ks cos θ − kc sin θ) / (2 l), in a form that vectorises. Returns false at a dead
// centre (|dl/dθ| ≤ 1e-12 m/rad, or l = 0) in the block; one division a linkage, 2 l / (d(l²)/dθ).
__attribute__((always_inline)) inline bool per_metre(Coefficients L, const double* s, const double* c, std::size_t nb,
                                                     double* k) {
    std::uint64_t ok = 1;
    for (std::size_t j = 0; j < nb; ++j) {
        const double two_l = 2.0 * std::sqrt(std::max(0.0, L.k0 + L.kc * c[j] + L.ks * s[j]));
        const double d_l2 = L.ks * c[j] - L.kc * s[j];  // d(l²)/dθ = 2 l dl/dθ
        ok &= std::uint64_t{std::abs(d_l2) > dead_centre_arm * two_l};
        k[j] = two_l / d_l2;
    }
    return ok != 0;
}

// The Jacobians of [i0, i1), block by block: a branch-free check, the sines and cosines (detail::sincos),
// the closed form over the block into per-entry arrays, then the row-major n×6×4 output. Returns the first
// bad element (the blocks before its block written) or i1. Every element's result depends on its own
// inputs only, so the bits do not depend on the block or thread partition.
template <bool lengths>
__attribute__((always_inline)) inline std::size_t run_blocks(const Job& job, std::size_t i0, std::size_t i1) {
    const ChainLengths L = job.m->chain();
    const double l1 = L.l1, l2 = L.l2, l3 = L.l3, l4 = L.l4;
    const Bounds bd = bounds_of(*job.m, job.limits);
    const bool mask = job.limits == Limits::nan;
    auto coefficients = [](const CylinderLinkage* L) { return Coefficients{L->k0(), L->kc(), L->ks()}; };
    const Coefficients rear = coefficients(job.arms.rear), steer = coefficients(job.arms.steer),
                       front = coefficients(job.arms.front);
    alignas(64) double a[4][block], s[4][block], c[4][block], k[3][block];
    alignas(64) double o[24][block];
    alignas(64) std::uint64_t inside[block];
    for (std::size_t b0 = i0; b0 < i1; b0 += block) {
        const std::size_t nb = std::min(block, i1 - b0);
        const double* in[4] = {job.q.theta_r + b0, job.q.phi + b0, job.q.psi ? job.q.psi + b0 : nullptr,
                               job.q.theta_f + b0};
        std::uint64_t all = 1;
        for (std::size_t j = 0; j < nb; ++j) inside[j] = 1;
        for (int v = 0; v < 4; ++v) {
            if (in[v] == nullptr) {
                std::fill(a[v], a[v] + nb, 0.0);  // ψ = 0, within the roll limits
                continue;
            }
            for (std::size_t j = 0; j < nb; ++j) {
                const double x = in[v][j];
                inside[j] &= std::uint64_t{x >= bd.lo[v]} & std::uint64_t{x <= bd.hi[v]};
            }
        }
        for (std::size_t j = 0; j < nb; ++j) all &= inside[j];
        if (!all && !mask) {
            for (std::size_t j = 0; j < nb; ++j) {
                if (!inside[j]) return b0 + j;
            }
        }
        // A configuration Limits::nan masks is computed at neutral 0 and overwritten with NaN below.
        for (int v = 0; v < 4; ++v) {
            if (in[v] == nullptr) continue;
            for (std::size_t j = 0; j < nb; ++j) a[v][j] = inside[j] ? in[v][j] : 0.0;
        }
        for (int v = 0; v < 4; ++v) detail::sincos(a[v], nb, s[v], c[v]);
        if constexpr (lengths) {
            // Per metre of cylinder: the angle columns times dθ/dl (docs/jacobian.md), applied in the closed
            // form below; ψ keeps its column.
            const bool off_dead = per_metre(rear, s[0], c[0], nb, k[0]) & per_metre(steer, s[1], c[1], nb, k[1]) &
                                  per_metre(front, s[3], c[3], nb, k[2]);
            if (!off_dead) {
                for (std::size_t j = 0; j < nb; ++j) {
                    bool masked = false;
                    if (!element_ok(job, joints_at(job.q, b0 + j), masked)) return b0 + j;
                }
            }
        }
        for (std::size_t j = 0; j < nb; ++j) {
            const double sr = s[0][j], cr = c[0][j], sf = s[1][j], cf = c[1][j];
            const double sp = s[2][j], cp = c[2][j], st = s[3][j], ct = c[3][j];
            // O5 in frame 1, ¹T₅ (0, 0, 0, 1): eqs. (5), (4), (3), (2) applied from the right (chain.cpp).
            const double x4 = ct * l4, z4 = -st * l4;
            const double x3 = l3 + x4, y3 = -(sp * z4), z3 = cp * z4;
            const double x2 = l2 + cf * x3 - sf * y3, y2 = sf * x3 + cf * y3, z2 = z3;
            const double px = l1 + cr * x2 + sr * z2, py = y2, pz = -sr * x2 + cr * z2;
            // Joint axes in frame 1 and a point on each (the frame origins of eq. (6)):
            // θr: y of Rot(y, θr), eq. (2), through O2 = (l1, 0, 0).
            // φ: z of Rot(z, φ), eq. (3), ¹R₂ ẑ = (sin θr, 0, cos θr), through O3 = O2 + ¹R₂ (l2, 0, 0).
            // ψ: x of Rot(x, ψ), eq. (4), ¹R₃ x̂, through O3 as well (the x axis of frame 3 carries O3 and O4).
            // θf: y of Rot(y, θf), eq. (5), ¹R₄ ŷ, through O4 (the rotation precedes Trans(l4, 0, 0)).
            const double z2x = sr, z2z = cr;
            const double z3x = cr * cf, z3y = sf, z3z = -sr * cf;
            const double z4x = -(cr * (sf * cp)) + sr * sp, z4y = cf * cp, z4z = sr * (sf * cp) + cr * sp;
            const double o3x = l1 + cr * l2, o3z = -sr * l2;
            const double o4x = o3x + l3 * z3x, o4y = l3 * z3y, o4z = o3z + l3 * z3z;
            // Column i: [z_i × (O5 − o_i); z_i] (revolute joints, the frames of eq. (6)).
            const double rx = px - l1, rz = pz;                        // O5 − O2 (y: py)
            const double ux = px - o3x, uy = py, uz = pz - o3z;        // O5 − O3
            const double wx = px - o4x, wy = py - o4y, wz = pz - o4z;  // O5 − O4
            // Row-major entry (row r, column k) at index 4 r + k.
            o[0][j] = rz, o[4][j] = 0.0, o[8][j] = -rx;  // ŷ × (O5 − O2)
            o[12][j] = 0.0, o[16][j] = 1.0, o[20][j] = 0.0;
            o[1][j] = -(z2z * uy), o[5][j] = z2z * ux - z2x * uz, o[9][j] = z2x * uy;
            o[13][j] = z2x, o[17][j] = 0.0, o[21][j] = z2z;
            o[2][j] = z3y * uz - z3z * uy, o[6][j] = z3z * ux - z3x * uz, o[10][j] = z3x * uy - z3y * ux;
            o[14][j] = z3x, o[18][j] = z3y, o[22][j] = z3z;
            o[3][j] = z4y * wz - z4z * wy, o[7][j] = z4z * wx - z4x * wz, o[11][j] = z4x * wy - z4y * wx;
            o[15][j] = z4x, o[19][j] = z4y, o[23][j] = z4z;
            if constexpr (lengths) {
                for (std::size_t r = 0; r < 6; ++r) {
                    o[4 * r][j] *= k[0][j];
                    o[4 * r + 1][j] *= k[1][j];
                    o[4 * r + 3][j] *= k[2][j];
                }
            }
        }
        double* out = job.out + 24 * b0;
#if ASMKIN_X86
        if (job.stream) {
            // Two entries a 16-byte non-temporal store (the output is 16-byte aligned, 192 bytes a matrix);
            // values are only moved, so the bits are those of the ordinary stores.
            for (std::size_t j = 0; j < nb; ++j) {
                double* J = out + 24 * j;
                for (int e = 0; e < 24; e += 2) _mm_stream_pd(J + e, _mm_set_pd(o[e + 1][j], o[e][j]));
            }
        } else
#endif
        {
            for (std::size_t j = 0; j < nb; ++j) {
                double* J = out + 24 * j;
                for (int e = 0; e < 24; ++e) J[e] = o[e][j];
            }
        }
        if (!all) {
            for (std::size_t j = 0; j < nb; ++j) {
                if (!inside[j]) std::fill(out + 24 * j, out + 24 * (j + 1), nan);
            }
        }
    }
    return i1;
}

__attribute__((always_inline)) inline std::size_t run_any(const Job& job, std::size_t i0, std::size_t i1) {
    return job.wrt == JacobianWrt::lengths ? run_blocks<true>(job, i0, i1) : run_blocks<false>(job, i0, i1);
}

std::size_t run_baseline(const Job& job, std::size_t i0, std::size_t i1) { return run_any(job, i0, i1); }

#if ASMKIN_X86
// The same loops for AVX2 and AVX-512, chosen once per process as in batch.cpp (without FMA contraction,
// -ffp-contract=off, every path gives the same bits).
__attribute__((target("avx2"))) std::size_t run_avx2(const Job& job, std::size_t i0, std::size_t i1) {
    return run_any(job, i0, i1);
}
#if defined(__clang__)
__attribute__((target("avx512f,avx512dq")))
#else
__attribute__((target("avx512f,avx512dq,prefer-vector-width=512")))
#endif
std::size_t
run_avx512(const Job& job, std::size_t i0, std::size_t i1) {
    return run_any(job, i0, i1);
}

std::size_t run(const Job& job, std::size_t i0, std::size_t i1) {
    struct Fence {  // the non-temporal stores are visible before the thread reports
        bool stream;
        ~Fence() {
            if (stream) _mm_sfence();
        }
    } fence{job.stream};
    static const int level = detail::simd_backend() == detail::SimdBackend::avx512 && __builtin_cpu_supports("avx512dq")
                                 ? 2
                             : __builtin_cpu_supports("avx2") ? 1
                                                              : 0;
    return level == 2 ? run_avx512(job, i0, i1) : level == 1 ? run_avx2(job, i0, i1) : run_baseline(job, i0, i1);
}
#else
std::size_t run(const Job& job, std::size_t i0, std::size_t i1) { return run_baseline(job, i0, i1); }
#endif

}  // namespace

namespace detail {

void jacobian_batch(const Mechanism& m, const JointArrays& q, std::size_t n, double* J, JacobianWrt wrt, Limits limits,
                    unsigned threads) {
    require_enum(limits, Limits::raise, Limits::ignore, "limits", "raise (0), nan (1) or ignore (2)");
    require_enum(wrt, JacobianWrt::angles, JacobianWrt::lengths, "wrt", "angles (0) or lengths (1)");
    require_array(q.theta_r, n, "theta_r");
    require_array(q.phi, n, "phi");
    require_array(q.theta_f, n, "theta_f");
    require_array(J, n, "J");
    if (n == 0) return;
    Job job{&m,
            q,
            J,
            wrt,
            limits,
            {&m.linkage(Cylinder::rear_pitch), &m.linkage(Cylinder::steer_right), &m.linkage(Cylinder::front_pitch)}};
    const std::size_t bytes = n * 24 * sizeof(double);
    job.stream =
        ASMKIN_X86 && bytes >= stream_bytes && reinterpret_cast<std::uintptr_t>(J) % 16 == 0 && resident(J, bytes);
    // Contiguous chunks of whole blocks, as the kernels of batch.cpp: each reports its first bad element,
    // and a chunk past a bad element already found is skipped.
    const unsigned count = batch_threads(n, threads);
    const std::size_t per = count <= 1 ? n : ((n + count - 1) / count + block - 1) / block * block;
    std::atomic<std::size_t> bad{n};
    parallel_for(n, count, per, [&](std::size_t, std::size_t i0, std::size_t i1) {
        if (i0 > bad.load()) return;
        const std::size_t r = run(job, i0, i1);
        for (std::size_t b = bad.load(); r < i1 && r < b && !bad.compare_exchange_weak(b, r);) {
        }
    });
    if (const std::size_t first = bad.load(); first < n) throw_for(job, first, n);
}

}  // namespace detail

void jacobian_batch(const Mechanism& m, const JointArrays& q, std::size_t n, double* J, JacobianWrt wrt,
                    Limits limits) {
    detail::jacobian_batch(m, q, n, J, wrt, limits, 0);
}

Jacobian jacobian(const Mechanism& m, const JointAngles& q, JacobianWrt wrt, Limits limits) {
    Eigen::Matrix<double, 6, 4, Eigen::RowMajor> J;
    const JointArrays a{&q.theta_r, &q.phi, &q.psi, &q.theta_f};
    jacobian_batch(m, a, 1, J.data(), wrt, limits);
    return J;
}

}  // namespace asmkin
