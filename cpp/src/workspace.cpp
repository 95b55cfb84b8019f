#include "asmkin/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "asmkin/detail/check.hpp"
#include "asmkin/detail/parallel.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;

// Samples in one streaming call beyond which a request is a mistake (about an hour here), not a job.
constexpr double max_streamed_samples = 1e12;

std::vector<double> linspace(double lo, double hi, std::size_t n) {
    if (n == 1) return {0.0};  // one sample: the neutral angle
    std::vector<double> v(n);
    // As numpy.linspace computes it, so that the samples match it bit for bit: i·step + lo, exact end.
    const double step = (hi - lo) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<double>(i) * step + lo;
    v[n - 1] = hi;
    return v;
}

// A pitch joint, by cylinder: the length evenly across the lengths at the range ends.
std::vector<double> by_length(const CylinderLinkage& L, const JointRange& r, std::size_t n) {
    if (n == 1) return {0.0};
    const std::vector<double> lengths = linspace(L.length(r.lo), L.length(r.hi), n);
    std::vector<double> angles(n);
    for (std::size_t i = 0; i < n; ++i) angles[i] = std::clamp(L.angle(lengths[i]), r.lo, r.hi);
    angles.front() = r.lo;  // the ends exactly, whatever the inverse rounds to
    angles.back() = r.hi;
    return angles;
}

// The steer, by cylinder: the extending cylinder's elongation evenly from 0 to full on each side.
std::vector<double> steer_by_length(const Mechanism& m, std::size_t n) {
    if (n == 1) return {0.0};
    const JointRange& r = m.joint_ranges().steer;
    const CylinderLinkage& bc = m.linkage(Cylinder::steer_right);  // extends for φ > 0
    const double l0 = bc.neutral_length(), full = bc.length(r.hi) - l0;
    std::vector<double> phi(n, 0.0);
    // The upper half from BC's elongation; the lower half is its mirror (AD's elongation, as
    // l_AD(φ) = l_BC(−φ)), copied so that the samples are symmetric exactly.
    for (std::size_t i = n / 2; i < n; ++i) {
        const double u = (2.0 * static_cast<double>(i) - static_cast<double>(n - 1)) / static_cast<double>(n - 1);
        if (u <= 0.0) continue;  // the middle sample of an odd count: φ = 0
        phi[i] = i + 1 == n ? r.hi : std::clamp(bc.angle(l0 + u * full), 0.0, r.hi);
        phi[n - 1 - i] = -phi[i];
    }
    return phi;
}

// The affine form of O5 in the rear frame for fixed (θr, φ, ψ): the closed form of eqs. (2)–(5)
// (chain.hpp, point_in_rear) is p = k0 + ka·(l4 cos θf) + kb·(l4 sin θf).
struct Affine {
    double k0[3], ka[3], kb[3];
};

Affine affine(const ChainLengths& L, double cr, double sr, double cs, double ss, double cp, double sp) {
    Affine a;
    a.k0[0] = L.l1 + cr * L.l2 + cr * cs * L.l3;
    a.k0[1] = ss * L.l3;
    a.k0[2] = -sr * L.l2 - sr * cs * L.l3;
    a.ka[0] = cr * cs;
    a.ka[1] = ss;
    a.ka[2] = -sr * cs;
    a.kb[0] = -cr * ss * sp - sr * cp;
    a.kb[1] = cs * sp;
    a.kb[2] = sr * ss * sp - cr * cp;
    return a;
}

// Sines and cosines of every axis, computed once (the grid is separable).
struct Trig {
    std::vector<double> cr, sr, cs, ss, cp, sp, a, b;  // a, b: l4 cos θf, l4 sin θf
};

Trig trig(const WorkspaceAxes& x, double l4) {
    Trig t;
    auto fill = [](const std::vector<double>& v, std::vector<double>& c, std::vector<double>& s, double scale) {
        c.resize(v.size());
        s.resize(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            c[i] = scale * std::cos(v[i]);
            s[i] = scale * std::sin(v[i]);
        }
    };
    fill(x.theta_r, t.cr, t.sr, 1.0);
    fill(x.phi, t.cs, t.ss, 1.0);
    fill(x.psi, t.cp, t.sp, 1.0);
    fill(x.theta_f, t.a, t.b, l4);
    return t;
}

