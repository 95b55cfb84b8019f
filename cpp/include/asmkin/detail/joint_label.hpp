#pragma once
// The words for a joint in error messages ("rear pitch"), shared by transmission.cpp and articulation.cpp
// so that both name a joint alike.

#include <stdexcept>
#include <string>

#include "asmkin/transmission.hpp"

namespace asmkin::detail {

// "rear pitch", "steer", "roll", "front pitch"; to_string(joint) gives the symbol ("theta_r", ...).
inline const char* joint_label(Joint joint) {
    switch (joint) {
        case Joint::theta_r: return "rear pitch";
        case Joint::phi: return "steer";
        case Joint::psi: return "roll";
        case Joint::theta_f: return "front pitch";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

}  // namespace asmkin::detail
