// The pin layout of pins.hpp: placed on the chain by frames() (eqs. (2)–(6)), each cylinder's two pins are
// cylinder_lengths() apart (eqs. (11), (12), (22), (25), from the linkage coefficients, which do not read
// the layout), at random configurations inside the ranges; and the out-of-plane choices of pins.hpp.

#include <random>

#include "asmkin/mechanism.hpp"
#include "asmkin/pins.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

Eigen::Vector3d placed(const std::array<Eigen::Matrix4d, 5>& T, int frame, const Eigen::Vector3d& p) {
    REQUIRE(frame >= 1);
    REQUIRE(frame <= 5);
    const Eigen::Matrix4d& Ti = T[static_cast<std::size_t>(frame - 1)];
    return Ti.topLeftCorner<3, 3>() * p + Ti.topRightCorner<3, 1>();
}

double distance(const std::array<Eigen::Matrix4d, 5>& T, const CylinderPins& c) {
    return (placed(T, c.fixed_frame, c.fixed_pin) - placed(T, c.moving_frame, c.moving_pin)).norm();
}

}  // namespace

TEST_CASE("pin_layout: pin-to-pin distances are the cylinder lengths at random configurations", "[pins]") {
    const Mechanism m = Mechanism::reference();
    const PinLayout p = pin_layout(m);
    const JointRanges& r = m.joint_ranges();
    std::mt19937_64 rng(11);
    const auto in = [&rng](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (int i = 0; i < 2000; ++i) {
        JointAngles q;
        q.theta_r = in(r.rear_pitch.lo, r.rear_pitch.hi);
        q.phi = in(r.steer.lo, r.steer.hi);
        q.psi = in(m.roll_limits().lo, m.roll_limits().hi);
        q.theta_f = in(r.front_pitch.lo, r.front_pitch.hi);
        const auto T = m.frames(q);
        const CylinderLengths l = m.cylinder_lengths(q.theta_r, q.phi, q.theta_f);
        INFO("theta_r = " << q.theta_r << ", phi = " << q.phi << ", psi = " << q.psi << ", theta_f = " << q.theta_f);
        CHECK(close_abs(distance(T, p.steer_right), l.steer_right, 1e-14));
        CHECK(close_abs(distance(T, p.steer_left), l.steer_left, 1e-14));
        CHECK(close_abs(distance(T, p.rear_pitch_right), l.rear_pitch, 1e-14));
        CHECK(close_abs(distance(T, p.rear_pitch_left), l.rear_pitch, 1e-14));
        CHECK(close_abs(distance(T, p.front_pitch), l.front_pitch, 1e-14));
    }
}

TEST_CASE("pin_layout: the frames, letters and out-of-plane choices", "[pins]") {
    const Mechanism m = Mechanism::reference();
    const PinLayout p = pin_layout(m);
    // Each cylinder joins the two bodies of its joint: eqs. (2), (3), (5).
    for (const CylinderPins* c : {&p.steer_right, &p.steer_left}) {
        CHECK(c->fixed_frame == 2);
        CHECK(c->moving_frame == 3);
        CHECK(c->fixed_pin.z() == 0.0);  // the trapezoid in the plane z = 0
        CHECK(c->moving_pin.z() == 0.0);
    }
    CHECK(p.steer_right.fixed_pin.y() < 0);  // BC on the right (y < 0), Fig. 4(b)
    CHECK(p.steer_left.fixed_pin.y() > 0);
    CHECK((p.steer_right.fixed_letter == 'B' && p.steer_right.moving_letter == 'C'));
    CHECK((p.steer_left.fixed_letter == 'A' && p.steer_left.moving_letter == 'D'));
    const double w = m.steer().ab / 2;
    for (const CylinderPins* c : {&p.rear_pitch_right, &p.rear_pitch_left}) {
        CHECK((c->fixed_frame == 1 && c->moving_frame == 2));
        CHECK((c->fixed_letter == 'E' && c->moving_letter == 'F'));
    }
    CHECK(p.rear_pitch_right.fixed_pin.y() == -w);
    CHECK(p.rear_pitch_right.moving_pin.y() == -w);
    CHECK(p.rear_pitch_left.fixed_pin.y() == w);
    CHECK(p.rear_pitch_left.moving_pin.y() == w);
    CHECK((p.front_pitch.fixed_frame == 4 && p.front_pitch.moving_frame == 5));
    CHECK((p.front_pitch.fixed_letter == 'C' && p.front_pitch.moving_letter == 'D'));
    CHECK(p.front_pitch.fixed_pin.y() == 0.0);
    CHECK(p.front_pitch.moving_pin.y() == 0.0);
    // Fig. 7 by hand: D sits ad above the front pitch axis A = O4, which lies l4 behind O5 (eq. (5)).
    CHECK(p.front_pitch.moving_pin.x() == -m.chain().l4);
    CHECK(p.front_pitch.moving_pin.z() == m.front_pitch().ad);
}