// Runs body(worker, begin, end) over the outer index range [0, outer) on `threads` workers (parallel_for),
// calling `progress` from this thread: 0 first, then about every 100 ms, and 1 at the end.
void parallel(std::size_t outer, std::size_t inner, std::size_t threads, const Progress& progress,
              const detail::ChunkBody& body) {
    // Chunks of at most ~4M samples keep progress smooth and cancellation quick, and 16 a thread balance
    // the load; the split never changes a result.
    const std::size_t by_size = std::max<std::size_t>(1, (std::size_t{1} << 22) / std::max<std::size_t>(inner, 1));
    const std::size_t chunk = std::clamp<std::size_t>(outer / (std::max<std::size_t>(threads, 1) * 16), 1, by_size);
    bool cancelled = false;
    const auto report = [&](double fraction) {
        if (!progress(fraction)) cancelled = true;
        return !cancelled;
    };
    if (progress && !report(0.0)) throw WorkspaceCancelled("workspace: cancelled after 0 samples");
    detail::Poll poll;
    if (progress) {
        poll = [&](std::size_t done) { return report(static_cast<double>(done) / static_cast<double>(outer)); };
    }
    const std::size_t done = detail::parallel_for(outer, threads, chunk, body, poll);
    if (progress && !cancelled) report(1.0);
    if (cancelled) throw WorkspaceCancelled("workspace: cancelled after " + std::to_string(done * inner) + " samples");
}

std::size_t checked_count(std::size_t n, const char* name) {
    if (n == 0 || n > max_axis_samples) {
        throw std::invalid_argument(std::string(name) + " = " + std::to_string(n) + ": must be 1 to " +
                                    std::to_string(max_axis_samples));
    }
    return n;
}

void check_streamed(const WorkspaceGrid& grid) {
    // In floating point, so that a product past 2⁶⁴ is reported as too many samples, not an overflow.
    const double total = static_cast<double>(grid.n_rear) * static_cast<double>(grid.n_steer) *
                         static_cast<double>(grid.n_roll) * static_cast<double>(grid.n_front);
    if (total > max_streamed_samples) {
        throw std::invalid_argument("workspace of " + detail::format(total) + " samples: more than the " +
                                    detail::format(max_streamed_samples) + " one call streams; use fewer samples");
    }
}

}  // namespace

std::size_t WorkspaceGrid::size() const {
    std::size_t n = 1;
    for (const auto& [count, name] : {std::pair{n_rear, "n_rear"}, std::pair{n_steer, "n_steer"},
                                      std::pair{n_roll, "n_roll"}, std::pair{n_front, "n_front"}}) {
        checked_count(count, name);
        if (n > std::numeric_limits<std::size_t>::max() / count) {
            throw std::overflow_error("workspace grid n_rear·n_steer·n_roll·n_front overflows");
        }
        n *= count;
    }
    return n;
}

WorkspaceAxes workspace_axes(const Mechanism& m, const WorkspaceGrid& grid) {
    grid.size();  // validates the counts
    detail::require_enum(grid.by, Sampling::cylinder, Sampling::angle, "by", "cylinder (0) or angle (1)");
    const JointRanges& r = m.joint_ranges();
    const RollLimits& stops = m.roll_limits();
    std::array<double, 2> roll = grid.roll.value_or(std::array<double, 2>{stops.lo, stops.hi});
    detail::require_finite(roll[0], "roll[0]");
    detail::require_finite(roll[1], "roll[1]");
    if (!(roll[0] <= roll[1] && roll[0] >= stops.lo && roll[1] <= stops.hi)) {
        throw std::invalid_argument("roll = (" + detail::format(roll[0]) + ", " + detail::format(roll[1]) +
                                    "): must be an interval (lo <= hi) within the roll limits " +
                                    detail::interval(stops.lo, stops.hi) + " rad");
    }
    WorkspaceAxes x;
    if (grid.by == Sampling::angle) {
        x.theta_r = linspace(r.rear_pitch.lo, r.rear_pitch.hi, grid.n_rear);
        x.phi = linspace(r.steer.lo, r.steer.hi, grid.n_steer);
        x.theta_f = linspace(r.front_pitch.lo, r.front_pitch.hi, grid.n_front);
    } else {
        x.theta_r = by_length(m.linkage(Cylinder::rear_pitch), r.rear_pitch, grid.n_rear);
        x.phi = steer_by_length(m, grid.n_steer);
        x.theta_f = by_length(m.linkage(Cylinder::front_pitch), r.front_pitch, grid.n_front);
    }
    // One roll sample: ψ = 0, or the middle of an explicit interval (which need not contain 0).
    if (grid.n_roll == 1) {
        x.psi = {grid.roll ? 0.5 * (roll[0] + roll[1]) : 0.0};
    } else {
        x.psi = linspace(roll[0], roll[1], grid.n_roll);
    }
    return x;
}

