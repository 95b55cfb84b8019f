// articulation.hpp: the operating modes of section 2 on an Articulation's state. What each mode allows
// (docs/modes.md), that mode changes keep the state, command by angle and by length, float clamping at
// the range ends and the roll stops, and the oil volumes of a motion against π/4·D²·Δl.

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "asmkin/articulation.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

constexpr double bore = 0.040;
constexpr double rod = 0.022;

Mechanism plain_mechanism() { return paper_like_parts().make(); }

Mechanism hydraulic_mechanism() {
    Parts p = paper_like_parts();
    p.cylinder = CylinderSpec{0.150, 0.053, bore, rod};
    return p.make();
}

void check_state(const Articulation& a, const JointAngles& q) {
    CHECK(a.joints() == q);
    const CylinderLengths l = a.cylinder_lengths();
    const Mechanism& m = a.mechanism();
    CHECK(l.steer_right == Approx(pin_length(m, Cylinder::steer_right, q.phi)).epsilon(1e-12));
    CHECK(l.steer_left == Approx(pin_length(m, Cylinder::steer_left, q.phi)).epsilon(1e-12));
    CHECK(l.rear_pitch == Approx(pin_length(m, Cylinder::rear_pitch, q.theta_r)).epsilon(1e-12));
    CHECK(l.front_pitch == Approx(pin_length(m, Cylinder::front_pitch, q.theta_f)).epsilon(1e-12));
}

Command with(const std::string& name, double value) {
    Command c;
    if (name == "theta_r") c.theta_r = value;
    if (name == "phi") c.phi = value;
    if (name == "theta_f") c.theta_f = value;
    if (name == "rear_pitch") c.rear_pitch = value;
    if (name == "steer_right") c.steer_right = value;
    if (name == "steer_left") c.steer_left = value;
    if (name == "front_pitch") c.front_pitch = value;
    return c;
}

ImposedMotion imposed(const std::string& name, double value) {
    ImposedMotion i;
    if (name == "theta_r") i.theta_r = value;
    if (name == "phi") i.phi = value;
    if (name == "psi") i.psi = value;
    if (name == "theta_f") i.theta_f = value;
    return i;
}

}  // namespace

TEST_CASE("Articulation: starts at the neutral position, in lock by default", "[articulation]") {
    const Articulation a(plain_mechanism());
    CHECK(a.mode() == Mode::lock);
    check_state(a, JointAngles{});
    CHECK(a.mechanism() == plain_mechanism());
    CHECK(Articulation(plain_mechanism(), Mode::float_).mode() == Mode::float_);
    CHECK(to_string(Mode::float_) == "float");
    CHECK(to_string(Mode::lock) == "lock");
    CHECK(to_string(Mode::active) == "active");
    CHECK(to_string(RangeEnd::lo) == "lo");
    CHECK(to_string(RangeEnd::hi) == "hi");
}

TEST_CASE("Articulation: mode transitions keep the state", "[articulation][modes]") {
    Articulation a(plain_mechanism(), Mode::active);
    Command c;
    c.theta_r = 0.1;
    c.phi = -0.2;
    c.theta_f = 0.3;
    a.command(c);
    a.impose(imposed("psi", 0.25));
    const JointAngles q{0.1, -0.2, 0.25, 0.3};
    check_state(a, q);
    for (Mode next : {Mode::lock, Mode::float_, Mode::active, Mode::float_, Mode::lock, Mode::active, Mode::lock}) {
        a.set_mode(next);
        CHECK(a.mode() == next);
        check_state(a, q);
    }
}

