#include "asmkin/transforms.hpp"

#include <cmath>

#include "asmkin/detail/check.hpp"

namespace asmkin {

Eigen::Matrix4d rot(Axis axis, double angle) {
    detail::require_enum(axis, Axis::x, Axis::z, "axis", "x (0), y (1) or z (2)");
    detail::require_finite(angle, "angle");
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    // Rot(x, θ), Rot(y, θ), Rot(z, θ) alike: the plane of the two axes after `axis`, in cyclic order (y, z
    // for x; z, x for y; x, y for z), turns by θ.
    const int i = (static_cast<int>(axis) + 1) % 3, j = (static_cast<int>(axis) + 2) % 3;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T(i, i) = c;
    T(i, j) = -s;
    T(j, i) = s;
    T(j, j) = c;
    return T;
}

Eigen::Matrix4d trans(double x, double y, double z) {
    detail::require_finite(x, "x");
    detail::require_finite(y, "y");
    detail::require_finite(z, "z");
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 1>(0, 3) << x, y, z;
    return T;
}

bool RearPose::operator==(const RearPose& o) const {
    return x1 == o.x1 && y1 == o.y1 && z1 == o.z1 && psi1 == o.psi1 && theta1 == o.theta1 && phi1 == o.phi1;
}

Eigen::Matrix4d T_0_1(const RearPose& p) {
    detail::require_coordinate(p.x1, "rear_pose.x1");
    detail::require_coordinate(p.y1, "rear_pose.y1");
    detail::require_coordinate(p.z1, "rear_pose.z1");
    detail::require_finite(p.psi1, "rear_pose.psi1");
    detail::require_finite(p.theta1, "rear_pose.theta1");
    detail::require_finite(p.phi1, "rear_pose.phi1");
    // Eq. (1), the expanded product (the Z-Y-X Euler angles φ1, θ1, ψ1).
    const double cf = std::cos(p.phi1), sf = std::sin(p.phi1);
    const double ct = std::cos(p.theta1), st = std::sin(p.theta1);
    const double cp = std::cos(p.psi1), sp = std::sin(p.psi1);
    Eigen::Matrix4d T;
    T << cf * ct, cf * st * sp - sf * cp, cf * st * cp + sf * sp, p.x1, sf * ct, sf * st * sp + cf * cp,
        sf * st * cp - cf * sp, p.y1, -st, ct * sp, ct * cp, p.z1, 0.0, 0.0, 0.0, 1.0;
    return T;
}

}  // namespace asmkin
