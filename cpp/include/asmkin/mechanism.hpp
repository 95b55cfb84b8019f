#pragma once
// The articulated steering mechanism: the chain of section 3 with the cylinder linkages of section 4.

#include <array>
#include <string>

#include <Eigen/Core>

#include "asmkin/chain.hpp"
#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/cylinder_spec.hpp"
#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/joint_range.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"
#include "asmkin/transforms.hpp"

namespace asmkin {

// Mechanical stops of the passive roll joint ψ [rad]; lo ≤ 0 ≤ hi. The roll bearing has no cylinder,
// so these are the only roll limits.
struct RollLimits {
    double lo;  // lower stop [rad], ≤ 0
    double hi;  // upper stop [rad], ≥ 0

    // Throws std::invalid_argument unless −π ≤ lo ≤ 0 ≤ hi ≤ π, lo < hi, both finite.
    void validate() const;
    bool operator==(const RollLimits& other) const { return lo == other.lo && hi == other.hi; }
    bool operator!=(const RollLimits& other) const { return !(*this == other); }
};

// Pin-to-pin lengths of the cylinders at one configuration [m].
struct CylinderLengths {
    double steer_right;  // BC, eq. (11)
    double steer_left;   // AD, eq. (12) corrected
    double rear_pitch;   // EF, eq. (22)
    double front_pitch;  // CD, eq. (25)
};

// The ranges of the three actuated joints.
struct JointRanges {
    JointRange steer;        // φ
    JointRange rear_pitch;   // θr
    JointRange front_pitch;  // θf

    bool operator==(const JointRanges& other) const {
        return steer == other.steer && rear_pitch == other.rear_pitch && front_pitch == other.front_pitch;
    }
    bool operator!=(const JointRanges& other) const { return !(*this == other); }
};

// What a call does with an input outside its limits: a joint angle outside its range (ψ: outside the roll
// limits), or a cylinder length outside the stroke. The one policy of every Mechanism, batch, vehicle and
// transmission call (Python: limits="raise" | "nan" | "ignore").
enum class Limits {
    raise,   // throw std::domain_error naming the argument (element), its value and the allowed interval
    nan,     // mask: every output that depends on an input outside its limits, or on a NaN or infinite
             // joint angle or length, is NaN (a whole 4×4 transform, a point, a length, an angle)
    ignore,  // evaluate the geometry anywhere (inputs must still be finite); joint_angle: see there
};

// The articulated steering mechanism: the chain (section 3), the three cylinder linkages (section 4), one
// cylinder type for all five cylinders, the roll stops, and the joint ranges they give (section 5).
// Every member function is const: a Mechanism is a value, changed only by assigning a new one. Any number
// of threads may call one Mechanism at once (it has no caches or other hidden state; tests/cpp/
// test_threads.cpp); assigning to a Mechanism while another thread reads it is a data race.
class Mechanism {
public:
    // Validates every part and that the neutral position lies strictly inside every stroke and off
    // every dead centre; throws std::invalid_argument naming the offending field otherwise.
    Mechanism(const ChainLengths& chain, const SteerGeometry& steer, const RearPitchGeometry& rear_pitch,
              const FrontPitchGeometry& front_pitch, const CylinderSpec& cylinder, const RollLimits& roll_limits);

    // The reference design: docs/reference-design.md, synthesised by asmkin.design.synthesize.
    static Mechanism reference();

    // The parts, as validated by the constructor.
    const ChainLengths& chain() const { return chain_; }
    const SteerGeometry& steer() const { return steer_; }
    const RearPitchGeometry& rear_pitch() const { return rear_pitch_; }
    const FrontPitchGeometry& front_pitch() const { return front_pitch_; }
    const CylinderSpec& cylinder() const { return cylinder_; }
    const RollLimits& roll_limits() const { return roll_limits_; }

    // The linkage of one cylinder (section 4).
    const CylinderLinkage& linkage(Cylinder cylinder) const;

    // Ranges of φ, θr and θf, computed once at construction (section 5).
    const JointRanges& joint_ranges() const { return ranges_; }

    // True if every angle lies in its joint range and ψ in the roll limits.
    bool within_limits(const JointAngles& q) const;

    // Throws std::domain_error naming the first joint outside its range or roll limits, and
    // std::invalid_argument for a non-finite angle. `suffix` follows each name in the message, as
    // batch calls give the element: "phi[17] = 0.9: outside the steer range [-0.42, 0.42] rad".
    void require_within_limits(const JointAngles& q, const std::string& suffix = {}) const;

    // Eq. (6): ⁰T₁ … ⁰T₅ and ⁰T₅. See Limits: with Limits::nan, every matrix is NaN for a configuration
    // outside the limits or with a non-finite angle.
    std::array<Eigen::Matrix4d, 5> frames(const JointAngles& q, const RearPose& pose = {},
                                          Limits limits = Limits::raise) const;
    Eigen::Matrix4d forward(const JointAngles& q, const RearPose& pose = {}, Limits limits = Limits::raise) const;

    // O5 and any point of the front unit (given in frame 5) in the rear frame 1 or the world [m]; with
    // Limits::nan, NaN for a configuration outside the limits or with a non-finite angle.
    Eigen::Vector3d front_center(const JointAngles& q, Limits limits = Limits::raise) const;
    Eigen::Vector3d point_in_rear(const JointAngles& q, const Eigen::Vector3d& p_5,
                                  Limits limits = Limits::raise) const;
    Eigen::Vector3d point_in_world(const JointAngles& q, const Eigen::Vector3d& p_5, const RearPose& pose = {},
                                   Limits limits = Limits::raise) const;

    // Pin-to-pin lengths at (θr, φ, θf) [m], eqs. (11), (12), (22), (25). The roll has no cylinder.
    // With Limits::nan each length is NaN whose own joint (φ for the steer, θr, θf) is outside its range
    // or not finite; the other lengths are computed.
    CylinderLengths cylinder_lengths(double theta_r, double phi, double theta_f, Limits limits = Limits::raise) const;

    // The joint angle at which `cylinder` has pin-to-pin length `length` [rad]: φ for the steer
    // cylinders, θr and θf for the pitch cylinders (the closed-form inverse of CylinderLinkage).
    // Limits::raise: the length must lie within the stroke and map into the joint range (std::domain_error
    // otherwise); Limits::nan: NaN for such a length and for a non-finite one; Limits::ignore: the stroke
    // and the joint range are not checked, and any length the linkage reaches on its neutral branch (between
    // the lengths at its two dead centres, CylinderLinkage::min_length()/max_length()) is inverted there;
    // a length the linkage cannot reach at all still throws std::domain_error. Lengths within
    // 1e-12 m of a stroke end, and angles within 1e-12 rad of a range end, count as at that end, so the
    // inverse of cylinder_lengths() at a range end is the range end exactly. `name` is the
    // argument named in error messages (default: the cylinder's name, "steer_right", ...).
    double joint_angle(Cylinder cylinder, double length, Limits limits = Limits::raise,
                       const std::string& name = {}) const;

    bool operator==(const Mechanism& other) const;
    bool operator!=(const Mechanism& other) const { return !(*this == other); }

private:
    ChainLengths chain_;
    SteerGeometry steer_;
    RearPitchGeometry rear_pitch_;
    FrontPitchGeometry front_pitch_;
    CylinderSpec cylinder_;
    RollLimits roll_limits_;
    std::array<CylinderLinkage, 4> linkages_;  // indexed by Cylinder
    JointRanges ranges_;
};

}  // namespace asmkin
