#include "asmkin/transmission.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

// Below this |dl/dθ| the joint is taken to be at a dead centre [m/rad]: the reference design's moment
// arms are centimetres, and a range that ends at a dead centre reaches it only to rounding.
constexpr double dead_centre_arm = 1e-12;

// "rear pitch (theta_r) range", "roll (psi) limits": what an angle of `joint` must lie in.
std::string joint_interval(Joint joint) {
    return joint_label(joint) + " (" + angle_symbol(joint) + ") " + (joint == Joint::roll ? "limits" : "range");
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Limits::nan: whether `angle` of `joint` is outside its limits (or not finite), so the result is NaN.
bool masked(const Mechanism& m, Joint joint, double angle, Limits limits) {
    detail::require_enum(limits, Limits::raise, Limits::ignore, "limits", "raise (0), nan (1) or ignore (2)");
    const AngleInterval r = joint_limits(m, joint);
    return limits == Limits::nan && !(angle >= r.lo && angle <= r.hi);
}

// `name`: the caller's argument, "angle" or "phi".
double checked_arm(const Mechanism& m, Cylinder c, double angle, Limits limits, const char* name = "angle") {
    const Joint j = joint_of(c);
    if (limits == Limits::raise) {
        check_joint_angle(m, j, angle, name);
    } else {
        detail::require_finite(angle, name);
    }
    return m.linkage(c).moment_arm(angle);
}

// Finite arguments whose product or quotient is past the largest double (a speed of 1e307 m/s over a
// moment arm of centimetres): reported, not returned as ±inf or NaN.
double finite_result(double value, const char* quantity, const std::string& arguments) {
    if (!std::isfinite(value)) {
        throw std::domain_error(std::string(quantity) + " = " + detail::format(value) + ": overflows for " + arguments);
    }
    return value;
}

}  // namespace

Joint joint_of(Cylinder cylinder) {
    // In Cylinder's order: steer_right, steer_left, rear_pitch, front_pitch.
    static constexpr std::array<Joint, 4> joints{Joint::steer, Joint::steer, Joint::rear_pitch, Joint::front_pitch};
    return detail::enum_lookup(joints, cylinder, "cylinder");
}

