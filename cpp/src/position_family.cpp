#include "asmkin/detail/position_family.hpp"

#include "asmkin/chain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>  // cross

namespace asmkin::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
// An angle or cosine this close past its range counts as at the end, as in inverse_kinematics.cpp.
constexpr double range_tolerance = 1e-12;
// At a breakpoint, where a joint is meant to sit on its range end, the decomposition can put it further past
// (ψ from acos near θf = 0): a looser check there, then the candidate is clamped into the box and kept only
// if it still reaches the target (offer in search).
constexpr double breakpoint_tolerance = 1e-9;

// The breakpoints: at most 2 values of θr for each of the 13 values of x below, plus the range ends.
struct Breakpoints {
    std::array<double, 32> t{};
    int n = 0;
};

// One target p: v = p − (l1, 0, 0) and, with s, c of θr, u = Ry(−θr) v = (c vₓ − s v_z, v_y, s vₓ + c v_z);
// p′ = u − (l2, 0, 0) is the target seen from the steer axis (inverse_kinematics.cpp, decompose_position).
// x = uₓ = ρ cos(θr + β) with ρ = √(vₓ² + v_z²), β = atan2(v_z, vₓ), and u_z² = ρ² − x², so
//     cos θf = C = (|p′|² − l3² − l4²) / (2 l3 l4) = a0 − a1 x,  a0 = (|v|² + l2² − l3² − l4²) / (2 l3 l4),
//     a1 = l2 / (l3 l4).
struct Target {
    const PositionFamily::Constants& k;
    Eigen::Vector3d v;
    double rho, beta, a0, a1;

    Target(const PositionFamily::Constants& constants, const Eigen::Vector3d& p)
        : k(constants), v(p - Eigen::Vector3d(constants.l1, 0.0, 0.0)) {
        rho = std::hypot(v.x(), v.z());
        beta = std::atan2(v.z(), v.x());
        a0 = (v.squaredNorm() + k.l2 * k.l2 - k.l3 * k.l3 - k.l4 * k.l4) / (2.0 * k.l3 * k.l4);
        a1 = k.l2 / (k.l3 * k.l4);
    }

    // θr ∈ [lo, hi] with x(θr) = X: θr = −β ± acos(X/ρ) modulo 2π.
    void at_x(double X, Breakpoints& b) const {
        if (!(rho > 0.0) || !(std::abs(X) <= rho)) return;
        const double a = std::acos(X / rho);
        for (const double base : {a - beta, -a - beta}) {
            double t = base + 2.0 * pi * std::ceil((k.lo[0] - base) / (2.0 * pi));
            for (; t <= k.hi[0] && b.n < static_cast<int>(b.t.size()); t += 2.0 * pi) b.t[b.n++] = t;
        }
    }