std::size_t workspace_bytes(std::size_t points, bool joints, bool poses) {
    const std::size_t per_point = sizeof(double) * (3 + (joints ? 4 : 0) + (poses ? 16 : 0));
    if (points > std::numeric_limits<std::size_t>::max() / per_point) return std::numeric_limits<std::size_t>::max();
    return points * per_point;
}

void check_workspace_memory(std::size_t bytes) {
    double available = 0.0;
    std::ifstream meminfo("/proc/meminfo");
    for (std::string key; meminfo >> key;) {
        double kib = 0.0;
        meminfo >> kib;
        if (key == "MemAvailable:") available = kib * 1024.0;
        meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
    if (available <= 0.0) {  // no /proc: fall back to physical memory
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
        available = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
#else
        return;
#endif
    }
    if (static_cast<double>(bytes) > available) {
        throw WorkspaceTooLarge("workspace: the points would need " + detail::format(static_cast<double>(bytes) / 1e9) +
                                " GB and " + detail::format(std::floor(available / 1e7) / 100) +
                                " GB are available; use the streaming form (workspace_voxels or workspace_bounds), "
                                "fewer samples, or an out= array");
    }
}

void workspace(const Mechanism& m, const WorkspaceGrid& grid, double* points, double* joints, double* poses,
               unsigned threads, const Progress& progress) {
    const WorkspaceAxes x = workspace_axes(m, grid);
    if (points == nullptr) throw std::invalid_argument("points: null pointer; pass an array of N x 3 values");
    const Trig t = trig(x, m.chain().l4);
    const std::size_t nr = x.theta_r.size(), ns = x.phi.size(), np = x.psi.size(), nf = x.theta_f.size();
    const double l4 = m.chain().l4;
    parallel(nr * ns * np, nf, detail::resolve_threads(threads), progress,
             [&](std::size_t, std::size_t begin, std::size_t end) {
                 for (std::size_t o = begin; o < end; ++o) {
                     const std::size_t ir = o / (ns * np), is = (o / np) % ns, ip = o % np;
                     const Affine k = affine(m.chain(), t.cr[ir], t.sr[ir], t.cs[is], t.ss[is], t.cp[ip], t.sp[ip]);
                     double* out = points + 3 * o * nf;
                     for (std::size_t f = 0; f < nf; ++f) {
                         out[3 * f + 0] = k.k0[0] + k.ka[0] * t.a[f] + k.kb[0] * t.b[f];
                         out[3 * f + 1] = k.k0[1] + k.ka[1] * t.a[f] + k.kb[1] * t.b[f];
                         out[3 * f + 2] = k.k0[2] + k.ka[2] * t.a[f] + k.kb[2] * t.b[f];
                     }
                     if (joints) {
                         double* q = joints + 4 * o * nf;
                         for (std::size_t f = 0; f < nf; ++f) {
                             q[4 * f + 0] = x.theta_r[ir];
                             q[4 * f + 1] = x.phi[is];
                             q[4 * f + 2] = x.psi[ip];
                             q[4 * f + 3] = x.theta_f[f];
                         }
                     }
                     if (poses) {
                         // ¹T₅ = Ry(θr) Rz(φ) Rx(ψ) Ry(θf) with O5 as translation: M = Ry Rz Rx per (θr, φ, ψ), then
                         // the columns of M Ry(θf): (c0 cos θf − c2 sin θf, c1, c0 sin θf + c2 cos θf).
                         const double cr = t.cr[ir], sr = t.sr[ir], cs = t.cs[is], ss = t.ss[is], cp = t.cp[ip],
                                      sp = t.sp[ip];
                         const double M[3][3] = {{cr * cs, -cr * ss * cp + sr * sp, cr * ss * sp + sr * cp},
                                                 {ss, cs * cp, -cs * sp},
                                                 {-sr * cs, sr * ss * cp + cr * sp, -sr * ss * sp + cr * cp}};
                         for (std::size_t f = 0; f < nf; ++f) {
                             const double c = t.a[f] / l4, s = t.b[f] / l4;
                             double* T = poses + 16 * (o * nf + f);
                             for (int i = 0; i < 3; ++i) {
                                 T[4 * i + 0] = M[i][0] * c - M[i][2] * s;
                                 T[4 * i + 1] = M[i][1];
                                 T[4 * i + 2] = M[i][0] * s + M[i][2] * c;
                                 T[4 * i + 3] = points[3 * (o * nf + f) + i];
                             }
                             T[12] = T[13] = T[14] = 0.0;
                             T[15] = 1.0;
                         }
                     }
                 }
             });
}

namespace {

// Per-thread running bounds.
struct Box {
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                    -std::numeric_limits<double>::infinity()};
};

}  // namespace

