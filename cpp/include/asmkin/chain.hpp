#pragma once
// The serial chain O1 → O2 → O3 → O4 → O5 of section 3, eqs. (2)–(6).

#include <array>

#include <Eigen/Core>

#include "asmkin/transforms.hpp"

namespace asmkin {

// Link lengths of the chain (section 3, after eq. (5)), all positive [m].
struct ChainLengths {
    double l1;  // O1 to the rear pitch axis; 2·l1 is the length of the rear unit
    double l2;  // rear pitch axis to steer axis, along their common perpendicular
    double l3;  // steer axis to front pitch axis, along their common perpendicular
    double l4;  // front pitch axis to O5; 2·l4 is the length of the front unit

    // Throws std::invalid_argument naming the first length that is not positive and finite, or above
    // 1e300 m (so that the chain's sums of lengths, positions and points cannot overflow).
    void validate() const;
    bool operator==(const ChainLengths& other) const;
    bool operator!=(const ChainLengths& other) const { return !(*this == other); }
};

// The four joint angles of the chain [rad].
struct JointAngles {
    double theta_r = 0.0;  // θr, rear pitch: rear unit relative to the yaw and pitch block 3, about y
    double phi = 0.0;      // φ, steer (yaw) about z; positive turns the front unit to the left
    double psi = 0.0;      // ψ, passive roll about x
    double theta_f = 0.0;  // θf, front pitch: front unit relative to the front roll block 5, about y

    // Throws std::invalid_argument naming the first angle that is not finite.
    void validate() const;
    bool operator==(const JointAngles& other) const;
    bool operator!=(const JointAngles& other) const { return !(*this == other); }
};

// ¹T₂ = Trans(l1, 0, 0) Rot(y, θr), eq. (2).
Eigen::Matrix4d T_1_2(double l1, double theta_r);
// ²T₃ = Trans(l2, 0, 0) Rot(z, φ), eq. (3).
Eigen::Matrix4d T_2_3(double l2, double phi);
// ³T₄ = Trans(l3, 0, 0) Rot(x, ψ), eq. (4).
Eigen::Matrix4d T_3_4(double l3, double psi);
// ⁴T₅ = Rot(y, θf) Trans(l4, 0, 0), eq. (5). Note the order: the translation follows the rotation.
Eigen::Matrix4d T_4_5(double l4, double theta_f);

// ⁰T₁ … ⁰T₅ (element i is ⁰T_{i+1}), composed as in eq. (6).
std::array<Eigen::Matrix4d, 5> frames(const ChainLengths& lengths, const JointAngles& q, const RearPose& pose = {});

// ⁰T₅, eq. (6).
Eigen::Matrix4d forward(const ChainLengths& lengths, const JointAngles& q, const RearPose& pose = {});

// A point given in frame 5 (the front unit), expressed in frame 1 (the rear unit) [m]: ¹T₅ p. Each
// coordinate of the point must be finite and within ±1e300 m (std::invalid_argument otherwise).
// The product of eqs. (2)–(5) is expanded in closed form, with no 4×4 products.
Eigen::Vector3d point_in_rear(const ChainLengths& lengths, const JointAngles& q, const Eigen::Vector3d& p_5);

// A point given in frame 5, expressed in the world frame 0 [m]: ⁰T₅ p.
Eigen::Vector3d point_in_world(const ChainLengths& lengths, const JointAngles& q, const Eigen::Vector3d& p_5,
                               const RearPose& pose = {});

// O5, the centre of the front unit, in frame 1 [m]: point_in_rear at p_5 = 0.
Eigen::Vector3d front_center(const ChainLengths& lengths, const JointAngles& q);

}  // namespace asmkin