std::vector<Cylinder> cylinders_of(Joint joint) {
    switch (joint) {
        case Joint::rear_pitch: return {Cylinder::rear_pitch};
        case Joint::steer: return {Cylinder::steer_right, Cylinder::steer_left};
        case Joint::roll: return {};
        case Joint::front_pitch: return {Cylinder::front_pitch};
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

int cylinder_count(Cylinder cylinder) {
    joint_of(cylinder);  // rejects an unknown value
    return cylinder == Cylinder::rear_pitch ? 2 : 1;
}

AngleInterval joint_limits(const Mechanism& m, Joint joint) {
    const JointRanges& r = m.joint_ranges();
    switch (joint) {
        case Joint::rear_pitch: return {r.rear_pitch.lo, r.rear_pitch.hi};
        case Joint::steer: return {r.steer.lo, r.steer.hi};
        case Joint::roll: return {m.roll_limits().lo, m.roll_limits().hi};
        case Joint::front_pitch: return {r.front_pitch.lo, r.front_pitch.hi};
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

void check_joint_angle(const Mechanism& m, Joint joint, double angle, const std::string& name) {
    const AngleInterval lim = joint_limits(m, joint);
    detail::require_angle_in(angle, lim.lo, lim.hi, name, joint_interval(joint));
}

// ---- oil volumes ----------------------------------------------------------------------------------------

OilVolume displaced_volume(const CylinderSpec& spec, double delta_length) {
    detail::require_finite(delta_length, "delta_length");
    // The cap chamber grows by A_piston·Δl; the rod chamber shrinks by A_annulus·Δl (docs/modes.md).
    // 0.0 − x rather than −x, so that Δl = 0 gives +0, not −0.
    const std::string arguments = "delta_length = " + detail::format(delta_length) + " m";
    return {finite_result(spec.piston_area() * delta_length, "cap volume", arguments),
            finite_result(0.0 - spec.annulus_area() * delta_length, "rod volume", arguments)};
}

OilVolume OilVolumes::rear_pitch_total() const { return {2.0 * rear_pitch.cap, 2.0 * rear_pitch.rod}; }

OilVolume OilVolumes::total() const {
    const OilVolume rear = rear_pitch_total();
    return {steer_right.cap + steer_left.cap + rear.cap + front_pitch.cap,
            steer_right.rod + steer_left.rod + rear.rod + front_pitch.rod};
}

OilVolumes displaced_volumes(const CylinderSpec& spec, const CylinderLengths& from, const CylinderLengths& to) {
    // Named here: displaced_volume would only say "delta_length".
    for (const auto& [value, name] :
         {std::pair{from.steer_right, "from.steer_right"}, std::pair{from.steer_left, "from.steer_left"},
          std::pair{from.rear_pitch, "from.rear_pitch"}, std::pair{from.front_pitch, "from.front_pitch"},
          std::pair{to.steer_right, "to.steer_right"}, std::pair{to.steer_left, "to.steer_left"},
          std::pair{to.rear_pitch, "to.rear_pitch"}, std::pair{to.front_pitch, "to.front_pitch"}}) {
        detail::require_finite(value, name);
    }
    // Differences of finite lengths can overflow too (1e308 − (−1e308)).
    for (const auto& [value, name] :
         {std::pair{to.steer_right - from.steer_right, "to.steer_right - from.steer_right"},
          std::pair{to.steer_left - from.steer_left, "to.steer_left - from.steer_left"},
          std::pair{to.rear_pitch - from.rear_pitch, "to.rear_pitch - from.rear_pitch"},
          std::pair{to.front_pitch - from.front_pitch, "to.front_pitch - from.front_pitch"}}) {
        detail::require_finite(value, name);
    }
    return {displaced_volume(spec, to.steer_right - from.steer_right),
            displaced_volume(spec, to.steer_left - from.steer_left),
            displaced_volume(spec, to.rear_pitch - from.rear_pitch),
            displaced_volume(spec, to.front_pitch - from.front_pitch)};
}

// ---- velocity -------------------------------------------------------------------------------------------

double cylinder_speed(const Mechanism& m, Cylinder cylinder, double angle, double joint_rate, Limits limits) {
    detail::require_finite(joint_rate, "joint_rate");
    if (masked(m, joint_of(cylinder), angle, limits)) return nan;
    return finite_result(checked_arm(m, cylinder, angle, limits) * joint_rate, "cylinder_speed",
                         "joint_rate = " + detail::format(joint_rate) + " rad/s");
}

double joint_rate(const Mechanism& m, Cylinder cylinder, double angle, double cylinder_speed, Limits limits) {
    detail::require_finite(cylinder_speed, "cylinder_speed");
    if (masked(m, joint_of(cylinder), angle, limits)) return nan;
    const double arm = checked_arm(m, cylinder, angle, limits);
    if (!(std::abs(arm) > dead_centre_arm)) {
        throw std::domain_error("angle = " + detail::format(angle) + ": " + to_string(cylinder) +
                                " is at a dead centre there (dl/dtheta = " + detail::format(arm) +
                                " m/rad), so its speed does not determine the joint rate");
    }
    return finite_result(cylinder_speed / arm, "joint_rate",
                         "cylinder_speed = " + detail::format(cylinder_speed) +
                             " m/s over dl/dtheta = " + detail::format(arm) + " m/rad");
}

// ---- force and torque -----------------------------------------------------------------------------------

double cylinder_force(const CylinderSpec& spec, double cap_pressure, double rod_pressure) {
    detail::require_finite(cap_pressure, "cap_pressure");
    detail::require_finite(rod_pressure, "rod_pressure");
    return finite_result(cap_pressure * spec.piston_area() - rod_pressure * spec.annulus_area(), "force",
                         "cap_pressure = " + detail::format(cap_pressure) +
                             " Pa, rod_pressure = " + detail::format(rod_pressure) + " Pa");
}

double joint_torque(const Mechanism& m, Cylinder cylinder, double angle, double force, Limits limits) {
    detail::require_finite(force, "force");
    if (masked(m, joint_of(cylinder), angle, limits)) return nan;
    // Virtual work: τ·δθ = n·F·δl, so τ = n·F·dl/dθ (docs/modes.md); F·dl/dθ first, which is finite
    // whenever τ is.
    return finite_result(force * checked_arm(m, cylinder, angle, limits) * cylinder_count(cylinder), "torque",
                         "force = " + detail::format(force) + " N");
}

double steer_torque(const Mechanism& m, double phi, double force_right, double force_left, Limits limits) {
    detail::require_finite(force_right, "force_right");
    detail::require_finite(force_left, "force_left");
    if (masked(m, Joint::steer, phi, limits)) return nan;
    return finite_result(
        force_right * checked_arm(m, Cylinder::steer_right, phi, limits, "phi") +
            force_left * checked_arm(m, Cylinder::steer_left, phi, limits, "phi"),
        "torque",
        "force_right = " + detail::format(force_right) + " N, force_left = " + detail::format(force_left) + " N");
}

double pressure_torque(const Mechanism& m, Joint joint, double angle, double pressure, int direction, Limits limits) {
    if (joint == Joint::roll) {
        throw std::invalid_argument("joint = roll: the roll is passive, no cylinder drives it");
    }
    if (direction != 1 && direction != -1) {
        throw std::invalid_argument("direction = " + std::to_string(direction) +
                                    ": must be +1 (towards +theta) or -1 (towards -theta)");
    }
    detail::require_finite(pressure, "pressure");
    if (!(pressure >= 0.0)) {
        throw std::invalid_argument("pressure = " + detail::format(pressure) +
                                    ": must be >= 0 (gauge); the direction gives the sense");
    }
    if (masked(m, joint, angle, limits)) return nan;
    const CylinderSpec& spec = m.cylinder();
    const double piston = spec.piston_area(), annulus = spec.annulus_area();
    double torque = 0.0;
    for (const Cylinder c : cylinders_of(joint)) {
        // On the neutral branch l is monotone, so the sign of dl/dθ is direction() over the whole range.
        const bool extends = direction * m.linkage(c).direction() > 0;
        const double force = extends ? pressure * piston : -pressure * annulus;
        torque += force * checked_arm(m, c, angle, limits) * cylinder_count(c);
    }
    return finite_result(torque, "torque", "pressure = " + detail::format(pressure) + " Pa");
}

}  // namespace asmkin
