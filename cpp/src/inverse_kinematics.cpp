#include "asmkin/inverse_kinematics.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "asmkin/detail/check.hpp"
#include "asmkin/detail/orientation_family.hpp"
#include "asmkin/detail/parallel.hpp"
#include "asmkin/detail/position_family.hpp"
#include "asmkin/transforms.hpp"  // Axis, rot

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double inf = std::numeric_limits<double>::infinity();
// An angle this close past a range end counts as at the end (the decompositions round).
constexpr double range_tolerance = 1e-12;  // [rad]
// The θr grid of the 1-D search: this many intervals over the rear pitch range (plus θr = 0).
constexpr int grid_intervals = 256;
// Start points of the nearest-solution search: this many θr values over the rear pitch range.
constexpr int start_count = 9;
// Intervals of the finer grid between the neighbours of a local minimum of the violation.
constexpr int fine_intervals = 32;
// The branches of decompose_position().
constexpr int position_branches = 5;
constexpr double inv_golden = 0.61803398874989484820;  // 1/φ, φ the golden ratio

using Vec4 = Eigen::Matrix<double, 4, 1>;

JointAngles as_joints(const Vec4& v) { return {v(0), v(1), v(2), v(3)}; }
Vec4 as_vec(const JointAngles& q) { return {q.theta_r, q.phi, q.psi, q.theta_f}; }

// The joint box, in the order (θr, φ, ψ, θf).
struct Box {
    Vec4 lo;
    Vec4 hi;
};

Box joint_box(const Mechanism& m) {
    const JointRanges& r = m.joint_ranges();
    Box b;
    b.lo << r.rear_pitch.lo, r.steer.lo, m.roll_limits().lo, r.front_pitch.lo;
    b.hi << r.rear_pitch.hi, r.steer.hi, m.roll_limits().hi, r.front_pitch.hi;
    return b;
}

// The angle in (−π, π].
double wrap(double a) {
    a = std::remainder(a, 2.0 * pi);
    return a <= -pi ? a + 2.0 * pi : a;
}

// How far q lies outside the box: the largest excess of a joint over its range [rad], 0 inside.
double box_excess(const JointAngles& q, const Box& b) {
    const Vec4 v = as_vec(q);
    return std::max(0.0, std::max((b.lo - v).maxCoeff(), (v - b.hi).maxCoeff()));
}

Vec4 clamped(const Vec4& v, const Box& b) { return v.cwiseMax(b.lo).cwiseMin(b.hi); }

// ¹R₅ = Ry(θr) Rz(φ) Rx(ψ) Ry(θf), the rotation part of eqs. (2)–(6), as products of the 3×3 blocks of
// Rot(y, ·), Rot(z, ·), Rot(x, ·) (transforms.hpp): the residual of every solution, so no 4×4 frames.
Eigen::Matrix3d relative_rotation(const JointAngles& q) {
    const auto Ry = [](double a) {
        const double c = std::cos(a), s = std::sin(a);
        return (Eigen::Matrix3d() << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c).finished();
    };
    const double cz = std::cos(q.phi), sz = std::sin(q.phi), cx = std::cos(q.psi), sx = std::sin(q.psi);
    const Eigen::Matrix3d Rz = (Eigen::Matrix3d() << cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0).finished();
    const Eigen::Matrix3d Rx = (Eigen::Matrix3d() << 1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx).finished();
    return Ry(q.theta_r) * Rz * Rx * Ry(q.theta_f);
}

// The angle of the rotation AᵀB [rad], from atan2(2 sin θ, 2 cos θ): accurate near 0 and π alike.
double rotation_angle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
    const Eigen::Matrix3d D = A.transpose() * B;
    const Eigen::Vector3d v(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    return std::atan2(v.norm(), D.trace() - 1.0);
}

// Numbers in the messages, to 6 significant digits: residuals and angles the reader compares by eye.
std::string text(double value) { return detail::format(value, 6); }

std::string joints_text(const JointAngles& q) {
    return "theta_r = " + text(q.theta_r) + ", phi = " + text(q.phi) + ", psi = " + text(q.psi) +
           ", theta_f = " + text(q.theta_f) + " rad";
}

std::string ranges_text(const Box& b) {
    return "ranges theta_r " + detail::interval(b.lo(0), b.hi(0)) + ", phi " + detail::interval(b.lo(1), b.hi(1)) +
           ", psi " + detail::interval(b.lo(2), b.hi(2)) + ", theta_f " + detail::interval(b.lo(3), b.hi(3)) + " rad";
}

// R checked (finite, orthonormal to 1e-6, det > 0) and projected onto SO(3) (the polar factor U Vᵀ).
Eigen::Matrix3d checked_rotation(const Eigen::Matrix3d& R, const std::string& name) {
    for (int i = 0; i < 3 && !R.allFinite(); ++i) {
        for (int j = 0; j < 3; ++j) {
            detail::require_finite(R(i, j), name + "[" + std::to_string(i) + ", " + std::to_string(j) + "]");
        }
    }
    constexpr double orthonormal_tolerance = 1e-6;
    const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (!(error <= orthonormal_tolerance)) {
        throw std::invalid_argument(name + ": not a rotation matrix: max |R^T R - I| = " + text(error) +
                                    ", allowed <= 1e-06");
    }
    const double det = R.determinant();
    if (!(det > 0.0)) {
        throw std::invalid_argument(name + ": det = " + text(det) + ": a reflection, not a rotation (need det = +1)");
    }
    // The polar factor by Newton–Schulz, X ← X (3I − XᵀX) / 2 = X − X E / 2 with E = XᵀX − I: it converges
    // to U Vᵀ of the SVD for |E| < 1, quadratically (1e-6, 1e-12, 1e-24), at a tenth of the SVD's cost.
    Eigen::Matrix3d X = R;
    for (int iteration = 0; iteration < 8; ++iteration) {
        const Eigen::Matrix3d E = X.transpose() * X - Eigen::Matrix3d::Identity();
        if (E.cwiseAbs().maxCoeff() <= 4 * std::numeric_limits<double>::epsilon()) break;
        X -= 0.5 * X * E;
    }
    return X;
}