TEST_CASE("Articulation: command by angle and by length agree", "[articulation][command]") {
    const Mechanism m = plain_mechanism();
    const JointRanges& r = m.joint_ranges();
    for (double f : {-0.9, -0.5, 0.0, 0.4, 0.95}) {
        const double theta_r = f * (f < 0 ? -r.rear_pitch.lo : r.rear_pitch.hi);
        const double phi = f * (f < 0 ? -r.steer.lo : r.steer.hi);
        const double theta_f = f * (f < 0 ? -r.front_pitch.lo : r.front_pitch.hi);
        const CylinderLengths l = m.cylinder_lengths(theta_r, phi, theta_f);
        INFO("fraction " << f);

        Articulation by_angle(m, Mode::active);
        Command ca;
        ca.theta_r = theta_r;
        ca.phi = phi;
        ca.theta_f = theta_f;
        const MotionResult ra = by_angle.command(ca);
        CHECK(ra.joints == (JointAngles{theta_r, phi, 0.0, theta_f}));
        CHECK(ra.stops.empty());
        CHECK_FALSE(ra.oil_volumes.has_value());  // no diameters given

        for (const char* steer : {"steer_right", "steer_left", "both"}) {
            Articulation by_length(m, Mode::active);
            Command cl;
            cl.rear_pitch = l.rear_pitch;
            cl.front_pitch = l.front_pitch;
            if (std::string(steer) != "steer_left") cl.steer_right = l.steer_right;
            if (std::string(steer) != "steer_right") cl.steer_left = l.steer_left;
            const MotionResult rl = by_length.command(cl);
            INFO(steer);
            CHECK(rl.joints.theta_r == Approx(theta_r).margin(1e-10));
            CHECK(rl.joints.phi == Approx(phi).margin(1e-10));
            CHECK(rl.joints.theta_f == Approx(theta_f).margin(1e-10));
            CHECK(rl.cylinder_lengths.steer_right == Approx(l.steer_right).margin(1e-12));
            CHECK(rl.cylinder_lengths.steer_left == Approx(l.steer_left).margin(1e-12));
            CHECK(rl.cylinder_lengths.rear_pitch == Approx(l.rear_pitch).margin(1e-12));
            CHECK(rl.cylinder_lengths.front_pitch == Approx(l.front_pitch).margin(1e-12));
        }
        // Angle and length together, consistent.
        Articulation both(m, Mode::active);
        Command cb;
        cb.phi = phi;
        cb.steer_right = l.steer_right;
        cb.steer_left = l.steer_left;
        CHECK(both.command(cb).joints.phi == phi);
    }
}

TEST_CASE("Articulation: command moves only the joints named", "[articulation][command]") {
    Articulation a(plain_mechanism(), Mode::active);
    a.command(with("theta_f", 0.2));
    a.command(with("phi", 0.1));
    check_state(a, JointAngles{0.0, 0.1, 0.0, 0.2});
    const double l = a.cylinder_lengths().rear_pitch + 0.004;
    a.command(with("rear_pitch", l));
    CHECK(a.joints().phi == 0.1);
    CHECK(a.joints().theta_f == 0.2);
    CHECK(a.cylinder_lengths().rear_pitch == Approx(l).margin(1e-12));
}

TEST_CASE("Articulation: command errors name the argument and leave the state", "[articulation][command][errors]") {
    const Mechanism m = plain_mechanism();
    Articulation a(m, Mode::active);
    a.command(with("theta_f", 0.1));
    const JointAngles before = a.joints();
    const JointRanges& r = m.joint_ranges();

    ASMKIN_CHECK_THROWS_CONTAINING(a.command(with("theta_r", r.rear_pitch.lo - 0.01)), std::domain_error,
                                   "outside the rear pitch (theta_r) range");
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(with("front_pitch", 0.149)), std::domain_error,
                                   "front_pitch = 0.149: outside the stroke [0.15, 0.203] m");
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(with("steer_left", 0.21)), std::domain_error, "steer_left = 0.21");
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(with("theta_f", nan_)), std::invalid_argument, "theta_f = nan");
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(with("rear_pitch", nan_)), std::invalid_argument, "rear_pitch = nan");

    // Two steer lengths of different angles.
    const CylinderLengths l1 = m.cylinder_lengths(0, 0.1, 0), l2 = m.cylinder_lengths(0, 0.2, 0);
    Command bad;
    bad.steer_right = l1.steer_right;
    bad.steer_left = l2.steer_left;
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(bad), std::invalid_argument, "describe different steer angles");
    Command bad2;
    bad2.theta_r = 0.1;
    bad2.rear_pitch = m.cylinder_lengths(0.05, 0, 0).rear_pitch;
    ASMKIN_CHECK_THROWS_CONTAINING(a.command(bad2), std::invalid_argument, "theta_r = 0.1 and rear_pitch");

    // All at once or not at all: a good target with a bad one moves nothing.
    Command mixed;
    mixed.theta_r = 0.1;
    mixed.theta_f = 5.0;
    CHECK_THROWS_AS(a.command(mixed), std::domain_error);
    CHECK(a.joints() == before);
}

