// Links the installed asmkin package: prints the reference design's joint ranges and the front unit's
// centre at a steered, pitched configuration, then shows a bad input being refused.
#include <cstdio>
#include <stdexcept>

#include <asmkin/asmkin.hpp>

int main() {
    const asmkin::Mechanism m = asmkin::Mechanism::reference();
    const asmkin::JointRanges& r = m.joint_ranges();
    std::printf("asmkin %s\n", ASMKIN_VERSION_STRING);
    std::printf("steer       phi     in [%+.4f, %+.4f] rad\n", r.steer.lo, r.steer.hi);
    std::printf("rear pitch  theta_r in [%+.4f, %+.4f] rad\n", r.rear_pitch.lo, r.rear_pitch.hi);
    std::printf("front pitch theta_f in [%+.4f, %+.4f] rad\n", r.front_pitch.lo, r.front_pitch.hi);

    const asmkin::JointAngles q{0.1, 0.3, 0.0, -0.2};  // theta_r, phi, psi, theta_f
    const Eigen::Vector3d o5 = m.front_center(q);
    const asmkin::CylinderLengths l = m.cylinder_lengths(q.theta_r, q.phi, q.theta_f);
    std::printf("O5 = (%.4f, %.4f, %.4f) m; steer cylinders BC %.4f m, AD %.4f m\n", o5.x(), o5.y(), o5.z(),
                l.steer_right, l.steer_left);
    try {
        m.front_center({0.0, 1.0, 0.0, 0.0});
        return 1;  // phi = 1 rad is past the steer range and must be refused
    } catch (const std::domain_error& e) {
        std::printf("refused: %s\n", e.what());
    }
    return 0;
}