// Yaw, pitch and roll of R in the convention of orientation_from_ypr (for messages).
std::string ypr_text(const Eigen::Matrix3d& R) {
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const double pitch = std::atan2(-R(2, 0), std::hypot(R(2, 1), R(2, 2)));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    return "yaw " + text(yaw) + ", pitch " + text(pitch) + ", roll " + text(roll) + " rad";
}

// ---------------------------------------------------------------------------------------------
// Closed-form solutions for a given θr.

// Orientation: M = Ry(−θr) R = Rz(φ) Rx(ψ) Ry(θf), whose elements are
//     M = [ cφcθ − sφsψsθ   −sφcψ   cφsθ + sφsψcθ ]
//         [ sφcθ + cφsψsθ    cφcψ   sφsθ − cφsψcθ ]
//         [ −cψsθ              sψ     cψcθ          ]      (θ = θf).
// Branch 0 takes cos ψ ≥ 0, branch 1 cos ψ < 0. At cos ψ = 0 only φ ± θf is determined (gimbal lock,
// possible only if the roll limits reach ±π/2): φ is taken as close to that sum as the steer range allows.
bool decompose_orientation(const Eigen::Matrix3d& R, double theta_r, int branch, const Box& box, JointAngles& q) {
    const Eigen::Matrix3d M = rot(Axis::y, -theta_r).topLeftCorner<3, 3>() * R;
    const double c = std::hypot(M(2, 0), M(2, 2));  // |cos ψ|
    double phi, psi, theta_f;
    if (c > 1e-9) {
        const double s = branch == 0 ? 1.0 : -1.0;
        psi = std::atan2(M(2, 1), s * c);
        phi = std::atan2(-s * M(0, 1), s * M(1, 1));
        theta_f = std::atan2(-s * M(2, 0), s * M(2, 2));
    } else {
        if (branch != 0) return false;
        // sψ = ±1: Rx(±π/2) Ry(θ) = Rz(±θ) Rx(±π/2), so M = Rz(φ ± θf) Rx(±π/2).
        const double sign = M(2, 1) > 0.0 ? 1.0 : -1.0;
        psi = sign * pi / 2;
        const double sum = std::atan2(M(1, 0), M(0, 0));
        phi = std::clamp(sum, box.lo(1), box.hi(1));
        theta_f = sign * (sum - phi);
    }
    q = {theta_r, wrap(phi), psi, wrap(theta_f)};
    return true;
}

// Position: with p' = Ry(−θr)(p − (l1, 0, 0)) − (l2, 0, 0), eqs. (2)–(5) give
//     p' = Rz(φ) [(l3, 0, 0) + Rx(ψ) Ry(θf) (l4, 0, 0)] = Rz(φ) (l3 + l4 cθf, l4 sψ sθf, −l4 cψ sθf),
// so |p'|² = l3² + l4² + 2 l3 l4 cos θf (θf up to sign), then cos ψ = −p'_z / (l4 sin θf) (ψ up to sign),
// and φ turns (l3 + l4 cθf, l4 sψ sθf) onto (p'_x, p'_y). Branches 0–3: bit 0 the sign of θf, bit 1 that
// of ψ. A cosine beyond ±1 (no solution at this θr) is clamped; the return value is the largest such
// excess (0 if none), or +∞ where the branch does not exist (bit 1 at sin θf = 0, with one roll only).
// Near θf = 0 these branches resolve θf only to ~√ε and ψ not at all (the roll moves O5 on a circle of
// radius l4 |sin θf|), so branch 4 takes ψ = 0 directly: then Rz(−φ) p' = (l3 + l4 cθf, 0, −l4 sθf), so
// φ = atan2(p'_y, p'_x), θf = atan2(−p'_z, |p'_xy| − l3), and the return value is how far O5 misses,
// | |(|p'_xy| − l3, p'_z)| − l4 | [m], 0 on the ψ = 0 solutions.
double decompose_position(const ChainLengths& c, const Eigen::Vector3d& p, double theta_r, int branch, JointAngles& q) {
    const Eigen::Vector3d pp = rot(Axis::y, -theta_r).topLeftCorner<3, 3>() * (p - Eigen::Vector3d(c.l1, 0.0, 0.0)) -
                               Eigen::Vector3d(c.l2, 0.0, 0.0);
    if (branch == 4) {
        const double rxy = std::hypot(pp.x(), pp.y());
        q = {theta_r, std::atan2(pp.y(), pp.x()), 0.0, std::atan2(-pp.z(), rxy - c.l3)};
        return std::abs(std::hypot(rxy - c.l3, pp.z()) - c.l4);
    }
    const double cf = (pp.squaredNorm() - c.l3 * c.l3 - c.l4 * c.l4) / (2.0 * c.l3 * c.l4);
    double excess = std::max(0.0, std::abs(cf) - 1.0);
    const double theta_f = ((branch & 1) ? -1.0 : 1.0) * std::acos(std::clamp(cf, -1.0, 1.0));
    const double sf = std::sin(theta_f);
    double psi = 0.0;
    if (std::abs(c.l4 * sf) > 1e-12) {
        const double cp = -pp.z() / (c.l4 * sf);
        excess = std::max(excess, std::abs(cp) - 1.0);
        psi = ((branch & 2) ? -1.0 : 1.0) * std::acos(std::clamp(cp, -1.0, 1.0));
    } else if (branch & 2) {
        return inf;
    }
    const double a = c.l3 + c.l4 * std::cos(theta_f), b = c.l4 * std::sin(psi) * sf;
    const double phi = std::atan2(pp.y(), pp.x()) - std::atan2(b, a);
    q = {theta_r, wrap(phi), psi, theta_f};
    return excess;
}

