#include "asmkin/steer_linkage.hpp"

#include "asmkin/detail/check.hpp"

namespace asmkin {

void SteerGeometry::validate() const {
    detail::require_fields(detail::require_positive, "SteerGeometry", {{"ab", ab}, {"cd", cd}, {"ge", ge}, {"gf", gf}});
}

CylinderLinkage SteerGeometry::right_linkage() const {
    validate();
    // Eq. (11), from (7)–(8) by Pythagoras.
    return {ab * ab / 4 + cd * cd / 4 + ge * ge + gf * gf, 2 * ge * gf - ab * cd / 2, ab * ge + cd * gf};
}

CylinderLinkage SteerGeometry::left_linkage() const {
    validate();
    // Eq. (12) as it follows from (9)–(10); the printed (12) has +(1/2) l_AB l_CD cos φ (errata E1).
    return {ab * ab / 4 + cd * cd / 4 + ge * ge + gf * gf, 2 * ge * gf - ab * cd / 2, -(ab * ge + cd * gf)};
}

bool SteerGeometry::operator==(const SteerGeometry& o) const {
    return ab == o.ab && cd == o.cd && ge == o.ge && gf == o.gf;
}

}  // namespace asmkin
