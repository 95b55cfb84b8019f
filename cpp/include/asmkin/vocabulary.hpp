#pragma once
// The names of the mechanism's parts that every layer uses: its four joints and its five cylinders, with
// the words the messages use for them.

#include <string>

namespace asmkin {

// The four joints of the chain (section 3), named as JointRanges and Cylinder name them; their angles keep
// the paper's symbols in JointAngles (angle_symbol).
enum class Joint {
    rear_pitch,   // θr, driven by the two rear pitch cylinders
    steer,        // φ, driven by the two steer cylinders
    roll,         // ψ, passive: no cylinder (section 2)
    front_pitch,  // θf, driven by the front pitch cylinder
};

// The five cylinders of the mechanism; the two rear pitch cylinders share one length.
enum class Cylinder {
    steer_right,  // steer cylinder BC, on the right (y < 0), Fig. 4(b)
    steer_left,   // steer cylinder AD, on the left (y > 0), Fig. 4(b)
    rear_pitch,   // the two rear pitch cylinders EF, Fig. 6
    front_pitch,  // the front pitch cylinder CD, Fig. 7
};

// "rear_pitch", "steer", "roll", "front_pitch", as used in Python.
std::string to_string(Joint joint);

// The symbol of the joint's angle, as JointAngles and the messages name it: "theta_r", "phi", "psi",
// "theta_f".
std::string angle_symbol(Joint joint);

// The joint in words, for messages: "rear pitch", "steer", "roll", "front pitch".
std::string joint_label(Joint joint);

// "steer_right", "steer_left", "rear_pitch", "front_pitch", as used in Python.
std::string to_string(Cylinder cylinder);

}  // namespace asmkin
