// The vehicle level: turning radii against the instantaneous centre found by intersecting the two units'
// lateral lines (a 2×2 linear solve); paths against circles about that centre and against the no-slip
// conditions checked by finite differences on the output; the nose rise against the printed chain
// (eqs. (2)–(5)) and the front pitch pin geometry (Fig. 7).

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "asmkin/vehicle.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// The instantaneous centre in the rear frame: the line x = 0 (O1's lateral line) meets the front unit's
// lateral line through O5 = (a + b cos φ, b sin φ) along (−sin φ, cos φ).
Eigen::Vector2d centre_of_rotation(double a, double b, double phi) {
    const Eigen::Vector2d o5(a + b * std::cos(phi), b * std::sin(phi)), n(-std::sin(phi), std::cos(phi));
    // (0, y) = o5 + s n:  [0  −n] [y s]ᵀ ... solved as 2×2: y e_y − s n = o5.
    Eigen::Matrix2d A;
    A << 0.0, -n.x(), 1.0, -n.y();
    const Eigen::Vector2d ys = A.fullPivLu().solve(o5);
    return {0.0, ys(0)};
}

Eigen::VectorXd linspace(double a, double b, int n) { return Eigen::VectorXd::LinSpaced(n, a, b); }

Eigen::VectorXd constant(int n, double v) { return Eigen::VectorXd::Constant(n, v); }

}  // namespace

TEST_CASE("turning_radius: the distances of O1 and O5 from the instantaneous centre", "[vehicle][turning]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const double a = m.chain().l1 + m.chain().l2, b = m.chain().l3 + m.chain().l4;
        const JointRange& r = m.joint_ranges().steer;
        for (int k = 0; k <= 40; ++k) {
            const double phi = r.lo + (r.hi - r.lo) * k / 40;
            if (phi == 0.0) continue;
            CAPTURE(phi);
            const Eigen::Vector2d c = centre_of_rotation(a, b, phi);
            const Eigen::Vector2d o5(a + b * std::cos(phi), b * std::sin(phi));
            const TurningRadius t = turning_radius(m, phi);
            const double sign = phi > 0 ? 1.0 : -1.0;  // left turn: centre on the left (y > 0)
            CHECK(close_rel(t.rear, sign * c.norm(), 1e-12));
            CHECK(close_rel(t.front, sign * (c - o5).norm(), 1e-12));
            CHECK((c.y() > 0) == (phi > 0));
            // Steady offtracking R_rear − R_front = (b − a) tan(φ/2) (docs/vehicle.md).
            CHECK(close_abs(t.rear - t.front, (b - a) * std::tan(phi / 2), 1e-12));
        }
    }
    const Mechanism m = paper_like_parts().make();
    CHECK(turning_radius(m, 0.0).rear == inf_);
    CHECK(turning_radius(m, 0.0).front == inf_);
    CHECK(turning_radius(m, -0.0).rear == inf_);
    // Hand value: a = b = L gives R_rear = R_front = L (1 + cos φ) / sin φ = L / tan(φ/2).
    Parts p = paper_like_parts();
    p.chain = {0.6, 0.1, 0.1, 0.6};
    const Mechanism sym = p.make();
    CHECK(turning_radius(sym, 0.3).rear == Approx(0.7 / std::tan(0.15)).epsilon(1e-14));
    CHECK(turning_radius(sym, 0.3).front == Approx(0.7 / std::tan(0.15)).epsilon(1e-14));
}

TEST_CASE("turning_radius: Limits::ignore evaluates outside the steer range", "[vehicle][turning]") {
    const Mechanism m = paper_like_parts().make();
    const JointRange& r = m.joint_ranges().steer;
    CHECK(std::isfinite(turning_radius(m, r.hi + 0.01, Limits::ignore).rear));
}

