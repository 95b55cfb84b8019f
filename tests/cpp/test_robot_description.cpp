// to_urdf and to_mjcf as text: the joints of eqs. (2)–(5) with their offsets and limits, the pins, the
// tendons. Their kinematics is checked by the peers that read them (Pinocchio, yourdfpy, MuJoCo:
// tests/python/test_urdf.py, test_mjcf.py).

#include <cstdlib>
#include <string>

#include "asmkin/mechanism.hpp"
#include "asmkin/robot_description.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) ++n;
    return n;
}

// The number after `key="` following the first `anchor`, read back as a double.
double number_after(const std::string& text, const std::string& anchor, const std::string& key) {
    const std::size_t at = text.find(anchor);
    REQUIRE(at != std::string::npos);
    const std::size_t value = text.find(key + "=\"", at);
    REQUIRE(value != std::string::npos);
    return std::strtod(text.c_str() + value + key.size() + 2, nullptr);
}

}  // namespace

TEST_CASE("to_urdf: the revolute joints of eqs. (2)-(5), their limits, the pins", "[robot_description]") {
    const Mechanism m = Mechanism::reference();
    const std::string urdf = to_urdf(m);
    CHECK(count(urdf, "type=\"revolute\"") == 4);
    // Eq. (2): Trans(l1, 0, 0) Rot(y, θr), with the range of section 5; the numbers read back exactly.
    CHECK(contains(urdf,
                   "<joint name=\"theta_r\" type=\"revolute\">\n    <parent link=\"rear_unit\"/>\n"
                   "    <child link=\"yaw_pitch_block\"/>\n    <origin xyz=\"0.75 0 0\" rpy=\"0 0 0\"/>\n"
                   "    <axis xyz=\"0 1 0\"/>"));
    CHECK(number_after(urdf, "name=\"theta_r\"", "lower") == m.joint_ranges().rear_pitch.lo);
    CHECK(number_after(urdf, "name=\"theta_f\"", "upper") == m.joint_ranges().front_pitch.hi);
    CHECK(number_after(urdf, "name=\"psi\"", "lower") == m.roll_limits().lo);
    // Eq. (5) rotates first: the θf joint at O4, then frame 5 fixed l4 along x.
    CHECK(contains(urdf,
                   "<joint name=\"front_unit_joint\" type=\"fixed\">\n    <parent link=\"front_unit_pitch\"/>\n"
                   "    <child link=\"front_unit\"/>\n    <origin xyz=\"0.75 0 0\""));
    // Ten pins, each a link fixed on its body.
    for (const char* pin :
         {"steer_right_B", "steer_right_C", "steer_left_A", "steer_left_D", "rear_pitch_right_E", "rear_pitch_right_F",
          "rear_pitch_left_E", "rear_pitch_left_F", "front_pitch_C", "front_pitch_D"}) {
        INFO(pin);
        CHECK(count(urdf, std::string("<link name=\"") + pin + "\">") == 1);
        CHECK(count(urdf, std::string("<child link=\"") + pin + "\"/>") == 1);
    }
    CHECK(count(urdf, "type=\"fixed\"") == 11);
}

TEST_CASE("to_mjcf: hinges, the five tendons with their actuators, the free joint", "[robot_description]") {
    const Mechanism m = Mechanism::reference();
    const std::string fixed = to_mjcf(m);
    const std::string free = to_mjcf(m, true);
    CHECK(count(fixed, "type=\"hinge\"") == 4);
    CHECK(count(fixed, "<freejoint") == 0);
    CHECK(count(free, "<freejoint") == 1);
    CHECK(count(fixed, "<spatial ") == 5);
    CHECK(count(fixed, "<position ") == 5);
    for (const char* tendon : {"steer_right", "steer_left", "rear_pitch_right", "rear_pitch_left", "front_pitch"}) {
        INFO(tendon);
        CHECK(number_after(fixed, std::string("<position name=\"") + tendon + "\"", "ctrlrange") ==
              m.cylinder().min_length());
    }
    CHECK(number_after(fixed, "name=\"phi\"", "range") == m.joint_ranges().steer.lo);
}
