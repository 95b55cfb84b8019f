// Mechanism: the reference design against the paper's section 5, limits, kinematic calls, cylinder
// lengths and their inverse, and constructor validation. The reference design's pin dimensions are
// not written here (they are being re-synthesised): it is tested through Mechanism::reference() and
// the paper's targets only.

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "asmkin/mechanism.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

const JointRange& range_of(const Mechanism& m, Cylinder c) {
    switch (c) {
        case Cylinder::rear_pitch: return m.joint_ranges().rear_pitch;
        case Cylinder::front_pitch: return m.joint_ranges().front_pitch;
        default: return m.joint_ranges().steer;
    }
}

// A grid of n + 1 points over [lo, hi].
std::vector<double> grid(double lo, double hi, int n) {
    std::vector<double> out;
    for (int k = 0; k <= n; ++k) out.push_back(lo + (hi - lo) * k / n);
    return out;
}

// Section 5's results, and what the design must give for them to hold for the reasons the paper
// states: the ranges end at the stroke (never at a dead centre), the cylinders keep a usable moment arm
// (|dl/dθ| ≥ 0.030 m) over each range, and the neutral position lies inside every stroke.
void check_paper_targets(const Mechanism& m) {
    const JointRanges& r = m.joint_ranges();
    INFO("steer " << r.steer.lo << " .. " << r.steer.hi << ", rear pitch " << r.rear_pitch.lo << " .. "
                  << r.rear_pitch.hi << ", front pitch " << r.front_pitch.lo << " .. " << r.front_pitch.hi);
    // Steer: symmetric, the maximum steer angle beyond 0.4 rad.
    CHECK(r.steer.hi >= 0.40);
    CHECK(close_abs(r.steer.lo, -r.steer.hi, 1e-12));
    // Rear pitch (−0.22, 0.27) rad, front pitch (−0.45, 0.5) rad.
    CHECK(close_abs(r.rear_pitch.lo, -0.22, 0.005));
    CHECK(close_abs(r.rear_pitch.hi, 0.27, 0.005));
    CHECK(close_abs(r.front_pitch.lo, -0.45, 0.005));
    CHECK(close_abs(r.front_pitch.hi, 0.50, 0.005));
    // No range ends at a dead centre.
    for (const JointRange* j : {&r.steer, &r.rear_pitch, &r.front_pitch}) {
        CAPTURE(to_string(j->lo_limit.cylinder), to_string(j->lo_limit.kind), to_string(j->hi_limit.cylinder),
                to_string(j->hi_limit.kind));
        CHECK(j->lo_limit.kind != LimitKind::dead_centre);
        CHECK(j->hi_limit.kind != LimitKind::dead_centre);
    }
    // The paper's cylinder type.
    CHECK(m.cylinder() == CylinderSpec::paper());
    const CylinderSpec& s = m.cylinder();
    for (Cylinder c : all_cylinders) {
        CAPTURE(to_string(c));
        // Neutral strictly inside the stroke, from the pins.
        const double l0 = pin_length(m, c, 0.0);
        CHECK(l0 > s.min_length());
        CHECK(l0 < s.max_length());
        // |moment arm| ≥ 0.030 m on a fine grid over the range; the library's moment arm is dl/dθ of the pins.
        const JointRange& jr = range_of(m, c);
        double smallest = inf_;
        for (double t : grid(jr.lo, jr.hi, 2000)) {
            const double arm = m.linkage(c).moment_arm(t);
            smallest = std::min(smallest, std::abs(arm));
            const double h = 1e-6;
            const double fd = (pin_length(m, c, t + h) - pin_length(m, c, t - h)) / (2 * h);
            if (std::abs(arm - fd) > 1e-8) {
                CAPTURE(t, arm, fd);
                FAIL_CHECK("moment arm differs from the finite difference of the pin length");
            }
        }
        CAPTURE(smallest);
        CHECK(smallest >= 0.030);
    }
}

}  // namespace

