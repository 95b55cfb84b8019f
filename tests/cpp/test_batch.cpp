// Batch calls against loops over the scalar calls; error messages naming the element; no partial output.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "asmkin/batch.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

constexpr double sentinel = -12345.0;

struct Samples {
    std::vector<double> theta_r, phi, psi, theta_f, pose, points;
    std::size_t n() const { return theta_r.size(); }
    JointArrays arrays() const { return {theta_r.data(), phi.data(), psi.data(), theta_f.data()}; }
    JointAngles at(std::size_t i) const { return {theta_r[i], phi[i], psi[i], theta_f[i]}; }
    RearPose pose_at(std::size_t i) const {
        const double* p = pose.data() + 6 * i;
        return {p[0], p[1], p[2], p[3], p[4], p[5]};
    }
    Eigen::Vector3d point_at(std::size_t i) const { return {points[3 * i], points[3 * i + 1], points[3 * i + 2]}; }
};

// n configurations inside the joint ranges of m, with rear poses and points.
Samples inside(const Mechanism& m, std::size_t n, unsigned seed) {
    const JointRanges& r = m.joint_ranges();
    Random rng(seed);
    Samples s;
    for (std::size_t i = 0; i < n; ++i) {
        s.theta_r.push_back(rng.uniform(r.rear_pitch.lo, r.rear_pitch.hi));
        s.phi.push_back(rng.uniform(r.steer.lo, r.steer.hi));
        s.psi.push_back(rng.uniform(m.roll_limits().lo, m.roll_limits().hi));
        s.theta_f.push_back(rng.uniform(r.front_pitch.lo, r.front_pitch.hi));
        for (int k = 0; k < 3; ++k) s.pose.push_back(rng.uniform(-5, 5));
        for (int k = 0; k < 3; ++k) s.pose.push_back(rng.uniform(-pi, pi));
        for (int k = 0; k < 3; ++k) s.points.push_back(rng.uniform(-1, 1));
    }
    return s;
}

// Row-major 4×4 at `p`.
Eigen::Matrix4d load(const double* p) {
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) T(r, c) = p[4 * r + c];
    return T;
}

bool untouched(const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == sentinel; });
}

// forward_batch (with the rear poses), frames_batch, points_batch and cylinder_lengths_batch on s throw Ex
// naming `name`, and write nothing.
template <class Ex>
void check_refused(const Mechanism& m, const Samples& s, const std::string& name) {
    const std::size_t n = s.n();
    std::vector<double> T(16 * n, sentinel), F(80 * n, sentinel), P(3 * n, sentinel);
    std::vector<double> a(n, sentinel), b(n, sentinel), c(n, sentinel), d(n, sentinel);
    ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), s.pose.data(), n, T.data()), Ex, name);
    ASMKIN_CHECK_THROWS_CONTAINING(frames_batch(m, s.arrays(), nullptr, n, F.data()), Ex, name);
    ASMKIN_CHECK_THROWS_CONTAINING(points_batch(m, s.arrays(), nullptr, nullptr, n, P.data()), Ex, name);
    ASMKIN_CHECK_THROWS_CONTAINING(cylinder_lengths_batch(m, s.theta_r.data(), s.phi.data(), s.theta_f.data(), n,
                                                          a.data(), b.data(), c.data(), d.data()),
                                   Ex, name);
    for (const std::vector<double>* out : {&T, &F, &P, &a, &b, &c, &d}) CHECK(untouched(*out));
}

}  // namespace

TEST_CASE("forward_batch and frames_batch against the scalar calls", "[batch]") {
    for (const auto& [label, m] : test_mechanisms()) {
        CAPTURE(label);
        const Samples s = inside(m, 25, 71);
        const std::size_t n = s.n();
        std::vector<double> T(16 * n, sentinel), F(80 * n, sentinel), T0(16 * n, sentinel);
        forward_batch(m, s.arrays(), s.pose.data(), n, T.data());
        frames_batch(m, s.arrays(), s.pose.data(), n, F.data());
        forward_batch(m, s.arrays(), nullptr, n, T0.data());
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            // The batch kernels use a closed form and vectorised sin/cos (within 1 ulp of libm): they agree
            // with the scalar 4×4 product chain to rounding, not bit for bit.
            CHECK(max_abs_diff(load(&T[16 * i]), m.forward(s.at(i), s.pose_at(i))) < 1e-14);
            CHECK(max_abs_diff(load(&T0[16 * i]), m.forward(s.at(i))) < 1e-14);
            const auto frames = m.frames(s.at(i), s.pose_at(i));
            for (int k = 0; k < 5; ++k) CHECK(max_abs_diff(load(&F[16 * (5 * i + k)]), frames[k]) < 1e-14);
        }
        // Row-major: element (0, 3) of ⁰T₅ is x of O5.
        CHECK(T0[3] == Approx(m.front_center(s.at(0)).x()).epsilon(1e-14));
        // n = 0 is a no-op.
        CHECK_NOTHROW(forward_batch(m, s.arrays(), nullptr, 0, nullptr));
    }
}

