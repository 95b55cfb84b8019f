// The serial chain of eqs. (2)–(6) against a second formulation (Eigen's AngleAxis and Translation,
// and quaternion vector rotation), plus hand checks.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "asmkin/chain.hpp"
#include "asmkin/transforms.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// ⁰T₁ … ⁰T₅ composed from Eigen's geometry module.
std::vector<Eigen::Matrix4d> frames_by_eigen(const ChainLengths& L, const JointAngles& q, const RearPose& p) {
    using Eigen::AngleAxisd;
    using Eigen::Translation3d;
    using Eigen::Vector3d;
    const Eigen::Affine3d T01 = Translation3d(p.x1, p.y1, p.z1) * AngleAxisd(p.phi1, Vector3d::UnitZ()) *
                                AngleAxisd(p.theta1, Vector3d::UnitY()) * AngleAxisd(p.psi1, Vector3d::UnitX());
    const Eigen::Affine3d T02 = T01 * Translation3d(L.l1, 0, 0) * AngleAxisd(q.theta_r, Vector3d::UnitY());
    const Eigen::Affine3d T03 = T02 * Translation3d(L.l2, 0, 0) * AngleAxisd(q.phi, Vector3d::UnitZ());
    const Eigen::Affine3d T04 = T03 * Translation3d(L.l3, 0, 0) * AngleAxisd(q.psi, Vector3d::UnitX());
    const Eigen::Affine3d T05 = T04 * AngleAxisd(q.theta_f, Vector3d::UnitY()) * Translation3d(L.l4, 0, 0);
    return {T01.matrix(), T02.matrix(), T03.matrix(), T04.matrix(), T05.matrix()};
}

// ¹T₅ p by rotating vectors with quaternions, one joint at a time from the front.
Eigen::Vector3d point_in_rear_by_quaternions(const ChainLengths& L, const JointAngles& q, const Eigen::Vector3d& p) {
    using Eigen::Quaterniond;
    using Eigen::Vector3d;
    const Quaterniond qr(Eigen::AngleAxisd(q.theta_r, Vector3d::UnitY()));
    const Quaterniond qphi(Eigen::AngleAxisd(q.phi, Vector3d::UnitZ()));
    const Quaterniond qpsi(Eigen::AngleAxisd(q.psi, Vector3d::UnitX()));
    const Quaterniond qf(Eigen::AngleAxisd(q.theta_f, Vector3d::UnitY()));
    const Vector3d x = Vector3d::UnitX();
    const Vector3d p4 = qf * (p + L.l4 * x);
    const Vector3d p3 = L.l3 * x + qpsi * p4;
    const Vector3d p2 = L.l2 * x + qphi * p3;
    return L.l1 * x + qr * p2;
}

struct Sample {
    ChainLengths lengths;
    JointAngles q;
    RearPose pose;
    Eigen::Vector3d p5;
};

std::vector<Sample> random_samples(unsigned seed, int n) {
    Random rng(seed);
    std::vector<Sample> out;
    for (int i = 0; i < n; ++i) {
        Sample s;
        s.lengths = {rng.uniform(0.05, 1.5), rng.uniform(0.02, 0.5), rng.uniform(0.02, 0.5), rng.uniform(0.05, 1.5)};
        s.q = {rng.angle(), rng.angle(), rng.angle(), rng.angle()};
        s.pose = {rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-10, 10),
                  rng.uniform(-pi, pi), rng.uniform(-pi, pi), rng.uniform(-pi, pi)};
        s.p5 = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        out.push_back(s);
    }
    return out;
}

const ChainLengths demo{0.6, 0.1, 0.15, 0.6};

}  // namespace

