#pragma once
// The paper's closed forms exactly as printed, and their corrections (docs/errata.md).
//
// THIS IS THE PAPER'S TEXT, NOT THE LIBRARY'S MODEL. The library computes every length from the
// geometric equations (7)–(10), (18)–(22), (25) through CylinderLinkage. These functions exist so that
// the paper can be checked, and each discrepancy shown, against that geometry.
//
// Conventions: `*_lhs` and `*_rhs` are the two sides of an equation; an equation holds when they are
// equal. Δ arguments are as each equation defines them (printed: the paper's reading; corrected: the
// elongation l' − l, except eq. (16) where the paper's "shortening" l − l' is kept). The neutral lengths
// l_BC = l_AD, l_EF and l_CD that the printed forms use come from eqs. (13), (21) and (26).
//
// Errors: std::invalid_argument for a geometry that fails its validate() or a non-finite angle or Δ;
// std::domain_error where the value itself is not finite (dimensions or a Δ so large that a product
// overflows, or so small that a ratio is 0/0).

#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"

namespace asmkin::paper {

namespace printed {
// Each function is one side of the equation it names, as printed (SI units: m, m², rad).
double eq11_bc_squared(const SteerGeometry& g, double phi);
double eq12_ad_squared(const SteerGeometry& g, double phi);
double eq13_neutral_squared(const SteerGeometry& g);
double eq14_lhs(const SteerGeometry& g, double delta_bc);
double eq14_rhs(const SteerGeometry& g, double phi);
double eq15_beta1(const SteerGeometry& g);
double eq16_lhs(const SteerGeometry& g, double delta_ad);
double eq16_rhs(const SteerGeometry& g, double phi);
double eq17_beta2(const SteerGeometry& g);
double eq23_lhs(const RearPitchGeometry& g, double delta_ef);
double eq23_rhs(const RearPitchGeometry& g, double theta_r);
double eq24_alpha1(const RearPitchGeometry& g);
double eq27_lhs(const FrontPitchGeometry& g, double delta_cd);
double eq27_rhs(const FrontPitchGeometry& g, double theta_f);
}  // namespace printed

namespace corrected {
// The same equations derived again from the geometry; the trailing comments name the erratum.
double eq11_bc_squared(const SteerGeometry& g, double phi);
double eq12_ad_squared(const SteerGeometry& g, double phi);  // E1: sign of the (1/2) l_AB l_CD cos φ term
double eq13_neutral_squared(const SteerGeometry& g);
double eq14_lhs(const SteerGeometry& g, double delta_bc);  // E2: Δ(Δ + 2 l_BC)
double eq14_rhs(const SteerGeometry& g, double phi);
double eq15_beta1(const SteerGeometry& g);
double eq16_lhs(const SteerGeometry& g, double delta_ad);  // E3: Δ(2 l_AD − Δ) for a shortening Δ
double eq16_rhs(const SteerGeometry& g, double phi);
double eq17_beta2(const SteerGeometry& g);                     // E4: tan β2 = −tan β1
double eq23_lhs(const RearPitchGeometry& g, double delta_ef);  // E5: Δ(2 l_EF + Δ) for an elongation Δ
double eq23_rhs(const RearPitchGeometry& g, double theta_r);   // E5: sign, and the missing 2 l_BC l_DE
double eq24_alpha1(const RearPitchGeometry& g);
double eq27_lhs(const FrontPitchGeometry& g, double delta_cd);
double eq27_rhs(const FrontPitchGeometry& g, double theta_f);  // E6: sign; E7: α2 defined
double eq27_alpha2(const FrontPitchGeometry& g);               // E7: tan α2 = l_BC / l_AB
}  // namespace corrected

}  // namespace asmkin::paper
