#pragma once
// The one-parameter family of position-IK solutions over θr, searched in closed form. With x = the first
// coordinate of Ry(−θr)(p − (l1, 0, 0)), a sinusoid of θr, every place where a joint meets a range end or a
// cosine reaches ±1 is a root of an equation linear or quadratic in x; between those breakpoints each
// branch is valid throughout or nowhere, and the distance from neutral is minimised on each valid piece by a
// bracketed root of its derivative along the family (from the null vector of the position Jacobian). Used by
// position_ik() (inverse_kinematics.cpp); docs/inverse-kinematics.md derives it.

#include <array>

#include <Eigen/Core>

#include "asmkin/detail/orientation_family.hpp"  // FamilyResult
#include "asmkin/mechanism.hpp"

namespace asmkin::detail {

// The search over one mechanism's position family, with its constants computed once (a batch shares one).
class PositionFamily {
public:
    explicit PositionFamily(const Mechanism& m);

    // The solution with |O5 − p| ≤ tolerance [m] (joints within range_tolerance of the ranges, put exactly
    // into them) nearest the neutral position, smallest θr² + φ² + ψ² + θf², over θr in the rear pitch range;
    // status none if no θr gives one.
    FamilyResult search(const Eigen::Vector3d& p, double tolerance) const;

    // The mechanism's numbers the search uses.
    struct Constants {
        double l1 = 0, l2 = 0, l3 = 0, l4 = 0;           // eqs. (2)–(5) [m]
        std::array<double, 4> lo{}, hi{};                // the joint box (θr, φ, ψ, θf) [rad]
        std::array<double, 3> steer_cos{}, steer_sin{};  // of the steer range ends and π
        std::array<double, 2> front_cos{};               // of the front pitch range ends
        std::array<double, 2> roll_cos{};                // of the roll limits
    };

private:
    Constants k_;
};

}  // namespace asmkin::detail