WorkspaceBounds workspace_bounds(const Mechanism& m, const WorkspaceGrid& grid, unsigned threads,
                                 const Progress& progress) {
    check_streamed(grid);
    const WorkspaceAxes x = workspace_axes(m, grid);
    const Trig t = trig(x, m.chain().l4);
    const std::size_t nr = x.theta_r.size(), ns = x.phi.size(), np = x.psi.size(), nf = x.theta_f.size();
    const std::size_t n_threads = std::min<std::size_t>(detail::resolve_threads(threads), nr * ns * np);
    std::vector<Box> boxes(n_threads);
    // For fixed (θr, φ, ψ) each coordinate is k0 + ka·l4 cos θf + kb·l4 sin θf = k0 + ρ cos(θf − α): over
    // the ascending θf samples (an arc shorter than π) its extremes lie at the samples nearest α (max)
    // and α ± π (min), or at the arc's ends. Evaluating those few candidates with the same expression as
    // the points gives the bounds exactly, in O(log n_front) per (θr, φ, ψ) instead of O(n_front).
    const std::vector<double>& f = x.theta_f;
    auto candidates = [&](double alpha, std::size_t* out) {
        std::size_t n = 0;
        out[n++] = 0;
        out[n++] = nf - 1;
        for (double target : {alpha, alpha + pi, alpha - pi, alpha + 2 * pi, alpha - 2 * pi}) {
            if (target < f.front() || target > f.back()) continue;
            const std::size_t i = static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), target) - f.begin());
            for (std::size_t j = i >= 2 ? i - 2 : 0; j <= std::min(nf - 1, i + 1); ++j) out[n++] = j;
        }
        return n;
    };
    parallel(nr * ns * np, nf, n_threads, progress, [&](std::size_t id, std::size_t begin, std::size_t end) {
        Box& box = boxes[id];
        std::size_t idx[2 + 5 * 4];
        for (std::size_t o = begin; o < end; ++o) {
            const std::size_t ir = o / (ns * np), is = (o / np) % ns, ip = o % np;
            const Affine k = affine(m.chain(), t.cr[ir], t.sr[ir], t.cs[is], t.ss[is], t.cp[ip], t.sp[ip]);
            for (int d = 0; d < 3; ++d) {
                const std::size_t n = candidates(std::atan2(k.kb[d], k.ka[d]), idx);
                for (std::size_t c = 0; c < n; ++c) {
                    const double v = k.k0[d] + k.ka[d] * t.a[idx[c]] + k.kb[d] * t.b[idx[c]];
                    box.lo[d] = std::min(box.lo[d], v);
                    box.hi[d] = std::max(box.hi[d], v);
                }
            }
        }
    });
    WorkspaceBounds b{Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                      Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()), grid.size()};
    for (const Box& box : boxes) {
        for (int d = 0; d < 3; ++d) {
            b.min[d] = std::min(b.min[d], box.lo[d]);
            b.max[d] = std::max(b.max[d], box.hi[d]);
        }
    }
    return b;
}

bool WorkspaceVoxels::occupied(std::size_t i, std::size_t j, std::size_t k) const {
    if (i >= shape[0] || j >= shape[1] || k >= shape[2]) return false;
    const std::size_t v = (i * shape[1] + j) * shape[2] + k;
    return (bits[v / 64] >> (v % 64)) & 1u;
}

std::size_t WorkspaceVoxels::occupied_count() const {
    std::size_t n = 0;
    for (std::uint64_t word : bits) n += static_cast<std::size_t>(__builtin_popcountll(word));
    return n;
}

double WorkspaceVoxels::occupied_volume() const {
    return static_cast<double>(occupied_count()) * resolution * resolution * resolution;
}