TEST_CASE("Mechanism::reference: joint ranges and moment arms against the paper (section 5)",
          "[mechanism][reference][paper]") {
    std::optional<Mechanism> m;
    REQUIRE_NOTHROW(m.emplace(Mechanism::reference()));
    check_paper_targets(*m);
}

TEST_CASE("Mechanism: the paper's targets are attainable (the paper-like test design meets them)",
          "[mechanism][paper]") {
    check_paper_targets(paper_like_parts().make());
}

TEST_CASE("Mechanism: linkages match the pins, ranges straddle 0", "[mechanism]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        for (Cylinder c : all_cylinders) {
            CAPTURE(to_string(c));
            CHECK(close_rel(m.linkage(c).neutral_length(), pin_length(m, c, 0.0), 1e-13));
            const JointRange& r = range_of(m, c);
            CHECK(r.lo < 0.0);
            CHECK(r.hi > 0.0);
            for (double t : grid(-1.0, 1.0, 50)) CHECK(close_rel(m.linkage(c).length(t), pin_length(m, c, t), 1e-12));
        }
        CHECK(m.linkage(Cylinder::steer_right) == m.steer().right_linkage());
        CHECK(m.linkage(Cylinder::steer_left) == m.steer().left_linkage());
        CHECK(m.linkage(Cylinder::rear_pitch) == m.rear_pitch().linkage());
        CHECK(m.linkage(Cylinder::front_pitch) == m.front_pitch().linkage());
        CHECK(m.roll_limits().lo < 0.0);
        CHECK(m.roll_limits().hi > 0.0);
    }
}

TEST_CASE("Mechanism: within_limits and require_within_limits", "[mechanism][limits]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const JointRanges& r = m.joint_ranges();
        const RollLimits& roll = m.roll_limits();

        CHECK(m.within_limits({}));
        CHECK_NOTHROW(m.require_within_limits({}));
        // The range ends are inside (closed intervals).
        const JointAngles lo{r.rear_pitch.lo, r.steer.lo, roll.lo, r.front_pitch.lo};
        const JointAngles hi{r.rear_pitch.hi, r.steer.hi, roll.hi, r.front_pitch.hi};
        CHECK(m.within_limits(lo));
        CHECK(m.within_limits(hi));
        CHECK_NOTHROW(m.require_within_limits(lo));
        CHECK_NOTHROW(m.require_within_limits(hi));

        struct Joint {
            const char* name;
            double JointAngles::*field;
            double lo, hi;
        };
        const std::vector<Joint> joints = {{"theta_r", &JointAngles::theta_r, r.rear_pitch.lo, r.rear_pitch.hi},
                                           {"phi", &JointAngles::phi, r.steer.lo, r.steer.hi},
                                           {"psi", &JointAngles::psi, roll.lo, roll.hi},
                                           {"theta_f", &JointAngles::theta_f, r.front_pitch.lo, r.front_pitch.hi}};
        for (const Joint& j : joints) {
            CAPTURE(j.name);
            for (double bad : {j.hi + 1e-9, j.lo - 1e-9, j.hi + 0.5, j.lo - 0.5}) {
                CAPTURE(bad);
                JointAngles q;
                q.*j.field = bad;
                CHECK_FALSE(m.within_limits(q));
                ASMKIN_CHECK_THROWS_CONTAINING(m.require_within_limits(q), std::domain_error,
                                               std::string(j.name) + " = ");
                ASMKIN_CHECK_THROWS_CONTAINING(m.require_within_limits(q, "[17]"), std::domain_error,
                                               std::string(j.name) + "[17] = ");
            }
            JointAngles q;
            q.*j.field = nan_;
            CHECK_FALSE(m.within_limits(q));
            ASMKIN_CHECK_THROWS_CONTAINING(m.require_within_limits(q), std::invalid_argument, j.name);
            q.*j.field = 0.5 * (j.lo + j.hi);
            CHECK(m.within_limits(q));
        }
    }
}