TEST_CASE("frames: against Eigen AngleAxis/Translation composition", "[chain][eq6]") {
    for (const Sample& s : random_samples(7, 60)) {
        const auto T = frames(s.lengths, s.q, s.pose);
        const auto E = frames_by_eigen(s.lengths, s.q, s.pose);
        for (int k = 0; k < 5; ++k) {
            CAPTURE(k, s.q.theta_r, s.q.phi, s.q.psi, s.q.theta_f);
            CHECK(max_abs_diff(T[k], E[k]) < 1e-13);
        }
        CHECK(max_abs_diff(forward(s.lengths, s.q, s.pose), E[4]) < 1e-13);
        CHECK(max_abs_diff(forward(s.lengths, s.q, s.pose), T[4]) == 0.0);
    }
}

TEST_CASE("frames: eq. (6) is the product of the printed matrices of eqs. (1)-(5)", "[chain][eq6]") {
    for (const Sample& s : random_samples(8, 30)) {
        const RearPose& p = s.pose;
        const ChainLengths& L = s.lengths;
        Eigen::Matrix4d expected = paper_eq1(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1);
        const auto T = frames(L, s.q, p);
        CHECK(max_abs_diff(T[0], expected) < 1e-13);
        expected = expected * paper_eq2(L.l1, s.q.theta_r);
        CHECK(max_abs_diff(T[1], expected) < 1e-13);
        expected = expected * paper_eq3(L.l2, s.q.phi);
        CHECK(max_abs_diff(T[2], expected) < 1e-13);
        expected = expected * paper_eq4(L.l3, s.q.psi);
        CHECK(max_abs_diff(T[3], expected) < 1e-13);
        expected = expected * paper_eq5(L.l4, s.q.theta_f);
        CHECK(max_abs_diff(T[4], expected) < 1e-13);
    }
}

TEST_CASE("frames: default pose is the world origin", "[chain]") {
    const JointAngles q{0.1, -0.2, 0.3, -0.4};
    const auto T = frames(demo, q);
    CHECK(max_abs_diff(T[0], Eigen::Matrix4d::Identity()) == 0.0);
    CHECK(max_abs_diff(forward(demo, q), frames_by_eigen(demo, q, {})[4]) < 1e-14);
}

TEST_CASE("point_in_rear, front_center: closed form against the 4x4 product and quaternions", "[chain]") {
    for (const Sample& s : random_samples(9, 80)) {
        const ChainLengths& L = s.lengths;
        const Eigen::Matrix4d T15 = paper_eq2(L.l1, s.q.theta_r) * paper_eq3(L.l2, s.q.phi) * paper_eq4(L.l3, s.q.psi) *
                                    paper_eq5(L.l4, s.q.theta_f);
        const Eigen::Vector3d expected = T15.block<3, 3>(0, 0) * s.p5 + T15.block<3, 1>(0, 3);
        const Eigen::Vector3d got = point_in_rear(L, s.q, s.p5);
        CHECK(max_abs_diff(got, expected) < 1e-13);
        CHECK(max_abs_diff(got, point_in_rear_by_quaternions(L, s.q, s.p5)) < 1e-13);
        // O5 is the translation column of ¹T₅.
        CHECK(max_abs_diff(front_center(L, s.q), Eigen::Vector3d(T15.block<3, 1>(0, 3))) < 1e-13);
        CHECK(max_abs_diff(front_center(L, s.q), point_in_rear(L, s.q, Eigen::Vector3d::Zero())) == 0.0);
    }
}

TEST_CASE("point_in_world: T_0_1 times the rear point, and ⁰T₅ p", "[chain]") {
    for (const Sample& s : random_samples(10, 80)) {
        const RearPose& p = s.pose;
        const Eigen::Matrix4d T01 = paper_eq1(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1);
        const Eigen::Vector3d rear = point_in_rear_by_quaternions(s.lengths, s.q, s.p5);
        const Eigen::Vector3d expected = T01.block<3, 3>(0, 0) * rear + T01.block<3, 1>(0, 3);
        const Eigen::Vector3d got = point_in_world(s.lengths, s.q, s.p5, p);
        CHECK(max_abs_diff(got, expected) < 1e-12);
        const Eigen::Vector4d h = frames_by_eigen(s.lengths, s.q, p)[4] * s.p5.homogeneous();
        CHECK(max_abs_diff(got, Eigen::Vector3d(h.head<3>())) < 1e-12);
    }
    // Default pose: world = rear.
    const JointAngles q{0.1, 0.2, 0.3, 0.4};
    const Eigen::Vector3d p5(0.1, 0.2, 0.3);
    CHECK(max_abs_diff(point_in_world(demo, q, p5), point_in_rear(demo, q, p5)) < 1e-15);
}