TEST_CASE("min_turning_radius: the radii at the ends of the steer range, the smallest in it", "[vehicle][turning]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const JointRange& r = m.joint_ranges().steer;
        const MinTurningRadius t = min_turning_radius(m);
        CHECK(t.phi_left == r.hi);
        CHECK(t.phi_right == r.lo);
        CHECK(t.left.rear == turning_radius(m, r.hi).rear);
        CHECK(t.right.front == turning_radius(m, r.lo).front);
        CHECK(t.left.rear > 0);
        CHECK(t.right.rear < 0);
        for (int k = 1; k < 20; ++k) {
            const double phi = r.hi * k / 20;
            CHECK(turning_radius(m, phi).rear > t.left.rear);
            CHECK(turning_radius(m, phi).front > t.left.front);
        }
    }
}

TEST_CASE("articulated_path: a constant steer angle gives circles of the turning radii", "[vehicle][path]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const double a = m.chain().l1 + m.chain().l2, b = m.chain().l3 + m.chain().l4;
        for (double phi : {0.35, -0.2}) {
            CAPTURE(phi);
            const int n = 3001;
            const PlanarPose start{1.0, -2.0, 0.7};
            const VehiclePath path = articulated_path(m, linspace(0, 30, n), constant(n, phi), constant(1, 1.5), start);
            const TurningRadius t = turning_radius(m, phi);
            // The centre, from the rear frame into the ground plane.
            const Eigen::Vector2d c_rear = centre_of_rotation(a, b, phi);
            const Eigen::Rotation2Dd turn(start.heading);
            const Eigen::Vector2d c = Eigen::Vector2d(start.x, start.y) + turn * c_rear;
            double worst_rear = 0, worst_front = 0, worst_off = 0;
            int defined = 0;
            for (int k = 0; k < n; ++k) {
                worst_rear = std::max(worst_rear,
                                      std::abs((path.rear.row(k).head<2>().transpose() - c).norm() - std::abs(t.rear)));
                worst_front = std::max(
                    worst_front, std::abs((path.front.row(k).head<2>().transpose() - c).norm() - std::abs(t.front)));
                CHECK(close_abs(path.front(k, 2), path.rear(k, 2) + phi, 1e-12));
                if (!std::isnan(path.offtracking[k])) {
                    ++defined;
                    worst_off = std::max(worst_off, std::abs(path.offtracking[k] - (t.rear - t.front)));
                }
            }
            CHECK(worst_rear <= 1e-9);
            CHECK(worst_front <= 1e-9);
            CHECK(worst_off <= 1e-9);
            // Undefined only until O1 has turned about the centre through the angle between O1 and O5, to
            // where the front path starts: that takes |R_rear| Δ / v.
            const Eigen::Vector2d o5(a + b * std::cos(phi), b * std::sin(phi));
            const double delta = std::acos((-c_rear).normalized().dot((o5 - c_rear).normalized()));
            const double t_start = std::abs(t.rear) * delta / 1.5;
            CAPTURE(t_start, defined);
            CHECK(std::abs((n - defined) - t_start / 0.01) <= 1.5);
            // The rear heading turns at v / R_rear.
            CHECK(close_abs(path.rear(n - 1, 2) - start.heading, 1.5 * 30 / t.rear, 1e-9));
        }
    }
}

