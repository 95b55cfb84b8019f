#pragma once
// The articulation in operation: the state of the joints and cylinders, and the three operating modes of
// section 2 ("float", "lock", "active control") that decide which motions the mechanism allows.
//
// The paper describes the modes in words only; docs/modes.md gives the reading implemented here:
// - float: the oil flows freely, the cylinders apply no force, every joint follows an imposed motion up
//   to the end of its range (a stroke end or a dead centre) or the roll stop.
// - lock: the oil is stopped, steer and both pitches are held; the roll bearing has no hydraulics, so the
//   roll still follows an imposed motion.
// - active: the valves drive the cylinders (command()); steer and pitches are held against imposed
//   motion, the roll follows it.
// The default mode is lock, the safe one: nothing moves unless asked to.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "asmkin/chain.hpp"
#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/transmission.hpp"

namespace asmkin {

// The operating modes of section 2. C++ spells "float" float_ (a keyword); Python has Mode.float,
// Mode.lock, Mode.active.
enum class Mode {
    float_,  // "float": oil flows into and out of the cylinders freely
    lock,    // "lock": oil movement completely stopped
    active,  // "active control": the valves extend and retract the cylinders
};

// "float", "lock", "active".
std::string to_string(Mode mode);

// An action the current mode forbids: command() outside active, or a motion imposed on a hydraulic joint
// outside float. what() names the mode and the joint. A std::logic_error: the call is wrong for the
// state, not for its values (Python: asmkin.ModeError, a RuntimeError).
class ModeError : public std::logic_error {
public:
    // `message` is the text of what(), which names `mode` and `joint`.
    ModeError(Mode mode, Joint joint, const std::string& message);
    // The mode that forbade the action, and the joint it was aimed at.
    Mode mode() const { return mode_; }
    Joint joint() const { return joint_; }

private:
    Mode mode_;
    Joint joint_;
};

// Which end of a joint's interval.
enum class RangeEnd { lo, hi };

// "lo", "hi".
std::string to_string(RangeEnd end);

// A joint that an imposed motion drove past an end of its interval, and where it stopped.
struct JointStop {
    Joint joint;                      // the joint stopped
    RangeEnd end;                     // at which end of its interval
    double requested;                 // the angle imposed [rad]
    double reached;                   // the end of the range (or roll limit) where it stopped [rad]
    std::optional<RangeLimit> limit;  // what ends the range there; empty for the roll stop (no cylinder)

    bool operator==(const JointStop& other) const;
    bool operator!=(const JointStop& other) const { return !(*this == other); }
};

// The outcome of one motion.
struct MotionResult {
    JointAngles joints;                     // after the motion [rad]
    CylinderLengths cylinder_lengths;       // after the motion [m]
    std::vector<JointStop> stops;           // joints stopped at an end (impose() in float, and the roll)
    std::optional<OilVolumes> oil_volumes;  // displaced by the motion; only if the cylinder type has diameters
};

// A command to the valves (active mode): each actuated joint by its angle [rad] or by the length of a
// cylinder that drives it [m]. Several targets for one joint must agree: the lengths given must be those
// of the angle given (or of each other) within 1e-9 m. Joints not named keep their angle.
struct Command {
    std::optional<double> theta_r;      // rear pitch θr [rad]
    std::optional<double> phi;          // steer φ [rad]
    std::optional<double> theta_f;      // front pitch θf [rad]
    std::optional<double> rear_pitch;   // length of the rear pitch cylinders (both) [m]
    std::optional<double> steer_right;  // length of BC [m]
    std::optional<double> steer_left;   // length of AD [m]
    std::optional<double> front_pitch;  // length of CD [m]
};

// A motion imposed from outside (terrain, load) [rad]; joints not named keep their angle.
struct ImposedMotion {
    std::optional<double> theta_r;  // rear pitch θr [rad]
    std::optional<double> phi;      // steer φ [rad]
    std::optional<double> psi;      // passive roll ψ [rad]
    std::optional<double> theta_f;  // front pitch θf [rad]
};

// The mechanism in an operating mode (docs/modes.md): its current joint angles, the mode, and the motions
// the mode allows (command() in active, impose() in float and for the passive roll). Not thread-safe:
// command(), impose() and set_mode() change the state, so give each thread its own Articulation (or guard
// a shared one with a lock); its Mechanism is a copy, so many Articulations may come from one Mechanism.
class Articulation {
public:
    // Starts at the neutral position (all joint angles 0) in `mode`.
    explicit Articulation(Mechanism mechanism, Mode mode = Mode::lock);

    // The mechanism and the current mode.
    const Mechanism& mechanism() const { return mechanism_; }
    Mode mode() const { return mode_; }
    // Any mode can follow any other; the state is kept.
    void set_mode(Mode mode);

    // The current joint angles [rad].
    const JointAngles& joints() const { return joints_; }
    // The lengths at the current joints [m].
    CylinderLengths cylinder_lengths() const;

    // Drives the cylinders to the targets of `command`, all at once or not at all. Throws ModeError outside
    // active (naming the first joint commanded), std::invalid_argument if nothing is commanded, a value is
    // not finite or two targets of one joint disagree, and std::domain_error if an angle lies outside its
    // joint range or a length outside the stroke or the lengths of the joint range.
    MotionResult command(const Command& command);

    // Applies a motion from outside, all at once or not at all. float: every joint follows; an angle past
    // an end of its range (or the roll limits) stops there and is reported in MotionResult::stops. lock and
    // active: only the roll follows (clamped at the roll stops likewise); a motion imposed on θr, φ or θf
    // throws ModeError naming the mode and that joint. std::invalid_argument if nothing is imposed or an
    // angle is not finite.
    MotionResult impose(const ImposedMotion& motion);

private:
    MotionResult move_to(const JointAngles& target, std::vector<JointStop> stops);

    Mechanism mechanism_;
    Mode mode_;
    JointAngles joints_;
};

}  // namespace asmkin