// ---------------------------------------------------------------------------------------------
// The 1-D search over θr.

// The solution at θr on `branch`, filled into q, and how far it is from a valid one: 0 if it lies within
// the ranges (to range_tolerance, and is then put exactly into them) and reaches the target; otherwise a
// positive violation (the largest excess over a range [rad], or of a cosine beyond ±1), +∞ where the
// branch does not exist.
using Candidate = std::function<double(double theta_r, int branch, JointAngles& q)>;
// What the policy maximises.
using Objective = std::function<double(const JointAngles& q)>;

struct Best {
    bool found = false;
    JointAngles q{};
    double value = -inf;

    void offer(const JointAngles& candidate, double v) {
        if (!found || v > value) {
            found = true;
            q = candidate;
            value = v;
        }
    }
};

// Golden-section maximisation of f over [a, b]. When the probes tie (both −∞, say) the bracket shrinks
// towards `anchor`. Returns the best point probed and its value (−∞ if none was better).
std::pair<double, double> golden_max(const std::function<double(double)>& f, double a, double b, double anchor) {
    double best_x = anchor, best_f = -inf;
    for (int iteration = 0; iteration < 200 && b - a > 1e-15 * std::max(1.0, std::abs(a) + std::abs(b)); ++iteration) {
        const double c = b - inv_golden * (b - a), d = a + inv_golden * (b - a);
        const double fc = f(c), fd = f(d);
        if (fc > best_f) best_x = c, best_f = fc;
        if (fd > best_f) best_x = d, best_f = fd;
        const bool tie = !(fc > fd) && !(fd > fc);  // NaN included
        if (fc > fd || (tie && anchor <= c)) {
            b = d;
        } else if (fd > fc || (tie && anchor >= d)) {
            a = c;
        } else {
            a = c;
            b = d;
        }
    }
    return {best_x, best_f};
}

// The indices of the strict local minima of v among its positive finite values (the first of a run of
// equal values).
std::vector<int> local_minima(const std::vector<double>& v) {
    std::vector<int> out;
    const int n = static_cast<int>(v.size());
    for (int k = 0; k < n; ++k) {
        if (!(v[k] > 0.0 && v[k] < inf)) continue;
        if ((k > 0 && !(v[k] < v[k - 1])) || (k + 1 < n && !(v[k] <= v[k + 1]))) continue;
        out.push_back(k);
    }
    return out;
}