    // The x where cos ψ = ±w on the branches (u_z = ∓w l4 sin θf, squared): ρ² − x² = w² l4² (1 − C²), i.e.
    // (1 − K a1²) x² + 2 K a0 a1 x + K (1 − a0²) − ρ² = 0 with K = w² l4².
    void at_roll_cosine(double w, Breakpoints& b) const {
        const double K = w * w * k.l4 * k.l4;
        const double A = 1.0 - K * a1 * a1, B = 2.0 * K * a0 * a1, C = K * (1.0 - a0 * a0) - rho * rho;
        if (A == 0.0) {
            if (B != 0.0) at_x(-C / B, b);
            return;
        }
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return;
        const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));  // the stable pair of roots
        if (q != 0.0)
            at_x(q / A, b), at_x(C / q, b);
        else
            at_x(0.0, b);
    }

    // |θf| = acos C at θr, every branch's (C clamped to ±1).
    double theta_f_size(double t) const {
        const double s = std::sin(t), c = std::cos(t);
        const double px = c * v.x() - s * v.z() - k.l2, py = v.y(), pz = s * v.x() + c * v.z();
        const double C = (px * px + py * py + pz * pz - k.l3 * k.l3 - k.l4 * k.l4) / (2.0 * k.l3 * k.l4);
        return std::acos(std::clamp(C, -1.0, 1.0));
    }

    // The joints at θr on branch 0–3 (bit 0 the sign of θf, bit 1 that of ψ) or 4 (ψ = 0), and whether they
    // are valid: cosines within ±1 and joints within the box, to `slack`.
    bool joints(double t, int branch, JointAngles& q, double slack = range_tolerance) const {
        const double s = std::sin(t), c = std::cos(t);
        const double px = c * v.x() - s * v.z() - k.l2, py = v.y(), pz = s * v.x() + c * v.z();
        if (branch == 4) {
            // ψ = 0: Rz(−φ) p′ = (l3 + l4 cθf, 0, −l4 sθf), valid where O5 reaches p this way.
            const double rxy = std::hypot(px, py);
            q = {t, std::atan2(py, px), 0.0, std::atan2(-pz, rxy - k.l3)};
            if (std::abs(std::hypot(rxy - k.l3, pz) - k.l4) > range_tolerance * k.l4) return false;
        } else {
            const double C = (px * px + py * py + pz * pz - k.l3 * k.l3 - k.l4 * k.l4) / (2.0 * k.l3 * k.l4);
            if (std::abs(C) > 1.0 + range_tolerance) return false;
            // sin and cos of θf and ψ from their cosines (no sin, cos of the angles), each joint checked as
            // soon as it is known.
            const double Cc = std::clamp(C, -1.0, 1.0), f_sign = (branch & 1) ? -1.0 : 1.0;
            const double theta_f = f_sign * std::acos(Cc), sf = f_sign * std::sqrt(1.0 - Cc * Cc);
            if (!(theta_f >= k.lo[3] - slack && theta_f <= k.hi[3] + slack)) return false;
            double psi = 0.0, sp = 0.0;
            if (std::abs(k.l4 * sf) > 1e-12) {
                const double cp = -pz / (k.l4 * sf);
                if (std::abs(cp) > 1.0 + range_tolerance) return false;
                const double cpc = std::clamp(cp, -1.0, 1.0), p_sign = (branch & 2) ? -1.0 : 1.0;
                psi = p_sign * std::acos(cpc);
                sp = p_sign * std::sqrt(1.0 - cpc * cpc);
                if (!(psi >= k.lo[2] - slack && psi <= k.hi[2] + slack)) return false;
            } else if ((branch & 2) || std::abs(pz) > range_tolerance * k.l4) {
                return false;  // θf = 0 or π: O5 on the x axis of Rz(φ), so p′_z must be 0 (ψ is then free: 0)
            }
            const double a = k.l3 + k.l4 * Cc, bb = k.l4 * sp * sf;
            double phi = std::atan2(py, px) - std::atan2(bb, a);  // in (−2π, 2π): into (−π, π]
            phi = phi > pi ? phi - 2.0 * pi : phi <= -pi ? phi + 2.0 * pi : phi;
            q = {t, phi, psi, theta_f};
        }
        const double x[4] = {q.theta_r, q.phi, q.psi, q.theta_f};
        for (std::size_t i = 1; i < 4; ++i) {
            if (!(x[i] >= k.lo[i] - slack && x[i] <= k.hi[i] + slack)) return false;
        }
        return true;
    }

    // The null vector n of the position Jacobian [zᵢ × (O5 − oᵢ)] at q (O5 = p; the axes of eqs. (2)–(5)),
    // nᵢ = (−1)ⁱ det(Jacobian without column i): the family's tangent, dq/dθr = n / n₀ where n₀ ≠ 0.
    Eigen::Vector4d tangent(const JointAngles& q) const {
        const double s = std::sin(q.theta_r), c = std::cos(q.theta_r);
        const double sp = std::sin(q.phi), cp = std::cos(q.phi), ss = std::sin(q.psi), cs = std::cos(q.psi);
        const Eigen::Vector3d o5 = v + Eigen::Vector3d(k.l1, 0.0, 0.0);
        const Eigen::Vector3d o2(k.l1, 0.0, 0.0), o3(k.l1 + k.l2 * c, 0.0, -k.l2 * s);
        const Eigen::Vector3d z0(0.0, 1.0, 0.0), z1(s, 0.0, c), z2(c * cp, sp, -s * cp);
        const Eigen::Vector3d o4 = o3 + k.l3 * z2;
        const Eigen::Vector3d z3(-c * sp * cs + s * ss, cp * cs, s * sp * cs + c * ss);
        const Eigen::Vector3d a0 = z0.cross(o5 - o2), a1 = z1.cross(o5 - o3), a2 = z2.cross(o5 - o4),
                              a3 = z3.cross(o5 - o4);
        const auto det = [](const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
            return x.dot(y.cross(z));
        };
        return {det(a1, a2, a3), -det(a0, a2, a3), det(a0, a1, a3), -det(a0, a1, a2)};
    }

    // d(|q|²)/dθr / 2 = q · n / n₀ along the family at q. Where the family folds back in θr (cos ψ = ±1,
    // the edge between ψ's two branches) n₀ = 0 and the slope is infinite: then `towards` (a point of the
    // piece) orients n, and the slope's sign is returned as ±1 with fold = true.
    double slope(const JointAngles& q, const JointAngles& towards, bool& fold) const {
        const Eigen::Vector4d n = tangent(q);
        const Eigen::Vector4d x(q.theta_r, q.phi, q.psi, q.theta_f);
        fold = !(std::abs(n(0)) > 1e-9 * n.norm());
        if (!fold) return x.dot(n) / n(0);
        const Eigen::Vector4d d(towards.theta_r - q.theta_r, towards.phi - q.phi, towards.psi - q.psi,
                                towards.theta_f - q.theta_f);
        // d/dθr has the sign of the step into the piece, d.x, times that of |q|² along n turned towards it.
        return (x.dot(n) * n.dot(d) >= 0.0 ? 1.0 : -1.0) * (d(0) >= 0.0 ? 1.0 : -1.0);
    }

    // A breakpoint meant to put a joint on its range end can miss it by far more than its own rounding where
    // the family turns fast (ψ near θf = 0 turns by 1e5 rad per rad of θr): Newton steps of θr along the
    // family, dθr = −(excess of the worst joint) / (its dq/dθr), onto the end. True with q valid.
    bool onto_range_end(double t, int branch, JointAngles& q) const {
        constexpr double near = 1e-4;  // [rad] how far past an end a breakpoint's joint is taken for a miss
        if (!joints(t, branch, q, near)) return false;
        for (int iteration = 0; iteration < 4; ++iteration) {
            const double x[4] = {q.theta_r, q.phi, q.psi, q.theta_f};
            std::size_t worst = 0;
            double excess = 0.0;
            for (std::size_t i = 1; i < 4; ++i) {
                const double e = x[i] > k.hi[i] ? x[i] - k.hi[i] : x[i] < k.lo[i] ? x[i] - k.lo[i] : 0.0;
                if (std::abs(e) > std::abs(excess)) worst = i, excess = e;
            }
            if (std::abs(excess) <= breakpoint_tolerance) return true;
            const Eigen::Vector4d n = tangent(q);
            if (!(std::abs(n(0)) > 1e-9 * n.norm()) || n(static_cast<Eigen::Index>(worst)) == 0.0) return false;
            t -= excess * n(0) / n(static_cast<Eigen::Index>(worst));
            if (!(t >= k.lo[0] && t <= k.hi[0]) || !joints(t, branch, q, near)) return false;
        }
        return joints(t, branch, q, breakpoint_tolerance);
    }
};

