#include "asmkin/vocabulary.hpp"

#include <array>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {

// The words for one joint: its Python name, its angle's symbol and its name in messages.
struct JointWords {
    const char* name;
    const char* symbol;
    const char* label;
};

// In Joint's order (vocabulary.hpp).
constexpr std::array<JointWords, 4> joint_words{{
    {"rear_pitch", "theta_r", "rear pitch"},
    {"steer", "phi", "steer"},
    {"roll", "psi", "roll"},
    {"front_pitch", "theta_f", "front pitch"},
}};

}  // namespace

std::string to_string(Joint joint) { return detail::enum_lookup(joint_words, joint, "joint").name; }

std::string angle_symbol(Joint joint) { return detail::enum_lookup(joint_words, joint, "joint").symbol; }

std::string joint_label(Joint joint) { return detail::enum_lookup(joint_words, joint, "joint").label; }

std::string to_string(Cylinder cylinder) {
    // In Cylinder's order (vocabulary.hpp).
    static constexpr std::array<const char*, 4> names{"steer_right", "steer_left", "rear_pitch", "front_pitch"};
    return detail::enum_lookup(names, cylinder, "cylinder");
}

}  // namespace asmkin