TEST_CASE("chain: hand checks of O5", "[chain]") {
    const ChainLengths L{0.6, 0.1, 0.15, 0.55};
    const double total = L.l1 + L.l2 + L.l3 + L.l4;

    SECTION("all angles 0: O5 on the x axis at l1 + l2 + l3 + l4") {
        const Eigen::Vector3d o5 = front_center(L, {});
        CHECK(o5.x() == Approx(total).epsilon(1e-15));
        CHECK(o5.y() == 0.0);
        CHECK(o5.z() == 0.0);
        const Eigen::Matrix4d T = forward(L, {});
        CHECK(max_abs_diff(T.block<3, 3>(0, 0), Eigen::Matrix3d::Identity()) == 0.0);
        CHECK(T(0, 3) == Approx(total).epsilon(1e-15));
    }
    SECTION("theta_r > 0 lowers O5 (Rot(y) turns x downward)") {
        const double t = 0.2;
        const Eigen::Vector3d o5 = front_center(L, {t, 0, 0, 0});
        CHECK(o5.z() < 0.0);
        const double arm = L.l2 + L.l3 + L.l4;  // everything after the rear pitch axis
        CHECK(o5.x() == Approx(L.l1 + arm * std::cos(t)).epsilon(1e-14));
        CHECK(o5.z() == Approx(-arm * std::sin(t)).epsilon(1e-14));
        CHECK(std::abs(o5.y()) < 1e-16);
        CHECK(front_center(L, {-t, 0, 0, 0}).z() > 0.0);
    }
    SECTION("phi > 0 turns O5 to the left (y > 0)") {
        const double f = 0.3;
        const Eigen::Vector3d o5 = front_center(L, {0, f, 0, 0});
        CHECK(o5.y() > 0.0);
        const double arm = L.l3 + L.l4;  // after the steer axis
        CHECK(o5.x() == Approx(L.l1 + L.l2 + arm * std::cos(f)).epsilon(1e-14));
        CHECK(o5.y() == Approx(arm * std::sin(f)).epsilon(1e-14));
        CHECK(std::abs(o5.z()) < 1e-16);
        CHECK(front_center(L, {0, -f, 0, 0}).y() < 0.0);
    }
    SECTION("theta_f > 0 lowers O5 about the front pitch axis") {
        const double t = 0.4;
        const Eigen::Vector3d o5 = front_center(L, {0, 0, 0, t});
        CHECK(o5.x() == Approx(L.l1 + L.l2 + L.l3 + L.l4 * std::cos(t)).epsilon(1e-14));
        CHECK(o5.z() == Approx(-L.l4 * std::sin(t)).epsilon(1e-14));
    }
    SECTION("roll alone leaves O5 on the axis but turns the front unit") {
        const Eigen::Vector3d o5 = front_center(L, {0, 0, 0.7, 0});
        CHECK(o5.x() == Approx(total).epsilon(1e-15));
        CHECK(std::abs(o5.y()) < 1e-16);
        CHECK(std::abs(o5.z()) < 1e-16);
        // A point on the front unit's y axis is rolled into +z.
        const Eigen::Vector3d p = point_in_rear(L, {0, 0, pi / 2, 0}, Eigen::Vector3d(0, 1, 0));
        CHECK(p.x() == Approx(total).epsilon(1e-15));
        CHECK(std::abs(p.y()) < 1e-15);
        CHECK(p.z() == Approx(1.0).epsilon(1e-15));
    }
    SECTION("steer by pi/2: O5 sideways") {
        const Eigen::Vector3d o5 = front_center(L, {0, pi / 2, 0, 0});
        CHECK(o5.x() == Approx(L.l1 + L.l2).epsilon(1e-14));
        CHECK(o5.y() == Approx(L.l3 + L.l4).epsilon(1e-14));
    }
}

