#pragma once
// The geometric Jacobian of the front unit in the rear frame 1, from the frames of eqs. (2)–(5), and its
// map from cylinder lengths (section 4) instead of joint angles. docs/jacobian.md derives both.
//
// Rows: (vx, vy, vz) of O5 [m/s] and (ωx, ωy, ωz) of frame 5 [rad/s], both in frame 1 (the frame of
// Mechanism::front_center, and of Mechanism::forward with the zero rear pose). Columns in the order of the
// Joint enum: θr, φ, ψ, θf. With JacobianWrt::angles column k is d/dq_k [m/rad, rad/rad]; with
// JacobianWrt::lengths the actuated columns are per metre of cylinder length [m/m, rad/m]: θr by the rear
// pitch cylinder EF, φ by the steer cylinder BC (AD moving with it, push-pull), θf by the front pitch
// cylinder CD; ψ (passive, no cylinder) stays per radian.

#include <cstddef>

#include <Eigen/Core>

#include "asmkin/batch.hpp"
#include "asmkin/chain.hpp"
#include "asmkin/mechanism.hpp"

namespace asmkin {

// What the columns of the Jacobian differentiate by (Python: wrt="angles" | "lengths").
enum class JacobianWrt {
    angles,   // the joint angles θr, φ, ψ, θf [rad]
    lengths,  // the cylinder lengths EF, BC, CD [m], and ψ [rad]
};

// The 6×4 Jacobian: rows (vx, vy, vz, ωx, ωy, ωz) in frame 1, columns θr, φ, ψ, θf (header comment).
using Jacobian = Eigen::Matrix<double, 6, 4>;

// The Jacobian at one configuration; the same bits as jacobian_batch with n = 1. `limits` as for forward
// (mechanism.hpp): raise throws std::domain_error for an angle outside its range or roll limits, nan gives
// an all-NaN matrix, ignore evaluates anywhere (finite angles; with JacobianWrt::lengths, std::domain_error
// at a dead centre of a linkage, |dl/dθ| ≤ 1e-12 m/rad, where the cylinder cannot move its joint).
// Non-finite angles throw std::invalid_argument (raise, ignore).
Jacobian jacobian(const Mechanism& m, const JointAngles& q, JacobianWrt wrt = JacobianWrt::angles,
                  Limits limits = Limits::raise);

// n Jacobians, n×6×4 row-major into `J`; `q.psi` may be null (ψ = 0). The checks and the partial-output rule
// of batch.hpp: each block of 64 configurations is checked before it is written, an error names the element
// ("phi[17] = 0.9: outside the steer range ..."), and the blocks before it may have been written.
void jacobian_batch(const Mechanism& m, const JointArrays& q, std::size_t n, double* J,
                    JacobianWrt wrt = JacobianWrt::angles, Limits limits = Limits::raise);

}  // namespace asmkin