TEST_CASE("Articulation: every forbidden action raises ModeError naming mode and joint",
          "[articulation][modes][errors]") {
    const Mechanism m = plain_mechanism();
    const CylinderLengths l0 = m.cylinder_lengths(0, 0, 0);
    struct Target {
        const char* arg;
        double value;
        Joint joint;
    };
    const std::vector<Target> commands = {{"theta_r", 0.05, Joint::rear_pitch},
                                          {"phi", 0.05, Joint::steer},
                                          {"theta_f", 0.05, Joint::front_pitch},
                                          {"rear_pitch", l0.rear_pitch, Joint::rear_pitch},
                                          {"steer_right", l0.steer_right, Joint::steer},
                                          {"steer_left", l0.steer_left, Joint::steer},
                                          {"front_pitch", l0.front_pitch, Joint::front_pitch}};
    for (Mode mode : {Mode::lock, Mode::float_}) {
        for (const Target& t : commands) {
            Articulation a(m, mode);
            const auto e = exception_of<ModeError>([&] { a.command(with(t.arg, t.value)); });
            INFO(to_string(mode) << " command " << t.arg);
            REQUIRE(e.has_value());
            CHECK(e->mode() == mode);
            CHECK(e->joint() == t.joint);
            const std::string what = e->what();
            CHECK(contains(what, to_string(mode) + " mode"));
            CHECK(contains(what, "joint " + angle_symbol(t.joint)));
            CHECK(contains(what, std::string("command(") + t.arg + "="));
            check_state(a, JointAngles{});
        }
    }
    for (Mode mode : {Mode::lock, Mode::active}) {
        for (const char* arg : {"theta_r", "phi", "theta_f"}) {
            Articulation a(m, mode);
            const auto e = exception_of<ModeError>([&] { a.impose(imposed(arg, 0.05)); });
            INFO(to_string(mode) << " impose " << arg);
            REQUIRE(e.has_value());
            CHECK(e->mode() == mode);
            CHECK(angle_symbol(e->joint()) == arg);
            const std::string what = e->what();
            CHECK(contains(what, to_string(mode) + " mode"));
            CHECK(contains(what, std::string("joint ") + arg));
            CHECK(contains(what, std::string("impose(") + arg + "=0.05)"));
            check_state(a, JointAngles{});
        }
    }
    // A ModeError is a std::logic_error.
    Articulation a(m);
    CHECK_THROWS_AS(a.command(with("phi", 0.1)), std::logic_error);
    // The roll together with a hydraulic joint: nothing moves.
    ImposedMotion both;
    both.psi = 0.2;
    both.theta_f = 0.1;
    CHECK_THROWS_AS(a.impose(both), ModeError);
    check_state(a, JointAngles{});
}

