// joint_range: hand-built linkages with known ranges, a brute-force scan-and-bisect reference, the
// limits reported, and errors. Also the reference mechanism's range ends against the stroke.

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

double pin_length(const Pins& p, double t) { return (p.fixed - rotate2(t, p.moving)).norm(); }
// d(l²)/dθ from the pins: −2 (a − R b)·(R b)' with (R b)' = R(θ)(−b_y, b_x).
double pin_dlsq(const Pins& p, double t) {
    const Eigen::Vector2d rb = rotate2(t, p.moving);
    const Eigen::Vector2d drb(-rb.y(), rb.x());
    return -2.0 * (p.fixed - rb).dot(drb);
}

struct End {
    double angle;
    LimitKind kind;
};

// Walk from 0 towards `side` in small steps until the length leaves the stroke or dl/dθ changes sign,
// then bisect the step.
End scan_end(const Pins& p, const CylinderSpec& spec, int side) {
    const double d0 = pin_dlsq(p, 0.0);
    auto stopped = [&](double t) {
        const double l = pin_length(p, t);
        return l < spec.min_length() || l > spec.max_length() || pin_dlsq(p, t) * d0 <= 0.0;
    };
    const double h = 1e-3;
    double inside = 0.0, outside = side * h;
    while (!stopped(outside)) {
        inside = outside;
        outside += side * h;
    }
    for (int i = 0; i < 200 && std::abs(outside - inside) > 1e-15; ++i) {
        const double mid = 0.5 * (inside + outside);
        (stopped(mid) ? outside : inside) = mid;
    }
    const double t = 0.5 * (inside + outside);
    const double l = pin_length(p, outside);
    LimitKind kind;
    if (pin_dlsq(p, outside) * d0 <= 0.0 && l >= spec.min_length() && l <= spec.max_length()) {
        kind = LimitKind::dead_centre;
    } else {
        kind = l > spec.max_length() ? LimitKind::max_length : LimitKind::min_length;
    }
    return {t, kind};
}

const CylinderSpec spec = CylinderSpec::paper();  // [0.150, 0.203] m

// l² = 0.025 − 0.015 sin θ: shortens as θ grows; reaches 0.150 at sin θ = 1/6; longest 0.2 < 0.203.
const Pins pins_a{{-0.15, 0.0}, {0.0, 0.05}};
// l² = 0.0314 − 0.017 sin θ: reaches 0.203 at sin θ = (0.0314 − 0.203²)/0.017, 0.150 at (0.0314 − 0.0225)/0.017.
const Pins pins_b{{-0.17, 0.0}, {0.0, 0.05}};
// The mirror of pins_a: l² = 0.025 + 0.015 sin θ.
const Pins pins_c{{-0.15, 0.0}, {0.0, -0.05}};

CylinderLinkage linkage_of(const Pins& p) { return CylinderLinkage::from_pins(p.fixed, p.moving); }

}  // namespace

TEST_CASE("joint_range: single cylinder ending at the stroke and at a dead centre", "[joint_range]") {
    const JointRange r = joint_range({{Cylinder::rear_pitch, linkage_of(pins_a)}}, spec);
    CHECK(r.hi == Approx(std::asin(1.0 / 6.0)).epsilon(1e-12));
    CHECK(r.hi_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::min_length});
    // The cylinder never reaches 0.203: the range ends at its dead centre θ = −π/2.
    CHECK(r.lo == Approx(-pi / 2).epsilon(1e-12));
    CHECK(r.lo_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::dead_centre});
    CHECK(pin_length(pins_a, r.hi) == Approx(0.150).epsilon(1e-12));
    CHECK(r.contains(0.0));
    CHECK(r.contains(r.lo));
    CHECK(r.contains(r.hi));
    CHECK_FALSE(r.contains(r.hi + 1e-9));
    CHECK_FALSE(r.contains(r.lo - 1e-9));

    const JointRange m = joint_range({{Cylinder::front_pitch, linkage_of(pins_c)}}, spec);
    CHECK(m.lo == Approx(-std::asin(1.0 / 6.0)).epsilon(1e-12));
    CHECK(m.lo_limit == RangeLimit{Cylinder::front_pitch, LimitKind::min_length});
    CHECK(m.hi == Approx(pi / 2).epsilon(1e-12));
    CHECK(m.hi_limit == RangeLimit{Cylinder::front_pitch, LimitKind::dead_centre});
}

