#include "asmkin/rear_pitch_linkage.hpp"

#include "asmkin/detail/check.hpp"

namespace asmkin {

void RearPitchGeometry::validate() const {
    detail::require_fields(detail::require_positive, "RearPitchGeometry",
                           {{"ab", ab}, {"af", af}, {"bc", bc}, {"cd", cd}, {"de", de}});
}

CylinderLinkage RearPitchGeometry::linkage() const {
    validate();
    // Eq. (22) with (18)–(20): l_GC − de = (bc − de) + ab cos θr − af sin θr and
    // l_GF' − cd = af cos θr + ab sin θr − cd, since l_BF cos(θr + atan(af/ab)) = ab cos θr − af sin θr and
    // l_BF sin(θr + atan(af/ab)) = af cos θr + ab sin θr. Squaring and adding:
    const double e = bc - de;
    return {e * e + cd * cd + ab * ab + af * af, 2 * (ab * e - af * cd), -2 * (af * e + ab * cd)};
}

bool RearPitchGeometry::operator==(const RearPitchGeometry& o) const {
    return ab == o.ab && af == o.af && bc == o.bc && cd == o.cd && de == o.de;
}

}  // namespace asmkin