TEST_CASE("Articulation: the roll is passive in every mode", "[articulation][modes]") {
    for (Mode mode : {Mode::lock, Mode::active, Mode::float_}) {
        Articulation a(plain_mechanism(), mode);
        const MotionResult r = a.impose(imposed("psi", -0.3));
        CHECK(r.joints == (JointAngles{0.0, 0.0, -0.3, 0.0}));
        CHECK(r.stops.empty());
        // Past the roll stop (RollLimits{-0.5, 0.5}): stops there, reported without a cylinder.
        const MotionResult s = a.impose(imposed("psi", 0.8));
        CHECK(s.joints.psi == 0.5);
        REQUIRE(s.stops.size() == 1);
        CHECK(s.stops[0] == (JointStop{Joint::roll, RangeEnd::hi, 0.8, 0.5, std::nullopt}));
        const MotionResult t = a.impose(imposed("psi", -2.0));
        CHECK(t.joints.psi == -0.5);
        REQUIRE(t.stops.size() == 1);
        CHECK(t.stops[0].end == RangeEnd::lo);
        CHECK_FALSE(t.stops[0].limit.has_value());
    }
}

TEST_CASE("Articulation: float lets every joint follow, stopping at the range ends", "[articulation][modes]") {
    const Mechanism m = plain_mechanism();
    const JointRanges& r = m.joint_ranges();
    Articulation a(m, Mode::float_);

    const MotionResult inside = a.impose({0.1, -0.2, 0.05, 0.3});
    CHECK(inside.joints == (JointAngles{0.1, -0.2, 0.05, 0.3}));
    CHECK(inside.stops.empty());

    // Past the upper end of the front pitch: stops at hi, where the front pitch cylinder is fully retracted
    // for this design (test_support.hpp), reported with that RangeLimit.
    ImposedMotion up;
    up.theta_f = r.front_pitch.hi + 0.3;
    const MotionResult s = a.impose(up);
    CHECK(s.joints.theta_f == r.front_pitch.hi);
    REQUIRE(s.stops.size() == 1);
    CHECK(s.stops[0].joint == Joint::front_pitch);
    CHECK(s.stops[0].end == RangeEnd::hi);
    CHECK(s.stops[0].requested == r.front_pitch.hi + 0.3);
    CHECK(s.stops[0].reached == r.front_pitch.hi);
    REQUIRE(s.stops[0].limit.has_value());
    CHECK(*s.stops[0].limit == r.front_pitch.hi_limit);
    CHECK(*s.stops[0].limit == (RangeLimit{Cylinder::front_pitch, LimitKind::min_length}));
    CHECK(s.cylinder_lengths.front_pitch == Approx(m.cylinder().min_length()).margin(1e-12));
    // The other joints kept their angles.
    CHECK(s.joints.theta_r == 0.1);
    CHECK(s.joints.phi == -0.2);
    CHECK(s.joints.psi == 0.05);

    // Several joints past their ends at once, in the order theta_r, phi, psi, theta_f.
    const MotionResult many = a.impose({r.rear_pitch.lo - 1.0, r.steer.hi + 1.0, -3.0, r.front_pitch.lo - 0.01});
    CHECK(many.joints == (JointAngles{r.rear_pitch.lo, r.steer.hi, -0.5, r.front_pitch.lo}));
    REQUIRE(many.stops.size() == 4);
    CHECK(many.stops[0] ==
          (JointStop{Joint::rear_pitch, RangeEnd::lo, r.rear_pitch.lo - 1.0, r.rear_pitch.lo, r.rear_pitch.lo_limit}));
    CHECK(many.stops[1] == (JointStop{Joint::steer, RangeEnd::hi, r.steer.hi + 1.0, r.steer.hi, r.steer.hi_limit}));
    CHECK(many.stops[2] == (JointStop{Joint::roll, RangeEnd::lo, -3.0, -0.5, std::nullopt}));
    CHECK(many.stops[3] == (JointStop{Joint::front_pitch, RangeEnd::lo, r.front_pitch.lo - 0.01, r.front_pitch.lo,
                                      r.front_pitch.lo_limit}));
    // This design's ends (test_support.hpp): rear pitch and front pitch fully extended at lo, steer ended
    // by a steer cylinder fully retracted.
    CHECK(many.stops[0].limit->kind == LimitKind::max_length);
    CHECK(many.stops[1].limit->kind == LimitKind::min_length);
    CHECK(many.stops[3].limit->kind == LimitKind::max_length);
    CHECK(many.cylinder_lengths.rear_pitch == Approx(m.cylinder().max_length()).margin(1e-12));

    // An angle exactly at an end is reached without a stop.
    ImposedMotion at_end;
    at_end.phi = r.steer.lo;
    const MotionResult e = a.impose(at_end);
    CHECK(e.stops.empty());
    CHECK(e.joints.phi == r.steer.lo);

    ASMKIN_CHECK_THROWS_CONTAINING(a.impose(imposed("theta_r", nan_)), std::invalid_argument, "theta_r = nan");
}