// The best valid solution over θr ∈ [lo, hi] and the branches. On each branch:
//  1. the candidates on a grid of `intervals` intervals (plus θr = 0 when inside);
//  2. golden-section refinement of the objective between the neighbours of the best valid grid point;
//  3. since a valid θr interval can be narrower than the grid (a target reached only with a joint at a
//     range end, say): around each local minimum of the violation on the grid, a finer grid of
//     fine_intervals intervals between its neighbours; its valid points, and golden-section
//     minimisation of the violation around each of its local minima, each refined as in 2.
Best search(const Candidate& candidate, int branches, const Objective& objective, double lo, double hi, int intervals) {
    std::vector<double> grid;
    for (int k = 0; k <= intervals; ++k) grid.push_back(lo + (hi - lo) * k / intervals);
    if (lo < 0.0 && hi > 0.0 && std::find(grid.begin(), grid.end(), 0.0) == grid.end()) {
        grid.insert(std::upper_bound(grid.begin(), grid.end(), 0.0), 0.0);
    }
    const int n = static_cast<int>(grid.size());
    Best best;
    for (int branch = 0; branch < branches; ++branch) {
        Best on_branch;
        // The objective at θr, −∞ where no valid solution; every valid one is offered.
        const auto value = [&](double theta_r) {
            JointAngles q;
            if (candidate(theta_r, branch, q) != 0.0) return -inf;
            const double v = objective(q);
            on_branch.offer(q, v);
            return v;
        };
        const auto refine_around = [&](int k, double anchor) {
            golden_max(value, grid[std::max(k - 1, 0)], grid[std::min(k + 1, n - 1)], anchor);
        };
        std::vector<double> violation(n);
        int k_best = -1;
        double v_best = -inf;
        for (int k = 0; k < n; ++k) {
            JointAngles q;
            violation[k] = candidate(grid[k], branch, q);
            if (violation[k] != 0.0) continue;
            const double v = objective(q);
            on_branch.offer(q, v);
            if (k_best < 0 || v > v_best) k_best = k, v_best = v;
        }
        if (k_best >= 0) refine_around(k_best, grid[k_best]);
        const auto feasibility = [&](double theta_r) {
            JointAngles q;
            return -candidate(theta_r, branch, q);
        };
        for (int k : local_minima(violation)) {
            // Two valid points can lie between neighbouring grid points (the two pitch solutions of a target
            // reached only near θf = 0, say): the violation's local minima on a finer grid there.
            const double a = grid[std::max(k - 1, 0)], b = grid[std::min(k + 1, n - 1)];
            std::vector<double> fine(fine_intervals + 1), fine_violation(fine_intervals + 1);
            for (int j = 0; j <= fine_intervals; ++j) {
                fine[j] = a + (b - a) * j / fine_intervals;
                fine_violation[j] = -feasibility(fine[j]);
            }
            int j_best = -1;
            double v_fine = -inf;
            for (int j = 0; j <= fine_intervals; ++j) {
                if (fine_violation[j] != 0.0) continue;
                const double v = value(fine[j]);
                if (j_best < 0 || v > v_fine) j_best = j, v_fine = v;
            }
            if (j_best >= 0) {
                golden_max(value, fine[std::max(j_best - 1, 0)], fine[std::min(j_best + 1, fine_intervals)],
                           fine[j_best]);
            }
            for (int j : local_minima(fine_violation)) {
                const double fa = fine[std::max(j - 1, 0)], fb = fine[std::min(j + 1, fine_intervals)];
                const auto [theta_r, f] = golden_max(feasibility, fa, fb, fine[j]);
                if (f == 0.0) {
                    value(theta_r);
                    golden_max(value, fa, fb, theta_r);
                }
            }
        }
        if (on_branch.found) best.offer(on_branch.q, on_branch.value);
    }
    return best;
}

// ---------------------------------------------------------------------------------------------
// Bounded least squares for the nearest reachable solution.

// The residual r(q) and its Jacobian dr/dq.
using Residual = std::function<void(const Vec4& q, Eigen::VectorXd& r, Eigen::MatrixXd& J)>;

// Projected Levenberg–Marquardt: minimises |r(q)|² over the box, the joints with fixed[i] held at their
// start value. A joint at a bound whose gradient points out of the box is held for that iteration (the
// active set). The damping is λ·max diag(JᵀJ)·I, the same for every joint, so that a joint that hardly
// moves the residual (the roll at θf ≈ 0, say) takes a small step, not a large one: the steps tend to
// the minimum-norm Gauss–Newton step as λ → 0. Returns the final q.
Vec4 bounded_least_squares(const Residual& f, Vec4 q, const Box& box, const std::array<bool, 4>& fixed) {
    for (int i = 0; i < 4; ++i) {
        if (!fixed[i]) q(i) = std::clamp(q(i), box.lo(i), box.hi(i));
    }
    Eigen::VectorXd r, r_new;
    Eigen::MatrixXd J, J_new;
    f(q, r, J);
    double cost = r.squaredNorm();
    double lambda = 1e-3;
    for (int iteration = 0; iteration < 300 && cost > 1e-32; ++iteration) {
        const Vec4 g = J.transpose() * r;
        std::vector<int> free;
        for (int i = 0; i < 4; ++i) {
            if (fixed[i]) continue;
            if (q(i) <= box.lo(i) && g(i) > 0.0) continue;
            if (q(i) >= box.hi(i) && g(i) < 0.0) continue;
            free.push_back(i);
        }
        if (free.empty()) break;
        const int n = static_cast<int>(free.size());
        Eigen::MatrixXd Jf(J.rows(), n);
        Eigen::VectorXd gf(n);
        for (int k = 0; k < n; ++k) {
            Jf.col(k) = J.col(free[k]);
            gf(k) = g(free[k]);
        }
        const Eigen::MatrixXd A = Jf.transpose() * Jf;
        const double scale = std::max(A.diagonal().maxCoeff(), 1e-300);
        bool accepted = false;
        Vec4 q_new = q;
        double cost_new = cost;
        while (lambda < 1e12) {
            Eigen::MatrixXd A_damped = A;
            A_damped.diagonal().array() += lambda * scale;
            const Eigen::VectorXd step = A_damped.ldlt().solve(-gf);
            q_new = q;
            for (int k = 0; k < n; ++k) {
                const int i = free[k];
                q_new(i) = std::clamp(q(i) + step(k), box.lo(i), box.hi(i));
            }
            f(q_new, r_new, J_new);
            cost_new = r_new.squaredNorm();
            if (cost_new < cost) {
                accepted = true;
                lambda = std::max(lambda / 3.0, 1e-12);
                break;
            }
            lambda *= 4.0;
        }
        if (!accepted) break;
        const double change = (q_new - q).cwiseAbs().maxCoeff();
        const double decrease = cost - cost_new;
        q = q_new;
        r = r_new;
        J = J_new;
        cost = cost_new;
        if (change < 1e-15 || decrease <= 1e-15 * cost) break;
    }
    return q;
}

