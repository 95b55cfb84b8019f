// Numeric errata checks: the paper's closed forms as printed and as corrected (asmkin/paper.hpp)
// against the true lengths computed here from the pin coordinates, over random geometries.
//
// Δ as each function expects it: eq. (14) the elongation l_BC' − l_BC; eq. (16) the shortening
// l_AD − l_AD' (the paper's reading, kept by the correction); eq. (23) and eq. (27) the elongation
// l' − l. "Disagree" is a relative residual |a − b| / max(|a|, |b|) > 1e-6; "agree" is a relative
// difference ≤ 1e-12 (measured against the size of the squared lengths involved, since several
// quantities are differences of squared lengths that pass through 0).

#include <cmath>
#include <functional>
#include <stdexcept>

#include "asmkin/mechanism.hpp"
#include "asmkin/paper.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;
namespace printed = asmkin::paper::printed;
namespace corrected = asmkin::paper::corrected;

namespace {

constexpr int geometries = 200;
constexpr int angles_per_geometry = 5;
constexpr double agree = 1e-12;
constexpr double disagree = 1e-6;

// An equation as printed that does not hold: its two sides disagree, and its left side is not the truth.
void check_printed_sides_disagree(double lhs, double rhs, double truth) {
    CHECK(rel_residual(lhs, rhs) > disagree);
    CHECK(rel_residual(lhs, truth) > disagree);
}

// A corrected equation: each side is the truth from the pins, so the two sides agree.
void check_corrected_sides(double lhs, double rhs, double truth, double scale) {
    CHECK(close_rel(lhs, truth, agree, scale));
    CHECK(close_rel(rhs, truth, agree, scale));
    CHECK(close_rel(lhs, rhs, agree, scale));
}

// The elongation Δ = l(t) − l(0) of the cylinder whose squared length at t is sq(t), and l(t)² − l(0)², the truth
// both sides of its corrected equation equal; a shortening and its truth are their negatives.
struct Elongation {
    double delta;
    double truth;
};
Elongation elongation(const std::function<double(double)>& sq, double t) {
    const double l0_sq = sq(0.0), l_sq = sq(t);
    return {std::sqrt(l_sq) - std::sqrt(l0_sq), l_sq - l0_sq};
}

}  // namespace

TEST_CASE("paper: steer lengths, eqs. (11)-(13)", "[paper][steer]") {
    Random rng(81);
    for (int i = 0; i < geometries; ++i) {
        const SteerGeometry g = rng.steer();
        const double scale = steer_scale(g);
        const double l0_sq = steer_right_sq(g, 0.0);
        CAPTURE(g.ab, g.cd, g.ge, g.gf);
        // Eq. (13), l_AD² = l_BC² at φ = 0: as printed it agrees.
        CHECK(close_rel(printed::eq13_neutral_squared(g), l0_sq, agree));
        CHECK(close_rel(printed::eq13_neutral_squared(g), steer_left_sq(g, 0.0), agree));
        CHECK(close_rel(corrected::eq13_neutral_squared(g), l0_sq, agree));
        for (int k = 0; k < angles_per_geometry; ++k) {
            const double phi = rng.angle_off_zero();
            CAPTURE(phi);
            const double bc_sq = steer_right_sq(g, phi), ad_sq = steer_left_sq(g, phi);
            // Eq. (11) as printed agrees.
            CHECK(close_rel(printed::eq11_bc_squared(g, phi), bc_sq, agree, scale));
            CHECK(close_rel(corrected::eq11_bc_squared(g, phi), bc_sq, agree, scale));
            // Eq. (12) as printed does not (E1); its error is exactly + l_AB l_CD cos φ.
            CHECK(rel_residual(printed::eq12_ad_squared(g, phi), ad_sq) > disagree);
            CHECK(close_rel(printed::eq12_ad_squared(g, phi) - ad_sq, g.ab * g.cd * std::cos(phi), 1e-10, scale));
            CHECK(close_rel(corrected::eq12_ad_squared(g, phi), ad_sq, agree, scale));
        }
    }
}

TEST_CASE("paper: steer elongation, eq. (14)", "[paper][steer]") {
    Random rng(82);
    for (int i = 0; i < geometries; ++i) {
        const SteerGeometry g = rng.steer();
        const double scale = steer_scale(g);
        CAPTURE(g.ab, g.cd, g.ge, g.gf);
        for (int k = 0; k < angles_per_geometry; ++k) {
            const double phi = rng.angle_off_zero();
            CAPTURE(phi);
            const auto [delta, truth] = elongation([&g](double t) { return steer_right_sq(g, t); }, phi);  // of BC
            // As printed, Δ(Δ + l_BC) ≠ the right side (E2).
            check_printed_sides_disagree(printed::eq14_lhs(g, delta), printed::eq14_rhs(g, phi), truth);
            // The printed right side itself is l_BC'² − l_BC².
            CHECK(close_rel(printed::eq14_rhs(g, phi), truth, agree, scale));
            // Corrected: Δ(Δ + 2 l_BC) = right side = l_BC'² − l_BC².
            check_corrected_sides(corrected::eq14_lhs(g, delta), corrected::eq14_rhs(g, phi), truth, scale);
        }
    }
}