TEST_CASE("chain: validation errors", "[chain][errors]") {
    const JointAngles q{};
    const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    check_bad_fields(
        demo,
        {{"ChainLengths.l1", &ChainLengths::l1},
         {"ChainLengths.l2", &ChainLengths::l2},
         {"ChainLengths.l3", &ChainLengths::l3},
         {"ChainLengths.l4", &ChainLengths::l4}},
        non_lengths, &ChainLengths::validate, [&](const ChainLengths& L) { return frames(L, q); },
        [&](const ChainLengths& L) { return forward(L, q); }, [&](const ChainLengths& L) { return front_center(L, q); },
        [&](const ChainLengths& L) { return point_in_rear(L, q, origin); },
        [&](const ChainLengths& L) { return point_in_world(L, q, origin); });
    check_bad_fields(
        q,
        {{"theta_r", &JointAngles::theta_r},
         {"phi", &JointAngles::phi},
         {"psi", &JointAngles::psi},
         {"theta_f", &JointAngles::theta_f}},
        {nan_}, &JointAngles::validate, [](const JointAngles& bad) { return frames(demo, bad); },
        [](const JointAngles& bad) { return front_center(demo, bad); },
        [&](const JointAngles& bad) { return point_in_rear(demo, bad, origin); });
    CHECK_NOTHROW(demo.validate());
    CHECK_NOTHROW(q.validate());
}

TEST_CASE("ChainLengths, JointAngles equality", "[chain]") {
    ChainLengths a = demo;
    CHECK(a == demo);
    a.l3 = 0.2;
    CHECK(a != demo);
    const JointAngles q{0.1, 0.2, 0.3, 0.4};
    JointAngles r = q;
    CHECK(q == r);
    r.psi = 0.0;
    CHECK(q != r);
    CHECK(JointAngles{} == JointAngles{0, 0, 0, 0});
}

// Found with the fuzz target's geometry (docs/reliability.md): l1 = l2 = 1e308 passed validate(), their sum
// overflowed to inf in ⁰T₃, and inf·0 in the next 4×4 product gave NaN entries. Lengths, positions and
// points are now bounded by 1e300 m, where a few sums of them stay finite.
TEST_CASE("chain: lengths, positions and points beyond 1e300 m are refused (was NaN)", "[chain][errors]") {
    const JointAngles q{0.1, 0.2, 0.05, -0.1};
    ChainLengths big = demo;
    big.l1 = big.l2 = 1e308;
    CHECK_THROWS_AS(forward(big, q), std::invalid_argument);
    ASMKIN_CHECK_THROWS_CONTAINING(T_1_2(1e301, 0.0), std::invalid_argument, "l1 = 1e+301: must be at most 1e300 m");
    ASMKIN_CHECK_THROWS_CONTAINING(forward(demo, q, RearPose{0, 0, -1e301, 0, 0, 0}), std::invalid_argument,
                                   "rear_pose.z1 = -1e+301: must lie within +-1e300 m");
    // The pose's angles are angles: any finite value.
    CHECK(forward(demo, q, RearPose{0, 0, 0, 1e301, 1e302, -1e303}).allFinite());
    // At the bound everything is finite. At q = 0 and the zero pose, O5 = (l1 + l2 + l3 + l4, 0, 0) by hand.
    const ChainLengths edge{1e300, 1e300, 1e300, 1e300};
    const Eigen::Matrix4d T = forward(edge, JointAngles{});
    CHECK(close_rel(T(0, 3), 4e300, 1e-15));
    CHECK(T.allFinite());
    const RearPose far{1e300, -1e300, 1e300, 0.3, -0.2, 0.1};
    CHECK(forward(edge, q, far).allFinite());
    CHECK(point_in_world(edge, q, Eigen::Vector3d(1e300, -1e300, 1e300), far).allFinite());
    for (const auto& F : frames(edge, q, far)) CHECK(F.allFinite());
}
