// The rear pitch mechanism of Fig. 6: the linkage of cylinder EF against eqs. (18)–(22) and the pins.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "asmkin/rear_pitch_linkage.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// l_BF and l_AC, which the paper uses without defining: √(ab² + af²) and ab + bc.
double l_BF(const RearPitchGeometry& g) { return std::sqrt(g.ab * g.ab + g.af * g.af); }
double l_AC(const RearPitchGeometry& g) { return g.ab + g.bc; }

// Eqs. (18), (19), (20) as printed.
double eq18_GF(const RearPitchGeometry& g, double t) { return l_BF(g) * std::sin(t + std::atan(g.af / g.ab)); }
double eq19_BG(const RearPitchGeometry& g, double t) { return -l_BF(g) * std::cos(t + std::atan(g.af / g.ab)); }
double eq20_GC(const RearPitchGeometry& g, double t) { return g.bc + l_BF(g) * std::cos(t + std::atan(g.af / g.ab)); }
// Eq. (22): l_EF'² = (l_GC − l_DE)² + (l_GF' − l_CD)².
double eq22_sq(const RearPitchGeometry& g, double t) {
    const double x = eq20_GC(g, t) - g.de, y = eq18_GF(g, t) - g.cd;
    return x * x + y * y;
}
// Eq. (21): l_EF² = (l_AC − l_DE)² + (l_AF − l_CD)².
double eq21_sq(const RearPitchGeometry& g) {
    const double x = l_AC(g) - g.de, y = g.af - g.cd;
    return x * x + y * y;
}

}  // namespace

TEST_CASE("RearPitchGeometry: linkage against eqs. (18)-(22) over random geometries", "[rear_pitch]") {
    Random rng(31);
    for (int i = 0; i < 300; ++i) {
        const RearPitchGeometry g = rng.rear_pitch();
        const CylinderLinkage L = g.linkage();
        const double scale = rear_scale(g);
        CAPTURE(g.ab, g.af, g.bc, g.cd, g.de);
        // Eqs. (19)–(20): G lies between B and C on the line AC, l_BG + l_GC = l_BC.
        CHECK(close_rel(eq19_BG(g, 0.3) + eq20_GC(g, 0.3), g.bc, 1e-13));
        // At θr = 0, eq. (22) reduces to eq. (21).
        CHECK(close_rel(eq22_sq(g, 0.0), eq21_sq(g), 1e-12, scale));
        CHECK(close_rel(L.neutral_length() * L.neutral_length(), eq21_sq(g), 1e-12, scale));
        for (int k = 0; k < 8; ++k) {
            const double t = rng.angle();
            CAPTURE(t);
            CHECK(close_rel(L.length_squared(t), eq22_sq(g, t), 1e-12, scale));
            CHECK(close_rel(L.length_squared(t), rear_sq(g, t), 1e-12, scale));
        }
    }
}

TEST_CASE("RearPitchGeometry: hand example", "[rear_pitch]") {
    // ab = af = 0.1: l_BF = 0.1√2, F at 135°. bc = 0.15, de = 0.05, cd = 0.1: E = (0.1, 0.1).
    const RearPitchGeometry g{0.1, 0.1, 0.15, 0.1, 0.05};
    const CylinderLinkage L = g.linkage();
    // θr = 0: F = (−0.1, 0.1), |EF| = 0.2.
    CHECK(L.length(0.0) == Approx(0.2).epsilon(1e-14));
    // θr = π/4: F' = (0, 0.1√2), |EF'|² = 0.01 + (0.1√2 − 0.1)².
    const double y = 0.1 * std::sqrt(2.0) - 0.1;
    CHECK(L.length_squared(pi / 4) == Approx(0.01 + y * y).epsilon(1e-13));
    // θr = −π/4: F' = (−0.1√2, 0), |EF'|² = (0.1 + 0.1√2)² + 0.01.
    const double x = 0.1 + 0.1 * std::sqrt(2.0);
    CHECK(L.length_squared(-pi / 4) == Approx(x * x + 0.01).epsilon(1e-13));
}

TEST_CASE("RearPitchGeometry: validation names the field", "[rear_pitch][errors]") {
    const RearPitchGeometry good{0.08, 0.06, 0.15, 0.04, 0.02};
    CHECK_NOTHROW(good.validate());
    check_bad_fields(good,
                     {{"RearPitchGeometry.ab", &RearPitchGeometry::ab},
                      {"RearPitchGeometry.af", &RearPitchGeometry::af},
                      {"RearPitchGeometry.bc", &RearPitchGeometry::bc},
                      {"RearPitchGeometry.cd", &RearPitchGeometry::cd},
                      {"RearPitchGeometry.de", &RearPitchGeometry::de}},
                     non_lengths, &RearPitchGeometry::validate, &RearPitchGeometry::linkage);
}

TEST_CASE("RearPitchGeometry: equality", "[rear_pitch]") {
    const RearPitchGeometry a{0.08, 0.06, 0.15, 0.04, 0.02};
    RearPitchGeometry b = a;
    CHECK(a == b);
    b.de = 0.021;
    CHECK(a != b);
}
