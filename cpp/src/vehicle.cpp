#include "asmkin/vehicle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "asmkin/chain.hpp"
#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// The planar model's lengths: the steer axis is a ahead of O1 and b behind O5.
struct Planar {
    double a;  // l1 + l2
    double b;  // l3 + l4
};

Planar planar(const Mechanism& m) { return {m.chain().l1 + m.chain().l2, m.chain().l3 + m.chain().l4}; }

void check_steer(const Mechanism& m, double phi, const std::string& name, Limits limits) {
    detail::require_enum(limits, Limits::raise, Limits::ignore, "limits", "raise (0), nan (1) or ignore (2)");
    detail::require_finite(phi, name);
    if (limits == Limits::raise) {
        const JointRange& r = m.joint_ranges().steer;
        detail::require_angle_in(phi, r.lo, r.hi, name, "steer range");
    }
    if (!(std::abs(phi) < pi / 2)) {
        throw std::domain_error(name + " = " + detail::format(phi) +
                                ": the planar vehicle model needs |phi| < pi/2 rad");
    }
}

// e(χ) and n(χ): the unit heading and its left normal.
Eigen::Vector2d heading_vector(double chi) { return {std::cos(chi), std::sin(chi)}; }
Eigen::Vector2d normal_vector(double chi) { return {-std::sin(chi), std::cos(chi)}; }

// The state (x, y, χ) of O1 and its rate, for speed v, steer φ and steer rate φ'.
using State = Eigen::Vector3d;

State rate(const Planar& g, const State& s, double v, double phi, double phi_rate) {
    // No slip of the front unit (docs/vehicle.md): χ' = (v sin φ − b φ') / (a cos φ + b).
    const double chi_rate = (v * std::sin(phi) - g.b * phi_rate) / (g.a * std::cos(phi) + g.b);
    return {v * std::cos(s.z()), v * std::sin(s.z()), chi_rate};
}

// O5 and its velocity, from O1's state: O5 = O1 + a e(χ) + b e(χ + φ).
Eigen::Vector2d front_position(const Planar& g, const State& s, double phi) {
    return s.head<2>() + g.a * heading_vector(s.z()) + g.b * heading_vector(s.z() + phi);
}

Eigen::Vector2d front_velocity(const Planar& g, const State& s, double v, double phi, double phi_rate) {
    const double chi_rate = rate(g, s, v, phi, phi_rate).z();
    return v * heading_vector(s.z()) + g.a * chi_rate * normal_vector(s.z()) +
           g.b * (chi_rate + phi_rate) * normal_vector(s.z() + phi);
}

// The front path between two samples: the cubic Hermite curve through O5 at both ends with O5's
// velocities (times the interval) as end tangents, u ∈ [0, 1]. Within one interval φ and v are linear,
// the motion is smooth, and the curve matches the path to O(Δt⁴).
struct HermiteSegment {
    Eigen::Vector2d p0, m0, p1, m1;

    Eigen::Vector2d at(double u) const {
        const double u2 = u * u, u3 = u2 * u;
        return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
    }
    Eigen::Vector2d d1(double u) const {
        const double u2 = u * u;
        return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
    }
    Eigen::Vector2d d2(double u) const {
        return (12 * u - 6) * p0 + (6 * u - 4) * m0 + (-12 * u + 6) * p1 + (6 * u - 2) * m1;
    }
};

// Distance from p to the chord of segment j.
double chord_distance(const HermiteSegment& s, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = s.p1 - s.p0;
    const double len2 = d.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - s.p0).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (s.p0 + u * d - p).norm();
}

// The foot of p on the segment: the u minimising |H(u) − p|, by Newton's method from the chord's foot.
double foot_parameter(const HermiteSegment& s, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = s.p1 - s.p0;
    const double len2 = d.squaredNorm();
    double u = len2 > 0.0 ? std::clamp((p - s.p0).dot(d) / len2, 0.0, 1.0) : 0.0;
    for (int iteration = 0; iteration < 30; ++iteration) {
        const Eigen::Vector2d r = s.at(u) - p, h1 = s.d1(u);
        const double g = h1.dot(r), dg = s.d2(u).dot(r) + h1.squaredNorm();
        if (!(dg > 0.0)) break;
        const double next = std::clamp(u - g / dg, 0.0, 1.0);
        if (std::abs(next - u) < 1e-15) {
            u = next;
            break;
        }
        u = next;
    }
    return u;
}

}  // namespace

TurningRadius turning_radius(const Mechanism& m, double phi, Limits limits) {
    if (limits == Limits::nan && !m.joint_ranges().steer.contains(phi)) return {nan, nan};
    check_steer(m, phi, "phi", limits);
    if (phi == 0.0) return {inf, inf};
    const Planar g = planar(m);
    // The instantaneous centre lies on both units' lateral lines through their centres (docs/vehicle.md).
    const double s = std::sin(phi), c = std::cos(phi);
    return {(g.a * c + g.b) / s, (g.a + g.b * c) / s};
}

