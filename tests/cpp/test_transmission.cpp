// transmission.hpp: the cylinder type's areas, oil volumes, velocity and force transmission. Expected
// values come from hand formulas (π/4·D²·Δl, …) and from finite differences of the pin-to-pin distances
// of test_support.hpp (never from CylinderLinkage): the joint rate against a difference quotient of the
// inverse, the torque against the virtual work of the cylinder forces.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "asmkin/cylinder_spec.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/transmission.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// A 40 mm bore, 22 mm rod: piston area π/4·0.04² = 1.2566e-3 m², annulus π/4·(0.04² − 0.022²) = 8.765e-4 m².
constexpr double bore = 0.040;
constexpr double rod = 0.022;

CylinderSpec spec_with_areas() { return {0.150, 0.053, bore, rod}; }

Mechanism hydraulic_mechanism() {
    Parts p = paper_like_parts();
    p.cylinder = spec_with_areas();
    return p.make();
}

// dl/dθ by a central difference of the pin distance.
double fd_arm(const Mechanism& m, Cylinder c, double t, double h = 1e-6) {
    return (pin_length(m, c, t + h) - pin_length(m, c, t - h)) / (2 * h);
}

const JointRange& range_of(const Mechanism& m, Cylinder c) {
    switch (c) {
        case Cylinder::rear_pitch: return m.joint_ranges().rear_pitch;
        case Cylinder::front_pitch: return m.joint_ranges().front_pitch;
        default: return m.joint_ranges().steer;
    }
}

// Interior sample angles of a range: 2 % to 98 %.
std::vector<double> interior(const JointRange& r, int n = 12) {
    std::vector<double> out;
    for (int k = 0; k <= n; ++k) out.push_back(r.lo + (r.hi - r.lo) * (0.02 + 0.96 * k / n));
    return out;
}

}  // namespace

TEST_CASE("CylinderSpec: optional bore and rod diameters", "[transmission][cylinder_spec]") {
    const CylinderSpec p = CylinderSpec::paper();
    CHECK_FALSE(p.has_areas());
    CHECK_FALSE(p.bore_diameter.has_value());
    CHECK_FALSE(p.rod_diameter.has_value());
    ASMKIN_CHECK_THROWS_CONTAINING(p.annulus_area(), std::invalid_argument, "rod_diameter");

    const CylinderSpec s = spec_with_areas();
    s.validate();
    CHECK(s.has_areas());
    CHECK(s.min_length() == 0.150);
    CHECK(s.piston_area() == Approx(pi / 4 * 0.0016).epsilon(1e-15));
    CHECK(s.annulus_area() == Approx(pi / 4 * (0.0016 - 0.000484)).epsilon(1e-14));
    CHECK(s.piston_area() == Approx(1.2566370614359172e-3).epsilon(1e-14));

    CHECK(s == CylinderSpec{0.150, 0.053, 0.040, 0.022});
    CHECK(s != CylinderSpec::paper());
    CHECK(s != (CylinderSpec{0.150, 0.053, 0.040, 0.020}));
    CHECK(s != (CylinderSpec{0.150, 0.053, 0.041, 0.022}));
    CHECK(CylinderSpec::paper() == (CylinderSpec{0.150, 0.053}));

    SECTION("validation names the field") {
        ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{0.15, 0.05, {}, 0.02}.validate()), std::invalid_argument,
                                       "CylinderSpec.bore_diameter is not given but rod_diameter = 0.02");
        ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{0.15, 0.05, 0.04, 0.05}.validate()), std::invalid_argument,
                                       "CylinderSpec.rod_diameter = 0.05");
        for (double bad : {0.0, -0.01, nan_, inf_}) {
            ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{0.15, 0.05, bad, 0.02}.validate()), std::invalid_argument,
                                           "CylinderSpec.bore_diameter");
            ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{0.15, 0.05, 0.04, bad}.validate()), std::invalid_argument,
                                           "CylinderSpec.rod_diameter");
        }
    }

    SECTION("a Mechanism validates the diameters and compares them") {
        Parts parts = paper_like_parts();
        parts.cylinder = CylinderSpec{0.150, 0.053, 0.03, 0.03};
        ASMKIN_CHECK_THROWS_CONTAINING(parts.make(), std::invalid_argument, "CylinderSpec.rod_diameter = 0.03");
        CHECK(hydraulic_mechanism() != paper_like_parts().make());
        // The diameters do not change the kinematics.
        CHECK(hydraulic_mechanism().joint_ranges().steer == paper_like_parts().make().joint_ranges().steer);
        CHECK(hydraulic_mechanism().joint_ranges().front_pitch == paper_like_parts().make().joint_ranges().front_pitch);
    }
}