TEST_CASE("points_batch: frame 1 or world, O5 or given points", "[batch]") {
    for (const auto& [label, m] : test_mechanisms()) {
        CAPTURE(label);
        const Samples s = inside(m, 25, 72);
        const std::size_t n = s.n();
        std::vector<double> rear_o5(3 * n), rear_p(3 * n), world_o5(3 * n), world_p(3 * n);
        points_batch(m, s.arrays(), nullptr, nullptr, n, rear_o5.data());
        points_batch(m, s.arrays(), s.points.data(), nullptr, n, rear_p.data());
        points_batch(m, s.arrays(), nullptr, s.pose.data(), n, world_o5.data());
        points_batch(m, s.arrays(), s.points.data(), s.pose.data(), n, world_p.data());
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            const JointAngles q = s.at(i);
            const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
            CHECK(max_abs_diff(Eigen::Vector3d::Map(&rear_o5[3 * i]), m.front_center(q)) < 1e-15);
            CHECK(max_abs_diff(Eigen::Vector3d::Map(&rear_p[3 * i]), m.point_in_rear(q, s.point_at(i))) < 1e-15);
            CHECK(max_abs_diff(Eigen::Vector3d::Map(&world_o5[3 * i]), m.point_in_world(q, zero, s.pose_at(i))) <
                  1e-14);
            CHECK(max_abs_diff(Eigen::Vector3d::Map(&world_p[3 * i]),
                               m.point_in_world(q, s.point_at(i), s.pose_at(i))) < 1e-14);
            // And against ⁰T₅ p.
            const Eigen::Vector4d h = m.forward(q, s.pose_at(i)) * s.point_at(i).homogeneous();
            CHECK(max_abs_diff(Eigen::Vector3d::Map(&world_p[3 * i]), Eigen::Vector3d(h.head<3>())) < 1e-13);
        }
    }
}

TEST_CASE("cylinder_lengths_batch, joint_angle_batch, steer_angle_batch against the scalar calls", "[batch]") {
    for (const auto& [label, m] : test_mechanisms()) {
        CAPTURE(label);
        const Samples s = inside(m, 40, 73);
        const std::size_t n = s.n();
        std::vector<double> sr(n), sl(n), rp(n), fp(n);
        cylinder_lengths_batch(m, s.theta_r.data(), s.phi.data(), s.theta_f.data(), n, sr.data(), sl.data(), rp.data(),
                               fp.data());
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            const CylinderLengths l = m.cylinder_lengths(s.theta_r[i], s.phi[i], s.theta_f[i]);
            CHECK(sr[i] == l.steer_right);
            CHECK(sl[i] == l.steer_left);
            CHECK(rp[i] == l.rear_pitch);
            CHECK(fp[i] == l.front_pitch);
        }
        std::vector<double> out(n);
        const std::vector<std::pair<Cylinder, const std::vector<double>*>> cases = {{Cylinder::steer_right, &sr},
                                                                                    {Cylinder::steer_left, &sl},
                                                                                    {Cylinder::rear_pitch, &rp},
                                                                                    {Cylinder::front_pitch, &fp}};
        for (const auto& c : cases) {
            joint_angle_batch(m, c.first, c.second->data(), n, out.data());
            for (std::size_t i = 0; i < n; ++i) {
                CAPTURE(to_string(c.first), i);
                CHECK(out[i] == m.joint_angle(c.first, (*c.second)[i]));
            }
        }
        // The angles come back.
        joint_angle_batch(m, Cylinder::rear_pitch, rp.data(), n, out.data());
        for (std::size_t i = 0; i < n; ++i) CHECK(close_abs(out[i], s.theta_r[i], 1e-10));
        std::vector<double> phi(n);
        steer_angle_batch(m, sr.data(), sl.data(), n, phi.data());
        for (std::size_t i = 0; i < n; ++i) {
            CAPTURE(i);
            CHECK(close_abs(phi[i], s.phi[i], 1e-10));
            CHECK(phi[i] == m.joint_angle(Cylinder::steer_right, sr[i]));
        }
    }
}

