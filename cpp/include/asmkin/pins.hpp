#pragma once
// Where the cylinder pins sit on the bodies of the chain: the one statement of the pin layout, which the
// Python drawings (pins.py), the URDF and the MJCF (robot_description.hpp) all place on the chain.

#include <Eigen/Core>

#include "asmkin/mechanism.hpp"

namespace asmkin {

// One cylinder's two pins, each fixed in one frame of the chain (the paper's frame numbers 1 … 5:
// 1 the rear unit, 2 the yaw and pitch block, 3 the rear roll block, 4 the front roll block, 5 the front
// unit; section 3) at a point given in that frame [m]. ¹T_i p (frames(), eqs. (2)–(6)) places a pin in
// frame 1, and the two pins are then cylinder_lengths() apart.
struct CylinderPins {
    char fixed_letter;           // the paper's letter of the pin on the body before the joint (B, A, E, E, C)
    int fixed_frame;             // the frame that pin is fixed in, 1 … 5
    Eigen::Vector3d fixed_pin;   // its point in that frame [m]
    char moving_letter;          // the paper's letter of the pin on the body the joint turns (C, D, F, F, D)
    int moving_frame;            // the frame that pin is fixed in, 1 … 5
    Eigen::Vector3d moving_pin;  // its point in that frame [m]
};

// The pins of the five cylinders.
//
// The coordinates are those of the header comments of steer_linkage.hpp (Fig. 4(b)),
// rear_pitch_linkage.hpp (Fig. 6) and front_pitch_linkage.hpp (Fig. 7), which reproduce eqs. (11), (12),
// (22) and (25) term by term, placed on the chain of eqs. (2)–(5):
//
// - steer (Fig. 4(b), eqs. (7)–(12)): A, B in frame 2 at (l2 − gf, ±ab/2, 0), since the steer axis G is at
//   (l2, 0, 0) of frame 2 (eq. (3)); C, D in frame 3 at (ge, ∓cd/2, 0), turned by Rot(z, φ);
// - rear pitch (Fig. 6, eqs. (18)–(22)): E in frame 1 at (l1 + bc − de, ±w, cd), since the rear pitch axis B
//   is O2 = (l1, 0, 0) of frame 1 (eq. (2)); F in frame 2 at (−ab, ±w, af), turned by Rot(y, θr);
// - front pitch (Fig. 7, eq. (25)): C in frame 4 at (ab, 0, bc), the front pitch axis A being O4; D in
//   frame 5 at (−l4, 0, ad), since eq. (5) puts O5 at l4 along the turned x axis from A.
//
// The paper gives no offsets out of the figures' planes; chosen here (docs/drawing.md): the steer pins at
// z = 0, the front pitch cylinder at y = 0, and the two rear pitch cylinders side by side at y = ±w with
// w = ab/2 of the steer (as wide apart as the steer pins A and B). An offset along a joint's axis is the
// same for both pins of a cylinder, so none of these changes a length.
struct PinLayout {
    CylinderPins steer_right;       // BC (y < 0), eq. (11): B in frame 2, C in frame 3
    CylinderPins steer_left;        // AD (y > 0), eq. (12) corrected: A in frame 2, D in frame 3
    CylinderPins rear_pitch_right;  // EF at y = −w, eq. (22): E in frame 1, F in frame 2
    CylinderPins rear_pitch_left;   // EF at y = +w, eq. (22)
    CylinderPins front_pitch;       // CD, eq. (25): C in frame 4, D in frame 5
};

// The pin layout of `mechanism` (see PinLayout). Any valid Mechanism has one: no argument can be bad.
PinLayout pin_layout(const Mechanism& mechanism);

}  // namespace asmkin