TEST_CASE("paper: steer phases, eqs. (15) and (17)", "[paper][steer]") {
    Random rng(83);
    for (int i = 0; i < geometries; ++i) {
        const SteerGeometry g = rng.steer();
        CAPTURE(g.ab, g.cd, g.ge, g.gf);
        // l_BC'²(φ) = k + a cos φ + b sin φ = k' + √(a² + b²) sin(φ + β1): β1 = atan2(a, b).
        const Eigen::Vector2d bc = harmonic_coefficients([&](double t) { return steer_right_sq(g, t); });
        const double beta1 = std::atan2(bc.x(), bc.y());
        CHECK(close_abs(printed::eq15_beta1(g), beta1, 1e-12));
        CHECK(close_abs(corrected::eq15_beta1(g), beta1, 1e-12));
        // l_AD² − l_AD'²(φ) = k + a cos φ + b sin φ = k' + √(a² + b²) sin(φ + β2): β2 = atan2(a, b).
        const double l0_sq = steer_left_sq(g, 0.0);
        const Eigen::Vector2d ad = harmonic_coefficients([&](double t) { return l0_sq - steer_left_sq(g, t); });
        const double beta2 = std::atan2(ad.x(), ad.y());
        CAPTURE(beta1, beta2, printed::eq17_beta2(g), corrected::eq17_beta2(g));
        CHECK(std::abs(printed::eq17_beta2(g) - beta2) > disagree);  // E4
        CHECK(close_abs(corrected::eq17_beta2(g), beta2, 1e-12));
        CHECK(close_abs(corrected::eq17_beta2(g), -beta1, 1e-12));  // tan β2 = −tan β1
    }
}

TEST_CASE("paper: steer shortening, eq. (16) with eq. (17)", "[paper][steer]") {
    Random rng(84);
    for (int i = 0; i < geometries; ++i) {
        const SteerGeometry g = rng.steer();
        const double scale = steer_scale(g);
        CAPTURE(g.ab, g.cd, g.ge, g.gf);
        for (int k = 0; k < angles_per_geometry; ++k) {
            const double phi = rng.angle_off_zero();
            CAPTURE(phi);
            const Elongation e = elongation([&g](double t) { return steer_left_sq(g, t); }, phi);
            const double delta = -e.delta, truth = -e.truth;  // the shortening of AD, and l_AD² − l_AD'²
            // As printed (with the printed β2 of eq. (17)), the two sides disagree, and neither is the truth.
            check_printed_sides_disagree(printed::eq16_lhs(g, delta), printed::eq16_rhs(g, phi), truth);
            CHECK(rel_residual(printed::eq16_rhs(g, phi), truth) > disagree);
            // Corrected: Δ(2 l_AD − Δ) = right side = l_AD² − l_AD'².
            check_corrected_sides(corrected::eq16_lhs(g, delta), corrected::eq16_rhs(g, phi), truth, scale);
        }
    }
}

TEST_CASE("paper: rear pitch, eqs. (23) and (24)", "[paper][rear_pitch]") {
    Random rng(85);
    for (int i = 0; i < geometries; ++i) {
        const RearPitchGeometry g = rng.rear_pitch();
        const double scale = rear_scale(g);
        CAPTURE(g.ab, g.af, g.bc, g.cd, g.de);
        // Eq. (24): l_EF'² as a function of u = θr + atan(l_AF/l_AB) is k + a cos u + b sin u
        // = k − 2 l_BF √(l_CD² + (l_BC − l_DE)²) sin(u + α1), so α1 = atan2(−a, −b).
        const Eigen::Vector2d h = harmonic_coefficients([&](double u) { return rear_sq_of_u(g, u); });
        const double alpha1 = std::atan2(-h.x(), -h.y());
        CHECK(close_abs(printed::eq24_alpha1(g), alpha1, 1e-12));
        CHECK(close_abs(corrected::eq24_alpha1(g), alpha1, 1e-12));
        // … and the amplitude is 2 l_BF √(l_CD² + (l_BC − l_DE)²).
        const double amplitude = 2 * std::hypot(g.ab, g.af) * std::hypot(g.cd, g.bc - g.de);
        CHECK(close_rel(h.norm(), amplitude, 1e-12, scale));
        for (int k = 0; k < angles_per_geometry; ++k) {
            const double t = rng.angle_off_zero();
            CAPTURE(t);
            const auto [delta, truth] = elongation([&g](double u) { return rear_sq(g, u); }, t);  // of EF
            // As printed (E5): the two sides disagree.
            check_printed_sides_disagree(printed::eq23_lhs(g, delta), printed::eq23_rhs(g, t), truth);
            // The printed right side is l_EF² − l_EF'² less 2 l_BC l_DE.
            CHECK(close_rel(printed::eq23_rhs(g, t) + 2 * g.bc * g.de, -truth, agree, scale));
            // Corrected: Δ(2 l_EF + Δ) = right side = l_EF'² − l_EF².
            check_corrected_sides(corrected::eq23_lhs(g, delta), corrected::eq23_rhs(g, t), truth, scale);
        }
    }
}

