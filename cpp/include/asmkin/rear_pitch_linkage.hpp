#pragma once
// The rear pitch mechanism of Fig. 6, eqs. (18)–(22): two identical cylinders side by side.

#include "asmkin/cylinder_linkage.hpp"

namespace asmkin {

// Pin geometry of the rear pitch mechanism [m] (Fig. 6). In the plane of the figure, with the rear
// pitch axis B at the origin and A, B, C on one line: A = (−ab, 0), C = (bc, 0); the moving pin F sits
// at (−ab, af) at θr = 0 and turns about B; the fixed pin E = (bc − de, cd). This reproduces
// eqs. (18)–(22): l_BF = √(ab² + af²) and l_AC = ab + bc, which the paper uses without defining.
struct RearPitchGeometry {
    double ab;  // l_AB, from A to the pitch axis B along the line AC
    double af;  // l_AF, from the line AC to the moving pin F
    double bc;  // l_BC, from B to C along the line AC
    double cd;  // l_CD, from the line AC to D
    double de;  // l_DE, from D to the fixed pin E, parallel to AC towards A

    // Cylinder EF, eq. (22) expanded with eqs. (18)–(20):
    // l² = (bc − de)² + cd² + ab² + af² + 2 (ab (bc − de) − af cd) cos θr − 2 (af (bc − de) + ab cd) sin θr.
    CylinderLinkage linkage() const;

    // Throws std::invalid_argument naming the first dimension that is not positive and finite.
    void validate() const;
    bool operator==(const RearPitchGeometry& other) const;
    bool operator!=(const RearPitchGeometry& other) const { return !(*this == other); }
};

}  // namespace asmkin
