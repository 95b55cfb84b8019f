#pragma once
// The steer mechanism of Fig. 4(b), eqs. (7)–(13): two cylinders in a trapezoid about the steer axis G.

#include "asmkin/cylinder_linkage.hpp"

namespace asmkin {

// Pin geometry of the steer trapezoid [m] (Fig. 4(b)). With x forward, y to the left and the steer
// axis G at the origin: A = (−gf, ab/2), B = (−gf, −ab/2) on one body; C = (ge, −cd/2),
// D = (ge, cd/2) on the other, which turns by φ about G. Cylinder BC is on the vehicle's right
// (y < 0) and AD on its left; these coordinates reproduce eqs. (7)–(10) term by term.
struct SteerGeometry {
    double ab;  // l_AB, distance between the pins A and B
    double cd;  // l_CD, distance between the pins C and D
    double ge;  // l_GE, from the steer axis G to the line CD
    double gf;  // l_GF, from the steer axis G to the line AB

    // Cylinder BC, eq. (11): l² = ab²/4 + cd²/4 + ge² + gf² + (2 ge gf − ab cd/2) cos φ
    //                             + (ab ge + cd gf) sin φ. It lengthens when φ > 0 (a left turn).
    CylinderLinkage right_linkage() const;
    // Cylinder AD, eq. (12) with its sign corrected (docs/errata.md, E1): the same as BC with
    // sin φ → −sin φ, so l_AD(φ) = l_BC(−φ). It shortens when φ > 0.
    CylinderLinkage left_linkage() const;

    // Throws std::invalid_argument naming the first dimension that is not positive and finite.
    void validate() const;
    bool operator==(const SteerGeometry& other) const;
    bool operator!=(const SteerGeometry& other) const { return !(*this == other); }
};

}  // namespace asmkin
