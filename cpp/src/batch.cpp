#include "asmkin/batch.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

std::string suffix(std::size_t i, std::size_t n) { return n > 1 ? "[" + std::to_string(i) + "]" : ""; }

JointAngles joints_at(const JointArrays& q, std::size_t i) {
    return {q.theta_r[i], q.phi[i], q.psi ? q.psi[i] : 0.0, q.theta_f[i]};
}

RearPose pose_at(const double* rear_pose, std::size_t i) {
    if (!rear_pose) return {};
    const double* p = rear_pose + 6 * i;
    return {p[0], p[1], p[2], p[3], p[4], p[5]};
}

// Checks every element before any output is written, so a failure leaves no partial result.
void validate(const Mechanism& m, const JointArrays& q, const double* rear_pose, const double* points,
              std::size_t n, LimitCheck check) {
    static const char* const pose_names[6] = {"x1", "y1", "z1", "psi1", "theta1", "phi1"};
    for (std::size_t i = 0; i < n; ++i) {
        const JointAngles qi = joints_at(q, i);
        const bool finite = std::isfinite(qi.theta_r) && std::isfinite(qi.phi) && std::isfinite(qi.psi) &&
                            std::isfinite(qi.theta_f);
        if (!finite || (check == LimitCheck::enforce && !m.within_limits(qi))) m.check_limits(qi, suffix(i, n));
        for (int k = 0; rear_pose && k < 6; ++k) {
            detail::require_finite(rear_pose[6 * i + k], std::string("rear_pose") + suffix(i, n) + "." + pose_names[k]);
        }
        for (int k = 0; points && k < 3; ++k) {
            detail::require_finite(points[3 * i + k], "point" + suffix(i, n) + "[" + std::to_string(k) + "]");
        }
    }
}

using RowMajor4d = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

void store(const Eigen::Matrix4d& T, double* out) { RowMajor4d::Map(out) = T; }

}  // namespace

void forward_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* T_0_5,
                   LimitCheck check) {
    validate(m, q, rear_pose, nullptr, n, check);
    for (std::size_t i = 0; i < n; ++i) {
        store(forward(m.chain(), joints_at(q, i), pose_at(rear_pose, i)), T_0_5 + 16 * i);
    }
}

void frames_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* out,
                  LimitCheck check) {
    validate(m, q, rear_pose, nullptr, n, check);
    for (std::size_t i = 0; i < n; ++i) {
        const auto T = frames(m.chain(), joints_at(q, i), pose_at(rear_pose, i));
        for (std::size_t k = 0; k < T.size(); ++k) store(T[k], out + 16 * (5 * i + k));
    }
}

void points_batch(const Mechanism& m, const JointArrays& q, const double* points_5, const double* rear_pose,
                  std::size_t n, double* out, LimitCheck check) {
    validate(m, q, rear_pose, points_5, n, check);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p = points_5 ? Eigen::Vector3d(points_5[3 * i], points_5[3 * i + 1], points_5[3 * i + 2])
                                           : Eigen::Vector3d::Zero();
        const JointAngles qi = joints_at(q, i);
        Eigen::Vector3d::Map(out + 3 * i) =
            rear_pose ? point_in_world(m.chain(), qi, p, pose_at(rear_pose, i)) : point_in_rear(m.chain(), qi, p);
    }
}

void cylinder_lengths_batch(const Mechanism& m, const double* theta_r, const double* phi, const double* theta_f,
                            std::size_t n, double* steer_right, double* steer_left, double* rear_pitch,
                            double* front_pitch, LimitCheck check) {
    const JointArrays q{theta_r, phi, nullptr, theta_f};
    validate(m, q, nullptr, nullptr, n, check);
    const CylinderLinkage& right = m.linkage(Cylinder::steer_right);
    const CylinderLinkage& left = m.linkage(Cylinder::steer_left);
    const CylinderLinkage& rear = m.linkage(Cylinder::rear_pitch);
    const CylinderLinkage& front = m.linkage(Cylinder::front_pitch);
    for (std::size_t i = 0; i < n; ++i) {
        steer_right[i] = right.length(phi[i]);
        steer_left[i] = left.length(phi[i]);
        rear_pitch[i] = rear.length(theta_r[i]);
        front_pitch[i] = front.length(theta_f[i]);
    }
}

void joint_angle_batch(const Mechanism& m, Cylinder cylinder, const double* lengths, std::size_t n, double* out,
                       OutOfRange policy, const char* name) {
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = m.joint_angle(cylinder, lengths[i], OutOfRange::return_nan);
        // Only a failure pays for the message, under the caller's argument name and element index.
        if (std::isnan(out[i]) && policy == OutOfRange::raise) m.joint_angle(cylinder, lengths[i], policy, name + suffix(i, n));
    }
}

void steer_angle_batch(const Mechanism& m, const double* steer_right, const double* steer_left, std::size_t n,
                       double* phi, OutOfRange policy) {
    joint_angle_batch(m, Cylinder::steer_right, steer_right, n, phi, policy, "steer_right");
    std::vector<double> phi_left(n);
    joint_angle_batch(m, Cylinder::steer_left, steer_left, n, phi_left.data(), policy, "steer_left");
    const CylinderLinkage& left = m.linkage(Cylinder::steer_left);
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(phi[i]) || std::isnan(phi_left[i])) {
            phi[i] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        if (std::abs(left.length(phi[i]) - steer_left[i]) > 1e-9) {
            throw std::invalid_argument("steer_right" + suffix(i, n) + " = " + detail::format(steer_right[i]) +
                                        " and steer_left" + suffix(i, n) + " = " + detail::format(steer_left[i]) +
                                        " m describe different steer angles, phi = " + detail::format(phi[i]) +
                                        " and " + detail::format(phi_left[i]) + " rad");
        }
    }
}

}  // namespace asmkin
