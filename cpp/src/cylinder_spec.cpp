#include "asmkin/cylinder_spec.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;

void require_areas(const CylinderSpec& s, const char* what) {
    if (!s.has_areas()) {
        throw std::invalid_argument(std::string("CylinderSpec.bore_diameter and rod_diameter are not given: ") + what +
                                    " needs both");
    }
    s.validate();  // a NaN or negative diameter would give a silent NaN or negative area
}

}  // namespace

double CylinderSpec::piston_area() const {
    require_areas(*this, "piston_area");
    const double D = *bore_diameter;
    return pi / 4.0 * D * D;
}

double CylinderSpec::annulus_area() const {
    require_areas(*this, "annulus_area");
    const double D = *bore_diameter, d = *rod_diameter;
    return pi / 4.0 * (D * D - d * d);
}

void CylinderSpec::validate() const {
    detail::require_positive(retracted_length, "CylinderSpec.retracted_length");
    detail::require_positive(stroke, "CylinderSpec.stroke");
    if (bore_diameter) detail::require_positive(*bore_diameter, "CylinderSpec.bore_diameter");
    if (rod_diameter) detail::require_positive(*rod_diameter, "CylinderSpec.rod_diameter");
    if (bore_diameter && !rod_diameter) {
        throw std::invalid_argument("CylinderSpec.rod_diameter is not given but bore_diameter = " +
                                    detail::format(*bore_diameter) + ": give both diameters or neither");
    }
    if (rod_diameter && !bore_diameter) {
        throw std::invalid_argument("CylinderSpec.bore_diameter is not given but rod_diameter = " +
                                    detail::format(*rod_diameter) + ": give both diameters or neither");
    }
    // A bore (or rod) as wide as the whole retracted cylinder is a value in mm among values in m (issue 13).
    for (const auto& [field, value] :
         {std::pair{"bore_diameter", bore_diameter}, std::pair{"rod_diameter", rod_diameter}}) {
        if (value && !(*value < retracted_length)) {
            throw std::invalid_argument(std::string("CylinderSpec.") + field + " = " + detail::format(*value) +
                                        ": must be less than retracted_length = " + detail::format(retracted_length) +
                                        "; " + detail::metres_advice);
        }
    }
    if (bore_diameter && !(*rod_diameter < *bore_diameter)) {
        throw std::invalid_argument("CylinderSpec.rod_diameter = " + detail::format(*rod_diameter) +
                                    ": must be less than bore_diameter = " + detail::format(*bore_diameter));
    }
}

bool CylinderSpec::operator==(const CylinderSpec& o) const {
    return retracted_length == o.retracted_length && stroke == o.stroke && bore_diameter == o.bore_diameter &&
           rod_diameter == o.rod_diameter;
}

}  // namespace asmkin