TEST_CASE("Joint helpers: names, cylinders, limits", "[transmission]") {
    CHECK(to_string(Joint::rear_pitch) == "rear_pitch");
    CHECK(to_string(Joint::steer) == "steer");
    CHECK(to_string(Joint::roll) == "roll");
    CHECK(to_string(Joint::front_pitch) == "front_pitch");
    CHECK(angle_symbol(Joint::rear_pitch) == "theta_r");
    CHECK(angle_symbol(Joint::steer) == "phi");
    CHECK(angle_symbol(Joint::roll) == "psi");
    CHECK(angle_symbol(Joint::front_pitch) == "theta_f");
    CHECK(joint_of(Cylinder::steer_right) == Joint::steer);
    CHECK(joint_of(Cylinder::steer_left) == Joint::steer);
    CHECK(joint_of(Cylinder::rear_pitch) == Joint::rear_pitch);
    CHECK(joint_of(Cylinder::front_pitch) == Joint::front_pitch);
    CHECK(cylinders_of(Joint::steer) == std::vector<Cylinder>{Cylinder::steer_right, Cylinder::steer_left});
    CHECK(cylinders_of(Joint::rear_pitch) == std::vector<Cylinder>{Cylinder::rear_pitch});
    CHECK(cylinders_of(Joint::front_pitch) == std::vector<Cylinder>{Cylinder::front_pitch});
    CHECK(cylinders_of(Joint::roll).empty());
    // Section 2: two rear pitch cylinders 9, two steer cylinders 10 (one per side), one front pitch cylinder 11.
    CHECK(cylinder_count(Cylinder::rear_pitch) == 2);
    CHECK(cylinder_count(Cylinder::steer_right) == 1);
    CHECK(cylinder_count(Cylinder::steer_left) == 1);
    CHECK(cylinder_count(Cylinder::front_pitch) == 1);

    const Mechanism m = paper_like_parts().make();
    const JointRanges& r = m.joint_ranges();
    CHECK(joint_limits(m, Joint::steer).lo == r.steer.lo);
    CHECK(joint_limits(m, Joint::rear_pitch).hi == r.rear_pitch.hi);
    CHECK(joint_limits(m, Joint::front_pitch).lo == r.front_pitch.lo);
    CHECK(joint_limits(m, Joint::roll).lo == -0.5);
    CHECK(joint_limits(m, Joint::roll).hi == 0.5);
    check_joint_angle(m, Joint::roll, 0.5, "psi");
    ASMKIN_CHECK_THROWS_CONTAINING(check_joint_angle(m, Joint::roll, 0.6, "psi"), std::domain_error,
                                   "psi = 0.6: outside the roll (psi) limits [-0.5, 0.5] rad");
}

TEST_CASE("Oil volumes: pi/4 D^2 dl on the cap side, pi/4 (D^2 - d^2) dl out of the rod side", "[transmission]") {
    const CylinderSpec s = spec_with_areas();
    const double dl = 0.010;
    const OilVolume v = displaced_volume(s, dl);
    // By hand: π/4·0.04²·0.01 = 1.2566e-5 m³ in; π/4·(0.04² − 0.022²)·0.01 = 8.7650e-6 m³ out.
    CHECK(v.cap == Approx(pi / 4 * bore * bore * dl).epsilon(1e-14));
    CHECK(v.rod == Approx(-pi / 4 * (bore * bore - rod * rod) * dl).epsilon(1e-14));
    CHECK(v.cap == Approx(1.2566370614359173e-5).epsilon(1e-12));
    CHECK(v.rod == Approx(-8.765043503515523e-6).epsilon(1e-12));
    // The net intake is the rod's volume: π/4·d²·Δl.
    CHECK(v.net() == Approx(pi / 4 * rod * rod * dl).epsilon(1e-12));
    // Retracting reverses both.
    const OilVolume back = displaced_volume(s, -dl);
    CHECK(back.cap == -v.cap);
    CHECK(back.rod == -v.rod);
    const OilVolume none = displaced_volume(s, 0.0);
    CHECK(none.cap == 0.0);
    CHECK(none.rod == 0.0);

    SECTION("per cylinder, the rear pitch pair and the total") {
        const CylinderLengths from{0.170, 0.180, 0.160, 0.190};
        const CylinderLengths to{0.175, 0.171, 0.168, 0.185};
        const OilVolumes o = displaced_volumes(s, from, to);
        const double Ap = pi / 4 * bore * bore, Aa = pi / 4 * (bore * bore - rod * rod);
        CHECK(o.steer_right.cap == Approx(Ap * 0.005).epsilon(1e-9));
        CHECK(o.steer_left.cap == Approx(Ap * -0.009).epsilon(1e-9));
        CHECK(o.steer_left.rod == Approx(Aa * 0.009).epsilon(1e-9));
        CHECK(o.rear_pitch.cap == Approx(Ap * 0.008).epsilon(1e-9));
        CHECK(o.front_pitch.rod == Approx(Aa * 0.005).epsilon(1e-9));
        CHECK(o.rear_pitch_total().cap == Approx(2 * Ap * 0.008).epsilon(1e-9));
        CHECK(o.rear_pitch_total().rod == Approx(-2 * Aa * 0.008).epsilon(1e-9));
        // Five cylinders: the two steer, two rear pitch, one front pitch.
        const double dsum = 0.005 - 0.009 + 2 * 0.008 - 0.005;
        CHECK(o.total().cap == Approx(Ap * dsum).epsilon(1e-9));
        CHECK(o.total().rod == Approx(-Aa * dsum).epsilon(1e-9));
    }
}