TEST_CASE("joint_range: single cylinder ending at both stroke limits", "[joint_range]") {
    const JointRange r = joint_range({{Cylinder::front_pitch, linkage_of(pins_b)}}, spec);
    CHECK(r.lo == Approx(std::asin((0.0314 - 0.203 * 0.203) / 0.017)).epsilon(1e-12));
    CHECK(r.lo_limit == RangeLimit{Cylinder::front_pitch, LimitKind::max_length});
    CHECK(r.hi == Approx(std::asin((0.0314 - 0.0225) / 0.017)).epsilon(1e-12));
    CHECK(r.hi_limit == RangeLimit{Cylinder::front_pitch, LimitKind::min_length});
    CHECK(pin_length(pins_b, r.lo) == Approx(0.203).epsilon(1e-12));
    CHECK(pin_length(pins_b, r.hi) == Approx(0.150).epsilon(1e-12));
}

TEST_CASE("joint_range: a stroke end at the branch's extreme length is a stroke limit at the dead centre (N-7)",
          "[joint_range]") {
    // pins_a is longest, √(0.025 + 0.015) = 0.2 m, at its dead centre θ = −π/2. A stroke ending exactly at
    // the computed longest length reaches it there: the range ends at the dead centre, labelled by the
    // stroke limit; the crossing of l = l_max moves off the dead centre as √Δc, so within
    // √(2·2ε) ≈ 3e-8 rad (docs/errors.md N-3). An ulp longer stroke never reaches l_max: a dead centre.
    const CylinderLinkage L = linkage_of(pins_a);
    const double l_top = L.max_length();
    CHECK(std::abs(l_top - 0.2) <= 2 * std::numeric_limits<double>::epsilon() * 0.2);
    const double retracted = 0.15;
    const CylinderSpec tie{retracted, l_top - retracted};  // l_top − 0.15 is exact (Sterbenz), so is the sum
    REQUIRE(tie.max_length() == l_top);
    const JointRange r = joint_range({{Cylinder::rear_pitch, L}}, tie);
    CHECK(r.lo_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::max_length});
    CHECK(std::abs(r.lo + pi / 2) <= 3e-8);

    const CylinderSpec longer{retracted, std::nextafter(l_top, 1.0) - retracted};
    REQUIRE(longer.max_length() > l_top);
    const JointRange d = joint_range({{Cylinder::rear_pitch, L}}, longer);
    CHECK(d.lo_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::dead_centre});
    CHECK(d.lo == L.branch().lo);
    CHECK(std::abs(d.lo + pi / 2) <= 1e-15);

    const CylinderSpec shorter{retracted, std::nextafter(l_top, 0.0) - retracted};
    const JointRange s = joint_range({{Cylinder::rear_pitch, L}}, shorter);
    CHECK(s.lo_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::max_length});
    CHECK(s.lo >= d.lo);
    CHECK(std::abs(s.lo + pi / 2) <= 3e-8);
    CHECK(pin_length(pins_a, s.lo) == Approx(shorter.max_length()).epsilon(1e-14));
}

TEST_CASE("joint_range: a neutral length inside the stroke by rounding only is refused (N-8, fuzz F10)",
          "[joint_range]") {
    // l(0) = |(−0.15, 0.02) − (0.05, 0.07)| = √0.0425 m. A stroke ending one ulp above it leaves the joint
    // |Δl / (dl/dθ)| ≈ 1e-16 rad on that side, below rounding: its end computed as 0 rad, which broke
    // lo < 0 < hi. Such a neutral length is refused like one at the stroke end.
    const Pins p{{-0.15, 0.02}, {0.05, 0.07}};
    const CylinderLinkage L = linkage_of(p);
    const double l0 = std::sqrt(0.0425);
    CHECK(std::abs(L.neutral_length() - l0) <= 1e-16);
    const double top = std::nextafter(L.neutral_length(), 1.0);
    const CylinderSpec tight{0.1, top - 0.1};
    REQUIRE(tight.max_length() == top);
    const double dl = pin_dlsq(p, 0.0) / (2 * l0);  // dl/dθ at neutral [m/rad]
    CHECK(std::abs((top - L.neutral_length()) / dl) < 1e-15);
    ASMKIN_CHECK_THROWS_CONTAINING(joint_range({{Cylinder::front_pitch, L}}, tight), std::invalid_argument,
                                   "neutral length of front_pitch = 0.206155281280883 m: must lie strictly inside "
                                   "the stroke");
    ASMKIN_CHECK_THROWS_CONTAINING(joint_range({{Cylinder::front_pitch, L}}, tight), std::invalid_argument,
                                   "by more than rounding (it is at l_max = 0.20615528128088303 m to rounding: the");

    // 2^20 ulps (3e-11 m) of stroke give a proper end, at Δl / (dl/dθ) to first order.
    double far = L.neutral_length();
    for (int i = 0; i < (1 << 20); ++i) far = std::nextafter(far, 1.0);
    const CylinderSpec roomy{0.1, far - 0.1};
    const JointRange r = joint_range({{Cylinder::front_pitch, L}}, roomy);
    const double side_end = dl > 0 ? r.hi : r.lo;
    CHECK(side_end == Approx((roomy.max_length() - L.neutral_length()) / dl).epsilon(1e-4));
    CHECK((r.lo < 0.0 && 0.0 < r.hi));

    // The input the fuzzer found: pins of 1e-100 m, l_min 8 ulps below the neutral length, lower end 0 rad.
    const CylinderLinkage tiny = CylinderLinkage::from_pins({9.7041870671612756e-101, 7.2871169606426951e-307},
                                                            {9.704187067161221e-101, 9.7041870671612756e-101});
    ASMKIN_CHECK_THROWS_CONTAINING(
        joint_range({{Cylinder::front_pitch, tiny}}, CylinderSpec{9.7041870671612756e-101, 9.7041870671612756e-101}),
        std::invalid_argument,
        "it is at l_min = 9.704187067161276e-101 m to rounding: the lower range end computes as 0 rad");
}

