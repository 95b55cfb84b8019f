// The paper's closed forms as printed, and corrected (docs/errata.md). See asmkin/paper.hpp.

#include "asmkin/paper.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "asmkin/detail/check.hpp"

namespace asmkin::paper {

namespace {

// Terms shared by eqs. (11)–(17). With P = l_AB l_GE + l_CD l_GF and Q = 2 l_GE l_GF − l_AB l_CD / 2,
// eq. (11) is l_BC'² = K + P sin φ + Q cos φ with K = l_AB²/4 + l_CD²/4 + l_GE² + l_GF².
double steer_p(const SteerGeometry& g) { return g.ab * g.ge + g.cd * g.gf; }
double steer_q(const SteerGeometry& g) { return 2 * g.ge * g.gf - g.ab * g.cd / 2; }
double steer_k(const SteerGeometry& g) { return g.ab * g.ab / 4 + g.cd * g.cd / 4 + g.ge * g.ge + g.gf * g.gf; }
// The amplitude √(P² + Q²) of eqs. (14) and (16): √((l_AB l_GE + l_CD l_GF)² + ¼(l_AB l_CD − 4 l_GF l_GE)²).
double steer_amplitude(const SteerGeometry& g) { return std::hypot(steer_p(g), steer_q(g)); }
// l_BC = l_AD at φ = 0, eq. (13).
double steer_neutral(const SteerGeometry& g) { return std::sqrt(printed::eq13_neutral_squared(g)); }

// Eq. (21) and the implied l_AC = l_AB + l_BC, l_BF = √(l_AB² + l_AF²).
double rear_ac(const RearPitchGeometry& g) { return g.ab + g.bc; }
double rear_bf(const RearPitchGeometry& g) { return std::hypot(g.ab, g.af); }
double rear_neutral(const RearPitchGeometry& g) {
    return std::hypot(rear_ac(g) - g.de, g.af - g.cd);  // eq. (21)
}
// The trigonometric term of eq. (23): 2 l_BF √(l_CD² + (l_BC − l_DE)²) sin(θr + atan(l_AF/l_AB) + α1).
double rear_wave(const RearPitchGeometry& g, double theta_r) {
    return 2 * rear_bf(g) * std::hypot(g.cd, g.bc - g.de) *
           std::sin(theta_r + std::atan(g.af / g.ab) + printed::eq24_alpha1(g));
}
// The constant of eq. (23) as printed: l_AC² + l_AF² − l_BC² − l_BF² − 2 l_AC l_DE − 2 l_AF l_CD.
double rear_printed_constant(const RearPitchGeometry& g) {
    const double ac = rear_ac(g), bf = rear_bf(g);
    return ac * ac + g.af * g.af - g.bc * g.bc - bf * bf - 2 * ac * g.de - 2 * g.af * g.cd;
}

double front_neutral(const FrontPitchGeometry& g) { return std::hypot(g.ab, g.bc - g.ad); }  // eq. (26)

// The equations are evaluated as written, unscaled: dimensions or a Δ far beyond any mechanism's overflow
// (products of two of them past 1e308), and tiny ones can make a ratio 0/0. Such a value is reported, not
// returned.
double result(double value, const char* equation) {
    if (!std::isfinite(value)) {
        throw std::domain_error(std::string(equation) + " = " + detail::format(value) +
                                ": not finite for these dimensions and arguments (an overflow or 0/0)");
    }
    return value;
}

// One side of an equation: the geometry checked, then the argument if there is one, then the value.
template <class Geometry, class F>
double side(const char* equation, const Geometry& g, F value) {
    g.validate();
    return result(value(), equation);
}

template <class Geometry, class F>
double side(const char* equation, const Geometry& g, double arg, const char* arg_name, F value) {
    g.validate();
    detail::require_finite(arg, arg_name);
    return result(value(), equation);
}

}  // namespace

namespace printed {

double eq11_bc_squared(const SteerGeometry& g, double phi) {
    return side("paper::printed::eq11_bc_squared", g, phi, "phi", [&] {
        return std::sin(phi) * g.ab * g.ge + std::sin(phi) * g.cd * g.gf - 0.5 * g.ab * g.cd * std::cos(phi) +
               2 * std::cos(phi) * g.ge * g.gf + steer_k(g);
    });
}

double eq12_ad_squared(const SteerGeometry& g, double phi) {
    return side("paper::printed::eq12_ad_squared", g, phi, "phi", [&] {
        return 0.5 * g.ab * g.cd * std::cos(phi) + 2 * std::cos(phi) * g.ge * g.gf - std::sin(phi) * g.ab * g.ge -
               std::sin(phi) * g.cd * g.gf + steer_k(g);
    });
}

double eq13_neutral_squared(const SteerGeometry& g) {
    return side("paper::printed::eq13_neutral_squared", g, [&] {
        return g.ab * g.ab / 4 - g.ab * g.cd / 2 + g.cd * g.cd / 4 + g.ge * g.ge + 2 * g.gf * g.ge + g.gf * g.gf;
    });
}

double eq14_lhs(const SteerGeometry& g, double delta_bc) {
    return side("paper::printed::eq14_lhs", g, delta_bc, "delta_bc",
                [&] { return delta_bc * (delta_bc + steer_neutral(g)); });
}

double eq14_rhs(const SteerGeometry& g, double phi) {
    return side("paper::printed::eq14_rhs", g, phi, "phi",
                [&] { return steer_amplitude(g) * std::sin(phi + eq15_beta1(g)) + g.ab * g.cd / 2 - 2 * g.gf * g.ge; });
}

double eq15_beta1(const SteerGeometry& g) {
    return side("paper::printed::eq15_beta1", g,
                [&] { return std::atan((4 * g.gf * g.ge - g.ab * g.cd) / (2 * (g.ab * g.ge + g.cd * g.gf))); });
}

double eq16_lhs(const SteerGeometry& g, double delta_ad) {
    return side("paper::printed::eq16_lhs", g, delta_ad, "delta_ad",
                [&] { return delta_ad * (delta_ad + steer_neutral(g)); });
}

double eq16_rhs(const SteerGeometry& g, double phi) {
    return side("paper::printed::eq16_rhs", g, phi, "phi",
                [&] { return steer_amplitude(g) * std::sin(phi + eq17_beta2(g)) - g.ab * g.cd / 2 + 2 * g.gf * g.ge; });
}

double eq17_beta2(const SteerGeometry& g) {
    return side("paper::printed::eq17_beta2", g,
                [&] { return std::atan((2 * g.ab * g.ge + 2 * g.cd * g.gf) / (g.ab * g.cd - 4 * g.gf * g.ge)); });
}

double eq23_lhs(const RearPitchGeometry& g, double delta_ef) {
    return side("paper::printed::eq23_lhs", g, delta_ef, "delta_ef",
                [&] { return delta_ef * (2 * rear_neutral(g) - delta_ef); });
}

double eq23_rhs(const RearPitchGeometry& g, double theta_r) {
    return side("paper::printed::eq23_rhs", g, theta_r, "theta_r",
                [&] { return rear_printed_constant(g) + rear_wave(g, theta_r); });
}

double eq24_alpha1(const RearPitchGeometry& g) {
    return side("paper::printed::eq24_alpha1", g, [&] { return std::atan((-g.bc + g.de) / g.cd); });
}

double eq27_lhs(const FrontPitchGeometry& g, double delta_cd) {
    return side("paper::printed::eq27_lhs", g, delta_cd, "delta_cd",
                [&] { return delta_cd * (2 * front_neutral(g) + delta_cd); });
}

double eq27_rhs(const FrontPitchGeometry& g, double theta_f) {
    return side("paper::printed::eq27_rhs", g, theta_f, "theta_f",
                [&] { return 2 * g.ad * (g.ab * std::sin(theta_f) + g.bc * std::cos(theta_f) - g.bc); });
}

}  // namespace printed

namespace corrected {

double eq11_bc_squared(const SteerGeometry& g, double phi) {
    return side("paper::corrected::eq11_bc_squared", g, phi, "phi", [&] { return printed::eq11_bc_squared(g, phi); });
}

// E1: l_AD'² = K − P sin φ + Q cos φ; the printed (12) has +l_AB l_CD cos φ / 2 where Q has −.
double eq12_ad_squared(const SteerGeometry& g, double phi) {
    return side("paper::corrected::eq12_ad_squared", g, phi, "phi",
                [&] { return steer_k(g) - steer_p(g) * std::sin(phi) + steer_q(g) * std::cos(phi); });
}

double eq13_neutral_squared(const SteerGeometry& g) {
    return side("paper::corrected::eq13_neutral_squared", g, [&] { return printed::eq13_neutral_squared(g); });
}

// E2: l_BC'² − l_BC² = (l_BC + Δ)² − l_BC² = Δ(Δ + 2 l_BC).
double eq14_lhs(const SteerGeometry& g, double delta_bc) {
    return side("paper::corrected::eq14_lhs", g, delta_bc, "delta_bc",
                [&] { return delta_bc * (delta_bc + 2 * steer_neutral(g)); });
}

double eq14_rhs(const SteerGeometry& g, double phi) {
    return side("paper::corrected::eq14_rhs", g, phi, "phi", [&] { return printed::eq14_rhs(g, phi); });
}

double eq15_beta1(const SteerGeometry& g) {
    return side("paper::corrected::eq15_beta1", g, [&] { return printed::eq15_beta1(g); });
}

// E3: for a shortening Δ, l_AD² − l_AD'² = l_AD² − (l_AD − Δ)² = Δ(2 l_AD − Δ).
double eq16_lhs(const SteerGeometry& g, double delta_ad) {
    return side("paper::corrected::eq16_lhs", g, delta_ad, "delta_ad",
                [&] { return delta_ad * (2 * steer_neutral(g) - delta_ad); });
}

double eq16_rhs(const SteerGeometry& g, double phi) {
    return side("paper::corrected::eq16_rhs", g, phi, "phi",
                [&] { return steer_amplitude(g) * std::sin(phi + eq17_beta2(g)) - g.ab * g.cd / 2 + 2 * g.gf * g.ge; });
}

// E4: P sin φ − Q cos φ = √(P² + Q²) sin(φ + β2) needs tan β2 = −Q/P = −tan β1 (P > 0, so atan is exact).
double eq17_beta2(const SteerGeometry& g) {
    return side("paper::corrected::eq17_beta2", g,
                [&] { return std::atan((g.ab * g.cd - 4 * g.gf * g.ge) / (2 * (g.ab * g.ge + g.cd * g.gf))); });
}

// E5: for an elongation Δ, l_EF'² − l_EF² = Δ(2 l_EF + Δ).
double eq23_lhs(const RearPitchGeometry& g, double delta_ef) {
    return side("paper::corrected::eq23_lhs", g, delta_ef, "delta_ef",
                [&] { return delta_ef * (2 * rear_neutral(g) + delta_ef); });
}

// E5: the printed right side is l_EF² − l_EF'² less its term 2 l_BC l_DE; negated for an elongation.
double eq23_rhs(const RearPitchGeometry& g, double theta_r) {
    return side("paper::corrected::eq23_rhs", g, theta_r, "theta_r",
                [&] { return -(rear_printed_constant(g) + 2 * g.bc * g.de) - rear_wave(g, theta_r); });
}

double eq24_alpha1(const RearPitchGeometry& g) {
    return side("paper::corrected::eq24_alpha1", g, [&] { return printed::eq24_alpha1(g); });
}

double eq27_lhs(const FrontPitchGeometry& g, double delta_cd) {
    return side("paper::corrected::eq27_lhs", g, delta_cd, "delta_cd", [&] { return printed::eq27_lhs(g, delta_cd); });
}

// E6, E7: l_C'D² − l_CD² = −2 l_AD (l_AB sin θf + l_BC cos θf − l_BC)
//                         = −2 l_AD (√(l_AB² + l_BC²) sin(θf + α2) − l_BC).
double eq27_rhs(const FrontPitchGeometry& g, double theta_f) {
    return side("paper::corrected::eq27_rhs", g, theta_f, "theta_f",
                [&] { return -2 * g.ad * (std::hypot(g.ab, g.bc) * std::sin(theta_f + eq27_alpha2(g)) - g.bc); });
}

// E7: l_AB sin θf + l_BC cos θf = √(l_AB² + l_BC²) sin(θf + α2) with tan α2 = l_BC / l_AB.
double eq27_alpha2(const FrontPitchGeometry& g) {
    return side("paper::corrected::eq27_alpha2", g, [&] { return std::atan(g.bc / g.ab); });
}

}  // namespace corrected

}  // namespace asmkin::paper
