#include "asmkin/chain.hpp"

#include <cmath>

#include "asmkin/detail/check.hpp"

namespace asmkin {

void ChainLengths::validate() const {
    detail::require_fields(detail::require_length, "ChainLengths", {{"l1", l1}, {"l2", l2}, {"l3", l3}, {"l4", l4}});
}

bool ChainLengths::operator==(const ChainLengths& o) const {
    return l1 == o.l1 && l2 == o.l2 && l3 == o.l3 && l4 == o.l4;
}

void JointAngles::validate() const {
    detail::require_fields(detail::require_finite, "",
                           {{"theta_r", theta_r}, {"phi", phi}, {"psi", psi}, {"theta_f", theta_f}});
}

bool JointAngles::operator==(const JointAngles& o) const {
    return theta_r == o.theta_r && phi == o.phi && psi == o.psi && theta_f == o.theta_f;
}

// Each checks its own arguments, so that a message names l1 and theta_r rather than trans's x and rot's angle.
// A link length is positive (section 3) and at most 1e300 m, as ChainLengths::validate asks.
Eigen::Matrix4d T_1_2(double l1, double theta_r) {
    detail::require_length(l1, "l1");
    detail::require_finite(theta_r, "theta_r");
    return trans(l1, 0, 0) * rot(Axis::y, theta_r);
}
Eigen::Matrix4d T_2_3(double l2, double phi) {
    detail::require_length(l2, "l2");
    detail::require_finite(phi, "phi");
    return trans(l2, 0, 0) * rot(Axis::z, phi);
}
Eigen::Matrix4d T_3_4(double l3, double psi) {
    detail::require_length(l3, "l3");
    detail::require_finite(psi, "psi");
    return trans(l3, 0, 0) * rot(Axis::x, psi);
}
Eigen::Matrix4d T_4_5(double l4, double theta_f) {
    detail::require_length(l4, "l4");
    detail::require_finite(theta_f, "theta_f");
    return rot(Axis::y, theta_f) * trans(l4, 0, 0);
}

std::array<Eigen::Matrix4d, 5> frames(const ChainLengths& L, const JointAngles& q, const RearPose& pose) {
    L.validate();
    q.validate();
    std::array<Eigen::Matrix4d, 5> T;
    T[0] = T_0_1(pose);
    T[1] = T[0] * T_1_2(L.l1, q.theta_r);
    T[2] = T[1] * T_2_3(L.l2, q.phi);
    T[3] = T[2] * T_3_4(L.l3, q.psi);
    T[4] = T[3] * T_4_5(L.l4, q.theta_f);  // eq. (6)
    return T;
}

Eigen::Matrix4d forward(const ChainLengths& L, const JointAngles& q, const RearPose& pose) {
    return frames(L, q, pose)[4];
}

Eigen::Vector3d point_in_rear(const ChainLengths& L, const JointAngles& q, const Eigen::Vector3d& p) {
    L.validate();
    q.validate();
    for (int i = 0; i < 3; ++i) detail::require_coordinate(p[i], "point[" + std::to_string(i) + "]");
    const double cr = std::cos(q.theta_r), sr = std::sin(q.theta_r);
    const double cf = std::cos(q.phi), sf = std::sin(q.phi);
    const double cp = std::cos(q.psi), sp = std::sin(q.psi);
    const double ct = std::cos(q.theta_f), st = std::sin(q.theta_f);
    // ¹T₅ p with the product of eqs. (2)–(5) applied from the right, one factor at a time.
    // Eq. (5): Rot(y, θf) Trans(l4, 0, 0).
    const double x4 = ct * (p.x() + L.l4) + st * p.z();
    const double y4 = p.y();
    const double z4 = -st * (p.x() + L.l4) + ct * p.z();
    // Eq. (4): Trans(l3, 0, 0) Rot(x, ψ).
    const double x3 = L.l3 + x4;
    const double y3 = cp * y4 - sp * z4;
    const double z3 = sp * y4 + cp * z4;
    // Eq. (3): Trans(l2, 0, 0) Rot(z, φ).
    const double x2 = L.l2 + cf * x3 - sf * y3;
    const double y2 = sf * x3 + cf * y3;
    const double z2 = z3;
    // Eq. (2): Trans(l1, 0, 0) Rot(y, θr).
    return {L.l1 + cr * x2 + sr * z2, y2, -sr * x2 + cr * z2};
}

Eigen::Vector3d point_in_world(const ChainLengths& L, const JointAngles& q, const Eigen::Vector3d& p,
                               const RearPose& pose) {
    const Eigen::Vector3d p_1 = point_in_rear(L, q, p);
    const Eigen::Matrix4d T = T_0_1(pose);
    return T.block<3, 3>(0, 0) * p_1 + T.block<3, 1>(0, 3);
}

Eigen::Vector3d front_center(const ChainLengths& L, const JointAngles& q) {
    return point_in_rear(L, q, Eigen::Vector3d::Zero());
}

}  // namespace asmkin