TEST_CASE("joint_range: two cylinders, the tighter end of each side wins", "[joint_range]") {
    const JointRange r =
        joint_range({{Cylinder::steer_right, linkage_of(pins_a)}, {Cylinder::steer_left, linkage_of(pins_b)}}, spec);
    // hi: a at asin(1/6) ≈ 0.167 before b at ≈ 0.551; lo: b at ≈ −0.615 before a's dead centre −π/2.
    CHECK(r.hi == Approx(std::asin(1.0 / 6.0)).epsilon(1e-12));
    CHECK(r.hi_limit == RangeLimit{Cylinder::steer_right, LimitKind::min_length});
    CHECK(r.lo == Approx(std::asin((0.0314 - 0.203 * 0.203) / 0.017)).epsilon(1e-12));
    CHECK(r.lo_limit == RangeLimit{Cylinder::steer_left, LimitKind::max_length});
    // The order of the list does not matter.
    const JointRange s =
        joint_range({{Cylinder::steer_left, linkage_of(pins_b)}, {Cylinder::steer_right, linkage_of(pins_a)}}, spec);
    CHECK(s == r);
}

TEST_CASE("joint_range: against scan and bisection for random pins", "[joint_range]") {
    Random rng(51);
    int tested = 0, dead_centres = 0;
    while (tested < 150) {
        const Pins p{{rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)},
                     {rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)}};
        const double l0 = pin_length(p, 0.0);
        if (!(l0 > spec.min_length() + 1e-3 && l0 < spec.max_length() - 1e-3)) continue;
        const double cr = p.fixed.x() * p.moving.y() - p.fixed.y() * p.moving.x();
        if (std::abs(cr) < 1e-4) continue;
        ++tested;
        CAPTURE(p.fixed.x(), p.fixed.y(), p.moving.x(), p.moving.y());
        const JointRange r = joint_range({{Cylinder::rear_pitch, linkage_of(p)}}, spec);
        const End hi = scan_end(p, spec, +1), lo = scan_end(p, spec, -1);
        CHECK(close_abs(r.hi, hi.angle, 1e-9));
        CHECK(close_abs(r.lo, lo.angle, 1e-9));
        CHECK(r.hi_limit == RangeLimit{Cylinder::rear_pitch, hi.kind});
        CHECK(r.lo_limit == RangeLimit{Cylinder::rear_pitch, lo.kind});
        CHECK(r.lo < 0.0);
        CHECK(r.hi > 0.0);
        dead_centres += (hi.kind == LimitKind::dead_centre) + (lo.kind == LimitKind::dead_centre);
    }
    CHECK(dead_centres > 0);  // the sample exercises both kinds of end
}

TEST_CASE("joint_range: errors", "[joint_range][errors]") {
    SECTION("a neutral length outside the stroke throws std::invalid_argument naming the cylinder") {
        const Pins too_long{{-0.3, 0.0}, {0.0, 0.05}};  // l(0) ≈ 0.304
        ASMKIN_CHECK_THROWS_CONTAINING(joint_range({{Cylinder::rear_pitch, linkage_of(too_long)}}, spec),
                                       std::invalid_argument, "rear_pitch");
        // One bad cylinder among good ones.
        ASMKIN_CHECK_THROWS_CONTAINING(
            joint_range({{Cylinder::steer_right, linkage_of(pins_a)}, {Cylinder::steer_left, linkage_of(too_long)}},
                        spec),
            std::invalid_argument, "steer_left");
    }
}

