#pragma once
// The vehicle level: steady turning radii, the paths of both units for a steering profile, and the nose
// of the front unit as the front pitch cylinder strokes (the obstacle climbing of section 2's "active
// control" mode). Not in the paper, which stops at the mechanism; docs/vehicle.md derives every formula.
//
// Planar kinematic model (turning radii and paths): flat ground, θr = ψ = θf = 0, no track slip, so each
// unit's centre moves along its own longitudinal axis. The steer axis lies a = l1 + l2 ahead of O1 and
// b = l3 + l4 behind O5 (eqs. (2)–(5) at zero pitch and roll). Positions in the plane of the ground [m],
// headings from the x axis, counter-clockwise positive [rad].

#include <Eigen/Core>

#include "asmkin/mechanism.hpp"

namespace asmkin {

// Signed radii [m] of the paths of O1 and O5 about the instantaneous centre of rotation in steady
// articulated steering: positive for a left turn (φ > 0, centre on the left, y > 0), negative for a right
// turn, +∞ for φ = 0 (straight ahead). A φ ≠ 0 below (l1 + l2 + l3 + l4)/DBL_MAX in magnitude (about
// 1e-308 rad: subnormal angles) gives a radius beyond the largest double: ±∞ with the sign of φ, the
// straight-ahead limit, as IEEE division rounds it.
struct TurningRadius {
    double rear;   // R_rear = (a cos φ + b) / sin φ
    double front;  // R_front = (a + b cos φ) / sin φ
};

// The radii at steer angle φ [rad]. With Limits::raise, throws std::invalid_argument for a non-finite φ
// and std::domain_error for φ outside the steer range; with Limits::nan, both radii are NaN for such a φ;
// with Limits::ignore, std::invalid_argument for a non-finite φ and std::domain_error for |φ| ≥ π/2
// (outside the model: the units would fold back past a right angle).
TurningRadius turning_radius(const Mechanism& m, double phi, Limits limits = Limits::raise);

// The tightest turns: at the ends of the steer range, φ = hi (left) and φ = lo (right).
struct MinTurningRadius {
    double phi_left;      // the steer range's upper end [rad]
    TurningRadius left;   // radii at phi_left (positive)
    double phi_right;     // the steer range's lower end [rad]
    TurningRadius right;  // radii at phi_right (negative)
};

// turning_radius() at both ends of the steer range of `m`.
MinTurningRadius min_turning_radius(const Mechanism& m);

// The rear unit's pose in the ground plane.
struct PlanarPose {
    double x = 0.0;        // O1 [m]
    double y = 0.0;        // O1 [m]
    double heading = 0.0;  // of the rear unit's x axis [rad]
};

// Both units' paths for a steering profile, at the sample times.
struct VehiclePath {
    Eigen::VectorXd t;       // sample times [s]
    Eigen::VectorXd phi;     // steer angle at t [rad]
    Eigen::MatrixX3d rear;   // rows (x, y, heading) of O1 [m, m, rad]
    Eigen::MatrixX3d front;  // rows (x, y, heading) of O5 [m, m, rad]; heading = rear heading + φ
    // Signed distance of O1 from the path O5 has traced so far [m], positive to the right of that
    // path's direction of travel; NaN where O1 has no foot on it (before O1 reaches the start of the
    // front path, or when the vehicle reverses). In a steady turn it equals R_rear − R_front.
    Eigen::VectorXd offtracking;
};

// Integrates the planar kinematic model: O1 moves at `speed` along the rear heading χ, and the no-slip
// condition of the front unit gives
//     χ' = (v sin φ − b φ') / (a cos φ + b),
// with O5 = O1 + a e(χ) + b e(χ + φ). φ and v are linear between samples (φ' constant on each interval);
// each interval is integrated by `substeps` classical fixed-step RK4 steps.
// `t`: n ≥ 2 strictly increasing finite times [s]; `phi`: n steer angles [rad] (within the steer range
// unless limits is Limits::ignore, and |φ| < π/2 always); `speed`: 1 value (constant) or n values
// [m/s], finite; `substeps` in [1, 10000], with substeps·(n − 1) ≤ 10⁸. Throws std::invalid_argument
// naming the offending argument (and element) otherwise, std::domain_error for φ outside the range.
// Limits::nan throws std::invalid_argument: the integration would carry one masked sample's NaN into
// every later pose.
VehiclePath articulated_path(const Mechanism& m, const Eigen::VectorXd& t, const Eigen::VectorXd& phi,
                             const Eigen::VectorXd& speed, const PlanarPose& start = {}, int substeps = 10,
                             Limits limits = Limits::raise);

// The front unit's nose as the front pitch cylinder strokes (active control mode, section 2), the other
// joints held.
struct NoseRise {
    Eigen::VectorXd front_pitch;  // front pitch cylinder length, increasing over the range of θf [m]
    Eigen::VectorXd theta_f;      // θf at that length (the closed-form inverse of eq. (25)) [rad]
    Eigen::MatrixX3d nose;        // the nose point in the rear frame 1 [m]; nose.col(2) is its height
    // d(nose height)/d(cylinder length) [m/m]: > 0 means extending the cylinder raises the nose. With the
    // library's conventions (eqs. (5), (25)) it is > 0: retracting lowers the nose (docs/vehicle.md).
    Eigen::VectorXd dz_dl;
};

// `samples` ∈ [2, 10⁶] lengths, evenly spaced between the front pitch cylinder's lengths at the two ends of the
// front pitch range (its whole stroke when both ends are stroke ends). `nose` is a point of the front
// unit in frame 5 [m] (the front end of its centre line is (l4, 0, 0), the overload without it); θr, φ, ψ
// are held [rad] and must lie within their ranges. Throws std::invalid_argument / std::domain_error naming
// the argument otherwise.
NoseRise nose_rise(const Mechanism& m, int samples, const Eigen::Vector3d& nose, double theta_r = 0.0, double phi = 0.0,
                   double psi = 0.0);
NoseRise nose_rise(const Mechanism& m, int samples = 101);

}  // namespace asmkin
