#include "asmkin/transmission.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

// Below this |dl/dθ| the joint is taken to be at a dead centre [m/rad]: the reference design's moment
// arms are centimetres, and a range that ends at a dead centre reaches it only to rounding.
constexpr double dead_centre_arm = 1e-12;

const char* joint_label(Joint joint) {
    switch (joint) {
        case Joint::theta_r: return "rear pitch (theta_r) range";
        case Joint::phi: return "steer (phi) range";
        case Joint::psi: return "roll (psi) limits";
        case Joint::theta_f: return "front pitch (theta_f) range";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

double checked_arm(const Mechanism& m, Cylinder c, double angle, LimitCheck check) {
    const Joint j = joint_of(c);
    if (check == LimitCheck::enforce) {
        check_joint_angle(m, j, angle, "angle");
    } else {
        detail::require_finite(angle, "angle");
    }
    return m.linkage(c).moment_arm(angle);
}

}  // namespace

std::string to_string(Joint joint) {
    switch (joint) {
        case Joint::theta_r: return "theta_r";
        case Joint::phi: return "phi";
        case Joint::psi: return "psi";
        case Joint::theta_f: return "theta_f";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

Joint joint_of(Cylinder cylinder) {
    switch (cylinder) {
        case Cylinder::steer_right:
        case Cylinder::steer_left: return Joint::phi;
        case Cylinder::rear_pitch: return Joint::theta_r;
        case Cylinder::front_pitch: return Joint::theta_f;
    }
    throw std::invalid_argument("cylinder: unknown value " + std::to_string(static_cast<int>(cylinder)));
}

std::vector<Cylinder> cylinders_of(Joint joint) {
    switch (joint) {
        case Joint::theta_r: return {Cylinder::rear_pitch};
        case Joint::phi: return {Cylinder::steer_right, Cylinder::steer_left};
        case Joint::psi: return {};
        case Joint::theta_f: return {Cylinder::front_pitch};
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
        case Joint::theta_r: return {r.rear_pitch.lo, r.rear_pitch.hi};
        case Joint::phi: return {r.steer.lo, r.steer.hi};
        case Joint::psi: return {m.roll_limits().lo, m.roll_limits().hi};
        case Joint::theta_f: return {r.front_pitch.lo, r.front_pitch.hi};
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

void check_joint_angle(const Mechanism& m, Joint joint, double angle, const std::string& name) {
    detail::require_finite(angle, name);
    const AngleInterval lim = joint_limits(m, joint);
    if (!(angle >= lim.lo && angle <= lim.hi)) {
        throw std::domain_error(name + " = " + detail::format(angle) + ": outside the " + joint_label(joint) + " " +
                                detail::interval(lim.lo, lim.hi) + " rad");
    }
}

// ---- oil volumes ----------------------------------------------------------------------------------------

OilVolume displaced_volume(const CylinderSpec& spec, double delta_length) {
    detail::require_finite(delta_length, "delta_length");
    // The cap chamber grows by A_piston·Δl; the rod chamber shrinks by A_annulus·Δl (docs/modes.md).
    // 0.0 − x rather than −x, so that Δl = 0 gives +0, not −0.
    return {spec.piston_area() * delta_length, 0.0 - spec.annulus_area() * delta_length};
}

OilVolume OilVolumes::rear_pitch_total() const { return {2.0 * rear_pitch.cap, 2.0 * rear_pitch.rod}; }

OilVolume OilVolumes::total() const {
    const OilVolume rear = rear_pitch_total();
    return {steer_right.cap + steer_left.cap + rear.cap + front_pitch.cap,
            steer_right.rod + steer_left.rod + rear.rod + front_pitch.rod};
}

OilVolumes displaced_volumes(const CylinderSpec& spec, const CylinderLengths& from, const CylinderLengths& to) {
    return {displaced_volume(spec, to.steer_right - from.steer_right),
            displaced_volume(spec, to.steer_left - from.steer_left),
            displaced_volume(spec, to.rear_pitch - from.rear_pitch),
            displaced_volume(spec, to.front_pitch - from.front_pitch)};
}

// ---- velocity -------------------------------------------------------------------------------------------

double cylinder_speed(const Mechanism& m, Cylinder cylinder, double angle, double joint_rate, LimitCheck check) {
    detail::require_finite(joint_rate, "joint_rate");
    return checked_arm(m, cylinder, angle, check) * joint_rate;
}

double joint_rate(const Mechanism& m, Cylinder cylinder, double angle, double cylinder_speed, LimitCheck check) {
    detail::require_finite(cylinder_speed, "cylinder_speed");
    const double arm = checked_arm(m, cylinder, angle, check);
    if (!(std::abs(arm) > dead_centre_arm)) {
        throw std::domain_error("angle = " + detail::format(angle) + ": " + to_string(cylinder) +
                                " is at a dead centre there (dl/dtheta = " + detail::format(arm) +
                                " m/rad), so its speed does not determine the joint rate");
    }
    return cylinder_speed / arm;
}

// ---- force and torque -----------------------------------------------------------------------------------

double cylinder_force(const CylinderSpec& spec, double cap_pressure, double rod_pressure) {
    detail::require_finite(cap_pressure, "cap_pressure");
    detail::require_finite(rod_pressure, "rod_pressure");
    return cap_pressure * spec.piston_area() - rod_pressure * spec.annulus_area();
}

double joint_torque(const Mechanism& m, Cylinder cylinder, double angle, double force, LimitCheck check) {
    detail::require_finite(force, "force");
    // Virtual work: τ·δθ = n·F·δl, so τ = n·F·dl/dθ (docs/modes.md).
    return cylinder_count(cylinder) * force * checked_arm(m, cylinder, angle, check);
}

double steer_torque(const Mechanism& m, double phi, double force_right, double force_left, LimitCheck check) {
    detail::require_finite(force_right, "force_right");
    detail::require_finite(force_left, "force_left");
    return force_right * checked_arm(m, Cylinder::steer_right, phi, check) +
           force_left * checked_arm(m, Cylinder::steer_left, phi, check);
}

double pressure_torque(const Mechanism& m, Joint joint, double angle, double pressure, int direction,
                       LimitCheck check) {
    if (joint == Joint::psi) {
        throw std::invalid_argument("joint = psi: the roll is passive, no cylinder drives it");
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
    const CylinderSpec& spec = m.cylinder();
    const double piston = spec.piston_area(), annulus = spec.annulus_area();
    double torque = 0.0;
    for (const Cylinder c : cylinders_of(joint)) {
        // On the neutral branch l is monotone, so the sign of dl/dθ is direction() over the whole range.
        const bool extends = direction * m.linkage(c).direction() > 0;
        const double force = extends ? pressure * piston : -pressure * annulus;
        torque += cylinder_count(c) * force * checked_arm(m, c, angle, check);
    }
    return torque;
}

}  // namespace asmkin