TEST_CASE("Velocity: cylinder speed = dl/dtheta x joint rate, against the pins", "[transmission]") {
    const Mechanism m = paper_like_parts().make();
    for (Cylinder c : all_cylinders) {
        for (double t : interior(range_of(m, c))) {
            INFO(to_string(c) << " at " << t);
            const double rate = 0.3;  // [rad/s]
            CHECK(close_rel(cylinder_speed(m, c, t, rate), fd_arm(m, c, t) * rate, 1e-7));
            // And back: the joint rate of that speed.
            const double v = 0.02;  // [m/s]
            CHECK(close_rel(joint_rate(m, c, t, v), v / fd_arm(m, c, t), 1e-7));
        }
    }
}

TEST_CASE("Velocity: joint rate = speed / moment arm = speed x d(theta)/dl of the inverse", "[transmission]") {
    // θ(l) by the closed-form inverse; its difference quotient is dθ/dl, a second formulation of 1/(dl/dθ).
    const Mechanism m = paper_like_parts().make();
    for (Cylinder c : all_cylinders) {
        for (double t : interior(range_of(m, c), 8)) {
            const double l = pin_length(m, c, t), h = 1e-7;
            const double dtheta_dl = (m.joint_angle(c, l + h) - m.joint_angle(c, l - h)) / (2 * h);
            const double v = -0.015;
            INFO(to_string(c) << " at " << t);
            CHECK(close_rel(joint_rate(m, c, t, v), v * dtheta_dl, 1e-6));
        }
    }
}

TEST_CASE("Velocity: the two steer cylinders move in opposite senses", "[transmission]") {
    const Mechanism m = paper_like_parts().make();
    for (double t : interior(m.joint_ranges().steer)) {
        CHECK(cylinder_speed(m, Cylinder::steer_right, t, 0.1) > 0.0);  // BC lengthens for a left turn
        CHECK(cylinder_speed(m, Cylinder::steer_left, t, 0.1) < 0.0);   // AD shortens
    }
    // Mirror symmetry l_AD(φ) = l_BC(−φ) (errata): at φ = 0 the speeds are equal and opposite.
    CHECK(cylinder_speed(m, Cylinder::steer_left, 0.0, 0.1) ==
          Approx(-cylinder_speed(m, Cylinder::steer_right, 0.0, 0.1)).epsilon(1e-12));
}

TEST_CASE("Velocity: errors", "[transmission][errors]") {
    const Mechanism m = paper_like_parts().make();
    const double hi = m.joint_ranges().front_pitch.hi;
    CHECK_NOTHROW(cylinder_speed(m, Cylinder::front_pitch, hi + 0.01, 0.1, Limits::ignore));
    ASMKIN_CHECK_THROWS_CONTAINING(joint_rate(m, Cylinder::rear_pitch, nan_, 0.1), std::invalid_argument,
                                   "angle = nan");
}

