// Elementary transforms and eq. (1), and eqs. (2)–(5), against the paper's printed matrices.

#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>

#include "asmkin/chain.hpp"
#include "asmkin/transforms.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

const std::vector<double> sample_angles = {0.0, 0.3, -0.7, 1.2, -2.5, pi / 2, pi, 3.0};

Eigen::Vector4d point(double x, double y, double z) { return {x, y, z, 1.0}; }
Eigen::Vector4d direction(double x, double y, double z) { return {x, y, z, 0.0}; }

}  // namespace

TEST_CASE("rot: hand values of quarter turns", "[transforms]") {
    // Rot(z, π/2): x → y, y → −x, z fixed.
    const Eigen::Matrix4d Rz = rot(Axis::z, pi / 2);
    CHECK(max_abs_diff(Rz * direction(1, 0, 0), direction(0, 1, 0)) < 1e-15);
    CHECK(max_abs_diff(Rz * direction(0, 1, 0), direction(-1, 0, 0)) < 1e-15);
    CHECK(max_abs_diff(Rz * direction(0, 0, 1), direction(0, 0, 1)) < 1e-15);
    // Rot(y, π/2): z → x, x → −z.
    const Eigen::Matrix4d Ry = rot(Axis::y, pi / 2);
    CHECK(max_abs_diff(Ry * direction(0, 0, 1), direction(1, 0, 0)) < 1e-15);
    CHECK(max_abs_diff(Ry * direction(1, 0, 0), direction(0, 0, -1)) < 1e-15);
    CHECK(max_abs_diff(Ry * direction(0, 1, 0), direction(0, 1, 0)) < 1e-15);
    // Rot(x, π/2): y → z, z → −y.
    const Eigen::Matrix4d Rx = rot(Axis::x, pi / 2);
    CHECK(max_abs_diff(Rx * direction(0, 1, 0), direction(0, 0, 1)) < 1e-15);
    CHECK(max_abs_diff(Rx * direction(0, 0, 1), direction(0, -1, 0)) < 1e-15);
    CHECK(max_abs_diff(Rx * direction(1, 0, 0), direction(1, 0, 0)) < 1e-15);
    // A rotation leaves the origin where it is and has the homogeneous last row.
    for (Axis a : {Axis::x, Axis::y, Axis::z}) {
        const Eigen::Matrix4d R = rot(a, 0.8);
        CHECK(max_abs_diff(R * point(0, 0, 0), point(0, 0, 0)) == 0.0);
        CHECK(max_abs_diff(R.row(3), Eigen::RowVector4d(0, 0, 0, 1)) == 0.0);
        CHECK(max_abs_diff(R.block<3, 3>(0, 0).transpose() * R.block<3, 3>(0, 0), Eigen::Matrix3d::Identity()) < 1e-15);
        CHECK(std::abs(R.block<3, 3>(0, 0).determinant() - 1.0) < 1e-15);
        CHECK(max_abs_diff(rot(a, 0.0), Eigen::Matrix4d::Identity()) == 0.0);
    }
}

TEST_CASE("rot: element by element against the printed Rot(x|y|z, θ) of eq. (1)", "[transforms][eq1]") {
    for (double a : sample_angles) {
        CAPTURE(a);
        CHECK(max_abs_diff(rot(Axis::x, a), paper_rot_x(a)) < 1e-15);
        CHECK(max_abs_diff(rot(Axis::y, a), paper_rot_y(a)) < 1e-15);
        CHECK(max_abs_diff(rot(Axis::z, a), paper_rot_z(a)) < 1e-15);
    }
    // Rot(z, 0.25) by hand: (cos, sin) of 0.25 in the first column.
    const Eigen::Matrix4d R = rot(Axis::z, 0.25);
    CHECK(R(0, 0) == Approx(0.96891242171064473).epsilon(1e-15));
    CHECK(R(1, 0) == Approx(0.24740395925452294).epsilon(1e-15));
    CHECK(R(0, 1) == Approx(-0.24740395925452294).epsilon(1e-15));
}

TEST_CASE("trans: hand values", "[transforms]") {
    const Eigen::Matrix4d T = trans(0.1, -0.2, 0.3);
    CHECK(max_abs_diff(T, paper_trans(0.1, -0.2, 0.3)) == 0.0);
    CHECK(max_abs_diff(T * point(1, 2, 3), point(1.1, 1.8, 3.3)) < 1e-15);
    // Directions are not translated.
    CHECK(max_abs_diff(T * direction(1, 2, 3), direction(1, 2, 3)) == 0.0);
    CHECK(max_abs_diff(trans(0, 0, 0), Eigen::Matrix4d::Identity()) == 0.0);
    // Trans(d, 0, 0) Rot(z, π/2) vs Rot(z, π/2) Trans(d, 0, 0): the order matters.
    const Eigen::Vector4d p1 = trans(1, 0, 0) * rot(Axis::z, pi / 2) * point(1, 0, 0);
    const Eigen::Vector4d p2 = rot(Axis::z, pi / 2) * trans(1, 0, 0) * point(1, 0, 0);
    CHECK(max_abs_diff(p1, point(1, 1, 0)) < 1e-15);
    CHECK(max_abs_diff(p2, point(0, 2, 0)) < 1e-15);
}

TEST_CASE("rot, trans: non-finite arguments throw std::invalid_argument", "[transforms][errors]") {
    for (double bad : {nan_, inf_, -inf_}) {
        CAPTURE(bad);
        for (Axis a : {Axis::x, Axis::y, Axis::z}) CHECK_THROWS_AS(rot(a, bad), std::invalid_argument);
        CHECK_THROWS_AS(trans(bad, 0, 0), std::invalid_argument);
        CHECK_THROWS_AS(trans(0, bad, 0), std::invalid_argument);
        CHECK_THROWS_AS(trans(0, 0, bad), std::invalid_argument);
    }
}