TEST_CASE("Mechanism: kinematic calls, Limits::raise and ignore", "[mechanism][limits]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const JointRanges& r = m.joint_ranges();
        const JointAngles inside{0.5 * r.rear_pitch.hi, 0.5 * r.steer.lo, 0.1, 0.5 * r.front_pitch.hi};
        const JointAngles outside{r.rear_pitch.hi + 0.05, 0.0, 0.0, 0.0};
        const RearPose pose{1, 2, 3, 0.1, -0.2, 0.3};
        const Eigen::Vector3d p5(0.1, -0.2, 0.3);

        // Inside the ranges: the chain's functions with the mechanism's lengths.
        CHECK(max_abs_diff(m.forward(inside, pose), forward(m.chain(), inside, pose)) == 0.0);
        const auto F = m.frames(inside, pose);
        const auto G = frames(m.chain(), inside, pose);
        for (int k = 0; k < 5; ++k) CHECK(max_abs_diff(F[k], G[k]) == 0.0);
        CHECK(max_abs_diff(m.front_center(inside), front_center(m.chain(), inside)) == 0.0);
        CHECK(max_abs_diff(m.point_in_rear(inside, p5), point_in_rear(m.chain(), inside, p5)) == 0.0);
        CHECK(max_abs_diff(m.point_in_world(inside, p5, pose), point_in_world(m.chain(), inside, p5, pose)) == 0.0);
        // O5 at the neutral position, from the chain lengths.
        const ChainLengths& L = m.chain();
        CHECK(m.front_center({}).x() == Approx(L.l1 + L.l2 + L.l3 + L.l4).epsilon(1e-15));

        // Outside: enforce throws std::domain_error, ignore evaluates the geometry.
        CHECK_THROWS_AS(m.forward(outside), std::domain_error);
        CHECK_THROWS_AS(m.forward(outside, pose, Limits::raise), std::domain_error);
        CHECK_THROWS_AS(m.front_center(outside), std::domain_error);
        CHECK_THROWS_AS(m.point_in_rear(outside, p5), std::domain_error);
        CHECK_THROWS_AS(m.point_in_world(outside, p5, pose), std::domain_error);
        ASMKIN_CHECK_THROWS_CONTAINING(m.forward(outside), std::domain_error, "theta_r");
        CHECK_NOTHROW(m.forward(outside, pose, Limits::ignore));
        CHECK(max_abs_diff(m.forward(outside, pose, Limits::ignore), forward(m.chain(), outside, pose)) == 0.0);
        CHECK(max_abs_diff(m.front_center(outside, Limits::ignore), front_center(m.chain(), outside)) == 0.0);
        CHECK_NOTHROW(m.frames(outside, pose, Limits::ignore));
        CHECK_NOTHROW(m.point_in_rear(outside, p5, Limits::ignore));
        CHECK_NOTHROW(m.point_in_world(outside, p5, pose, Limits::ignore));
        // Outside the roll limits.
        CHECK_THROWS_AS(m.forward({0, 0, m.roll_limits().hi + 0.1, 0}), std::domain_error);
        // Non-finite angles throw std::invalid_argument even when limits are ignored.
        CHECK_THROWS_AS(m.forward({nan_, 0, 0, 0}), std::invalid_argument);
        CHECK_THROWS_AS(m.front_center({0, 0, 0, inf_}, Limits::ignore), std::invalid_argument);
    }
}

