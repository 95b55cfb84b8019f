#pragma once
// The mechanism as a robot description for the tools that read one: URDF (ROS, RViz, Pinocchio) and MJCF
// (MuJoCo), both written from one description of the bodies, joints and pins (docs/formats.md).

#include <string>

#include "asmkin/mechanism.hpp"

namespace asmkin {

// The URDF text of `mechanism`: the open chain of section 3 and the cylinder pins as fixed frames.
//
// - The root link `rear_unit` is frame 1 at O1. The revolute joints `theta_r`, `phi`, `psi`, `theta_f`
//   follow eqs. (2)–(5): each joint's origin is the translation of its equation and its axis the
//   rotation's (y, z, x, y), so that a link's frame is ¹T_i of frames(). Eq. (5), ⁴T₅ = Rot(y, θf)
//   Trans(l4, 0, 0), rotates before it translates: the `theta_f` joint turns the link
//   `front_unit_pitch` about O4, and a fixed joint at (l4, 0, 0) of it gives the last link, `front_unit`,
//   frame 5 at O5. The links `yaw_pitch_block`, `rear_roll_block` and `front_roll_block` are frames 2, 3, 4
//   (the paper's blocks 3, 4 and 5, section 2).
// - Joint limits: θr, φ, θf from joint_ranges() (section 5), ψ from roll_limits(). URDF requires `effort`
//   and `velocity` on a limit and the paper gives neither: both are written as 0, which here means "not
//   given" (an XML comment in the file says so).
// - Each cylinder pin of pin_layout() is a link of its own, named after the cylinder and the pin's letter
//   (`steer_right_B`, `rear_pitch_left_F`, `front_pitch_D` …), fixed (joint `<link>_joint`) on the link
//   of its frame. URDF cannot close a loop, so the cylinders themselves are not in it.
// - Visuals only (no collision, no inertia): the units as boxes 2·l1 and 2·l4 long about O1 and O5 (width
//   2/3 and height 1/2 of the half length, as the drawings of docs/drawing.md), the blocks as boxes from
//   one joint to the next, the front roll block as the front pitch shaft, the pins as spheres. The paper
//   gives no body shapes; these are chosen (docs/formats.md).
//
// Every number is printed in the shortest form that reads back as the same double, so that a reader's
// forward kinematics agrees with frames() to rounding. Any valid Mechanism has one: no argument can be bad.
std::string to_urdf(const Mechanism& mechanism);

// The MJCF (MuJoCo) text of `mechanism`: the same bodies, joints and pins as to_urdf(), with the five
// cylinders as spatial tendons.
//
// - The rear unit is fixed to the world and `qpos` is (θr, φ, ψ, θf); with `free`, the rear unit has a
//   free joint (`rear_unit_free`, 7 more qpos in front: position, then the quaternion).
// - Hinge joints `theta_r`, `phi`, `psi`, `theta_f` with the ranges of to_urdf().
// - Sites: every pin of pin_layout() (named as the URDF pin links) and O1 … O5 at the frame origins.
// - Tendons: each cylinder a spatial tendon from pin to pin, `steer_right`, `steer_left`,
//   `rear_pitch_right`, `rear_pitch_left`, `front_pitch`, whose length is cylinder_lengths() (eqs. (11),
//   (12), (22), (25)), limited to the stroke [min_length, max_length] of the CylinderSpec: the cylinder's
//   end stops.
// - Actuators: a position actuator per tendon, of the same name, ctrlrange the stroke, so that a control
//   is a commanded cylinder length (the ACTIVE mode of docs/modes.md). Its gain kp = 1e7 N/m and damping
//   kv = 1e6 N·s/m are a choice, not the paper's (which gives no forces); the implicitfast integrator.
// - Mass: the visual geoms of to_urdf() at MuJoCo's default density, 1000 kg/m³; the paper gives no masses
//   or inertias. Contacts are off (contype = conaffinity = 0): the joints' ranges are the stops.
std::string to_mjcf(const Mechanism& mechanism, bool free = false);

}  // namespace asmkin