TEST_CASE("articulated_path: the output satisfies the no-slip conditions of both units", "[vehicle][path]") {
    const Mechanism m = paper_like_parts().make();
    const double a = m.chain().l1 + m.chain().l2, b = m.chain().l3 + m.chain().l4;
    const double phi_max = 0.9 * m.joint_ranges().steer.hi;
    const int n = 20001;
    const Eigen::VectorXd t = linspace(0, 20, n);
    Eigen::VectorXd phi(n), v(n);
    for (int k = 0; k < n; ++k) {
        phi[k] = phi_max * std::sin(0.5 * t[k]);
        v[k] = 1.0 + 0.5 * std::sin(0.3 * t[k]);
    }
    const VehiclePath path = articulated_path(m, t, phi, v, {}, 4);
    double worst_rear = 0, worst_front = 0, worst_speed = 0, worst_geometry = 0;
    for (int k = 1; k + 1 < n; ++k) {
        const double h = t[k + 1] - t[k - 1];
        const Eigen::Vector2d vr = (path.rear.row(k + 1).head<2>() - path.rear.row(k - 1).head<2>()).transpose() / h;
        const Eigen::Vector2d vf = (path.front.row(k + 1).head<2>() - path.front.row(k - 1).head<2>()).transpose() / h;
        const double chr = path.rear(k, 2), chf = path.front(k, 2);
        // Lateral velocity of each centre ≈ 0; O1 moves at v.
        worst_rear = std::max(worst_rear, std::abs(-std::sin(chr) * vr.x() + std::cos(chr) * vr.y()));
        worst_front = std::max(worst_front, std::abs(-std::sin(chf) * vf.x() + std::cos(chf) * vf.y()));
        worst_speed = std::max(worst_speed, std::abs(vr.norm() - v[k]));
        // The hinge geometry: O5 = O1 + a e(χ) + b e(χ + φ).
        const Eigen::Vector2d o5 = path.rear.row(k).head<2>().transpose() +
                                   a * Eigen::Vector2d(std::cos(chr), std::sin(chr)) +
                                   b * Eigen::Vector2d(std::cos(chr + phi[k]), std::sin(chr + phi[k]));
        worst_geometry = std::max(worst_geometry, (o5 - path.front.row(k).head<2>().transpose()).norm());
    }
    // Central differences over 2 ms: errors O(h²) ≈ 1e-6 of the speeds.
    CHECK(worst_rear <= 1e-5);
    CHECK(worst_front <= 1e-5);
    CHECK(worst_speed <= 1e-5);
    CHECK(worst_geometry <= 1e-12);
}

TEST_CASE("articulated_path: straight ahead, and RK4 converges at fourth order", "[vehicle][path]") {
    const Mechanism m = paper_like_parts().make();
    const double b = m.chain().l3 + m.chain().l4;
    const VehiclePath straight = articulated_path(m, linspace(0, 10, 101), constant(101, 0.0), constant(1, 2.0));
    CHECK(close_abs(straight.rear(100, 0), 20.0, 1e-12));
    CHECK(straight.rear(100, 1) == 0.0);
    CHECK(straight.offtracking[100] == Approx(0.0).margin(1e-12));
    // A coarse grid on a steady turn: the radius error falls ~16× per halving of the step.
    const double phi = 0.3;
    const TurningRadius t = turning_radius(m, phi);
    auto error = [&](int substeps) {
        const VehiclePath p =
            articulated_path(m, linspace(0, 40, 21), constant(21, phi), constant(1, 2.0), {}, substeps);
        const Eigen::Vector2d c(0.0, t.rear);
        return std::abs((p.rear.row(20).head<2>().transpose() - c).norm() - t.rear);
    };
    const double e1 = error(2), e2 = error(4);
    CAPTURE(e1, e2, b);
    CHECK(e1 > 1e-7);
    CHECK(e1 / e2 > 10.0);
}

TEST_CASE("articulated_path: validation names the argument", "[vehicle][path][errors]") {
    const Mechanism m = paper_like_parts().make();
    const Eigen::VectorXd t = linspace(0, 1, 5), phi = constant(5, 0.1), v = constant(1, 1.0);
    ASMKIN_CHECK_THROWS_CONTAINING(articulated_path(m, t, phi, v, {nan_, 0, 0}), std::invalid_argument,
                                   "start.x = nan");
}

