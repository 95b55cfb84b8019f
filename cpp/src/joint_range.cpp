#include "asmkin/joint_range.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

struct End {
    double angle;
    RangeLimit limit;
};

// How far the joint can turn from 0 towards `side` (+1 up, −1 down) before this cylinder stops it.
End cylinder_end(const JointCylinder& jc, const CylinderSpec& spec, int side) {
    const CylinderLinkage& L = jc.linkage;
    const AngleInterval branch = L.branch();
    const double dead_centre = side > 0 ? branch.hi : branch.lo;
    if (side * L.direction() > 0) {  // the cylinder extends on this side
        if (spec.max_length() <= L.max_length())
            return {L.angle(spec.max_length()), {jc.cylinder, LimitKind::max_length}};
    } else {  // it retracts on this side
        if (spec.min_length() >= L.min_length())
            return {L.angle(spec.min_length()), {jc.cylinder, LimitKind::min_length}};
    }
    return {dead_centre, {jc.cylinder, LimitKind::dead_centre}};
}

}  // namespace

JointRange joint_range(const std::vector<JointCylinder>& cylinders, const CylinderSpec& spec) {
    spec.validate();
    if (cylinders.empty()) throw std::invalid_argument("cylinders: must name at least one cylinder");
    for (const JointCylinder& jc : cylinders) {
        const double l0 = jc.linkage.neutral_length();
        // Strictly inside: at a stroke end the joint could not move to one side of neutral at all.
        if (!(l0 > spec.min_length() && l0 < spec.max_length())) {
            throw std::invalid_argument("neutral length of " + to_string(jc.cylinder) + " = " + detail::format(l0) +
                                        " m: must lie strictly inside the stroke " +
                                        detail::interval(spec.min_length(), spec.max_length()) + " m");
        }
    }
    End hi = cylinder_end(cylinders.front(), spec, +1);
    End lo = cylinder_end(cylinders.front(), spec, -1);
    for (std::size_t i = 1; i < cylinders.size(); ++i) {
        const End up = cylinder_end(cylinders[i], spec, +1);
        const End down = cylinder_end(cylinders[i], spec, -1);
        if (up.angle < hi.angle) hi = up;
        if (down.angle > lo.angle) lo = down;
    }
    // A neutral length a few ulps inside a stroke end passes the check above, but the end it sets can round
    // to 0 or past it (fuzz F10: about one linkage in ten with its stroke end 1 to 3 ulps from the neutral
    // length): the joint cannot leave neutral on that side by more than rounding, so such a design is
    // refused as one whose neutral length is at the stroke end.
    auto refuse = [&](const End& e, const char* side) {
        double l0 = 0.0;
        for (const JointCylinder& jc : cylinders) {
            if (jc.cylinder == e.limit.cylinder) l0 = jc.linkage.neutral_length();
        }
        const std::string end = e.limit.kind == LimitKind::min_length ? "l_min = " + detail::format(spec.min_length())
                                                                      : "l_max = " + detail::format(spec.max_length());
        throw std::invalid_argument("neutral length of " + to_string(e.limit.cylinder) + " = " + detail::format(l0) +
                                    " m: must lie strictly inside the stroke " +
                                    detail::interval(spec.min_length(), spec.max_length()) +
                                    " m by more than rounding (it is at " + end + " m to rounding: the " + side +
                                    " range end computes as " + detail::format(e.angle) + " rad)");
    };
    if (!(lo.angle < 0.0)) refuse(lo, "lower");
    if (!(hi.angle > 0.0)) refuse(hi, "upper");
    return {lo.angle, hi.angle, lo.limit, hi.limit};
}

bool JointRange::operator==(const JointRange& o) const {
    return lo == o.lo && hi == o.hi && lo_limit == o.lo_limit && hi_limit == o.hi_limit;
}

std::string to_string(LimitKind kind) {
    static constexpr std::array<const char*, 3> names{"min_length", "max_length", "dead_centre"};  // LimitKind's order
    return detail::enum_lookup(names, kind, "kind");
}

}  // namespace asmkin