double norm2(const JointAngles& q) {
    return q.theta_r * q.theta_r + q.phi * q.phi + q.psi * q.psi + q.theta_f * q.theta_f;
}

// Which end of a bracket of the slope is a fold of the family (cos ψ = ±1, where θr turns back).
enum class Fold { none, at_a, at_b };

// The minimum of |q|² on a valid piece (a, b) of `branch`, where the slope g goes from negative at a to
// positive at b: the root of g by Brent's method (inverse quadratic interpolation, secant and bisection),
// to 1e-14 rad. Near a fold θr − θr,fold grows like the square of the arc length, and g like its inverse
// square root: there the root is sought in u ∈ [0, 1] with θr = a + (b − a) u² (fold at a) or
// b − (b − a)(1 − u)² (at b), of g·dθr/du, which is smooth; elsewhere θr = a + (b − a) u. Returns the
// joints of the smallest |q|² it evaluated.
JointAngles minimum(const Target& f, int branch, double a, double ga, double b, double gb, Fold fold) {
    JointAngles q{}, best{};
    double best_norm = std::numeric_limits<double>::infinity();
    const auto theta_r = [&](double u) {
        return fold == Fold::at_a   ? a + (b - a) * u * u
               : fold == Fold::at_b ? b - (b - a) * (1.0 - u) * (1.0 - u)
                                    : a + (b - a) * u;
    };
    // g·dθr/du up to a positive factor; false where the joints are not valid (by rounding at a piece end).
    const auto slope_at = [&](double u, double& value) {
        if (!f.joints(theta_r(u), branch, q)) return false;
        if (norm2(q) < best_norm) best = q, best_norm = norm2(q);
        bool at_fold = false;
        value = f.slope(q, q, at_fold) * (fold == Fold::at_a ? u : fold == Fold::at_b ? 1.0 - u : 1.0);
        return !at_fold;
    };
    double x0 = 0.0, f0 = fold == Fold::at_a ? ga * std::abs(gb) : ga;
    double x1 = 1.0, f1 = fold == Fold::at_b ? gb * std::abs(ga) : gb;
    double x2 = x0, f2 = f0, d = x1 - x0, e = d;
    // θr to 1e-14 rad, in u: |q|² is flat at its minimum, and even where ψ turns by 1e6 rad per rad of θr
    // (θf near 0) that leaves it within 1e-16 of the least.
    const double tol = 1e-14 / (b - a);
    for (int iteration = 0; iteration < 60; ++iteration) {
        if ((f1 > 0.0) == (f2 > 0.0)) x2 = x0, f2 = f0, d = e = x1 - x0;
        if (std::abs(f2) < std::abs(f1)) x0 = x1, x1 = x2, x2 = x0, f0 = f1, f1 = f2, f2 = f0;
        const double m = 0.5 * (x2 - x1);
        if (std::abs(m) <= tol || f1 == 0.0) break;
        if (std::abs(e) >= tol && std::abs(f0) > std::abs(f1)) {
            double p, r;
            const double s = f1 / f0;
            if (x0 == x2) {
                p = 2.0 * m * s;
                r = 1.0 - s;
            } else {
                const double u = f0 / f2, w = f1 / f2;
                p = s * (2.0 * m * u * (u - w) - (x1 - x0) * (w - 1.0));
                r = (u - 1.0) * (w - 1.0) * (s - 1.0);
            }
            if (p > 0.0)
                r = -r;
            else
                p = -p;
            if (2.0 * p < std::min(3.0 * m * r - std::abs(tol * r), std::abs(e * r))) {
                e = d;
                d = p / r;
            } else {
                d = e = m;
            }
        } else {
            d = e = m;
        }
        x0 = x1;
        f0 = f1;
        x1 += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
        if (!slope_at(x1, f1)) break;
    }
    return best;
}

}  // namespace

