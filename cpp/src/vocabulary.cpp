#include "asmkin/vocabulary.hpp"

#include <stdexcept>

namespace asmkin {

std::string to_string(Joint joint) {
    switch (joint) {
        case Joint::rear_pitch: return "rear_pitch";
        case Joint::steer: return "steer";
        case Joint::roll: return "roll";
        case Joint::front_pitch: return "front_pitch";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

std::string angle_symbol(Joint joint) {
    switch (joint) {
        case Joint::rear_pitch: return "theta_r";
        case Joint::steer: return "phi";
        case Joint::roll: return "psi";
        case Joint::front_pitch: return "theta_f";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

std::string joint_label(Joint joint) {
    switch (joint) {
        case Joint::rear_pitch: return "rear pitch";
        case Joint::steer: return "steer";
        case Joint::roll: return "roll";
        case Joint::front_pitch: return "front pitch";
    }
    throw std::invalid_argument("joint: unknown value " + std::to_string(static_cast<int>(joint)));
}

std::string to_string(Cylinder cylinder) {
    switch (cylinder) {
        case Cylinder::steer_right: return "steer_right";
        case Cylinder::steer_left: return "steer_left";
        case Cylinder::rear_pitch: return "rear_pitch";
        case Cylinder::front_pitch: return "front_pitch";
    }
    throw std::invalid_argument("cylinder: unknown value " + std::to_string(static_cast<int>(cylinder)));
}

}  // namespace asmkin
