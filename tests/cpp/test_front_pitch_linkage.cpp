// The front pitch mechanism of Fig. 7: the linkage of cylinder CD against eq. (25), first line.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "asmkin/front_pitch_linkage.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// Eq. (25), first line: l_C'D² = (l_AB − l_AD sin θf)² + (l_BC − l_AD cos θf)².
double eq25_first_line(const FrontPitchGeometry& g, double t) {
    const double x = g.ab - g.ad * std::sin(t), y = g.bc - g.ad * std::cos(t);
    return x * x + y * y;
}
// Eq. (26): l_CD² = l_AB² + (l_BC − l_AD)².
double eq26(const FrontPitchGeometry& g) { return g.ab * g.ab + (g.bc - g.ad) * (g.bc - g.ad); }

}  // namespace

TEST_CASE("FrontPitchGeometry: linkage against eq. (25) over random geometries", "[front_pitch]") {
    Random rng(41);
    for (int i = 0; i < 300; ++i) {
        const FrontPitchGeometry g = rng.front_pitch();
        const CylinderLinkage L = g.linkage();
        const double scale = front_scale(g);
        CAPTURE(g.ab, g.bc, g.ad);
        CHECK(close_rel(L.neutral_length() * L.neutral_length(), eq26(g), 1e-12, scale));
        for (int k = 0; k < 8; ++k) {
            const double t = rng.angle();
            CAPTURE(t);
            CHECK(close_rel(L.length_squared(t), eq25_first_line(g, t), 1e-12, scale));
            CHECK(close_rel(L.length_squared(t), front_sq(g, t), 1e-12, scale));
        }
        // It shortens as θf grows.
        CHECK(L.direction() == -1);
        CHECK(L.moment_arm(0.0) < 0.0);
    }
}

TEST_CASE("FrontPitchGeometry: hand example", "[front_pitch]") {
    // A at the origin, C = (0.15, 0.12), D = (0, 0.08) at θf = 0.
    const FrontPitchGeometry g{0.15, 0.12, 0.08};
    const CylinderLinkage L = g.linkage();
    CHECK(L.length(0.0) == Approx(std::hypot(0.15, 0.04)).epsilon(1e-14));
    // θf = π/2: D' = (0.08, 0), |CD'| = hypot(0.07, 0.12).
    CHECK(L.length(pi / 2) == Approx(std::hypot(0.07, 0.12)).epsilon(1e-14));
    // θf = −π/2: D' = (−0.08, 0), |CD'| = hypot(0.23, 0.12).
    CHECK(L.length(-pi / 2) == Approx(std::hypot(0.23, 0.12)).epsilon(1e-14));
}

TEST_CASE("FrontPitchGeometry: validation names the field", "[front_pitch][errors]") {
    const FrontPitchGeometry good{0.15, 0.12, 0.08};
    CHECK_NOTHROW(good.validate());
    check_bad_fields(good,
                     {{"FrontPitchGeometry.ab", &FrontPitchGeometry::ab},
                      {"FrontPitchGeometry.bc", &FrontPitchGeometry::bc},
                      {"FrontPitchGeometry.ad", &FrontPitchGeometry::ad}},
                     non_lengths, &FrontPitchGeometry::validate, &FrontPitchGeometry::linkage);
}

TEST_CASE("FrontPitchGeometry: equality", "[front_pitch]") {
    const FrontPitchGeometry a{0.15, 0.12, 0.08};
    FrontPitchGeometry b = a;
    CHECK(a == b);
    b.ad = 0.081;
    CHECK(a != b);
}
