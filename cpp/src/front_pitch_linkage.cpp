#include "asmkin/front_pitch_linkage.hpp"

#include "asmkin/detail/check.hpp"

namespace asmkin {

void FrontPitchGeometry::validate() const {
    detail::require_fields(detail::require_positive, "FrontPitchGeometry", {{"ab", ab}, {"bc", bc}, {"ad", ad}});
}

CylinderLinkage FrontPitchGeometry::linkage() const {
    validate();
    // Eq. (25), second line.
    return {ab * ab + ad * ad + bc * bc, -2 * ad * bc, -2 * ab * ad};
}

bool FrontPitchGeometry::operator==(const FrontPitchGeometry& o) const {
    return ab == o.ab && bc == o.bc && ad == o.ad;
}

}  // namespace asmkin
