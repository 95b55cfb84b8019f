#pragma once
// The front pitch mechanism of Fig. 7, eqs. (25)–(26): one cylinder CD.

#include "asmkin/cylinder_linkage.hpp"

namespace asmkin {

// Pin geometry of the front pitch mechanism [m] (Fig. 7). With the front pitch axis A at the origin:
// the moving pin D turns about A and sits at (0, ad) at θf = 0; the fixed pin C = (ab, bc), B = (ab, 0).
// This reproduces eq. (25) term by term.
struct FrontPitchGeometry {
    double ab;  // l_AB, from the pitch axis A to B
    double bc;  // l_BC, from B to the fixed pin C
    double ad;  // l_AD, from the pitch axis A to the moving pin D

    // Cylinder CD, eq. (25): l² = ab² + ad² + bc² − 2 ab ad sin θf − 2 ad bc cos θf.
    // It shortens as θf grows (ks = −2 ab ad < 0 for any positive dimensions).
    CylinderLinkage linkage() const;

    // Throws std::invalid_argument naming the first dimension that is not positive and finite.
    void validate() const;
    bool operator==(const FrontPitchGeometry& other) const;
    bool operator!=(const FrontPitchGeometry& other) const { return !(*this == other); }
};

}  // namespace asmkin