TEST_CASE("Articulation: oil volumes of a motion, per cylinder and in total", "[articulation][oil]") {
    const Mechanism m = hydraulic_mechanism();
    const double Ap = pi / 4 * bore * bore, Aa = pi / 4 * (bore * bore - rod * rod);
    Articulation a(m, Mode::active);
    const JointAngles q{0.12, 0.2, 0.0, -0.3};
    const MotionResult r = a.command({q.theta_r, q.phi, q.theta_f, {}, {}, {}, {}});
    REQUIRE(r.oil_volumes.has_value());
    const OilVolumes& o = *r.oil_volumes;
    const double d_right = pin_length(m, Cylinder::steer_right, q.phi) - pin_length(m, Cylinder::steer_right, 0.0);
    const double d_left = pin_length(m, Cylinder::steer_left, q.phi) - pin_length(m, Cylinder::steer_left, 0.0);
    const double d_rear = pin_length(m, Cylinder::rear_pitch, q.theta_r) - pin_length(m, Cylinder::rear_pitch, 0.0);
    const double d_front = pin_length(m, Cylinder::front_pitch, q.theta_f) - pin_length(m, Cylinder::front_pitch, 0.0);
    CHECK(o.steer_right.cap == Approx(Ap * d_right).epsilon(1e-9));
    CHECK(o.steer_right.rod == Approx(-Aa * d_right).epsilon(1e-9));
    CHECK(o.steer_left.cap == Approx(Ap * d_left).epsilon(1e-9));
    CHECK(o.steer_left.rod == Approx(-Aa * d_left).epsilon(1e-9));
    CHECK(o.rear_pitch.cap == Approx(Ap * d_rear).epsilon(1e-9));  // one of the pair
    CHECK(o.rear_pitch_total().cap == Approx(2 * Ap * d_rear).epsilon(1e-9));
    CHECK(o.rear_pitch_total().rod == Approx(-2 * Aa * d_rear).epsilon(1e-9));
    CHECK(o.front_pitch.cap == Approx(Ap * d_front).epsilon(1e-9));
    CHECK(o.front_pitch.rod == Approx(-Aa * d_front).epsilon(1e-9));
    CHECK(o.total().cap == Approx(Ap * (d_right + d_left + 2 * d_rear + d_front)).epsilon(1e-9));
    // Left turn: BC extends (oil into its cap side), AD retracts (oil into its rod side).
    CHECK(o.steer_right.cap > 0.0);
    CHECK(o.steer_left.rod > 0.0);

    // Back to neutral in float (imposed): the same volumes with the opposite sign.
    a.set_mode(Mode::float_);
    const MotionResult back = a.impose({0.0, 0.0, 0.0, 0.0});
    REQUIRE(back.oil_volumes.has_value());
    CHECK(back.oil_volumes->total().cap == Approx(-o.total().cap).epsilon(1e-9));
    CHECK(back.oil_volumes->front_pitch.rod == Approx(-o.front_pitch.rod).epsilon(1e-9));

    // The roll moves no oil.
    const MotionResult roll = a.impose(imposed("psi", 0.3));
    REQUIRE(roll.oil_volumes.has_value());
    CHECK(roll.oil_volumes->total().cap == 0.0);
    CHECK(roll.oil_volumes->total().rod == 0.0);
}