// The nearest solution among runs from `starts`: the smallest cost, ties (within 1e-12 relative, or both
// below 1e-24) going to the smaller |q|.
Vec4 nearest_of(const Residual& f, const std::vector<Vec4>& starts, const Box& box, const std::array<bool, 4>& fixed) {
    Vec4 best = starts.front();
    double best_cost = inf;
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    for (const Vec4& start : starts) {
        const Vec4 q = bounded_least_squares(f, start, box, fixed);
        f(q, r, J);
        const double cost = r.squaredNorm();
        const bool first = best_cost == inf;
        const bool tie =
            !first && (std::abs(cost - best_cost) <= 1e-12 * best_cost || (cost < 1e-24 && best_cost < 1e-24));
        if (first || (!tie && cost < best_cost) || (tie && q.squaredNorm() < best.squaredNorm())) {
            best = q;
            best_cost = cost;
        }
    }
    return best;
}

// A solution the search accepted (its residual within the tolerance) polished by least squares from
// there, which moves the joints by about the residual; kept only if that reduces the residual.
JointAngles polished(const Residual& f, const JointAngles& q, const Box& box, const std::array<bool, 4>& fixed,
                     const std::function<double(const JointAngles&)>& residual_of) {
    const JointAngles p = as_joints(bounded_least_squares(f, as_vec(q), box, fixed));
    return residual_of(p) < residual_of(q) ? p : q;
}

// The joints' rotation axes (unit, rear frame) and points on them, from ⁰T₁ … ⁰T₅ at the zero pose:
// θr about y₂ through O2 (eq. (2)), φ about z₃ through O3 (eq. (3)), ψ about x₄ through O4 (eq. (4)),
// θf about y₅ = y₄ through O4 (eq. (5): the rotation precedes the translation).
struct JointAxes {
    std::array<Eigen::Vector3d, 4> axis;
    std::array<Eigen::Vector3d, 4> origin;
};

JointAxes joint_axes(const std::array<Eigen::Matrix4d, 5>& T) {
    JointAxes a;
    a.axis = {T[1].block<3, 1>(0, 1), T[2].block<3, 1>(0, 2), T[3].block<3, 1>(0, 0), T[4].block<3, 1>(0, 1)};
    a.origin = {T[1].block<3, 1>(0, 3), T[2].block<3, 1>(0, 3), T[3].block<3, 1>(0, 3), T[3].block<3, 1>(0, 3)};
    return a;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

IKSolution make_solution(const Mechanism& m, const JointAngles& q, double residual, bool reachable) {
    IKSolution s;
    s.joints = q;
    s.lengths = m.cylinder_lengths(q.theta_r, q.phi, q.theta_f, Limits::ignore);
    const double lo = m.cylinder().min_length(), hi = m.cylinder().max_length();
    auto margin = [&](double l) { return std::max(0.0, std::min(l - lo, hi - l)); };
    s.stroke_margin = {margin(s.lengths.steer_right), margin(s.lengths.steer_left), margin(s.lengths.rear_pitch),
                       margin(s.lengths.front_pitch)};
    s.residual = residual;
    s.reachable = reachable;
    return s;
}

void check_tolerance(double tolerance, const char* owner) {
    if (!(std::isfinite(tolerance) && tolerance > 0.0 && tolerance <= 0.1)) {
        throw std::invalid_argument(std::string(owner) + ".tolerance = " + detail::format(tolerance) +
                                    ": must lie in (0, 0.1]");
    }
}

void check_unreachable(Unreachable mode, const char* owner) {
    if (mode != Unreachable::raise && mode != Unreachable::nearest) {
        throw std::invalid_argument(std::string(owner) + ".on_unreachable: unknown value " +
                                    std::to_string(static_cast<int>(mode)));
    }
}

}  // namespace

UnreachableError::UnreachableError(const std::string& what, const IKSolution& nearest)
    : std::domain_error(what), nearest_(nearest) {}

void OrientationIKOptions::validate() const {
    const int p = static_cast<int>(policy);
    if (p < static_cast<int>(PitchPolicy::max_margin) || p > static_cast<int>(PitchPolicy::fixed_rear)) {
        throw std::invalid_argument("OrientationIKOptions.policy: unknown value " + std::to_string(p));
    }
    detail::require_finite(theta_r, "OrientationIKOptions.theta_r");
    check_unreachable(on_unreachable, "OrientationIKOptions");
    check_tolerance(tolerance, "OrientationIKOptions");
}

void PositionIKOptions::validate() const {
    check_unreachable(on_unreachable, "PositionIKOptions");
    check_tolerance(tolerance, "PositionIKOptions");
}

std::string to_string(PitchPolicy policy) {
    switch (policy) {
        case PitchPolicy::max_margin: return "max_margin";
        case PitchPolicy::rear_only: return "rear_only";
        case PitchPolicy::front_only: return "front_only";
        case PitchPolicy::equal_split: return "equal_split";
        case PitchPolicy::fixed_rear: return "fixed_rear";
    }
    return "PitchPolicy(" + std::to_string(static_cast<int>(policy)) + ")";
}

std::string to_string(Unreachable mode) {
    switch (mode) {
        case Unreachable::raise: return "raise";
        case Unreachable::nearest: return "nearest";
    }
    return "Unreachable(" + std::to_string(static_cast<int>(mode)) + ")";
}