TEST_CASE("paper: front pitch, eq. (27)", "[paper][front_pitch]") {
    Random rng(86);
    for (int i = 0; i < geometries; ++i) {
        const FrontPitchGeometry g = rng.front_pitch();
        const double scale = front_scale(g);
        const double l0_sq = front_sq(g, 0.0);
        CAPTURE(g.ab, g.bc, g.ad);
        // Eq. (26) agrees with the pins.
        CHECK(close_rel(g.ab * g.ab + (g.bc - g.ad) * (g.bc - g.ad), l0_sq, agree, scale));
        // α2 (E7): l_C'D² = k + a cos θ + b sin θ = k − 2 l_AD √(l_AB² + l_BC²) sin(θ + α2): α2 = atan2(−a, −b).
        const Eigen::Vector2d h = harmonic_coefficients([&](double t) { return front_sq(g, t); });
        CHECK(close_abs(corrected::eq27_alpha2(g), std::atan2(-h.x(), -h.y()), 1e-12));
        for (int k = 0; k < angles_per_geometry; ++k) {
            const double t = rng.angle_off_zero();
            CAPTURE(t);
            const auto [delta, truth] = elongation([&g](double u) { return front_sq(g, u); }, t);  // of CD
            // As printed: the left side is right, the right side has the wrong sign (E6).
            CHECK(close_rel(printed::eq27_lhs(g, delta), truth, agree, scale));
            CHECK(rel_residual(printed::eq27_lhs(g, delta), printed::eq27_rhs(g, t)) > disagree);
            CHECK(close_rel(printed::eq27_rhs(g, t), -truth, agree, scale));
            // Corrected.
            check_corrected_sides(corrected::eq27_lhs(g, delta), corrected::eq27_rhs(g, t), truth, scale);
        }
    }
}

// Fuzz finding (docs/reliability.md): finite but huge arguments made the unscaled forms overflow, and
// tiny dimensions a 0/0, returned as ±inf or NaN; now std::domain_error.
TEST_CASE("paper: a value that is not finite is reported, not returned (fuzz)", "[paper][errors]") {
    const SteerGeometry s = Mechanism::reference().steer();
    // Δ(Δ + 2 l_BC) with Δ = 1.9e185: Δ² = 3.6e370 overflows (the fuzzer's case, eq. (16)).
    ASMKIN_CHECK_THROWS_CONTAINING(corrected::eq16_lhs(s, 1.9e185), std::domain_error,
                                   "paper::corrected::eq16_lhs = -inf: not finite");
    ASMKIN_CHECK_THROWS_CONTAINING(printed::eq14_lhs(s, 1e200), std::domain_error,
                                   "paper::printed::eq14_lhs = inf: not finite");
    // Pin dimensions of 4.4e291 m: their products overflow in eq. (11).
    const SteerGeometry huge{4.4e291, 4.4e291, 4.4e291, 4.4e291};
    CHECK_THROWS_AS(printed::eq11_bc_squared(huge, 0.25), std::domain_error);
    // Dimensions of 1e-200 m: both sides of the ratio in eq. (17) underflow to 0.
    const SteerGeometry tiny{1e-200, 1e-200, 1e-200, 1e-200};
    CHECK_THROWS_AS(corrected::eq17_beta2(tiny), std::domain_error);
    // Large but representable: 1e100 m dimensions at φ = 0 give (ab/2 − cd/2)² + (ge + gf)² = 4e200 by hand.
    const SteerGeometry large{1e100, 1e100, 1e100, 1e100};
    CHECK(close_rel(printed::eq13_neutral_squared(large), 4e200, 1e-15));
}
