#pragma once
// Elementary homogeneous transforms of section 3 and the rear-unit pose of eq. (1).

#include <Eigen/Core>

namespace asmkin {

// The axis of an elementary rotation Rot(axis, θ).
enum class Axis { x, y, z };

// Rot(axis, θ): the 4×4 homogeneous rotation by `angle` [rad] about `axis` (section 3).
// Throws std::invalid_argument if `angle` is not finite.
Eigen::Matrix4d rot(Axis axis, double angle);

// Trans(x, y, z): the 4×4 homogeneous translation [m] (section 3).
// Throws std::invalid_argument if a component is not finite.
Eigen::Matrix4d trans(double x, double y, double z);

// Pose of the rear unit in the world frame O0, the vector (x1, y1, z1, ψ1, θ1, φ1) of section 3.
struct RearPose {
    double x1 = 0.0;      // position of O1 along x0 [m]
    double y1 = 0.0;      // position of O1 along y0 [m]
    double z1 = 0.0;      // position of O1 along z0 [m]
    double psi1 = 0.0;    // roll ψ1 about x [rad]
    double theta1 = 0.0;  // pitch θ1 about y [rad]
    double phi1 = 0.0;    // yaw φ1 about z [rad]

    bool operator==(const RearPose& other) const;
    bool operator!=(const RearPose& other) const { return !(*this == other); }
};

// ⁰T₁ = Trans(x1, y1, z1) Rot(z, φ1) Rot(y, θ1) Rot(x, ψ1), eq. (1).
// Throws std::invalid_argument if a pose component is not finite, or a position x1, y1, z1 lies beyond
// ±1e300 m (the chain adds lengths to it).
Eigen::Matrix4d T_0_1(const RearPose& pose);

}  // namespace asmkin
