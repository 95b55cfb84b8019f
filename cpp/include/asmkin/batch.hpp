#pragma once
// Batch evaluation over arrays of configurations, for the Python bindings and for C++ users with many
// samples. Inputs are contiguous arrays of n values; outputs are contiguous and row-major. Each call
// throws on the first bad element, naming it ("theta_r[17] = nan: must be finite"; positions and points
// beyond ±1e300 m count as bad, as in chain.hpp). The kinematic calls
// check each block of 64 configurations before they write it, so a call of up to 64 leaves its output
// untouched on error, and a longer one may have written the blocks before the bad element;
// joint_angle_batch and steer_angle_batch check as they go. `limits` is the policy of mechanism.hpp: with
// Limits::nan, each output (a 4×4 transform, a point, a length, an angle) whose joint angles lie outside
// the joint ranges or roll limits, or are not finite, or whose length lies outside the stroke, is NaN;
// the rear poses and points are checked as with the other policies. The other outputs are the same bits
// as with Limits::raise.

#include <cstddef>

#include "asmkin/mechanism.hpp"

namespace asmkin {

// n values each of θr, φ, ψ, θf [rad].
struct JointArrays {
    const double* theta_r;  // rear pitch θr, n values [rad]
    const double* phi;      // steer φ
    const double* psi;      // passive roll ψ
    const double* theta_f;  // front pitch θf
};

// `rear_pose` is n×6 (x1, y1, z1, ψ1, θ1, φ1) or nullptr for the zero pose; `T_0_5` is n×4×4.
void forward_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* T_0_5,
                   Limits limits = Limits::raise);

// `frames` is n×5×4×4: ⁰T₁ … ⁰T₅.
void frames_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* frames,
                  Limits limits = Limits::raise);

// `points_5` is n×3 in frame 5, or nullptr for O5; `out` is n×3 in frame 1 (rear_pose == nullptr)
// or in the world (rear_pose n×6).
void points_batch(const Mechanism& m, const JointArrays& q, const double* points_5, const double* rear_pose,
                  std::size_t n, double* out, Limits limits = Limits::raise);

// Four outputs of n lengths each [m]; the roll angle is not involved. With Limits::nan a length is NaN
// where its own joint (φ, θr, θf) is outside its range.
void cylinder_lengths_batch(const Mechanism& m, const double* theta_r, const double* phi, const double* theta_f,
                            std::size_t n, double* steer_right, double* steer_left, double* rear_pitch,
                            double* front_pitch, Limits limits = Limits::raise);

// n lengths of `cylinder` to joint angles; `name` is used in error messages.
void joint_angle_batch(const Mechanism& m, Cylinder cylinder, const double* lengths, std::size_t n, double* out,
                       Limits limits = Limits::raise, const char* name = "length");

// φ from both steer lengths at once: each gives φ, and the two must describe one configuration
// (|l_AD(φ from BC) − l_AD| ≤ 1e-9 m), else std::invalid_argument names both values.
void steer_angle_batch(const Mechanism& m, const double* steer_right, const double* steer_left, std::size_t n,
                       double* phi, Limits limits = Limits::raise);

}  // namespace asmkin