PositionFamily::PositionFamily(const Mechanism& m) {
    const ChainLengths& c = m.chain();
    k_.l1 = c.l1;
    k_.l2 = c.l2;
    k_.l3 = c.l3;
    k_.l4 = c.l4;
    const JointRanges& r = m.joint_ranges();
    k_.lo = {r.rear_pitch.lo, r.steer.lo, m.roll_limits().lo, r.front_pitch.lo};
    k_.hi = {r.rear_pitch.hi, r.steer.hi, m.roll_limits().hi, r.front_pitch.hi};
    for (std::size_t i = 0; i < 3; ++i) {
        const double phi = i == 0 ? k_.lo[1] : i == 1 ? k_.hi[1] : pi;
        k_.steer_cos[i] = std::cos(phi);
        k_.steer_sin[i] = std::sin(phi);
    }
    k_.front_cos = {std::cos(k_.lo[3]), std::cos(k_.hi[3])};
    k_.roll_cos = {std::cos(k_.lo[2]), std::cos(k_.hi[2])};
}

FamilyResult PositionFamily::search(const Eigen::Vector3d& p, double tolerance) const {
    const Target f(k_, p);
    // The breakpoints: the range ends; C = ±1 (θf = 0 or π, where θf's two branches meet and ψ is free);
    // C = cos of a front pitch range end; cos ψ = ±1 (ψ = 0 or π: the edge of branches 0–3) and cos ψ = cos of
    // a roll limit; φ = a steer range end or π (where φ wraps): Rz(−φ) p′ has first coordinate l3 + l4 C, so
    // cos φ (x − l2) + sin φ v_y = l3 + l4 (a0 − a1 x), linear in x.
    Breakpoints b;
    b.t[b.n++] = k_.lo[0];
    b.t[b.n++] = k_.hi[0];
    f.at_x((f.a0 - 1.0) / f.a1, b);
    f.at_x((f.a0 + 1.0) / f.a1, b);
    for (const double cf : k_.front_cos) f.at_x((f.a0 - cf) / f.a1, b);
    f.at_roll_cosine(1.0, b);
    for (const double cr : k_.roll_cos) f.at_roll_cosine(cr, b);
    f.at_x(f.rho, b);  // where x turns: C and |θf| are monotone between breakpoints
    f.at_x(-f.rho, b);
    for (std::size_t i = 0; i < 3; ++i) {
        const double cphi = k_.steer_cos[i], sphi = k_.steer_sin[i];
        const double d = cphi + k_.l4 * f.a1;
        if (d != 0.0) f.at_x((k_.l3 + k_.l4 * f.a0 + k_.l2 * cphi - p.y() * sphi) / d, b);
    }
    std::sort(b.t.begin(), b.t.begin() + b.n);
    const int n = static_cast<int>(std::unique(b.t.begin(), b.t.begin() + b.n) - b.t.begin());

    FamilyResult result;
    double best = std::numeric_limits<double>::infinity();
    const ChainLengths chain{k_.l1, k_.l2, k_.l3, k_.l4};
    // A candidate is put into the box and kept if it is nearer neutral and reaches p: a cosine or joint
    // within range_tolerance past its end can leave O5 up to about l4 √(2e-12) away.
    const auto offer = [&](const JointAngles& q) {
        const JointAngles c{std::clamp(q.theta_r, k_.lo[0], k_.hi[0]), std::clamp(q.phi, k_.lo[1], k_.hi[1]),
                            std::clamp(q.psi, k_.lo[2], k_.hi[2]), std::clamp(q.theta_f, k_.lo[3], k_.hi[3])};
        const double v = norm2(c);
        if (v < best && (front_center(chain, c) - p).norm() <= tolerance) {
            best = v;
            result.q = c;
            result.status = FamilyResult::Status::found;
        }
    };
    // Lower bounds of |q|² (θr² + θf², with |θf| = acos C the same on every branch): for a breakpoint, and for
    // a piece, where θr and C are monotone (x turns only at x = ±ρ, breakpoints too). Items are visited in
    // the order of their bounds, and the search stops at the first bound no better than the best found.
    std::array<double, 32> theta_f{};
    for (int i = 0; i < n; ++i) theta_f[static_cast<std::size_t>(i)] = f.theta_f_size(b.t[static_cast<std::size_t>(i)]);
    struct Item {
        double bound;
        int index;  // a breakpoint i ≥ 0, or the piece between breakpoints −i − 1 and −i
    };
    std::array<Item, 64> items{};
    int count = 0;
    for (int i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        items[static_cast<std::size_t>(count++)] = {b.t[u] * b.t[u] + theta_f[u] * theta_f[u], i};
        if (i + 1 < n) {
            const double ta = b.t[u], tb = b.t[u + 1], f_min = std::min(theta_f[u], theta_f[u + 1]);
            const double t_min = ta <= 0.0 && tb >= 0.0 ? 0.0 : std::min(ta * ta, tb * tb);
            items[static_cast<std::size_t>(count++)] = {t_min + f_min * f_min, -i - 1};
        }
    }
    std::sort(items.begin(), items.begin() + count, [](const Item& x, const Item& y) {
        return x.bound < y.bound || (x.bound == y.bound && x.index < y.index);
    });
    JointAngles q;
    for (int item = 0; item < count && items[static_cast<std::size_t>(item)].bound < best; ++item) {
        const int index = items[static_cast<std::size_t>(item)].index;
        if (index >= 0) {
            // Branch 4 (ψ = 0 exactly) only at the breakpoints: elsewhere it is valid only where ψ = 0 is one
            // of branches 0–3 anyway, and there it resolves θf near 0, where they cannot.
            for (int branch = 0; branch < 5; ++branch) {
                if (f.onto_range_end(b.t[static_cast<std::size_t>(index)], branch, q)) offer(q);
            }
            continue;
        }
        const auto i = static_cast<std::size_t>(-index - 1);
        const double ta = b.t[i], tb = b.t[i + 1];
        for (int branch = 0; branch < 4; ++branch) {
            // Between breakpoints no cosine reaches ±1 and no joint a range end: the piece is valid
            // throughout or nowhere, as its midpoint.
            JointAngles qa, qm, qb;
            if (!f.joints(0.5 * (ta + tb), branch, qm)) continue;
            // The piece's ends are limits of valid points, valid themselves unless a root rounded past the
            // tolerance: then the valid point nearest them on a few steps inwards.
            const auto inner = [&](double t, double towards, JointAngles& q_end) {
                for (const double step : {0.0, 1e-12, 1e-9, 1e-6, 1e-3}) {
                    if (f.joints(t + step * (towards - t), branch, q_end)) return true;
                }
                return false;
            };
            if (!inner(ta, tb, qa) || !inner(tb, ta, qb)) continue;
            // |q|² on [ta, tb]: its minimum at an end or where its slope turns from − to + (probed at both
            // ends and the midpoint).
            bool fold_a = false, fold_m = false, fold_b = false;
            const double gm = f.slope(qm, qm, fold_m);
            const double ga = f.slope(qa, qm, fold_a), gb = f.slope(qb, qm, fold_b);
            if (ga < 0.0 && gm > 0.0) {
                offer(minimum(f, branch, qa.theta_r, ga, qm.theta_r, gm, fold_a ? Fold::at_a : Fold::none));
            }
            if (gm < 0.0 && gb > 0.0) {
                offer(minimum(f, branch, qm.theta_r, gm, qb.theta_r, gb, fold_b ? Fold::at_b : Fold::none));
            }
            offer(qa);
            offer(qm);
            offer(qb);
        }
    }
    return result;
}

}  // namespace asmkin::detail
