#include "asmkin/vocabulary.hpp"

#include <array>

#include "asmkin/detail/check.hpp"

namespace asmkin {

// Each table follows its enum's order in vocabulary.hpp.

std::string to_string(Joint joint) {
    static constexpr std::array<const char*, 4> names{"rear_pitch", "steer", "roll", "front_pitch"};
    return detail::enum_lookup(names, joint, "joint");
}

std::string angle_symbol(Joint joint) {
    static constexpr std::array<const char*, 4> names{"theta_r", "phi", "psi", "theta_f"};
    return detail::enum_lookup(names, joint, "joint");
}

std::string joint_label(Joint joint) {
    static constexpr std::array<const char*, 4> names{"rear pitch", "steer", "roll", "front pitch"};
    return detail::enum_lookup(names, joint, "joint");
}

std::string to_string(Cylinder cylinder) {
    static constexpr std::array<const char*, 4> names{"steer_right", "steer_left", "rear_pitch", "front_pitch"};
    return detail::enum_lookup(names, cylinder, "cylinder");
}

}  // namespace asmkin