Eigen::Matrix3d orientation_from_ypr(double yaw, double pitch, double roll) {
    detail::require_finite(yaw, "yaw");
    detail::require_finite(pitch, "pitch");
    detail::require_finite(roll, "roll");
    // The rotation part of eq. (1): Rot(z, φ1) Rot(y, θ1) Rot(x, ψ1).
    return rot(Axis::z, yaw).topLeftCorner<3, 3>() * rot(Axis::y, pitch).topLeftCorner<3, 3>() *
           rot(Axis::x, roll).topLeftCorner<3, 3>();
}

namespace {

// orientation_ik with the family's constants given (a batch builds them once).
IKSolution solve_orientation(const Mechanism& m, const detail::OrientationFamily& family,
                             const Eigen::Matrix3d& R_given, const OrientationIKOptions& o, const std::string& name) {
    o.validate();
    const Eigen::Matrix3d R = checked_rotation(R_given, name);
    auto residual_of = [&](const JointAngles& q) { return rotation_angle(relative_rotation(q), R); };
    const bool searched = o.policy == PitchPolicy::max_margin || o.policy == PitchPolicy::equal_split;
    // The searched policies: the closed-form search of the family (orientation_family.hpp). The grid search
    // below only where a gimbal lock can lie in the range, the least squares where nothing is valid.
    detail::FamilyResult found;
    if (searched) {
        found = family.search(R, o.policy == PitchPolicy::equal_split ? detail::FamilyObjective::equal_split
                                                                      : detail::FamilyObjective::pitch_margin);
        if (found.status == detail::FamilyResult::Status::found) {
            const double residual = residual_of(found.q);
            if (residual <= o.tolerance) return make_solution(m, found.q, residual, true);
        }
    }
    const Box box = joint_box(m);
    const ChainLengths& chain = m.chain();
    if (o.policy == PitchPolicy::fixed_rear) {
        detail::require_angle_in(o.theta_r, box.lo(0), box.hi(0), "theta_r", "rear pitch range");
    }

    const Candidate candidate = [&](double theta_r, int branch, JointAngles& q) {
        if (!decompose_orientation(R, theta_r, branch, box, q)) return inf;
        double violation = box_excess(q, box);
        if (o.policy == PitchPolicy::rear_only) {
            violation = std::max(violation, std::abs(q.theta_f));
            if (std::abs(q.theta_f) <= o.tolerance) q.theta_f = 0.0;
        }
        if (violation > range_tolerance) return violation;
        q = as_joints(clamped(as_vec(q), box));
        const double residual = residual_of(q);
        return residual <= o.tolerance ? 0.0 : residual;
    };
    // max_margin: the smaller stroke margin of the two pitch cylinders [m]; equal_split: −|θr − θf|.
    const CylinderLinkage& rear = m.linkage(Cylinder::rear_pitch);
    const CylinderLinkage& front = m.linkage(Cylinder::front_pitch);
    const double l_min = m.cylinder().min_length(), l_max = m.cylinder().max_length();
    const Objective pitch_margin = [&](const JointAngles& q) {
        const double lr = rear.length(q.theta_r), lf = front.length(q.theta_f);
        return std::min({lr - l_min, l_max - lr, lf - l_min, l_max - lf});
    };
    const Objective equal = [](const JointAngles& q) { return -std::abs(q.theta_r - q.theta_f); };
    const Objective& objective = o.policy == PitchPolicy::equal_split ? equal : pitch_margin;

    // The θr values a fixed policy allows; rear_only solves (Ry(−θr) R)_{2,0} = 0 for θf = 0, i.e.
    // sin θr R₀₀ + cos θr R₂₀ = 0 (two solutions, π apart).
    std::vector<double> fixed_theta_r;
    if (o.policy == PitchPolicy::rear_only) {
        const double t = std::atan2(-R(2, 0), R(0, 0));
        fixed_theta_r = {t, wrap(t + pi)};
    } else if (o.policy == PitchPolicy::front_only) {
        fixed_theta_r = {0.0};
    } else if (o.policy == PitchPolicy::fixed_rear) {
        fixed_theta_r = {o.theta_r};
    }

    // Least squares on |¹R₅(q) − R|_F (a monotone function of the rotation angle between them), with
    // d¹R₅/dq_i = [a_i]× ¹R₅, the policy's fixed joint held: to polish solutions and for the nearest one.
    std::array<bool, 4> fixed{false, false, false, false};
    double held_theta_r = 0.0;
    if (o.policy == PitchPolicy::rear_only) fixed[3] = true;
    if (o.policy == PitchPolicy::front_only || o.policy == PitchPolicy::fixed_rear) {
        fixed[0] = true;
        held_theta_r = o.policy == PitchPolicy::fixed_rear ? o.theta_r : 0.0;
    }
    const Residual f = [&](const Vec4& v, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        const std::array<Eigen::Matrix4d, 5> T = frames(chain, as_joints(v));
        const Eigen::Matrix3d Rq = T[4].topLeftCorner<3, 3>();
        const Eigen::Matrix3d D = Rq - R;
        r = Eigen::Map<const Eigen::VectorXd>(D.data(), 9);
        const JointAxes axes = joint_axes(T);
        J.resize(9, 4);
        for (int i = 0; i < 4; ++i) {
            const Eigen::Matrix3d dR = skew(axes.axis[i]) * Rq;  // d¹R₅/dq_i
            J.col(i) = Eigen::Map<const Eigen::VectorXd>(dR.data(), 9);
        }
    };
    const auto solution = [&](const JointAngles& q) {
        const JointAngles p = polished(f, q, box, fixed, residual_of);
        return make_solution(m, p, residual_of(p), true);
    };

    Best best;
    if (searched) {
        if (found.status == detail::FamilyResult::Status::degenerate) {
            best = search(candidate, 2, objective, box.lo(0), box.hi(0), grid_intervals);
        }
    } else {
        for (double t : fixed_theta_r) {
            for (int branch = 0; branch < 2; ++branch) {
                JointAngles q;
                if (candidate(t, branch, q) == 0.0) best.offer(q, objective(q));
            }
        }
    }
    if (best.found) return solution(best.q);

    // Not found on the grid: the nearest reachable orientation, by the least squares above.
    std::vector<Vec4> starts;
    auto add_start = [&](double theta_r) {
        JointAngles q;
        if (!decompose_orientation(R, theta_r, 0, box, q)) q = {theta_r, 0.0, 0.0, 0.0};
        Vec4 v = clamped(as_vec(q), box);
        if (fixed[0]) v(0) = held_theta_r;
        if (fixed[3]) v(3) = 0.0;
        starts.push_back(v);
    };
    starts.emplace_back(fixed[0] ? held_theta_r : 0.0, 0.0, 0.0, 0.0);
    for (int k = 0; k < start_count; ++k) add_start(box.lo(0) + (box.hi(0) - box.lo(0)) * k / (start_count - 1));
    const JointAngles q_near = as_joints(nearest_of(f, starts, box, fixed));
    const double residual = residual_of(q_near);
    if (residual <= o.tolerance) {
        // Reachable on a θr interval narrower than the grid: search again around the solution.
        if (searched) {
            const double h = (box.hi(0) - box.lo(0)) / grid_intervals;
            best = search(candidate, 2, objective, std::max(box.lo(0), q_near.theta_r - h),
                          std::min(box.hi(0), q_near.theta_r + h), 64);
            if (best.found) return solution(best.q);
        }
        return make_solution(m, q_near, residual, true);
    }
    const IKSolution nearest = make_solution(m, q_near, residual, false);
    if (o.on_unreachable == Unreachable::nearest) return nearest;
    throw UnreachableError(name + " (" + ypr_text(R) + "): unreachable within the joint ranges with policy " +
                               to_string(o.policy) + ": the nearest reachable orientation is " + text(residual) +
                               " rad away, at " + joints_text(q_near) + "; " + ranges_text(box),
                           nearest);
}

}  // namespace

