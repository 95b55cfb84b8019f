#include "asmkin/articulation.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

// Two targets of one joint agree if their cylinder lengths differ by at most this much [m], as for the
// two steer lengths of Mechanism's joint_angles (batch.hpp).
constexpr double agreement_tolerance = 1e-9;

// "the front pitch joint theta_f"
std::string joint_phrase(Joint joint) {
    return std::string("the ") + joint_label(joint) + " joint " + angle_symbol(joint);
}

// One named optional argument of command() or impose().
struct Arg {
    const char* name;
    std::optional<double> value;
};

std::string call_text(const char* call, const Arg& arg) {
    return std::string(call) + "(" + arg.name + "=" + detail::format(*arg.value) + ")";
}

// The targets of one actuated joint in a Command: its angle and the lengths of its cylinders.
struct JointTargets {
    Joint joint;
    Arg angle;
    std::vector<std::pair<Cylinder, Arg>> lengths;

    const Arg* first_given() const {
        if (angle.value) return &angle;
        for (const auto& l : lengths)
            if (l.second.value) return &l.second;
        return nullptr;
    }
};

// The angle the targets of one joint ask for, or `current` if none is given. Throws as command() says.
double resolve(const Mechanism& m, const JointTargets& t, double current) {
    if (t.angle.value) detail::require_finite(*t.angle.value, t.angle.name);
    for (const auto& [cylinder, arg] : t.lengths)
        if (arg.value) detail::require_finite(*arg.value, arg.name);

    std::optional<double> target;
    const Arg* target_arg = nullptr;
    if (t.angle.value) {
        check_joint_angle(m, t.joint, *t.angle.value, t.angle.name);
        target = *t.angle.value;
        target_arg = &t.angle;
    }
    for (const auto& [cylinder, arg] : t.lengths) {
        if (!arg.value) continue;
        // Within the stroke, and mapping into the joint range (std::domain_error otherwise).
        const double angle = m.joint_angle(cylinder, *arg.value, Limits::raise, arg.name);
        if (!target) {
            target = angle;
            target_arg = &arg;
            continue;
        }
        const double expected = m.linkage(cylinder).length(*target);
        if (std::abs(expected - *arg.value) > agreement_tolerance) {
            throw std::invalid_argument(
                std::string(target_arg->name) + " = " + detail::format(*target_arg->value) + " and " + arg.name +
                " = " + detail::format(*arg.value) + " describe different " + joint_label(t.joint) + " angles, " +
                angle_symbol(t.joint) + " = " + detail::format(*target) + " and " + detail::format(angle) +
                " rad: at " + angle_symbol(t.joint) + " = " + detail::format(*target) + " rad, " + arg.name + " is " +
                detail::format(expected) + " m");
        }
    }
    return target ? *target : current;
}

// What ends the interval of `joint` at `end`: the RangeLimit of an actuated joint, nothing for the roll.
std::optional<RangeLimit> limit_at(const Mechanism& m, Joint joint, RangeEnd end) {
    const JointRanges& r = m.joint_ranges();
    const JointRange* range = joint == Joint::rear_pitch    ? &r.rear_pitch
                              : joint == Joint::steer       ? &r.steer
                              : joint == Joint::front_pitch ? &r.front_pitch
                                                            : nullptr;
    if (!range) return std::nullopt;
    return end == RangeEnd::lo ? range->lo_limit : range->hi_limit;
}

}  // namespace

std::string to_string(Mode mode) {
    static constexpr std::array<const char*, 3> names{"float", "lock", "active"};  // Mode's order
    return detail::enum_lookup(names, mode, "mode");
}

std::string to_string(RangeEnd end) {
    detail::require_enum(end, RangeEnd::lo, RangeEnd::hi, "end", "lo (0) or hi (1)");
    return end == RangeEnd::lo ? "lo" : "hi";
}

ModeError::ModeError(Mode mode, Joint joint, const std::string& message)
    : std::logic_error(message), mode_(mode), joint_(joint) {}

bool JointStop::operator==(const JointStop& o) const {
    return joint == o.joint && end == o.end && requested == o.requested && reached == o.reached && limit == o.limit;
}

Articulation::Articulation(Mechanism mechanism, Mode mode) : mechanism_(mechanism), mode_(mode), joints_{} {
    to_string(mode);  // rejects a value outside the enum
}

void Articulation::set_mode(Mode mode) {
    to_string(mode);  // rejects a value outside the enum
    mode_ = mode;
}

