#pragma once
// The one-parameter family of orientation-IK solutions over θr, searched in closed form: the breakpoints
// where a joint meets a range end, changes direction or wraps, or where a pitch cylinder passes mid-stroke,
// are roots of a·sin θr + b·cos θr = k; between them every joint and both objectives are monotone, so the
// best θr is a breakpoint or the crossing of the two objectives (one bracketed root). Used by
// orientation_ik() (inverse_kinematics.cpp) for the searched policies; docs/inverse-kinematics.md derives it.

#include <array>
#include <utility>

#include <Eigen/Core>

#include "asmkin/chain.hpp"
#include "asmkin/mechanism.hpp"

namespace asmkin::detail {

// What the family search maximises: min(f1, f2) of two functions monotone between the breakpoints.
enum class FamilyObjective {
    pitch_margin,  // f1, f2 the stroke margins min(l − l_min, l_max − l) of the rear and front pitch cylinders [m]
    equal_split,   // f1 = θr − θf, f2 = θf − θr: min(f1, f2) = −|θr − θf| [rad]
};

// The result of search_orientation_family.
struct FamilyResult {
    enum class Status {
        found,      // q is the best valid solution (joints within the ranges, put exactly into them)
        none,       // no θr in the rear pitch range gives a valid solution
        degenerate  // |R₁₁| = |cos φ cos ψ| < 1e-6: a gimbal lock can lie in the range; not searched here
    };
    Status status = Status::none;
    JointAngles q{};
};

// The search over one mechanism's family, with the constants it needs computed once (a batch shares one).
class OrientationFamily {
public:
    explicit OrientationFamily(const Mechanism& m);

    // The valid solution of ¹R₅ = R (a rotation) that maximises `objective` over θr in the rear pitch range.
    FamilyResult search(const Eigen::Matrix3d& R, FamilyObjective objective) const;

    // The mechanism's numbers the search uses.
    struct Constants {
        std::array<double, 4> lo{}, hi{};                      // the joint box (θr, φ, ψ, θf) [rad]
        double s_lo = 0, c_lo = 0, s_hi = 0, c_hi = 0;         // sin, cos of the rear pitch range ends
        std::array<double, 3> rear{}, front{};                 // (k0, kc, ks) of the pitch linkages, eqs. (22), (25)
        double l_min = 0, l_max = 0;                           // the stroke ends [m]
        std::array<std::pair<double, double>, 2> steer_end{};  // (cos, sin) of the steer range ends
        std::array<std::pair<bool, double>, 2> roll_end{};     // (limit below π in size, sin) of the roll limits
        std::array<std::pair<double, double>, 4> theta_f{};    // (cos, sin) of θf breakpoints: range ends, π, mid
        bool has_front_mid = false;                            // theta_f[3] is the front mid-stroke angle
        double rear_mid = 0;                                   // θr at rear mid-stroke inside the range, else π
        bool tangent_checks = false;                           // steer and front pitch ranges within ±1.5 rad
        std::array<double, 2> tan_steer{}, tan_front{}, sin_roll{};  // their ends' tangents, the roll's sines
    };

private:
    Constants k_;
};

}  // namespace asmkin::detail