IKSolution orientation_ik(const Mechanism& m, const Eigen::Matrix3d& R, const OrientationIKOptions& options,
                          const std::string& name) {
    return solve_orientation(m, detail::OrientationFamily(m), R, options, name);
}

namespace {

// position_ik with the family's constants given (a batch builds them once).
IKSolution solve_position(const Mechanism& m, const detail::PositionFamily& family, const Eigen::Vector3d& target,
                          const PositionIKOptions& o, const std::string& name) {
    o.validate();
    // The names are built only for a bad coordinate.
    for (int i = 0; i < 3 && !(target.cwiseAbs().maxCoeff() <= detail::max_coordinate); ++i) {
        detail::require_coordinate(target[i], name + "[" + std::to_string(i) + "]");
    }
    const Box box = joint_box(m);
    const ChainLengths& chain = m.chain();
    // A target far beyond the reach ρ = l1 + l2 + l3 + l4 of O5 (|O5| ≤ ρ) is searched for at 1e6 ρ along
    // its direction: the nearest O5 then depends on the direction alone, to about 1e-6 ρ, while residuals
    // of 1e20 m and more round to ties between all joints (the search kept its first point) and past
    // 1e154 m their squares overflow. The residual reported is to the target itself.
    const double far = 1e6 * (chain.l1 + chain.l2 + chain.l3 + chain.l4);
    const double distance = target.stableNorm();
    const Eigen::Vector3d aim = distance > far ? Eigen::Vector3d(target * (far / distance)) : target;
    auto residual_of = [&](const JointAngles& q) { return (front_center(chain, q) - aim).norm(); };
    // The closed-form search of the family (position_family.hpp); the grid search below only if it finds
    // nothing within the tolerance, the least squares where nothing is valid.
    if (const detail::FamilyResult found = family.search(aim, o.tolerance);
        found.status == detail::FamilyResult::Status::found) {
        const double residual = residual_of(found.q);
        if (residual <= o.tolerance) return make_solution(m, found.q, residual, true);
    }
    auto reported = [&](const JointAngles& q) { return (front_center(chain, q) - target).stableNorm(); };
    const Candidate candidate = [&](double theta_r, int branch, JointAngles& q) {
        const double violation = std::max(decompose_position(chain, aim, theta_r, branch, q), box_excess(q, box));
        if (violation > range_tolerance) return violation;
        q = as_joints(clamped(as_vec(q), box));
        const double residual = residual_of(q);
        return residual <= o.tolerance ? 0.0 : residual;
    };
    // Least squares on |O5(q) − target| over the box, with dO5/dq_i = a_i × (O5 − o_i): to polish
    // solutions and for the nearest one.
    const std::array<bool, 4> free{false, false, false, false};
    const Residual f = [&](const Vec4& v, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        const std::array<Eigen::Matrix4d, 5> T = frames(chain, as_joints(v));
        const Eigen::Vector3d o5 = T[4].block<3, 1>(0, 3);
        r = o5 - aim;
        const JointAxes axes = joint_axes(T);
        J.resize(3, 4);
        for (int i = 0; i < 4; ++i) J.col(i) = axes.axis[i].cross(o5 - axes.origin[i]);
    };
    const auto solution = [&](const JointAngles& q) {
        const JointAngles p = polished(f, q, box, free, residual_of);
        return make_solution(m, p, residual_of(p), true);
    };
    // Redundancy: the solution nearest the neutral position.
    const Objective neutral = [](const JointAngles& q) { return -as_vec(q).squaredNorm(); };
    Best best = search(candidate, position_branches, neutral, box.lo(0), box.hi(0), grid_intervals);
    if (best.found) return solution(best.q);

    // Not found on the grid: the least-squares point, by the least squares above.
    std::vector<Vec4> starts{Vec4::Zero()};
    for (int k = 0; k < start_count; ++k) {
        const double theta_r = box.lo(0) + (box.hi(0) - box.lo(0)) * k / (start_count - 1);
        for (int branch = 0; branch < position_branches; ++branch) {
            JointAngles q;
            if (decompose_position(chain, aim, theta_r, branch, q) < inf) {
                starts.push_back(clamped(as_vec(q), box));
            }
        }
    }
    const JointAngles q_near = as_joints(nearest_of(f, starts, box, free));
    const double residual = residual_of(q_near);
    if (residual <= o.tolerance) {
        const double h = (box.hi(0) - box.lo(0)) / grid_intervals;
        best = search(candidate, position_branches, neutral, std::max(box.lo(0), q_near.theta_r - h),
                      std::min(box.hi(0), q_near.theta_r + h), 64);
        if (best.found) return solution(best.q);
        return make_solution(m, q_near, residual, true);
    }
    const IKSolution nearest = make_solution(m, q_near, reported(q_near), false);
    if (o.on_unreachable == Unreachable::nearest) return nearest;
    const Eigen::Vector3d o5 = front_center(chain, q_near);
    throw UnreachableError(name + " = (" + text(target.x()) + ", " + text(target.y()) + ", " + text(target.z()) +
                               ") m: outside the reach of O5 within the joint ranges: the nearest reachable O5 is " +
                               text(nearest.residual) + " m away, at (" + text(o5.x()) + ", " + text(o5.y()) + ", " +
                               text(o5.z()) + ") m with " + joints_text(q_near) + "; " + ranges_text(box),
                           nearest);
}

}  // namespace