namespace {

// At each range end of m, the cylinder reported as limiting is at its stroke limit (from the pins), and
// every cylinder of the joint stays within the stroke over the range.
void check_range_ends(const Mechanism& m) {
    const CylinderSpec& s = m.cylinder();
    auto length = [&](Cylinder c, double t) { return asmkin_test::pin_length(m, c, t); };
    struct Case {
        const char* joint;
        JointRange range;
        std::vector<Cylinder> cylinders;
    };
    const JointRanges& R = m.joint_ranges();
    const std::vector<Case> cases = {{"steer", R.steer, {Cylinder::steer_right, Cylinder::steer_left}},
                                     {"rear_pitch", R.rear_pitch, {Cylinder::rear_pitch}},
                                     {"front_pitch", R.front_pitch, {Cylinder::front_pitch}}};
    for (const Case& c : cases) {
        for (int side = 0; side < 2; ++side) {
            const double angle = side ? c.range.hi : c.range.lo;
            const RangeLimit limit = side ? c.range.hi_limit : c.range.lo_limit;
            CAPTURE(c.joint, side, angle, to_string(limit.cylinder), to_string(limit.kind));
            bool belongs = false;
            for (Cylinder cyl : c.cylinders) belongs = belongs || cyl == limit.cylinder;
            CHECK(belongs);
            const double l = length(limit.cylinder, angle);
            if (limit.kind == LimitKind::min_length) CHECK(close_abs(l, s.min_length(), 1e-12));
            if (limit.kind == LimitKind::max_length) CHECK(close_abs(l, s.max_length(), 1e-12));
            // Every cylinder of the joint stays within the stroke over the range.
            for (Cylinder cyl : c.cylinders) {
                double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
                for (int k = 0; k <= 400; ++k) {
                    const double lk = length(cyl, c.range.lo + (c.range.hi - c.range.lo) * k / 400.0);
                    shortest = std::min(shortest, lk);
                    longest = std::max(longest, lk);
                }
                CAPTURE(to_string(cyl), shortest, longest);
                CHECK(shortest >= s.min_length() - 1e-12);
                CHECK(longest <= s.max_length() + 1e-12);
            }
        }
    }
}

}  // namespace

TEST_CASE("joint_range: reference mechanism, each range end's limiting cylinder is at its limit",
          "[joint_range][reference]") {
    // That reference() constructs is asserted in test_mechanism.cpp; a throw here fails the case anyway.
    check_range_ends(Mechanism::reference());
}

TEST_CASE("joint_range: paper-like test design, each range end's limiting cylinder is at its limit", "[joint_range]") {
    check_range_ends(paper_like_parts().make());
}

TEST_CASE("joint_range: to_string and equality", "[joint_range]") {
    CHECK(to_string(Cylinder::steer_right) == "steer_right");
    CHECK(to_string(Cylinder::steer_left) == "steer_left");
    CHECK(to_string(Cylinder::rear_pitch) == "rear_pitch");
    CHECK(to_string(Cylinder::front_pitch) == "front_pitch");
    CHECK(to_string(LimitKind::min_length) == "min_length");
    CHECK(to_string(LimitKind::max_length) == "max_length");
    CHECK(to_string(LimitKind::dead_centre) == "dead_centre");

    const JointRange a{
        -0.2, 0.3, {Cylinder::rear_pitch, LimitKind::max_length}, {Cylinder::rear_pitch, LimitKind::min_length}};
    JointRange b = a;
    CHECK(a == b);
    b.hi_limit.kind = LimitKind::dead_centre;
    CHECK(a != b);
    b = a;
    b.lo = -0.21;
    CHECK(a != b);
    CHECK(RangeLimit{Cylinder::steer_left, LimitKind::min_length} !=
          RangeLimit{Cylinder::steer_right, LimitKind::min_length});
}

TEST_CASE("CylinderSpec: the paper's type, contains, validation", "[joint_range][cylinder_spec]") {
    const CylinderSpec p = CylinderSpec::paper();
    CHECK(p.retracted_length == 0.150);
    CHECK(p.stroke == 0.053);
    CHECK(p.min_length() == 0.150);
    CHECK(p.max_length() == Approx(0.203).epsilon(1e-15));
    CHECK(p.contains(0.150));
    CHECK(p.contains(p.max_length()));
    CHECK(p.contains(0.18));
    CHECK_FALSE(p.contains(0.1499999));
    CHECK_FALSE(p.contains(0.2031));
    CHECK(p == CylinderSpec{0.150, 0.053});
    CHECK(p != CylinderSpec{0.150, 0.054});
    CHECK_NOTHROW(p.validate());
    for (double bad : {0.0, -1.0, nan_, std::numeric_limits<double>::infinity()}) {
        CAPTURE(bad);
        ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{bad, 0.05}.validate()), std::invalid_argument,
                                       "CylinderSpec.retracted_length");
        ASMKIN_CHECK_THROWS_CONTAINING((CylinderSpec{0.15, bad}.validate()), std::invalid_argument,
                                       "CylinderSpec.stroke");
    }
}
