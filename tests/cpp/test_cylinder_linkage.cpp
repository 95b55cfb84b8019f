// CylinderLinkage: l² = k0 + kc cos θ + ks sin θ, its inverse on the neutral branch, moment arm,
// dead centres and errors. Expected values come from pin positions rotated directly, from finite
// differences and from hand calculation.

#include <cmath>
#include <stdexcept>
#include <vector>

#include "asmkin/cylinder_linkage.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Pin pairs in ±0.3 m, away from the degenerate cases (collinear with the axis, equal radii).
std::vector<Pins> random_pins(unsigned seed, int n) {
    Random rng(seed);
    std::vector<Pins> out;
    while (static_cast<int>(out.size()) < n) {
        const Eigen::Vector2d a(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        const Eigen::Vector2d b(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        if (a.norm() < 0.02 || b.norm() < 0.02) continue;
        if (std::abs(cross(a, b)) < 1e-3 * a.norm() * b.norm()) continue;
        if (std::abs(a.norm() - b.norm()) < 0.01) continue;
        out.push_back({a, b});
    }
    return out;
}

// The pin-to-pin length with the moving pin turned by θ counter-clockwise about the origin.
double pin_length_sq(const Pins& p, double theta) { return (p.fixed - rotate2(theta, p.moving)).squaredNorm(); }

// The hand example: fixed pin (−0.15, 0), moving pin (0, 0.05). l² = 0.025 − 0.015 sin θ.
const Pins hand{{-0.15, 0.0}, {0.0, 0.05}};

}  // namespace

TEST_CASE("CylinderLinkage::from_pins against direct pin rotation", "[cylinder_linkage]") {
    Random rng(3);
    for (const Pins& p : random_pins(11, 200)) {
        const CylinderLinkage L = CylinderLinkage::from_pins(p.fixed, p.moving);
        const double scale = p.fixed.squaredNorm() + p.moving.squaredNorm();
        for (int k = 0; k < 10; ++k) {
            const double t = rng.uniform(-2 * pi, 2 * pi);
            CAPTURE(p.fixed.x(), p.fixed.y(), p.moving.x(), p.moving.y(), t);
            const double expected = pin_length_sq(p, t);
            CHECK(close_rel(L.length_squared(t), expected, 1e-12, scale));
            CHECK(close_rel(L.length(t), std::sqrt(expected), 1e-12, std::sqrt(scale)));
        }
        CHECK(close_rel(L.neutral_length(), (p.fixed - p.moving).norm(), 1e-13));
        CHECK(L.direction() == (cross(p.fixed, p.moving) > 0 ? 1 : -1));
    }
}

TEST_CASE("CylinderLinkage: coefficients are kept and evaluated as given", "[cylinder_linkage]") {
    const CylinderLinkage L(0.05, 0.01, -0.02);
    CHECK(L.k0() == 0.05);
    CHECK(L.kc() == 0.01);
    CHECK(L.ks() == -0.02);
    for (double t : {0.0, 0.4, -1.3, 2.9}) {
        CAPTURE(t);
        const double expected = 0.05 + 0.01 * std::cos(t) - 0.02 * std::sin(t);
        CHECK(L.length_squared(t) == Approx(expected).epsilon(1e-15));
        CHECK(L.length(t) == Approx(std::sqrt(expected)).epsilon(1e-15));
    }
    CHECK(L.neutral_length() == Approx(std::sqrt(0.06)).epsilon(1e-15));
    CHECK(L.direction() == -1);
    CHECK(CylinderLinkage(0.05, 0.01, 0.02).direction() == 1);
}

TEST_CASE("CylinderLinkage: hand example from pins (-0.15, 0) and (0, 0.05)", "[cylinder_linkage]") {
    const CylinderLinkage L = CylinderLinkage::from_pins(hand.fixed, hand.moving);
    // |a|² + |b|² = 0.025, a·b = 0, a × b = −0.0075.
    CHECK(L.k0() == Approx(0.025).epsilon(1e-15));
    CHECK(std::abs(L.kc()) < 1e-18);
    CHECK(L.ks() == Approx(-0.015).epsilon(1e-15));
    CHECK(L.direction() == -1);
    CHECK(L.neutral_length() == Approx(std::sqrt(0.025)).epsilon(1e-15));
    // Longest (0.2) at θ = −π/2, shortest (0.1) at θ = +π/2.
    CHECK(L.max_length() == Approx(0.2).epsilon(1e-14));
    CHECK(L.min_length() == Approx(0.1).epsilon(1e-14));
    CHECK(L.max_length_angle() == Approx(-pi / 2).epsilon(1e-14));
    CHECK(L.min_length_angle() == Approx(pi / 2).epsilon(1e-14));
    const AngleInterval b = L.branch();
    CHECK(b.lo == Approx(-pi / 2).epsilon(1e-14));
    CHECK(b.hi == Approx(pi / 2).epsilon(1e-14));
    // 0.15² = 0.025 − 0.015 sin θ → sin θ = 1/6.
    CHECK(L.angle(0.15) == Approx(std::asin(1.0 / 6.0)).epsilon(1e-13));
    // 0.18² = 0.0324 → sin θ = −0.0074/0.015.
    CHECK(L.angle(0.18) == Approx(std::asin(-0.0074 / 0.015)).epsilon(1e-13));
    // dl/dθ at 0: d(l²)/dθ / (2 l) = −0.015 / (2 √0.025).
    CHECK(L.moment_arm(0.0) == Approx(-0.015 / (2 * std::sqrt(0.025))).epsilon(1e-14));
}

TEST_CASE("CylinderLinkage: angle(length(theta)) == theta on the neutral branch", "[cylinder_linkage]") {
    Random rng(4);
    for (const Pins& p : random_pins(12, 200)) {
        const CylinderLinkage L = CylinderLinkage::from_pins(p.fixed, p.moving);
        const AngleInterval b = L.branch();
        for (int k = 0; k < 20; ++k) {
            const double t = rng.uniform(b.lo + 0.02, b.hi - 0.02);
            CAPTURE(p.fixed.x(), p.fixed.y(), p.moving.x(), p.moving.y(), t, b.lo, b.hi);
            CHECK(close_abs(L.angle(L.length(t)), t, 1e-10));
            // And with the length taken from the pins, not from the linkage.
            CHECK(close_abs(L.angle(std::sqrt(pin_length_sq(p, t))), t, 1e-10));
        }
        // The other way: any reachable length comes back.
        for (int k = 0; k < 10; ++k) {
            const double l = rng.uniform(L.min_length(), L.max_length());
            const double t = L.angle(l);
            CAPTURE(l, t);
            CHECK(t >= b.lo);
            CHECK(t <= b.hi);
            CHECK(close_rel(std::sqrt(pin_length_sq(p, t)), l, 1e-10));
        }
    }
}

TEST_CASE("CylinderLinkage: moment_arm against a central finite difference", "[cylinder_linkage]") {
    Random rng(5);
    for (const Pins& p : random_pins(13, 200)) {
        const CylinderLinkage L = CylinderLinkage::from_pins(p.fixed, p.moving);
        for (int k = 0; k < 10; ++k) {
            const double t = rng.uniform(-pi, pi);
            const double h = 1e-5;
            const double fd = (std::sqrt(pin_length_sq(p, t + h)) - std::sqrt(pin_length_sq(p, t - h))) / (2 * h);
            CAPTURE(t, fd);
            CHECK(close_abs(L.moment_arm(t), fd, 1e-8));
        }
    }
}

TEST_CASE("CylinderLinkage: dead centres, extreme lengths and the branch", "[cylinder_linkage]") {
    for (const Pins& p : random_pins(14, 200)) {
        const CylinderLinkage L = CylinderLinkage::from_pins(p.fixed, p.moving);
        CAPTURE(p.fixed.x(), p.fixed.y(), p.moving.x(), p.moving.y());
        // Extremes of |a − R(θ)b|: |a| + |b| and ||a| − |b||.
        const double ra = p.fixed.norm(), rb = p.moving.norm();
        CHECK(close_rel(L.max_length(), ra + rb, 1e-13));
        CHECK(close_rel(L.min_length(), std::abs(ra - rb), 1e-10));
        // At the dead centres: zero moment arm and the extreme lengths.
        const double scale = ra * ra + rb * rb;
        CHECK(close_abs(L.moment_arm(L.max_length_angle()), 0.0, 1e-12));
        CHECK(close_abs(L.moment_arm(L.min_length_angle()), 0.0, 1e-12));
        CHECK(close_abs(pin_length_sq(p, L.max_length_angle()), (ra + rb) * (ra + rb), 1e-13 * scale));
        CHECK(close_abs(pin_length_sq(p, L.min_length_angle()), (ra - rb) * (ra - rb), 1e-13 * scale));
        // The branch: lo < 0 < hi, width π, bounded by the two dead centres.
        const AngleInterval b = L.branch();
        CHECK(b.lo < 0.0);
        CHECK(b.hi > 0.0);
        CHECK(close_abs(b.hi - b.lo, pi, 1e-14));
        if (L.direction() > 0) {
            CHECK(b.hi == L.max_length_angle());
            CHECK(b.lo == L.min_length_angle());
        } else {
            CHECK(b.lo == L.max_length_angle());
            CHECK(b.hi == L.min_length_angle());
        }
        // Monotone on the branch, in the direction given; every length within [min, max].
        double previous = std::sqrt(pin_length_sq(p, b.lo));
        for (int k = 1; k <= 200; ++k) {
            const double t = b.lo + (b.hi - b.lo) * k / 200.0;
            const double l = std::sqrt(pin_length_sq(p, t));
            CHECK((l - previous) * L.direction() > 0.0);
            CHECK(l <= L.max_length() * (1 + 1e-14));
            CHECK(l >= L.min_length() * (1 - 1e-10));
            if (k < 200) CHECK(L.moment_arm(t) * L.direction() > 0.0);
            previous = l;
        }
        // direction(): the sign of dl/dθ at 0, by finite difference.
        const double h = 1e-6;
        const double d0 = std::sqrt(pin_length_sq(p, h)) - std::sqrt(pin_length_sq(p, -h));
        CHECK(L.direction() == (d0 > 0 ? 1 : -1));
    }
}

TEST_CASE("CylinderLinkage: a length exactly at a branch extreme returns the dead-centre angle", "[cylinder_linkage]") {
    for (const Pins& p : random_pins(15, 100)) {
        const CylinderLinkage L = CylinderLinkage::from_pins(p.fixed, p.moving);
        CAPTURE(p.fixed.x(), p.fixed.y(), p.moving.x(), p.moving.y());
        double t_max = nan_, t_min = nan_;
        CHECK_NOTHROW(t_max = L.angle(L.max_length()));
        CHECK_NOTHROW(t_min = L.angle(L.min_length()));
        // acos near ±1 amplifies one rounding of l² to ~√ε ≈ 1.5e-8 rad.
        CHECK(close_abs(t_max, L.max_length_angle(), 1e-7));
        CHECK(close_abs(t_min, L.min_length_angle(), 1e-7));
    }
    const CylinderLinkage H = CylinderLinkage::from_pins(hand.fixed, hand.moving);
    CHECK(close_abs(H.angle(0.2), -pi / 2, 1e-7));
    CHECK(close_abs(H.angle(0.1), pi / 2, 1e-7));
}

TEST_CASE("CylinderLinkage: errors", "[cylinder_linkage][errors]") {
    const CylinderLinkage L = CylinderLinkage::from_pins(hand.fixed, hand.moving);

    SECTION("non-finite coefficients throw std::invalid_argument") {
        for (double bad : {nan_, inf_, -inf_}) {
            CAPTURE(bad);
            CHECK_THROWS_AS(CylinderLinkage(0.05, bad, 0.01), std::invalid_argument);
        }
        ASMKIN_CHECK_THROWS_CONTAINING(CylinderLinkage(0.05, inf_, 0.01), std::invalid_argument, "kc");
    }
    SECTION("ks == -0.0 throws std::invalid_argument as ks == 0 does") {
        CHECK_THROWS_AS(CylinderLinkage(0.05, -0.01, -0.0), std::invalid_argument);
    }
    SECTION("k0 < sqrt(kc^2 + ks^2) throws std::invalid_argument") {
        CHECK_THROWS_AS(CylinderLinkage(-0.01, 0.0, 0.001), std::invalid_argument);
        CHECK_NOTHROW(CylinderLinkage(0.05, 0.03, 0.04));  // k0 = R: equal pin radii, allowed
    }
    SECTION("non-finite pins throw std::invalid_argument") {
        CHECK_THROWS_AS(CylinderLinkage::from_pins({nan_, 0.0}, {0.0, 0.05}), std::invalid_argument);
    }
    SECTION("a length outside [min_length, max_length] throws std::domain_error") {
        CHECK_THROWS_AS(L.angle(0.2 * (1 + 1e-9)), std::domain_error);
        CHECK_THROWS_AS(L.angle(0.1 * (1 - 1e-9)), std::domain_error);
        CHECK_THROWS_AS(L.angle(0.05), std::domain_error);
        CHECK_THROWS_AS(L.angle(0.0), std::domain_error);
        for (const Pins& p : random_pins(16, 50)) {
            const CylinderLinkage R = CylinderLinkage::from_pins(p.fixed, p.moving);
            CHECK_THROWS_AS(R.angle(R.max_length() * (1 + 1e-9)), std::domain_error);
            CHECK_THROWS_AS(R.angle(R.min_length() * (1 - 1e-9)), std::domain_error);
        }
    }
}

TEST_CASE("CylinderLinkage: equality", "[cylinder_linkage]") {
    const CylinderLinkage a(0.05, 0.01, 0.02);
    CHECK(a == CylinderLinkage(0.05, 0.01, 0.02));
    CHECK(a != CylinderLinkage(0.05, 0.01, 0.021));
    CHECK(a != CylinderLinkage(0.05, 0.011, 0.02));
    CHECK(a != CylinderLinkage(0.051, 0.01, 0.02));
}

// Fuzz findings (docs/reliability.md). δ = atan2(ks, kc) rounds to ±π once |ks| < ulp(π)/2 · |kc| with
// kc < 0, and then the neutral branch (δ, δ + π) or (δ − π, δ) no longer contains θ = 0: joint_range
// returned ranges with lo = 0 or hi = 0.
TEST_CASE("CylinderLinkage: a ks negligible against kc is a dead centre to rounding (fuzz)",
          "[cylinder_linkage][errors]") {
    // The fuzzer's coefficients, and a hand case: ks = 1e-16 against kc = −1 (π − 1e-16 rounds to π).
    ASMKIN_CHECK_THROWS_CONTAINING(
        CylinderLinkage(4.7136937785702206e+285, -8.1547451149984569e+121, -2.3534382795435191e-185),
        std::invalid_argument, "negligible against kc = -8.154745114998457e+121");
    ASMKIN_CHECK_THROWS_CONTAINING(CylinderLinkage(2.0, -1.0, 1e-16), std::invalid_argument,
                                   "ks = 1e-16: negligible against kc = -1, so the neutral position is a dead "
                                   "centre to rounding");
    // A moving pin 1e-72 m from the axis, the other 3e96 m away (the fuzzer's from_pins).
    CHECK_THROWS_AS(CylinderLinkage::from_pins(Eigen::Vector2d(1.999159279692682e+37, 3.1783490361081301e+96),
                                               Eigen::Vector2d(-1.4586893792465079e-244, 6.4838680192340762e-72)),
                    std::invalid_argument);
    // Ten times larger, δ = π − 1e-15 is representable: the branch (δ − π, δ) holds 0.
    const CylinderLinkage ok(2.0, -1.0, 1e-15);
    CHECK(ok.branch().lo < 0.0);
    CHECK(ok.branch().hi > 0.0);
    // With kc > 0, δ = atan2(ks, kc) ≈ ks/kc stays positive down to the underflow of the ratio.
    CHECK(CylinderLinkage(2.0, 1.0, 1e-300).branch().hi == 1e-300);
    CHECK_THROWS_AS(CylinderLinkage(2e300, 1e300, 1e-300), std::invalid_argument);  // δ underflows to 0
}

TEST_CASE("CylinderLinkage: squared lengths that overflow are refused (was max_length() = inf)",
          "[cylinder_linkage][errors]") {
    // R = √2·1e308 is finite, k0 + R is not.
    ASMKIN_CHECK_THROWS_CONTAINING(CylinderLinkage(1.7e308, 1e308, 1e308), std::invalid_argument,
                                   "the squared lengths overflow");
    const CylinderLinkage big(4e307, 1e307, 1e307);  // k0 + R = 5.4e307: kept
    CHECK(std::isfinite(big.max_length()));
    CHECK(std::isfinite(big.length(2.0)));
}

// Fuzz finding (docs/reliability.md): pins that meet at θ = 0 have k0 = −kc, and k0 + kc rounded below 0,
// so neutral_length() was √(negative) = NaN while length(0) (clamped) was 0.
TEST_CASE("CylinderLinkage: neutral_length() is l(0) where the pins meet at the neutral position (fuzz)",
          "[cylinder_linkage]") {
    // The fuzzer's pins, 1e-127 m from the axis and nearly on top of each other.
    const CylinderLinkage L =
        CylinderLinkage::from_pins(Eigen::Vector2d(-2.4983353906948992e-127, -2.4983353906949635e-127),
                                   Eigen::Vector2d(-2.4983353906949635e-127, -2.4983353906949635e-127));
    CHECK(L.k0() + L.kc() < 0.0);  // the rounding this guards against
    CHECK(L.neutral_length() == 0.0);
    CHECK(L.neutral_length() == L.length(0.0));
    // Hand case at unit scale: a = (1, 0) and b = a turned by 1e-4 rad: l(0) = |a − b| = 2 sin(0.5e-4).
    const CylinderLinkage M =
        CylinderLinkage::from_pins(Eigen::Vector2d(1, 0), Eigen::Vector2d(std::cos(1e-4), std::sin(1e-4)));
    CHECK(close_rel(M.neutral_length(), 2 * std::sin(0.5e-4), 1e-6));
    CHECK(M.neutral_length() == M.length(0.0));
}