IKSolution position_ik(const Mechanism& m, const Eigen::Vector3d& target, const PositionIKOptions& options,
                       const std::string& name) {
    return solve_position(m, detail::PositionFamily(m), target, options, name);
}

namespace {

// solve(i, name) for i < n on the workers; each chunk stops at its first failing element, and the failure
// of lowest index is then solved again on this thread with its element name, to throw its own error.
template <class Solve>
void solve_batch(std::size_t n, unsigned threads, const std::string& name, const Solve& solve) {
    // A solve costs 1 to 10 µs: a thread pays for its start (about 0.1 ms, more on a loaded machine) from a
    // few hundred targets on.
    constexpr std::size_t min_per_worker = 512;
    const std::size_t workers =
        std::min<std::size_t>(detail::resolve_threads(threads), std::max<std::size_t>(1, n / min_per_worker));
    std::atomic<std::size_t> bad{n};
    detail::parallel_for(n, workers, (n + workers - 1) / workers, [&](std::size_t, std::size_t i0, std::size_t i1) {
        for (std::size_t i = i0; i < i1 && i < bad.load(); ++i) {
            try {
                solve(i, name);
            } catch (...) {
                for (std::size_t b = bad.load(); i < b && !bad.compare_exchange_weak(b, i);) {
                }
                return;
            }
        }
    });
    if (const std::size_t first = bad.load(); first < n) solve(first, detail::element_name(name.c_str(), first, n));
}

}  // namespace

void orientation_ik_batch(const Mechanism& m, const double* R, std::size_t n, const OrientationIKOptions& options,
                          IKSolution* out, const double* theta_r, unsigned threads, const std::string& name) {
    options.validate();
    detail::require_array(R, n, "R");
    detail::require_array(out, n, "out");
    const detail::OrientationFamily family(m);
    solve_batch(n, threads, name, [&](std::size_t i, const std::string& element) {
        OrientationIKOptions o = options;
        if (theta_r != nullptr) o.theta_r = theta_r[i];
        out[i] = solve_orientation(m, family, Eigen::Matrix<double, 3, 3, Eigen::RowMajor>::Map(R + 9 * i), o, element);
    });
}

void position_ik_batch(const Mechanism& m, const double* targets, std::size_t n, const PositionIKOptions& options,
                       IKSolution* out, unsigned threads, const std::string& name) {
    options.validate();
    detail::require_array(targets, n, "targets");
    detail::require_array(out, n, "out");
    const detail::PositionFamily family(m);
    solve_batch(n, threads, name, [&](std::size_t i, const std::string& element) {
        out[i] = solve_position(m, family, Eigen::Vector3d::Map(targets + 3 * i), options, element);
    });
}

}  // namespace asmkin