TEST_CASE("Force: torque = n F dl/dtheta, by virtual work against the pins", "[transmission]") {
    // A constant force F on n cylinders does work W(θ) = n·F·(l(θ) − l(θ0)); the torque is dW/dθ.
    const Mechanism m = paper_like_parts().make();
    const double F = 12000.0;  // [N]
    for (Cylinder c : all_cylinders) {
        const int n = c == Cylinder::rear_pitch ? 2 : 1;  // two rear pitch cylinders side by side
        for (double t : interior(range_of(m, c))) {
            const double h = 1e-6;
            auto work = [&](double x) { return n * F * pin_length(m, c, x); };
            const double expected = (work(t + h) - work(t - h)) / (2 * h);
            INFO(to_string(c) << " at " << t);
            CHECK(close_rel(joint_torque(m, c, t, F), expected, 1e-7));
            CHECK(close_rel(joint_torque(m, c, t, -F), -expected, 1e-7));
        }
    }
    // The rear pitch pair gives exactly twice one cylinder's torque.
    const double t = 0.1;
    CHECK(joint_torque(m, Cylinder::rear_pitch, t, F) ==
          Approx(2 * F * m.linkage(Cylinder::rear_pitch).moment_arm(t)).epsilon(1e-15));
}

TEST_CASE("Force: steer push-pull signs and sum", "[transmission]") {
    const Mechanism m = paper_like_parts().make();
    const double F = 8000.0;
    for (double t : interior(m.joint_ranges().steer)) {
        // Left turn: BC (right) pushes, AD (left) pulls; both contributions are positive.
        const double tau = steer_torque(m, t, F, -F);
        CHECK(tau > 0.0);
        const double expected = F * fd_arm(m, Cylinder::steer_right, t) - F * fd_arm(m, Cylinder::steer_left, t);
        CHECK(close_rel(tau, expected, 1e-7));
        CHECK(F * fd_arm(m, Cylinder::steer_right, t) > 0.0);
        CHECK(-F * fd_arm(m, Cylinder::steer_left, t) > 0.0);
        // Right turn: the reverse.
        CHECK(steer_torque(m, t, -F, F) == Approx(-tau).epsilon(1e-15));
        // Virtual work of both forces.
        const double h = 1e-6;
        auto work = [&](double x) {
            return F * pin_length(m, Cylinder::steer_right, x) - F * pin_length(m, Cylinder::steer_left, x);
        };
        CHECK(close_rel(tau, (work(t + h) - work(t - h)) / (2 * h), 1e-7));
    }
    // At φ = 0 the trapezoid is symmetric: both pushing equally cancel, push-pull gives 2·F·dl_BC/dφ.
    CHECK(std::abs(steer_torque(m, 0.0, F, F)) <= 1e-12 * F);
    CHECK(steer_torque(m, 0.0, F, -F) == Approx(2 * F * fd_arm(m, Cylinder::steer_right, 0.0)).epsilon(1e-7));
}

TEST_CASE("Force: cylinder force from the chamber pressures", "[transmission]") {
    const CylinderSpec s = spec_with_areas();
    const double Ap = pi / 4 * bore * bore, Aa = pi / 4 * (bore * bore - rod * rod);
    CHECK(cylinder_force(s, 16e6, 0.0) == Approx(16e6 * Ap).epsilon(1e-14));  // 20.1 kN pushing
    CHECK(cylinder_force(s, 16e6, 0.0) == Approx(20106.19).epsilon(1e-6));
    CHECK(cylinder_force(s, 0.0, 16e6) == Approx(-16e6 * Aa).epsilon(1e-14));               // 14.0 kN pulling
    CHECK(cylinder_force(s, 1e6, 1e6) == Approx(1e6 * pi / 4 * rod * rod).epsilon(1e-12));  // regenerative
    ASMKIN_CHECK_THROWS_CONTAINING(cylinder_force(s, 0.0, inf_), std::invalid_argument, "rod_pressure = inf");
}