TEST_CASE("Mechanism: cylinder_lengths against the pin geometry", "[mechanism]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const JointRanges& r = m.joint_ranges();
        Random rng(61);
        for (int i = 0; i < 200; ++i) {
            const double tr = rng.uniform(r.rear_pitch.lo, r.rear_pitch.hi);
            const double ph = rng.uniform(r.steer.lo, r.steer.hi);
            const double tf = rng.uniform(r.front_pitch.lo, r.front_pitch.hi);
            CAPTURE(tr, ph, tf);
            const CylinderLengths l = m.cylinder_lengths(tr, ph, tf);
            CHECK(close_rel(l.steer_right, pin_length(m, Cylinder::steer_right, ph), 1e-12));
            CHECK(close_rel(l.steer_left, pin_length(m, Cylinder::steer_left, ph), 1e-12));
            CHECK(close_rel(l.rear_pitch, pin_length(m, Cylinder::rear_pitch, tr), 1e-12));
            CHECK(close_rel(l.front_pitch, pin_length(m, Cylinder::front_pitch, tf), 1e-12));
            for (double v : {l.steer_right, l.steer_left, l.rear_pitch, l.front_pitch}) {
                CHECK(m.cylinder().contains(v));
            }
        }
        // Outside a range Limits::ignore evaluates the geometry.
        const double far = r.front_pitch.hi + 0.1;
        const CylinderLengths l = m.cylinder_lengths(0, 0, far, Limits::ignore);
        CHECK(close_rel(l.front_pitch, pin_length(m, Cylinder::front_pitch, far), 1e-12));
        CHECK_THROWS_AS(m.cylinder_lengths(nan_, 0, 0), std::invalid_argument);
    }
}

TEST_CASE("Mechanism: joint_angle inverts cylinder_lengths", "[mechanism]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const JointRanges& r = m.joint_ranges();
        for (double f : grid(0.98 * r.steer.lo, 0.98 * r.steer.hi, 60)) {
            for (double tr : {0.98 * r.rear_pitch.lo, 0.0, 0.5 * r.rear_pitch.hi, 0.98 * r.rear_pitch.hi}) {
                const double tf = 0.7 * (f >= 0 ? r.front_pitch.hi : r.front_pitch.lo) * std::abs(f) / r.steer.hi;
                CAPTURE(f, tr, tf);
                const CylinderLengths l = m.cylinder_lengths(tr, f, tf);
                CHECK(close_abs(m.joint_angle(Cylinder::steer_right, l.steer_right), f, 1e-10));
                CHECK(close_abs(m.joint_angle(Cylinder::steer_left, l.steer_left), f, 1e-10));
                CHECK(close_abs(m.joint_angle(Cylinder::rear_pitch, l.rear_pitch), tr, 1e-10));
                CHECK(close_abs(m.joint_angle(Cylinder::front_pitch, l.front_pitch), tf, 1e-10));
                CHECK(close_abs(m.joint_angle(Cylinder::steer_right, l.steer_right, Limits::nan), f, 1e-10));
            }
        }
        // From pin lengths computed in the test.
        for (Cylinder c : all_cylinders) {
            const JointRange& jr = range_of(m, c);
            for (double t : grid(0.99 * jr.lo, 0.99 * jr.hi, 40)) {
                CAPTURE(to_string(c), t);
                CHECK(close_abs(m.joint_angle(c, pin_length(m, c, t)), t, 1e-10));
            }
        }
    }
}