WorkspaceVoxels workspace_voxels(const Mechanism& m, const WorkspaceGrid& grid, double resolution, unsigned threads,
                                 const Progress& progress) {
    detail::require_positive(resolution, "resolution");
    check_streamed(grid);
    // Progress over both passes: the bounds take the first half.
    const Progress half = progress ? Progress([&](double f) { return progress(0.5 * f); }) : Progress();
    const Progress second = progress ? Progress([&](double f) { return progress(0.5 + 0.5 * f); }) : Progress();
    const WorkspaceBounds bounds = workspace_bounds(m, grid, threads, half);
    WorkspaceVoxels v;
    v.resolution = resolution;
    v.origin = bounds.min;
    v.bounds = bounds;
    double voxels = 1.0;
    for (int d = 0; d < 3; ++d) {
        const double n = std::floor(bounds.extent()[d] / resolution) + 1.0;
        voxels *= n;
        v.shape[static_cast<std::size_t>(d)] = n < 1e18 ? static_cast<std::size_t>(n) : 0;
    }
    const WorkspaceAxes x = workspace_axes(m, grid);
    const std::size_t nr = x.theta_r.size(), ns = x.phi.size(), np = x.psi.size(), nf = x.theta_f.size();
    const std::size_t n_threads = std::min<std::size_t>(detail::resolve_threads(threads), nr * ns * np);
    if (voxels / 8.0 > static_cast<double>(max_voxel_bytes)) {
        throw WorkspaceTooLarge("workspace_voxels: resolution = " + detail::format(resolution) + " m needs " +
                                detail::format(voxels) + " voxels (" + detail::format(std::ceil(voxels / 8e6)) +
                                " MB a thread), more than the " + std::to_string(max_voxel_bytes >> 20) +
                                " MiB allowed; choose a coarser resolution");
    }
    const std::size_t words = (static_cast<std::size_t>(voxels) + 63) / 64;
    std::vector<std::vector<std::uint64_t>> bits(n_threads);
    const Trig t = trig(x, m.chain().l4);
    // One voxel: every index is 0. A resolution so small that 1/resolution overflows (below about 5.6e-309 m)
    // passes the size check above only then, and its offsets 0·inf would be NaN.
    const double inv = voxels == 1.0 ? 0.0 : 1.0 / resolution;
    const double o0 = v.origin[0], o1 = v.origin[1], o2 = v.origin[2];
    const std::size_t s0 = v.shape[0] - 1, s1 = v.shape[1] - 1, s2 = v.shape[2] - 1;
    const std::size_t stride0 = v.shape[1] * v.shape[2], stride1 = v.shape[2];
    parallel(nr * ns * np, nf, n_threads, second, [&](std::size_t id, std::size_t begin, std::size_t end) {
        std::vector<std::uint64_t>& b = bits[id];
        if (b.empty()) b.assign(words, 0);
        // Neighbouring samples mostly fall in the same 64-voxel word: collect its bits in a register and
        // write them when the word changes, rather than a read-modify-write of memory each sample.
        std::size_t word = 0;
        std::uint64_t pending = 0;
        for (std::size_t o = begin; o < end; ++o) {
            const std::size_t ir = o / (ns * np), is = (o / np) % ns, ip = o % np;
            const Affine k = affine(m.chain(), t.cr[ir], t.sr[ir], t.cs[is], t.ss[is], t.cp[ip], t.sp[ip]);
            for (std::size_t f = 0; f < nf; ++f) {
                const double px = k.k0[0] + k.ka[0] * t.a[f] + k.kb[0] * t.b[f];
                const double py = k.k0[1] + k.ka[1] * t.a[f] + k.kb[1] * t.b[f];
                const double pz = k.k0[2] + k.ka[2] * t.a[f] + k.kb[2] * t.b[f];
                // Points lie in the bounds, so the offsets are ≥ 0; the upper face belongs to the last voxel.
                // (A signed conversion is one instruction, an unsigned one several.)
                const auto i = std::min(static_cast<std::size_t>(static_cast<std::int64_t>((px - o0) * inv)), s0);
                const auto j = std::min(static_cast<std::size_t>(static_cast<std::int64_t>((py - o1) * inv)), s1);
                const auto l = std::min(static_cast<std::size_t>(static_cast<std::int64_t>((pz - o2) * inv)), s2);
                const std::size_t index = i * stride0 + j * stride1 + l;
                if ((index >> 6) != word) {
                    b[word] |= pending;
                    word = index >> 6;
                    pending = 0;
                }
                pending |= std::uint64_t{1} << (index & 63);
            }
        }
        b[word] |= pending;
    });
    // OR the threads' grids into the first: no further copy (a thread with no chunk left its grid empty).
    v.bits = std::move(bits[0]);
    v.bits.resize(words, 0);
    for (std::size_t i = 1; i < bits.size(); ++i) {
        for (std::size_t w = 0; w < bits[i].size(); ++w) v.bits[w] |= bits[i][w];
    }
    return v;
}

}  // namespace asmkin
