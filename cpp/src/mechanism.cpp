#include "asmkin/mechanism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;

// Builds a linkage, prefixing any geometry error with the Mechanism field it comes from.
template <class Make>
CylinderLinkage make_linkage(const char* field, Make make) {
    try {
        return make();
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string(field) + ": " + e.what());
    }
}

void require_limits(Limits limits) {
    detail::require_enum(limits, Limits::raise, Limits::ignore, "limits", "raise (0), nan (1) or ignore (2)");
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The point check of chain.cpp's point_in_rear, for a masked configuration that does not reach it.
void require_point(const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) detail::require_coordinate(p[i], "point[" + std::to_string(i) + "]");
}

// Whether a call evaluates the geometry at q: raise checks (and throws), ignore only needs finite angles
// (the chain's own check), nan masks a configuration outside the limits (a NaN angle is outside).
bool evaluate(const Mechanism& m, const JointAngles& q, Limits limits) {
    require_limits(limits);
    if (limits == Limits::raise) m.require_within_limits(q);
    return limits != Limits::nan || m.within_limits(q);
}

}  // namespace

void RollLimits::validate() const {
    detail::require_finite(lo, "RollLimits.lo");
    detail::require_finite(hi, "RollLimits.hi");
    if (!(lo >= -pi && lo <= 0.0)) {
        throw std::invalid_argument("RollLimits.lo = " + detail::format(lo) + ": must lie in [-pi, 0]");
    }
    if (!(hi >= 0.0 && hi <= pi)) {
        throw std::invalid_argument("RollLimits.hi = " + detail::format(hi) + ": must lie in [0, pi]");
    }
    if (!(lo < hi)) throw std::invalid_argument("RollLimits: lo = hi = 0 leaves no roll; need lo < hi");
}

Mechanism::Mechanism(const ChainLengths& chain, const SteerGeometry& steer, const RearPitchGeometry& rear_pitch,
                     const FrontPitchGeometry& front_pitch, const CylinderSpec& cylinder, const RollLimits& roll_limits)
    : chain_(chain),
      steer_(steer),
      rear_pitch_(rear_pitch),
      front_pitch_(front_pitch),
      cylinder_(cylinder),
      roll_limits_(roll_limits),
      linkages_{make_linkage("steer", [&] { return steer.right_linkage(); }),
                make_linkage("steer", [&] { return steer.left_linkage(); }),
                make_linkage("rear_pitch", [&] { return rear_pitch.linkage(); }),
                make_linkage("front_pitch", [&] { return front_pitch.linkage(); })},
      ranges_{} {
    chain_.validate();
    cylinder_.validate();
    roll_limits_.validate();
    ranges_.steer = joint_range({{Cylinder::steer_right, linkage(Cylinder::steer_right)},
                                 {Cylinder::steer_left, linkage(Cylinder::steer_left)}},
                                cylinder_);
    ranges_.rear_pitch = joint_range({{Cylinder::rear_pitch, linkage(Cylinder::rear_pitch)}}, cylinder_);
    ranges_.front_pitch = joint_range({{Cylinder::front_pitch, linkage(Cylinder::front_pitch)}}, cylinder_);
}

Mechanism Mechanism::reference() {
    // Whole millimetres; docs/reference-design.md gives the assumptions, and asmkin.design.synthesize
    // (scripts/synthesize_reference.py on the command line) the search that chose the pins.
    return {ChainLengths{0.750, 0.200, 0.250, 0.750},
            SteerGeometry{0.127, 0.197, 0.159, 0.014},
            RearPitchGeometry{0.192, 0.074, 0.020, 0.108, 0.036},
            FrontPitchGeometry{0.056, 0.015, 0.184},
            CylinderSpec::paper(),
            RollLimits{-0.5, 0.5}};
}

const CylinderLinkage& Mechanism::linkage(Cylinder cylinder) const {
    const auto i = static_cast<std::size_t>(cylinder);
    if (i >= linkages_.size()) throw std::invalid_argument("cylinder: unknown value " + std::to_string(i));
    return linkages_[i];
}

bool Mechanism::within_limits(const JointAngles& q) const {
    return ranges_.rear_pitch.contains(q.theta_r) && ranges_.steer.contains(q.phi) && q.psi >= roll_limits_.lo &&
           q.psi <= roll_limits_.hi && ranges_.front_pitch.contains(q.theta_f);
}

void Mechanism::require_within_limits(const JointAngles& q, const std::string& suffix) const {
    detail::require_angle_in(q.theta_r, ranges_.rear_pitch.lo, ranges_.rear_pitch.hi, "theta_r" + suffix,
                             "rear pitch range");
    detail::require_angle_in(q.phi, ranges_.steer.lo, ranges_.steer.hi, "phi" + suffix, "steer range");
    detail::require_angle_in(q.psi, roll_limits_.lo, roll_limits_.hi, "psi" + suffix, "roll limits");
    detail::require_angle_in(q.theta_f, ranges_.front_pitch.lo, ranges_.front_pitch.hi, "theta_f" + suffix,
                             "front pitch range");
}

std::array<Eigen::Matrix4d, 5> Mechanism::frames(const JointAngles& q, const RearPose& pose, Limits limits) const {
    if (evaluate(*this, q, limits)) return asmkin::frames(chain_, q, pose);
    (void)T_0_1(pose);  // a bad pose is an error whatever the joints, as in the batch calls
    std::array<Eigen::Matrix4d, 5> T;
    T.fill(Eigen::Matrix4d::Constant(nan));
    return T;
}