TEST_CASE("Mechanism: joint_angle outside the stroke or the range", "[mechanism][limits]") {
    for (const auto& entry : test_mechanisms()) {
        const Mechanism& m = entry.second;
        CAPTURE(entry.first);
        const CylinderSpec& s = m.cylinder();

        {  // outside the stroke: std::domain_error, or NaN
            for (Cylinder c : all_cylinders) {
                CAPTURE(to_string(c));
                for (double l : {s.min_length() - 1e-6, s.max_length() + 1e-6, 0.0, -0.1, 1.0}) {
                    CAPTURE(l);
                    CHECK_THROWS_AS(m.joint_angle(c, l), std::domain_error);
                    CHECK(std::isnan(m.joint_angle(c, l, Limits::nan)));
                }
                ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, 0.1), std::domain_error, to_string(c) + " = 0.1");
                ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, 0.1, Limits::raise, "my_length"), std::domain_error,
                                               "my_length = 0.1");
                ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, 0.1), std::domain_error, "stroke");
                // Non-finite: invalid_argument when raising, NaN when masking.
                CHECK_THROWS_AS(m.joint_angle(c, nan_), std::invalid_argument);
                CHECK_THROWS_AS(m.joint_angle(c, inf_), std::invalid_argument);
                CHECK(std::isnan(m.joint_angle(c, nan_, Limits::nan)));
            }
        }
        {  // steer: a length within the stroke that maps outside the steer range
            // At a range end the limiting steer cylinder is at its stroke limit; the other one is not, so
            // the remaining stretch of its stroke corresponds to angles beyond the range.
            const JointRange& r = m.joint_ranges().steer;
            int cases = 0;
            for (Cylinder c : {Cylinder::steer_right, Cylinder::steer_left}) {
                for (double end : {r.lo, r.hi}) {
                    const double at_end = pin_length(m, c, end);
                    // The stroke limit on the far side of this end for this cylinder.
                    const double slope = pin_length(m, c, end + 1e-6) - pin_length(m, c, end - 1e-6);
                    const bool beyond_grows = (end > 0) == (slope > 0);
                    const double limit = beyond_grows ? s.max_length() : s.min_length();
                    CAPTURE(to_string(c), end, at_end, limit);
                    if (std::abs(at_end - limit) < 1e-6) continue;  // this cylinder is the one that limits
                    ++cases;
                    CHECK_THROWS_AS(m.joint_angle(c, limit), std::domain_error);
                    ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, limit), std::domain_error, "joint range");
                    CHECK(std::isnan(m.joint_angle(c, limit, Limits::nan)));
                    // Just inside the range end it works.
                    const double inside = 0.999 * end;
                    CHECK(close_abs(m.joint_angle(c, pin_length(m, c, inside)), inside, 1e-10));
                }
            }
            CHECK(cases >= 1);
        }
    }
}

TEST_CASE("Mechanism: constructor validation names the field", "[mechanism][errors]") {
    const Parts good = paper_like_parts();
    CHECK_NOTHROW(good.make());

    struct Field {
        const char* name;
        std::function<void(Parts&, double)> set;
    };
    const std::vector<Field> fields = {
        {"ChainLengths.l1", [](Parts& p, double v) { p.chain.l1 = v; }},
        {"ChainLengths.l2", [](Parts& p, double v) { p.chain.l2 = v; }},
        {"ChainLengths.l3", [](Parts& p, double v) { p.chain.l3 = v; }},
        {"ChainLengths.l4", [](Parts& p, double v) { p.chain.l4 = v; }},
        {"SteerGeometry.ab", [](Parts& p, double v) { p.steer.ab = v; }},
        {"SteerGeometry.cd", [](Parts& p, double v) { p.steer.cd = v; }},
        {"SteerGeometry.ge", [](Parts& p, double v) { p.steer.ge = v; }},
        {"SteerGeometry.gf", [](Parts& p, double v) { p.steer.gf = v; }},
        {"RearPitchGeometry.ab", [](Parts& p, double v) { p.rear.ab = v; }},
        {"RearPitchGeometry.af", [](Parts& p, double v) { p.rear.af = v; }},
        {"RearPitchGeometry.bc", [](Parts& p, double v) { p.rear.bc = v; }},
        {"RearPitchGeometry.cd", [](Parts& p, double v) { p.rear.cd = v; }},
        {"RearPitchGeometry.de", [](Parts& p, double v) { p.rear.de = v; }},
        {"FrontPitchGeometry.ab", [](Parts& p, double v) { p.front.ab = v; }},
        {"FrontPitchGeometry.bc", [](Parts& p, double v) { p.front.bc = v; }},
        {"FrontPitchGeometry.ad", [](Parts& p, double v) { p.front.ad = v; }},
        {"CylinderSpec.retracted_length", [](Parts& p, double v) { p.cylinder.retracted_length = v; }},
        {"CylinderSpec.stroke", [](Parts& p, double v) { p.cylinder.stroke = v; }},
    };
    for (const Field& f : fields) {
        for (double bad : {0.0, -0.01, nan_, inf_}) {
            CAPTURE(f.name, bad);
            Parts p = good;
            f.set(p, bad);
            ASMKIN_CHECK_THROWS_CONTAINING(p.make(), std::invalid_argument, f.name);
        }
    }
}