CylinderLengths Articulation::cylinder_lengths() const {
    return mechanism_.cylinder_lengths(joints_.theta_r, joints_.phi, joints_.theta_f);
}

MotionResult Articulation::command(const Command& c) {
    const JointTargets targets[] = {
        {Joint::rear_pitch, {"theta_r", c.theta_r}, {{Cylinder::rear_pitch, {"rear_pitch", c.rear_pitch}}}},
        {Joint::steer,
         {"phi", c.phi},
         {{Cylinder::steer_right, {"steer_right", c.steer_right}},
          {Cylinder::steer_left, {"steer_left", c.steer_left}}}},
        {Joint::front_pitch, {"theta_f", c.theta_f}, {{Cylinder::front_pitch, {"front_pitch", c.front_pitch}}}},
    };
    const JointTargets* first = nullptr;
    for (const JointTargets& t : targets) {
        if (t.first_given()) {
            first = &t;
            break;
        }
    }
    if (!first) {
        throw std::invalid_argument(
            "command: no target given; name at least one of theta_r, phi, theta_f, rear_pitch, steer_right, "
            "steer_left, front_pitch");
    }
    if (mode_ != Mode::active) {
        const std::string why =
            mode_ == Mode::lock
                ? "the oil is stopped, so " + joint_phrase(first->joint) + " is held"
                : "the oil flows freely and the cylinders apply no force to " + joint_phrase(first->joint);
        throw ModeError(mode_, first->joint,
                        call_text("command", *first->first_given()) + ": not allowed in " + to_string(mode_) +
                            " mode: " + why + "; set the mode to active to drive it");
    }
    JointAngles target = joints_;
    target.theta_r = resolve(mechanism_, targets[0], joints_.theta_r);
    target.phi = resolve(mechanism_, targets[1], joints_.phi);
    target.theta_f = resolve(mechanism_, targets[2], joints_.theta_f);
    return move_to(target, {});
}

MotionResult Articulation::impose(const ImposedMotion& motion) {
    const std::pair<Joint, Arg> args[] = {{Joint::rear_pitch, {"theta_r", motion.theta_r}},
                                          {Joint::steer, {"phi", motion.phi}},
                                          {Joint::roll, {"psi", motion.psi}},
                                          {Joint::front_pitch, {"theta_f", motion.theta_f}}};
    bool any = false;
    for (const auto& [joint, arg] : args) {
        if (!arg.value) continue;
        any = true;
        if (joint != Joint::roll && mode_ != Mode::float_) {
            const std::string why = mode_ == Mode::lock ? "the oil is stopped, so " + joint_phrase(joint) + " is held"
                                                        : "the valves hold " + joint_phrase(joint);
            throw ModeError(mode_, joint,
                            call_text("impose", arg) + ": not allowed in " + to_string(mode_) + " mode: " + why +
                                "; only the passive roll psi follows an imposed motion outside float mode");
        }
    }
    if (!any) throw std::invalid_argument("impose: no motion given; name at least one of theta_r, phi, psi, theta_f");
    for (const auto& [joint, arg] : args)
        if (arg.value) detail::require_finite(*arg.value, arg.name);

    JointAngles target = joints_;
    std::vector<JointStop> stops;
    for (const auto& [joint, arg] : args) {
        if (!arg.value) continue;
        const AngleInterval lim = joint_limits(mechanism_, joint);
        double reached = *arg.value;
        if (reached < lim.lo || reached > lim.hi) {
            const RangeEnd end = reached < lim.lo ? RangeEnd::lo : RangeEnd::hi;
            reached = end == RangeEnd::lo ? lim.lo : lim.hi;
            stops.push_back({joint, end, *arg.value, reached, limit_at(mechanism_, joint, end)});
        }
        switch (joint) {
            case Joint::rear_pitch: target.theta_r = reached; break;
            case Joint::steer: target.phi = reached; break;
            case Joint::roll: target.psi = reached; break;
            case Joint::front_pitch: target.theta_f = reached; break;
        }
    }
    return move_to(target, std::move(stops));
}

MotionResult Articulation::move_to(const JointAngles& target, std::vector<JointStop> stops) {
    const CylinderLengths before = cylinder_lengths();
    const CylinderLengths after = mechanism_.cylinder_lengths(target.theta_r, target.phi, target.theta_f);
    MotionResult result{target, after, std::move(stops), std::nullopt};
    if (mechanism_.cylinder().has_areas()) result.oil_volumes = displaced_volumes(mechanism_.cylinder(), before, after);
    joints_ = target;
    return result;
}

}  // namespace asmkin
