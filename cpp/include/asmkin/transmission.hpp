#pragma once
// The hydraulic transmission between each cylinder and its joint: the oil a motion displaces, cylinder
// velocity against joint rate, and cylinder force (or pressure) against joint torque.
//
// None of this is in the paper, which stops at the cylinder lengths of section 4. Every relation follows
// from the length l(θ) of a CylinderLinkage and its derivative, the moment arm dl/dθ; docs/modes.md
// derives them. SI units: m, rad, s, N, Pa, N·m, m³.
//
// Every volume, speed, rate, force and torque below throws std::domain_error, naming the arguments, where
// finite arguments give a value past the largest double (1e307 m/s over a moment arm of 1 cm, say).
// `limits` (mechanism.hpp): with Limits::nan, a speed, rate or torque at an angle outside its joint range
// (or a non-finite angle) is NaN; its other arguments are checked as with Limits::raise.

#include <string>
#include <vector>

#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/cylinder_spec.hpp"
#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/vocabulary.hpp"

namespace asmkin {

// The joint a cylinder drives: θr for rear_pitch, φ for both steer cylinders, θf for front_pitch.
Joint joint_of(Cylinder cylinder);

// The cylinders that drive a joint, in the order of the Cylinder enum; empty for the roll ψ.
std::vector<Cylinder> cylinders_of(Joint joint);

// How many identical cylinders act side by side: 2 for rear_pitch (section 2: "two rear pitch cylinders
// 9", one length between them), 1 for the others.
int cylinder_count(Cylinder cylinder);

// The allowed interval [lo, hi] of a joint [rad]: its JointRange (θr, φ, θf) or the roll limits (ψ).
AngleInterval joint_limits(const Mechanism& mechanism, Joint joint);

// Throws std::invalid_argument if `angle` is not finite and std::domain_error if it lies outside
// joint_limits(), naming `name`, its value and the interval.
void check_joint_angle(const Mechanism& mechanism, Joint joint, double angle, const std::string& name);

// ---- oil volumes (not in the paper) ---------------------------------------------------------------------

// Oil that flows into the two chambers of one cylinder [m³], signed: > 0 into the chamber, < 0 out of it.
struct OilVolume {
    double cap;  // cap side (piston side, full bore)
    double rod;  // rod side (annulus)

    // cap + rod: what the circuit supplies to this cylinder (> 0) or takes back from it (< 0).
    double net() const { return cap + rod; }
    bool operator==(const OilVolume& other) const { return cap == other.cap && rod == other.rod; }
    bool operator!=(const OilVolume& other) const { return !(*this == other); }
};

// The oil one cylinder of type `spec` displaces when its length changes by `delta_length` [m]:
// cap = +π/4·D²·Δl, rod = −π/4·(D² − d²)·Δl. Linear in Δl, so for a speed [m/s] it gives the flows
// [m³/s]. Throws std::invalid_argument if `spec` has no diameters or Δl is not finite.
OilVolume displaced_volume(const CylinderSpec& spec, double delta_length);

// The oil displaced by a motion of the mechanism, per cylinder.
struct OilVolumes {
    OilVolume steer_right;  // BC
    OilVolume steer_left;   // AD
    OilVolume rear_pitch;   // ONE of the two identical rear pitch cylinders
    OilVolume front_pitch;

    // Both rear pitch cylinders: 2 × rear_pitch.
    OilVolume rear_pitch_total() const;
    // All five cylinders.
    OilVolume total() const;
};

// The oil the five cylinders of type `spec` displace from lengths `from` to lengths `to`.
// Throws std::invalid_argument if `spec` has no diameters.
OilVolumes displaced_volumes(const CylinderSpec& spec, const CylinderLengths& from, const CylinderLengths& to);

// ---- velocity (not in the paper) ------------------------------------------------------------------------

// The speed of `cylinder` [m/s] (> 0 extending) when its joint, at `angle` [rad], turns at `joint_rate`
// [rad/s]: dl/dt = (dl/dθ)·dθ/dt. With Limits::raise the angle must lie within the joint range.
double cylinder_speed(const Mechanism& mechanism, Cylinder cylinder, double angle, double joint_rate,
                      Limits limits = Limits::raise);

// The joint rate [rad/s] that a speed `cylinder_speed` [m/s] of `cylinder` gives at `angle`:
// dθ/dt = (dl/dt) / (dl/dθ). Throws std::domain_error where |dl/dθ| ≤ 1e-12 m/rad (a dead centre, where
// the cylinder cannot move the joint).
double joint_rate(const Mechanism& mechanism, Cylinder cylinder, double angle, double cylinder_speed,
                  Limits limits = Limits::raise);

// ---- force and torque (not in the paper) ----------------------------------------------------------------

// The axial force of one cylinder [N], > 0 pushing its pins apart: p_cap·A_piston − p_rod·A_annulus,
// with gauge pressures [Pa]. Throws std::invalid_argument if `spec` has no diameters or a pressure is
// not finite.
double cylinder_force(const CylinderSpec& spec, double cap_pressure, double rod_pressure);

// The torque about the joint [N·m] (> 0 turning it towards +θ) when each cylinder of kind `cylinder`
// pushes with `force` [N] (< 0 pulls): by virtual work, τ = n·F·dl/dθ, n = cylinder_count(cylinder)
// (the rear pitch pair gives twice the torque of one cylinder).
double joint_torque(const Mechanism& mechanism, Cylinder cylinder, double angle, double force,
                    Limits limits = Limits::raise);

// The steer torque [N·m] of both steer cylinders at φ: τ = F_right·dl_BC/dφ + F_left·dl_AD/dφ. One
// lengthens as the other shortens, so a left turn (τ > 0) needs the right one pushing and the left one
// pulling.
double steer_torque(const Mechanism& mechanism, double phi, double force_right, double force_left,
                    Limits limits = Limits::raise);

// The torque [N·m] when the valves drive `joint` towards +θ (direction = +1) or −θ (−1) with gauge supply
// pressure `pressure` ≥ 0 [Pa] and the return line at 0: each cylinder that lengthens in that direction
// has the pressure on its cap side (F = p·A_piston), each that shortens on its rod side
// (F = −p·A_annulus); τ sums n·F·dl/dθ over the joint's cylinders and has the sign of `direction`.
// Throws std::invalid_argument for the roll (no cylinder), a direction other than ±1, a negative or
// non-finite pressure, or a cylinder type without diameters.
double pressure_torque(const Mechanism& mechanism, Joint joint, double angle, double pressure, int direction,
                       Limits limits = Limits::raise);

}  // namespace asmkin