Eigen::Matrix4d Mechanism::forward(const JointAngles& q, const RearPose& pose, Limits limits) const {
    return frames(q, pose, limits)[4];
}

Eigen::Vector3d Mechanism::front_center(const JointAngles& q, Limits limits) const {
    if (evaluate(*this, q, limits)) return asmkin::front_center(chain_, q);
    return Eigen::Vector3d::Constant(nan);
}

Eigen::Vector3d Mechanism::point_in_rear(const JointAngles& q, const Eigen::Vector3d& p_5, Limits limits) const {
    if (evaluate(*this, q, limits)) return asmkin::point_in_rear(chain_, q, p_5);
    require_point(p_5);
    return Eigen::Vector3d::Constant(nan);
}

Eigen::Vector3d Mechanism::point_in_world(const JointAngles& q, const Eigen::Vector3d& p_5, const RearPose& pose,
                                          Limits limits) const {
    if (evaluate(*this, q, limits)) return asmkin::point_in_world(chain_, q, p_5, pose);
    require_point(p_5);
    (void)T_0_1(pose);
    return Eigen::Vector3d::Constant(nan);
}

CylinderLengths Mechanism::cylinder_lengths(double theta_r, double phi, double theta_f, Limits limits) const {
    require_limits(limits);
    if (limits == Limits::nan) {
        // Each length is masked by its own joint only: the lengths of one configuration are independent.
        auto length = [](const CylinderLinkage& L, const JointRange& r, double angle) {
            return r.contains(angle) ? L.length(angle) : nan;
        };
        const double right = length(linkage(Cylinder::steer_right), ranges_.steer, phi);
        const double left = length(linkage(Cylinder::steer_left), ranges_.steer, phi);
        return {right, left, length(linkage(Cylinder::rear_pitch), ranges_.rear_pitch, theta_r),
                length(linkage(Cylinder::front_pitch), ranges_.front_pitch, theta_f)};
    }
    const JointAngles q{theta_r, phi, 0.0, theta_f};  // ψ = 0 always lies within the roll limits
    q.validate();
    if (limits == Limits::raise) require_within_limits(q);
    return {linkage(Cylinder::steer_right).length(phi), linkage(Cylinder::steer_left).length(phi),
            linkage(Cylinder::rear_pitch).length(theta_r), linkage(Cylinder::front_pitch).length(theta_f)};
}

double Mechanism::joint_angle(Cylinder cylinder, double length, Limits limits, const std::string& name) const {
    detail::require_enum(cylinder, Cylinder::steer_right, Cylinder::front_pitch, "cylinder",
                         "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
    require_limits(limits);
    const std::string label = name.empty() ? to_string(cylinder) : name;
    const bool raise = limits != Limits::nan;
    if (raise) detail::require_finite(length, label);
    const CylinderLinkage& L = linkage(cylinder);
    // The forward model rounds: at a range end it can give a length an ulp past the stroke end, and
    // the inverse of an in-range length can land an ulp past the range. Within these tolerances a
    // value counts as at the limit, so inverse∘forward is the identity up to the range ends.
    constexpr double length_tolerance = 1e-12;  // [m]
    constexpr double angle_tolerance = 1e-12;   // [rad]
    if (limits == Limits::ignore) {
        // No stroke, no joint range: the neutral branch of the linkage alone, between its dead centres.
        if (!(length >= L.min_length() - length_tolerance && length <= L.max_length() + length_tolerance)) {
            throw std::domain_error(label + " = " + detail::format(length) + ": the linkage cannot reach it; its " +
                                    "lengths between its dead centres are " +
                                    detail::interval(L.min_length(), L.max_length()) + " m");
        }
        return L.angle(std::clamp(length, L.min_length(), L.max_length()));
    }
    const double lmin = cylinder_.min_length(), lmax = cylinder_.max_length();
    if (!(length >= lmin - length_tolerance && length <= lmax + length_tolerance)) {
        if (!raise) return nan;
        throw std::domain_error(label + " = " + detail::format(length) + ": outside the stroke " +
                                detail::interval(lmin, lmax) + " m");
    }
    const JointRange& range = cylinder == Cylinder::rear_pitch    ? ranges_.rear_pitch
                              : cylinder == Cylinder::front_pitch ? ranges_.front_pitch
                                                                  : ranges_.steer;
    // A length within the stroke can still lie past a dead centre, or (steer) put the other cylinder
    // out of its stroke: in both cases the angle falls outside the joint range.
    const double l = std::clamp(length, lmin, lmax);
    if (l >= L.min_length() - length_tolerance && l <= L.max_length() + length_tolerance) {
        const double angle = L.angle(std::clamp(l, L.min_length(), L.max_length()));
        if (angle >= range.lo - angle_tolerance && angle <= range.hi + angle_tolerance) {
            return std::clamp(angle, range.lo, range.hi);
        }
    }
    if (!raise) return nan;
    throw std::domain_error(label + " = " + detail::format(length) + " m: maps outside the joint range " +
                            detail::interval(range.lo, range.hi) + " rad, whose ends are set by " +
                            to_string(range.lo_limit.cylinder) + " (" + to_string(range.lo_limit.kind) + ") and " +
                            to_string(range.hi_limit.cylinder) + " (" + to_string(range.hi_limit.kind) + ")");
}

bool Mechanism::operator==(const Mechanism& o) const {
    return chain_ == o.chain_ && steer_ == o.steer_ && rear_pitch_ == o.rear_pitch_ && front_pitch_ == o.front_pitch_ &&
           cylinder_ == o.cylinder_ && roll_limits_ == o.roll_limits_;
}

}  // namespace asmkin
