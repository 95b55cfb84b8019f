// The steer trapezoid of Fig. 4(b): the linkages of cylinders BC and AD against the paper's
// definitional geometry, eqs. (7)–(10) with Pythagoras, and against the pin coordinates.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "asmkin/steer_linkage.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// Eqs. (7)–(10), written as printed.
double eq7_HC(const SteerGeometry& g, double phi) {
    return (0.5 * g.cd - g.ge * std::tan(phi)) * std::sin(phi) + g.gf + g.ge / std::cos(phi);
}
double eq8_BH(const SteerGeometry& g, double phi) {
    return 0.5 * g.ab - (0.5 * g.cd - g.ge * std::tan(phi)) * std::cos(phi);
}
double eq9_DJ(const SteerGeometry& g, double phi) {
    return g.gf + g.ge / std::cos(phi) - (0.5 * g.cd + g.ge * std::tan(phi)) * std::sin(phi);
}
double eq10_AJ(const SteerGeometry& g, double phi) {
    return 0.5 * g.ab - (0.5 * g.cd + g.ge * std::tan(phi)) * std::cos(phi);
}

}  // namespace

// Each cylinder of the trapezoid and the two legs of its right triangle, eqs. (7)-(8) for BC and (9)-(10)
// for AD: l'² = leg² + leg² (Pythagoras).
struct SteerSide {
    const char* cylinder;
    unsigned seed;
    CylinderLinkage (SteerGeometry::*linkage)() const;
    double (*leg1)(const SteerGeometry&, double);
    double (*leg2)(const SteerGeometry&, double);
    double (*pins_squared)(const SteerGeometry&, double);  // from the pin coordinates
};

TEST_CASE("SteerGeometry: right (BC) and left (AD) linkages against eqs. (7)-(10) over random geometries", "[steer]") {
    const SteerSide side = GENERATE(SteerSide{"BC", 21, &SteerGeometry::right_linkage, eq7_HC, eq8_BH, steer_right_sq},
                                    SteerSide{"AD", 22, &SteerGeometry::left_linkage, eq9_DJ, eq10_AJ, steer_left_sq});
    CAPTURE(side.cylinder);
    Random rng(side.seed);
    for (int i = 0; i < 300; ++i) {
        const SteerGeometry g = rng.steer();
        const CylinderLinkage linkage = (g.*side.linkage)();
        for (int k = 0; k < 8; ++k) {
            const double phi = rng.angle();
            CAPTURE(g.ab, g.cd, g.ge, g.gf, phi);
            const double leg1 = side.leg1(g, phi), leg2 = side.leg2(g, phi);
            const double expected = leg1 * leg1 + leg2 * leg2;
            CHECK(close_rel(linkage.length_squared(phi), expected, 1e-12));
            CHECK(close_rel(linkage.length_squared(phi), side.pins_squared(g, phi), 1e-12));
            CHECK(close_rel(linkage.length(phi), std::sqrt(expected), 1e-12));
        }
    }
}

TEST_CASE("SteerGeometry: the two cylinders mirror each other and move oppositely", "[steer]") {
    Random rng(23);
    for (int i = 0; i < 100; ++i) {
        const SteerGeometry g = rng.steer();
        const CylinderLinkage R = g.right_linkage(), L = g.left_linkage();
        CAPTURE(g.ab, g.cd, g.ge, g.gf);
        // Equal at the neutral position (eq. (13)), and l_AD(φ) = l_BC(−φ).
        CHECK(close_rel(R.neutral_length(), L.neutral_length(), 1e-15));
        const double l0sq = (g.ge + g.gf) * (g.ge + g.gf) + (g.ab - g.cd) * (g.ab - g.cd) / 4;
        CHECK(close_rel(R.neutral_length() * R.neutral_length(), l0sq, 1e-13));
        for (int k = 0; k < 5; ++k) {
            const double phi = rng.angle();
            CHECK(close_rel(L.length(phi), R.length(-phi), 1e-13));
        }
        // BC lengthens in a left turn (φ > 0); AD shortens.
        CHECK(R.direction() == 1);
        CHECK(L.direction() == -1);
        CHECK(R.moment_arm(0.0) > 0.0);
        CHECK(L.moment_arm(0.0) < 0.0);
    }
}

TEST_CASE("SteerGeometry: validation names the field", "[steer][errors]") {
    const SteerGeometry good{0.1, 0.06, 0.08, 0.09};
    CHECK_NOTHROW(good.validate());
    check_bad_fields(good,
                     {{"SteerGeometry.ab", &SteerGeometry::ab},
                      {"SteerGeometry.cd", &SteerGeometry::cd},
                      {"SteerGeometry.ge", &SteerGeometry::ge},
                      {"SteerGeometry.gf", &SteerGeometry::gf}},
                     non_lengths, &SteerGeometry::validate, &SteerGeometry::right_linkage,
                     &SteerGeometry::left_linkage);
}

TEST_CASE("SteerGeometry: equality", "[steer]") {
    const SteerGeometry a{0.1, 0.06, 0.08, 0.09};
    SteerGeometry b = a;
    CHECK(a == b);
    b.ge = 0.081;
    CHECK(a != b);
}
