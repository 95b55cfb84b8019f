#include "asmkin/cylinder_spec.hpp"

#include "asmkin/detail/check.hpp"

namespace asmkin {

void CylinderSpec::validate() const {
    detail::require_positive(retracted_length, "CylinderSpec.retracted_length");
    detail::require_positive(stroke, "CylinderSpec.stroke");
}

bool CylinderSpec::operator==(const CylinderSpec& o) const {
    return retracted_length == o.retracted_length && stroke == o.stroke;
}

}  // namespace asmkin