MinTurningRadius min_turning_radius(const Mechanism& m) {
    const JointRange& r = m.joint_ranges().steer;
    return {r.hi, turning_radius(m, r.hi), r.lo, turning_radius(m, r.lo)};
}

VehiclePath articulated_path(const Mechanism& m, const Eigen::VectorXd& t, const Eigen::VectorXd& phi,
                             const Eigen::VectorXd& speed, const PlanarPose& start, int substeps, Limits limits) {
    if (limits == Limits::nan) {
        throw std::invalid_argument(
            "limits = nan: a path integrates its samples, so one masked steer angle would "
            "turn the rest of the path into NaN; use raise or ignore");
    }
    const Eigen::Index n = t.size();
    if (n < 2) throw std::invalid_argument("t: " + std::to_string(n) + " samples given, need at least 2");
    for (Eigen::Index k = 0; k < n; ++k) {
        const std::string name = "t[" + std::to_string(k) + "]";
        detail::require_finite(t[k], name);
        if (k > 0 && !(t[k] > t[k - 1])) {
            throw std::invalid_argument(name + " = " + detail::format(t[k]) + ": must be greater than t[" +
                                        std::to_string(k - 1) + "] = " + detail::format(t[k - 1]) +
                                        " (t strictly increasing)");
        }
    }
    if (phi.size() != n) {
        throw std::invalid_argument("phi: " + std::to_string(phi.size()) + " samples, need one per time (" +
                                    std::to_string(n) + ")");
    }
    for (Eigen::Index k = 0; k < n; ++k) check_steer(m, phi[k], "phi[" + std::to_string(k) + "]", limits);
    if (speed.size() != 1 && speed.size() != n) {
        throw std::invalid_argument("speed: " + std::to_string(speed.size()) + " values, need 1 or one per time (" +
                                    std::to_string(n) + ")");
    }
    for (Eigen::Index k = 0; k < speed.size(); ++k) {
        detail::require_finite(speed[k], speed.size() == 1 ? std::string("speed") : "speed[" + std::to_string(k) + "]");
    }
    detail::require_finite(start.x, "start.x");
    detail::require_finite(start.y, "start.y");
    detail::require_finite(start.heading, "start.heading");
    if (!(substeps >= 1 && substeps <= 10000)) {
        throw std::invalid_argument("substeps = " + std::to_string(substeps) + ": must lie in [1, 10000]");
    }
    if (static_cast<double>(substeps) * static_cast<double>(n - 1) > 1e8) {
        throw std::invalid_argument("substeps = " + std::to_string(substeps) + " with " + std::to_string(n) +
                                    " samples: substeps * (len(t) - 1) must not exceed 1e8");
    }

    const Planar g = planar(m);
    auto v_at = [&](Eigen::Index k) { return speed.size() == 1 ? speed[0] : speed[k]; };
    VehiclePath path;
    path.t = t;
    path.phi = phi;
    path.rear.resize(n, 3);
    path.front.resize(n, 3);
    path.offtracking = Eigen::VectorXd::Constant(n, nan);

    std::vector<HermiteSegment> segments;
    segments.reserve(static_cast<std::size_t>(n - 1));
    State s(start.x, start.y, start.heading);
    auto record = [&](Eigen::Index k, const State& state) {
        path.rear.row(k) << state.x(), state.y(), state.z();
        const Eigen::Vector2d f = front_position(g, state, phi[k]);
        path.front.row(k) << f.x(), f.y(), state.z() + phi[k];
    };
    record(0, s);
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        // φ and v linear on [t_k, t_k+1]: classical RK4 with `substeps` equal steps.
        const double t0 = t[k], dt = t[k + 1] - t[k];
        const double phi_rate = (phi[k + 1] - phi[k]) / dt, v_rate = (v_at(k + 1) - v_at(k)) / dt;
        auto phi_of = [&](double tau) { return phi[k] + phi_rate * (tau - t0); };
        auto v_of = [&](double tau) { return v_at(k) + v_rate * (tau - t0); };
        auto f = [&](double tau, const State& x) { return rate(g, x, v_of(tau), phi_of(tau), phi_rate); };
        const State s0 = s;
        const double h = dt / substeps;
        for (int j = 0; j < substeps; ++j) {
            const double tau = t0 + j * h;
            const State k1 = f(tau, s);
            const State k2 = f(tau + h / 2, s + h / 2 * k1);
            const State k3 = f(tau + h / 2, s + h / 2 * k2);
            const State k4 = f(tau + h, s + h * k3);
            s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        // Finite inputs can still overflow: a speed near DBL_MAX, or φ' = Δφ/Δt for a Δt of a few ulps.
        if (!s.allFinite()) {
            throw std::domain_error("articulated_path: the path overflows between t[" + std::to_string(k) +
                                    "] = " + detail::format(t[k]) + " and t[" + std::to_string(k + 1) +
                                    "] = " + detail::format(t[k + 1]) + " s (speed " + detail::format(v_at(k)) +
                                    " to " + detail::format(v_at(k + 1)) + " m/s, steer rate " +
                                    detail::format(phi_rate) + " rad/s); every position and heading must stay finite");
        }
        record(k + 1, s);
        // The front path over this interval, with this interval's φ' at both ends.
        segments.push_back({front_position(g, s0, phi[k]), dt * front_velocity(g, s0, v_at(k), phi[k], phi_rate),
                            front_position(g, s, phi[k + 1]),
                            dt * front_velocity(g, s, v_at(k + 1), phi[k + 1], phi_rate)});
    }

    // Offtracking: the foot of O1(t_i) on the front path traced up to t_i (segments 0 … i−1), by a local
    // search from the previous foot along the chords, then Newton on the Hermite segments around it.
    std::size_t j = 0;
    for (Eigen::Index i = 1; i < n; ++i) {
        const Eigen::Vector2d p(path.rear(i, 0), path.rear(i, 1));
        const auto last = static_cast<std::size_t>(i - 1);
        j = std::min(j, last);
        while (j < last && chord_distance(segments[j + 1], p) < chord_distance(segments[j], p)) ++j;
        while (j > 0 && chord_distance(segments[j - 1], p) < chord_distance(segments[j], p)) --j;
        double best = inf, best_u = 0.0;
        std::size_t best_j = j;
        for (std::size_t c = (j > 0 ? j - 1 : 0); c <= std::min(j + 1, last); ++c) {
            const double u = foot_parameter(segments[c], p);
            const double d = (segments[c].at(u) - p).norm();
            if (d < best) {
                best = d;
                best_u = u;
                best_j = c;
            }
        }
        // No foot at the start of the front path (O1 not there yet) or at its current end (reversing).
        if ((best_j == 0 && best_u <= 1e-12) || (best_j == last && best_u >= 1.0 - 1e-12)) continue;
        const HermiteSegment& seg = segments[best_j];
        const Eigen::Vector2d tangent = seg.d1(best_u), offset = p - seg.at(best_u);
        const double cross = tangent.x() * offset.y() - tangent.y() * offset.x();  // > 0: O1 left of the path
        path.offtracking[i] = cross > 0.0 ? -best : best;
    }
    return path;
}