TEST_CASE("Force: pressure torque uses the piston area when extending, the annulus when retracting", "[transmission]") {
    const Mechanism m = hydraulic_mechanism();
    const double p = 10e6;  // 100 bar
    const double Ap = pi / 4 * bore * bore, Aa = pi / 4 * (bore * bore - rod * rod);
    struct Case {
        Joint joint;
        std::vector<Cylinder> cylinders;
        JointRange range;
    };
    const std::vector<Case> cases = {
        {Joint::rear_pitch, {Cylinder::rear_pitch}, m.joint_ranges().rear_pitch},
        {Joint::steer, {Cylinder::steer_right, Cylinder::steer_left}, m.joint_ranges().steer},
        {Joint::front_pitch, {Cylinder::front_pitch}, m.joint_ranges().front_pitch}};
    for (const Case& k : cases) {
        for (int direction : {+1, -1}) {
            for (double t : interior(k.range, 8)) {
                double expected = 0.0;
                for (Cylinder c : k.cylinders) {
                    const double arm = fd_arm(m, c, t);
                    const int n = c == Cylinder::rear_pitch ? 2 : 1;
                    // The cylinder lengthens in this direction iff direction·dl/dθ > 0: then cap side.
                    const double force = direction * arm > 0 ? p * Ap : -p * Aa;
                    expected += n * force * arm;
                }
                const double tau = pressure_torque(m, k.joint, t, p, direction);
                INFO(to_string(k.joint) << " direction " << direction << " at " << t);
                CHECK(close_rel(tau, expected, 1e-7));
                CHECK(tau * direction > 0.0);
            }
        }
    }
    // Steer, left turn: BC extends on its cap side and AD retracts on its rod side.
    const double t = 0.1;
    CHECK(close_rel(pressure_torque(m, Joint::steer, t, p, +1),
                    p * Ap * fd_arm(m, Cylinder::steer_right, t) - p * Aa * fd_arm(m, Cylinder::steer_left, t), 1e-7));
    CHECK(pressure_torque(m, Joint::steer, t, p, +1) ==
          Approx(steer_torque(m, t, cylinder_force(m.cylinder(), p, 0.0), cylinder_force(m.cylinder(), 0.0, p)))
              .epsilon(1e-14));
    CHECK(pressure_torque(m, Joint::front_pitch, t, 0.0, +1) == 0.0);

    ASMKIN_CHECK_THROWS_CONTAINING(pressure_torque(m, Joint::rear_pitch, 1.0, p, 1), std::domain_error,
                                   "rear pitch (theta_r) range");
}

// Fuzz finding (docs/reliability.md): joint_rate(front_pitch, θ = −2.7e-40, cylinder_speed = −1.67e307 m/s)
// returned −inf, the speed over a moment arm of centimetres. Every transmission value that overflows for
// finite arguments is now a std::domain_error naming them.
TEST_CASE("Transmission: values past the largest double are reported, not returned as inf (fuzz)",
          "[transmission][errors]") {
    const Mechanism m = paper_like_parts().make();
    const double big = std::numeric_limits<double>::max();
    // The paper-like pins are within 0.3 m of their axes, so |dl/dθ| < 1 m/rad: DBL_MAX / arm overflows.
    const double arm = m.linkage(Cylinder::front_pitch).moment_arm(-2.7226523566839745e-40);
    REQUIRE(std::abs(arm) < 1.0);
    ASMKIN_CHECK_THROWS_CONTAINING(
        joint_rate(m, Cylinder::front_pitch, -2.7226523566839745e-40, -1.6655098161224396e+307), std::domain_error,
        "joint_rate = inf: overflows for cylinder_speed = -1.6655098161224396e+307 m/s over dl/dtheta = -0.0");
    // Representable results are still returned: 1e300 m/s over the same arm.
    CHECK(close_rel(joint_rate(m, Cylinder::front_pitch, -2.7226523566839745e-40, 1e300), 1e300 / arm, 1e-15));
    // The rear pitch torque 2·F·dl/dθ is finite for F = DBL_MAX (|2 dl/dθ| < 1), so it must not overflow
    // on the way (2·F first would).
    const double rear_arm = m.linkage(Cylinder::rear_pitch).moment_arm(0.0);
    REQUIRE(std::abs(2 * rear_arm) < 1.0);
    CHECK(close_rel(joint_torque(m, Cylinder::rear_pitch, 0.0, big), big * rear_arm * 2, 1e-15));
    // A difference of finite lengths can overflow too.
    const CylinderSpec spec = spec_with_areas();
    ASMKIN_CHECK_THROWS_CONTAINING(
        displaced_volumes(spec, CylinderLengths{0.16, 0.16, 0.16, -1e308}, CylinderLengths{0.17, 0.17, 0.17, 1e308}),
        std::invalid_argument, "to.front_pitch - from.front_pitch = inf: must be finite");
    // A 2 m bore (of a 2.5 m cylinder): π m² of piston, so 1e308 m of stroke is π·1e308 m³.
    const CylinderSpec huge{2.5, 0.053, 2.0, 1.0};
    ASMKIN_CHECK_THROWS_CONTAINING(displaced_volume(huge, 1e308), std::domain_error,
                                   "cap volume = inf: overflows for delta_length = 1e+308 m");
}