TEST_CASE("nose_rise: the nose height against the front pitch cylinder, from the printed chain", "[vehicle][nose]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const ChainLengths& L = m.chain();
        const FrontPitchGeometry& g = m.front_pitch();
        const NoseRise r = nose_rise(m, 41);
        REQUIRE(r.front_pitch.size() == 41);
        const JointRange& range = m.joint_ranges().front_pitch;
        CHECK(close_abs(r.front_pitch[0], std::sqrt(front_sq(g, range.hi)), 1e-12));
        CHECK(close_abs(r.front_pitch[40], std::sqrt(front_sq(g, range.lo)), 1e-12));
        for (int k = 0; k < 41; ++k) {
            CAPTURE(k);
            const double l = r.front_pitch[k];
            // θf from the pin geometry of Fig. 7 by bisection (the length falls as θf grows).
            double lo = range.lo, hi = range.hi;
            for (int it = 0; it < 200; ++it) {
                const double mid = 0.5 * (lo + hi);
                (std::sqrt(front_sq(g, mid)) > l ? lo : hi) = mid;
            }
            CHECK(close_abs(r.theta_f[k], 0.5 * (lo + hi), 1e-10));
            const Eigen::Vector4d nose = paper_eq2(L.l1, 0) * paper_eq3(L.l2, 0) * paper_eq4(L.l3, 0) *
                                         paper_eq5(L.l4, r.theta_f[k]) * Eigen::Vector4d(L.l4, 0, 0, 1);
            CHECK(max_abs_diff(r.nose.row(k).transpose(), nose.head<3>()) <= 1e-12);
            // Hand: with θr = φ = ψ = 0 the nose (l4, 0, 0) sits at height −2 l4 sin θf.
            CHECK(close_abs(r.nose(k, 2), -2 * L.l4 * std::sin(r.theta_f[k]), 1e-12));
            // d(height)/dl by a central difference of the hand formula through the pin geometry.
            const double h = 1e-6;
            auto height_at = [&](double length) {
                double a = range.lo - 0.1, b = range.hi + 0.1;
                for (int it = 0; it < 200; ++it) {
                    const double mid = 0.5 * (a + b);
                    (std::sqrt(front_sq(g, mid)) > length ? a : b) = mid;
                }
                return -2 * L.l4 * std::sin(0.5 * (a + b));
            };
            CHECK(r.dz_dl[k] == Approx((height_at(l + h) - height_at(l - h)) / (2 * h)).epsilon(1e-6));
            // Extending raises the nose; retracting lowers it (docs/vehicle.md, docs/errata.md).
            CHECK(r.dz_dl[k] > 0.0);
        }
        // Fully retracted: θf > 0, nose below the rear frame's x axis; fully extended: above.
        CHECK(r.theta_f[0] > 0.0);
        CHECK(r.nose(0, 2) < 0.0);
        CHECK(r.nose(40, 2) > 0.0);
    }
}

TEST_CASE("nose_rise: other nose points and held joints", "[vehicle][nose]") {
    const Mechanism m = paper_like_parts().make();
    const ChainLengths& L = m.chain();
    const Eigen::Vector3d nose(0.3, 0.1, 0.2);
    const NoseRise r = nose_rise(m, 5, nose, 0.1, 0.2, -0.1);
    for (int k = 0; k < 5; ++k) {
        const Eigen::Vector4d p = paper_eq2(L.l1, 0.1) * paper_eq3(L.l2, 0.2) * paper_eq4(L.l3, -0.1) *
                                  paper_eq5(L.l4, r.theta_f[k]) * Eigen::Vector4d(0.3, 0.1, 0.2, 1);
        CHECK(max_abs_diff(r.nose.row(k).transpose(), p.head<3>()) <= 1e-12);
    }
}

// Fuzz finding (docs/reliability.md): for 0 < |φ| < (a + b)/DBL_MAX the radius (a cos φ + b)/sin φ exceeds
// the largest double; IEEE division gives ±inf with the sign of φ, which the header now documents.
TEST_CASE("turning_radius: a subnormal steer angle gives +-inf with its sign (fuzz)", "[vehicle][turning]") {
    const Mechanism m = paper_like_parts().make();
    const double a = m.chain().l1 + m.chain().l2, b = m.chain().l3 + m.chain().l4;
    for (const double phi : {5e-324, 1e-310, -1e-310}) {
        CAPTURE(phi);
        const TurningRadius r = turning_radius(m, phi);
        const double expected = phi > 0 ? inf_ : -inf_;
        CHECK(r.rear == expected);
        CHECK(r.front == expected);
    }
    // Just above the threshold, (a + b)/φ by hand, finite.
    const double phi = 4 * (a + b) / std::numeric_limits<double>::max();
    const TurningRadius r = turning_radius(m, phi);
    CHECK(close_rel(r.rear, (a + b) / phi, 1e-12));
    CHECK(close_rel(r.front, (a + b) / phi, 1e-12));
}