TEST_CASE("Mechanism: neutral position above the stroke throws", "[mechanism][errors]") {
    Parts p = paper_like_parts();
    p.cylinder = CylinderSpec{0.02, 0.01};  // every neutral length is far above 0.03
    CHECK_THROWS_AS(p.make(), std::invalid_argument);
}

TEST_CASE("Mechanism: neutral position exactly at a stroke end is not strictly inside", "[mechanism][errors]") {
    // mechanism.hpp: the constructor "validates ... that the neutral position lies strictly inside every
    // stroke". Put the shortest neutral length exactly at the retracted length.
    const Mechanism base = paper_like_parts().make();
    double shortest = inf_;
    for (Cylinder c : all_cylinders) shortest = std::min(shortest, base.linkage(c).neutral_length());
    Parts p = paper_like_parts();
    p.cylinder = CylinderSpec{shortest, 0.2};
    CAPTURE(shortest);
    CHECK_THROWS_AS(p.make(), std::invalid_argument);
}

TEST_CASE("Mechanism: bad RollLimits throw std::invalid_argument", "[mechanism][errors]") {
    const std::vector<RollLimits> bad = {{0.1, 0.5},  {-0.5, -0.1}, {0.0, 0.0},   {-4.0, 0.5},
                                         {-0.5, 4.0}, {nan_, 0.5},  {-0.5, nan_}, {-inf_, 0.5}};
    for (const RollLimits& r : bad) {
        CAPTURE(r.lo, r.hi);
        CHECK_THROWS_AS(r.validate(), std::invalid_argument);
        Parts p = paper_like_parts();
        p.roll = r;
        ASMKIN_CHECK_THROWS_CONTAINING(p.make(), std::invalid_argument, "RollLimits");
    }
    for (const RollLimits& r : std::vector<RollLimits>{{-pi, pi}, {0.0, 0.3}, {-0.3, 0.0}, {-0.5, 0.5}}) {
        CAPTURE(r.lo, r.hi);
        CHECK_NOTHROW(r.validate());
        Parts p = paper_like_parts();
        p.roll = r;
        CHECK_NOTHROW(p.make());
        CHECK(p.make().roll_limits() == r);
    }
}

TEST_CASE("Mechanism: rebuilt from its own parts it is equal", "[mechanism]") {
    for (const auto& entry : test_mechanisms()) {
        CAPTURE(entry.first);
        const Mechanism& m = entry.second;
        const Mechanism copy = Parts::of(m).make();
        CHECK(copy == m);
        CHECK(copy.joint_ranges().steer == m.joint_ranges().steer);
        CHECK(copy.joint_ranges().rear_pitch == m.joint_ranges().rear_pitch);
        CHECK(copy.joint_ranges().front_pitch == m.joint_ranges().front_pitch);
    }
}

TEST_CASE("Mechanism: accessors and equality", "[mechanism]") {
    const Parts p = paper_like_parts();
    const Mechanism m = p.make();
    CHECK(m.chain() == p.chain);
    CHECK(m.steer() == p.steer);
    CHECK(m.rear_pitch() == p.rear);
    CHECK(m.front_pitch() == p.front);
    CHECK(m.cylinder() == p.cylinder);
    CHECK(m.roll_limits() == p.roll);
    Parts q = p;
    q.chain.l1 *= 1.01;
    CHECK(q.make() != m);
    q = p;
    q.roll = {-0.1, 0.1};
    CHECK(q.make() != m);
    // The ranges are computed at construction and are those of joint_range on the linkages.
    const JointRange steer = joint_range({{Cylinder::steer_right, m.linkage(Cylinder::steer_right)},
                                          {Cylinder::steer_left, m.linkage(Cylinder::steer_left)}},
                                         m.cylinder());
    CHECK(steer == m.joint_ranges().steer);
}