NoseRise nose_rise(const Mechanism& m, int samples, const Eigen::Vector3d& nose, double theta_r, double phi,
                   double psi) {
    if (!(samples >= 2 && samples <= 1000000)) {
        throw std::invalid_argument("samples = " + std::to_string(samples) + ": must lie in [2, 1000000]");
    }
    for (int i = 0; i < 3; ++i) detail::require_finite(nose[i], "nose[" + std::to_string(i) + "]");
    m.require_within_limits({theta_r, phi, psi, 0.0});
    const JointRange& range = m.joint_ranges().front_pitch;
    const CylinderLinkage& L = m.linkage(Cylinder::front_pitch);
    const double l_lo = std::min(L.length(range.lo), L.length(range.hi));
    const double l_hi = std::max(L.length(range.lo), L.length(range.hi));
    NoseRise out;
    out.front_pitch.resize(samples);
    out.theta_f.resize(samples);
    out.nose.resize(samples, 3);
    out.dz_dl.resize(samples);
    for (int k = 0; k < samples; ++k) {
        const double l = k == samples - 1 ? l_hi : l_lo + (l_hi - l_lo) * k / (samples - 1);
        const double theta_f = m.joint_angle(Cylinder::front_pitch, l, Limits::raise, "front_pitch");
        const JointAngles q{theta_r, phi, psi, theta_f};
        const Eigen::Vector3d p = m.point_in_rear(q, nose);
        // dp/dθf = y₅ × (p − O4) (eq. (5): θf turns frame 5 about its y axis through O4), and
        // dθf/dl = 1 / (dl/dθf), the moment arm of eq. (25).
        const std::array<Eigen::Matrix4d, 5> T = frames(m.chain(), q);
        const Eigen::Vector3d axis = T[4].block<3, 1>(0, 1), o4 = T[3].block<3, 1>(0, 3);
        out.front_pitch[k] = l;
        out.theta_f[k] = theta_f;
        out.nose.row(k) = p.transpose();
        out.dz_dl[k] = axis.cross(p - o4).z() / L.moment_arm(theta_f);
    }
    return out;
}

NoseRise nose_rise(const Mechanism& m, int samples) {
    return nose_rise(m, samples, Eigen::Vector3d(m.chain().l4, 0.0, 0.0));
}

}  // namespace asmkin
