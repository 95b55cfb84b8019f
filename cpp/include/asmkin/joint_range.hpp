#pragma once
// The range of an actuated joint: the interval around the neutral position in which every cylinder of
// the joint stays within its stroke and on its monotone branch (section 5's ranges).

#include <string>
#include <vector>

#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/cylinder_spec.hpp"
#include "asmkin/vocabulary.hpp"

namespace asmkin {

// What stops a joint at one end of its range.
enum class LimitKind {
    min_length,   // the cylinder is fully retracted
    max_length,   // the cylinder is fully extended
    dead_centre,  // dl/dθ = 0: the cylinder can no longer drive the joint
};

// The cylinder and the kind of limit that end a range.
struct RangeLimit {
    Cylinder cylinder;  // the cylinder that ends the range
    LimitKind kind;     // its stroke end, or a dead centre

    bool operator==(const RangeLimit& other) const { return cylinder == other.cylinder && kind == other.kind; }
    bool operator!=(const RangeLimit& other) const { return !(*this == other); }
};

// A joint range [lo, hi] ∋ 0 [rad] and what limits each end.
struct JointRange {
    double lo;            // lower end [rad], ≤ 0
    double hi;            // upper end [rad], ≥ 0
    RangeLimit lo_limit;  // what stops the joint at lo
    RangeLimit hi_limit;  // what stops the joint at hi

    // lo ≤ angle ≤ hi.
    bool contains(double angle) const { return angle >= lo && angle <= hi; }
    bool operator==(const JointRange& other) const;
    bool operator!=(const JointRange& other) const { return !(*this == other); }
};

// One cylinder acting on a joint.
struct JointCylinder {
    Cylinder cylinder;        // which cylinder, for the RangeLimit
    CylinderLinkage linkage;  // its l(θ)
};

// The range of a joint driven by `cylinders`, all of type `spec`: walking out from θ = 0 on each side,
// the first angle at which some cylinder reaches its minimum or maximum length, or a dead centre of
// its neutral branch, whichever comes first. A stroke end equal to the branch's extreme length as computed
// (the cylinder reaches l_min or l_max just at its dead centre) is reported as that stroke limit, at the
// dead centre to within √(2Δc) (docs/errors.md N-7); past such an end the length turns back. Throws
// std::invalid_argument if `cylinders` is empty or a cylinder's neutral length does not lie strictly inside
// the stroke, or lies inside it by rounding only, so that a range end computes as 0 rad or past it (N-8).
JointRange joint_range(const std::vector<JointCylinder>& cylinders, const CylinderSpec& spec);

// "min_length", "max_length", "dead_centre", as used in Python (to_string(Cylinder): vocabulary.hpp).
std::string to_string(LimitKind kind);

}  // namespace asmkin