TEST_CASE("T_0_1: eq. (1) expanded matrix, element by element", "[transforms][eq1]") {
    Random rng(101);
    std::vector<RearPose> poses = {
        {}, {1, 2, 3, 0, 0, 0}, {0, 0, 0, 0.4, 0, 0}, {0, 0, 0, 0, -0.6, 0}, {0, 0, 0, 0, 0, 1.1}};
    for (int i = 0; i < 40; ++i) {
        poses.push_back({rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-pi, pi),
                         rng.uniform(-pi, pi), rng.uniform(-pi, pi)});
    }
    for (const RearPose& p : poses) {
        CAPTURE(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1);
        const Eigen::Matrix4d T = T_0_1(p);
        const Eigen::Matrix4d expanded = paper_eq1(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1);
        CHECK(max_abs_diff(T, expanded) < 1e-14);
        // The printed factors of the first line multiply out to the printed expansion (checks the
        // transcription of the paper, and eq. (1)'s algebra).
        const Eigen::Matrix4d product =
            paper_trans(p.x1, p.y1, p.z1) * paper_rot_z(p.phi1) * paper_rot_y(p.theta1) * paper_rot_x(p.psi1);
        CHECK(max_abs_diff(product, expanded) < 1e-14);
    }
}

TEST_CASE("T_0_1: hand checks", "[transforms][eq1]") {
    CHECK(max_abs_diff(T_0_1({}), Eigen::Matrix4d::Identity()) == 0.0);
    // Yaw π/2 turns the rear unit's heading x1 to y0.
    const Eigen::Matrix4d T = T_0_1({1, 2, 3, 0, 0, pi / 2});
    CHECK(max_abs_diff(T * direction(1, 0, 0), direction(0, 1, 0)) < 1e-15);
    CHECK(max_abs_diff(T * point(0, 0, 0), point(1, 2, 3)) == 0.0);
    // Positive pitch θ1 turns x1 downwards (Rot(y) maps x to −z).
    const Eigen::Matrix4d P = T_0_1({0, 0, 0, 0, 0.3, 0});
    CHECK((P * direction(1, 0, 0))(2) == Approx(-std::sin(0.3)).epsilon(1e-15));
}

TEST_CASE("T_0_1: non-finite pose components throw std::invalid_argument naming the component",
          "[transforms][errors]") {
    const char* names[6] = {"x1", "y1", "z1", "psi1", "theta1", "phi1"};
    for (int k = 0; k < 6; ++k) {
        CAPTURE(k);
        RearPose p;
        double* fields[6] = {&p.x1, &p.y1, &p.z1, &p.psi1, &p.theta1, &p.phi1};
        *fields[k] = nan_;
        ASMKIN_CHECK_THROWS_CONTAINING(T_0_1(p), std::invalid_argument, names[k]);
    }
}

TEST_CASE("RearPose equality", "[transforms]") {
    const RearPose a{1, 2, 3, 0.1, 0.2, 0.3};
    RearPose b = a;
    CHECK(a == b);
    CHECK_FALSE(a != b);
    b.theta1 = 0.25;
    CHECK(a != b);
    CHECK(RearPose{} == RearPose{0, 0, 0, 0, 0, 0});
}

TEST_CASE("T_1_2 .. T_4_5: eqs. (2)-(5) printed matrices, element by element", "[transforms][chain]") {
    const std::vector<double> lengths = {0.1, 0.6, 1.7};  // link lengths are positive (T_1_2 .. T_4_5 check)
    for (double l : lengths) {
        for (double a : sample_angles) {
            CAPTURE(l, a);
            CHECK(max_abs_diff(T_1_2(l, a), paper_eq2(l, a)) < 1e-15);
            CHECK(max_abs_diff(T_2_3(l, a), paper_eq3(l, a)) < 1e-15);
            CHECK(max_abs_diff(T_3_4(l, a), paper_eq4(l, a)) < 1e-15);
            CHECK(max_abs_diff(T_4_5(l, a), paper_eq5(l, a)) < 1e-15);
            // The factorisations the paper writes on the left of each equation.
            CHECK(max_abs_diff(paper_trans(l, 0, 0) * paper_rot_y(a), paper_eq2(l, a)) < 1e-15);
            CHECK(max_abs_diff(paper_trans(l, 0, 0) * paper_rot_z(a), paper_eq3(l, a)) < 1e-15);
            CHECK(max_abs_diff(paper_trans(l, 0, 0) * paper_rot_x(a), paper_eq4(l, a)) < 1e-15);
            CHECK(max_abs_diff(paper_rot_y(a) * paper_trans(l, 0, 0), paper_eq5(l, a)) < 1e-15);
        }
    }
    // Eq. (5): the translation follows the rotation, so O5 moves on a circle about the front pitch axis.
    const Eigen::Vector4d o5 = T_4_5(0.6, 0.5) * point(0, 0, 0);
    CHECK(max_abs_diff(o5, point(0.6 * std::cos(0.5), 0, -0.6 * std::sin(0.5))) < 1e-15);
    // Eq. (2): the translation comes first, so the origin of frame 2 does not move with θr.
    CHECK(max_abs_diff(T_1_2(0.6, 0.5) * point(0, 0, 0), point(0.6, 0, 0)) == 0.0);
}