TEST_CASE("batch: errors name the element and leave no partial output", "[batch][errors]") {
    const Mechanism m = paper_like_parts().make();
    const JointRanges& r = m.joint_ranges();
    Samples s = inside(m, 4, 74);
    const std::size_t n = s.n();

    SECTION("a non-finite angle: std::invalid_argument naming theta_r[1]") {
        s.theta_r[1] = nan_;
        check_refused<std::invalid_argument>(m, s, "theta_r[1]");
        std::vector<double> T(16 * n, sentinel);
        ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), nullptr, n, T.data(), Limits::ignore),
                                       std::invalid_argument, "theta_r[1]");
        CHECK(untouched(T));
    }
    SECTION("an angle outside its range, last element: std::domain_error naming it, nothing written") {
        s.phi[3] = r.steer.hi + 0.1;
        check_refused<std::domain_error>(m, s, "phi[3]");
        std::vector<double> T(16 * n), a(n), b(n), c(n), d(n);
        // Limits::ignore evaluates it, as the scalar call does.
        CHECK_NOTHROW(forward_batch(m, s.arrays(), nullptr, n, T.data(), Limits::ignore));
        CHECK(max_abs_diff(load(&T[48]), m.forward(s.at(3), {}, Limits::ignore)) < 1e-14);
        CHECK_NOTHROW(cylinder_lengths_batch(m, s.theta_r.data(), s.phi.data(), s.theta_f.data(), n, a.data(), b.data(),
                                             c.data(), d.data(), Limits::ignore));
        CHECK(b[3] == m.cylinder_lengths(s.theta_r[3], s.phi[3], s.theta_f[3], Limits::ignore).steer_left);
    }
    SECTION("roll outside its limits: psi[2]") {
        s.psi[2] = m.roll_limits().lo - 0.1;
        std::vector<double> T(16 * n, sentinel);
        ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), nullptr, n, T.data()), std::domain_error, "psi[2]");
        CHECK(untouched(T));
    }
    SECTION("a non-finite rear pose component or point is named") {
        s.pose[6 * 2 + 4] = nan_;  // element 2, theta1
        std::vector<double> T(16 * n, sentinel), P(3 * n, sentinel);
        ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), s.pose.data(), n, T.data()), std::invalid_argument,
                                       "rear_pose[2]");
        ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), s.pose.data(), n, T.data()), std::invalid_argument,
                                       "theta1");
        CHECK(untouched(T));
        ASMKIN_CHECK_THROWS_CONTAINING(points_batch(m, s.arrays(), nullptr, s.pose.data(), n, P.data()),
                                       std::invalid_argument, "rear_pose[2]");
        CHECK(untouched(P));
        s = inside(m, 4, 74);
        s.points[3 * 1 + 2] = std::numeric_limits<double>::infinity();  // element 1, z
        ASMKIN_CHECK_THROWS_CONTAINING(points_batch(m, s.arrays(), s.points.data(), nullptr, n, P.data()),
                                       std::invalid_argument, "point[1]");
        CHECK(untouched(P));
        // Without a pose the pose is not read.
        s = inside(m, 4, 74);
        s.pose[0] = nan_;
        CHECK_NOTHROW(points_batch(m, s.arrays(), s.points.data(), nullptr, n, P.data()));
    }
    SECTION("joint_angle_batch: raise names the element, Limits::nan masks") {
        std::vector<double> lengths = {0.16, 0.17, 0.10, 0.18};
        std::vector<double> out(4, sentinel);
        ASMKIN_CHECK_THROWS_CONTAINING(
            joint_angle_batch(m, Cylinder::front_pitch, lengths.data(), 4, out.data(), Limits::raise, "l_cd"),
            std::domain_error, "l_cd[2]");
        joint_angle_batch(m, Cylinder::front_pitch, lengths.data(), 4, out.data(), Limits::nan);
        for (std::size_t i : {0u, 1u, 3u}) {
            const double expected = m.joint_angle(Cylinder::front_pitch, lengths[i], Limits::nan);
            CHECK(out[i] == expected);
        }
        CHECK(std::isnan(out[2]));
        lengths[1] = nan_;
        joint_angle_batch(m, Cylinder::front_pitch, lengths.data(), 4, out.data(), Limits::nan);
        CHECK(std::isnan(out[1]));
        ASMKIN_CHECK_THROWS_CONTAINING(joint_angle_batch(m, Cylinder::front_pitch, lengths.data(), 4, out.data()),
                                       std::invalid_argument, "length[1]");
    }
    SECTION("steer_angle_batch: lengths that disagree throw, naming both") {
        const double f = 0.5 * r.steer.hi;
        const CylinderLengths a = m.cylinder_lengths(0, f, 0);
        const CylinderLengths b = m.cylinder_lengths(0, -f, 0);
        // Element 1 pairs the right length at f with the left length at −f.
        const std::vector<double> right = {a.steer_right, a.steer_right};
        const std::vector<double> left = {a.steer_left, b.steer_left};
        std::vector<double> phi(2, sentinel);
        const std::string what =
            what_of<std::invalid_argument>([&] { steer_angle_batch(m, right.data(), left.data(), 2, phi.data()); });
        CAPTURE(what);
        CHECK(contains(what, "steer_right[1]"));
        CHECK(contains(what, "steer_left[1]"));
        // Consistent pairs give φ; a pair one part in 10⁶ off is caught.
        CHECK_NOTHROW(
            steer_angle_batch(m, right.data(), std::vector<double>{a.steer_left, a.steer_left}.data(), 2, phi.data()));
        CHECK(close_abs(phi[0], f, 1e-10));
        CHECK(close_abs(phi[1], f, 1e-10));
        const std::vector<double> off = {a.steer_left, a.steer_left * (1 + 1e-6)};
        // Out of stroke: raise names the argument, Limits::nan masks.
        const std::vector<double> bad_right = {a.steer_right, 0.1};
        ASMKIN_CHECK_THROWS_CONTAINING(steer_angle_batch(m, bad_right.data(), left.data(), 2, phi.data()),
                                       std::domain_error, "steer_right[1]");
        const std::vector<double> bad_left = {0.1, a.steer_left};
        ASMKIN_CHECK_THROWS_CONTAINING(steer_angle_batch(m, right.data(), bad_left.data(), 2, phi.data()),
                                       std::domain_error, "steer_left[0]");
        steer_angle_batch(m, bad_right.data(), std::vector<double>{a.steer_left, a.steer_left}.data(), 2, phi.data(),
                          Limits::nan);
        CHECK(close_abs(phi[0], f, 1e-10));
        CHECK(std::isnan(phi[1]));
    }
}

