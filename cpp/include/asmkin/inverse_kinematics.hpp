#pragma once
// Inverse kinematics of the chain of section 3: the joint angles (θr, φ, ψ, θf) that give a desired
// orientation ¹R₅ = Ry(θr) Rz(φ) Rx(ψ) Ry(θf) (the rotation part of eqs. (2)–(5)) or a desired position of
// the front-unit centre O5 in the rear frame, within the joint ranges and roll limits. Not in the paper,
// which gives only the forward chain; docs/inverse-kinematics.md derives both decompositions and the
// redundancy resolutions.
//
// Both problems have one redundant degree of freedom (4 joints, 3 conditions). Both are solved the same
// way: for a given θr the other three joints follow in closed form (finitely many branches), and θr is
// chosen by a 1-D search over the rear pitch range (a dense grid, then golden-section refinement) for a
// documented objective. A target that no θr in range reaches is unreachable: the nearest reachable
// solution is found by bounded least squares (projected Levenberg–Marquardt from fixed start points).

#include <cstddef>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "asmkin/chain.hpp"
#include "asmkin/mechanism.hpp"

namespace asmkin {

// How orientation_ik() resolves the pitch redundancy: θr and θf both pitch the front unit.
enum class PitchPolicy {
    max_margin,   // default: the θr that maximises the smaller of the two pitch cylinders' stroke margins
    rear_only,    // θf = 0: the rear pitch joint alone pitches (¹R₅ = Ry(θr) Rz(φ) Rx(ψ))
    front_only,   // θr = 0: the front pitch joint alone pitches (¹R₅ = Rz(φ) Rx(ψ) Ry(θf))
    equal_split,  // θr as close to θf as the ranges allow (equal when reachable so)
    fixed_rear,   // θr = OrientationIKOptions::theta_r, given by the caller
};

// What an IK call does with a target it cannot reach within the joint ranges.
enum class Unreachable {
    raise,    // throw UnreachableError, which carries the nearest reachable solution
    nearest,  // return the nearest reachable solution, with reachable = false
};

// One IK solution. All joints lie within their ranges (and ψ within the roll limits).
struct IKSolution {
    JointAngles joints;             // (θr, φ, ψ, θf) [rad]
    CylinderLengths lengths;        // pin-to-pin lengths at `joints` [m], eqs. (11), (12), (22), (25)
    CylinderLengths stroke_margin;  // per cylinder min(l − l_min, l_max − l) [m], ≥ 0
    // Distance from the target: orientation_ik the rotation angle between ¹R₅(joints) and the target
    // [rad]; position_ik |O5(joints) − target| [m].
    double residual = 0.0;
    bool reachable = false;  // residual ≤ the tolerance of the call
};

// Thrown for an unreachable target (with Unreachable::raise). what() names the argument, the distance
// to the nearest reachable target and the joint ranges; nearest() is that solution.
class UnreachableError : public std::domain_error {
public:
    // `what` is the message; `nearest` the solution nearest to the target.
    UnreachableError(const std::string& what, const IKSolution& nearest);
    // The solution nearest to the unreachable target.
    const IKSolution& nearest() const noexcept { return nearest_; }

private:
    IKSolution nearest_;
};

// Options of orientation_ik.
struct OrientationIKOptions {
    PitchPolicy policy = PitchPolicy::max_margin;  // how the pitch is shared between θr and θf
    double theta_r = 0.0;  // θr for PitchPolicy::fixed_rear [rad]; must lie in the rear pitch range
    Unreachable on_unreachable = Unreachable::raise;  // throw, or return the nearest solution
    double tolerance = 1e-9;                          // largest residual [rad] that counts as reached

    // Throws std::invalid_argument for a non-finite theta_r, a tolerance outside (0, 0.1], or an
    // unknown enum value.
    void validate() const;
};

// Options of position_ik.
struct PositionIKOptions {
    Unreachable on_unreachable = Unreachable::raise;  // throw, or return the nearest solution
    double tolerance = 1e-9;                          // largest residual [m] that counts as reached

    // Throws std::invalid_argument for a tolerance outside (0, 0.1] or an unknown enum value.
    void validate() const;
};

// Rz(yaw) Ry(pitch) Rx(roll): the yaw–pitch–roll convention of eq. (1) (there for the rear unit's pose,
// here for the front unit relative to the rear). pitch > 0 turns the nose down, as θr and θf do.
// Throws std::invalid_argument naming the first angle that is not finite.
Eigen::Matrix3d orientation_from_ypr(double yaw, double pitch, double roll);

// The joints that give ¹R₅ = R within the ranges, the pitch redundancy resolved by options.policy.
// R must be a rotation: finite, max |RᵀR − I| ≤ 1e-6 and det R > 0 (it is then projected onto SO(3));
// otherwise std::invalid_argument naming `name`. fixed_rear with theta_r outside the rear pitch range
// throws std::domain_error. An unreachable R throws UnreachableError or returns the nearest reachable
// solution (with the policy's fixed joint kept: θf = 0 for rear_only, θr = 0 for front_only, θr =
// theta_r for fixed_rear), per options.on_unreachable.
IKSolution orientation_ik(const Mechanism& m, const Eigen::Matrix3d& R, const OrientationIKOptions& options = {},
                          const std::string& name = "R");

// The joints that put O5 (the front-unit centre, front_center()) at `target` in the rear frame [m],
// within the ranges. Of the one-parameter family of solutions, the one nearest the neutral position
// (smallest θr² + φ² + ψ² + θf²) is returned. A target coordinate that is not finite or beyond ±1e300 m
// throws std::invalid_argument naming `name`; an unreachable target throws UnreachableError or returns
// the nearest reachable solution (the least-squares point of the workspace), per options.on_unreachable.
// For a target farther than 1e6 (l1 + l2 + l3 + l4) from O1 that point is sought along the target's
// direction at that distance (it differs from the exact one by about 1e-6 of the reach); the residual is
// to the target itself.
IKSolution position_ik(const Mechanism& m, const Eigen::Vector3d& target, const PositionIKOptions& options = {},
                       const std::string& name = "target");

// Batches: out[i] = orientation_ik(m, Rᵢ, options) for the n rotations in R (row-major, 9 doubles each),
// with options.theta_r replaced by theta_r[i] where theta_r is not null (for PitchPolicy::fixed_rear). They
// run on `threads` workers (0: num_threads(), threads.hpp; at most one per 512 targets) and give the same bits
// for any count. The element of lowest index that fails throws what the scalar call throws for it, named
// "name[i]" (for n > 1); elements before it may have been written. out holds n solutions.
void orientation_ik_batch(const Mechanism& m, const double* R, std::size_t n, const OrientationIKOptions& options,
                          IKSolution* out, const double* theta_r = nullptr, unsigned threads = 0,
                          const std::string& name = "R");

// out[i] = position_ik(m, targetᵢ, options) for the n targets (3 doubles each) [m], as orientation_ik_batch.
void position_ik_batch(const Mechanism& m, const double* targets, std::size_t n, const PositionIKOptions& options,
                       IKSolution* out, unsigned threads = 0, const std::string& name = "target");

// "max_margin", "rear_only", "front_only", "equal_split", "fixed_rear"; "raise", "nearest".
std::string to_string(PitchPolicy policy);
std::string to_string(Unreachable mode);

}  // namespace asmkin