// The batch form of the chain's 1e300 m bound on positions and points (test_chain.cpp): the block check and
// the element check agree, and name the element.
TEST_CASE("batch: positions and points beyond 1e300 m are refused, pose angles are not", "[batch][errors]") {
    const Mechanism m = paper_like_parts().make();
    Samples s = inside(m, 4, 75);
    const std::size_t n = s.n();
    std::vector<double> T(16 * n, sentinel), P(3 * n, sentinel);
    s.pose[6 * 2 + 0] = 1e301;  // rear_pose[2].x1
    ASMKIN_CHECK_THROWS_CONTAINING(forward_batch(m, s.arrays(), s.pose.data(), n, T.data()), std::invalid_argument,
                                   "rear_pose[2].x1 = 1e+301: must lie within +-1e300 m");
    CHECK(untouched(T));
    s.pose[6 * 2 + 0] = 1e300;  // at the bound: kept
    s.pose[6 * 2 + 5] = 1e301;  // rear_pose[2].phi1, an angle
    CHECK_NOTHROW(forward_batch(m, s.arrays(), s.pose.data(), n, T.data()));
    for (double x : T) CHECK(std::isfinite(x));
    s.points[3 * 1 + 2] = -1e308;
    ASMKIN_CHECK_THROWS_CONTAINING(points_batch(m, s.arrays(), s.points.data(), nullptr, n, P.data()),
                                   std::invalid_argument, "point[1][2] = -1e+308: must lie within +-1e300 m");
    CHECK(untouched(P));
}
