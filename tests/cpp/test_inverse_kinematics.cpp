// Inverse kinematics: every solution is checked against the forward chain written from the paper's
// printed matrices (eqs. (2)–(5), test_support.hpp), never against the library's own forward model; the
// redundancy policies against hand results (pure pitch) and a brute-force search over the pin geometry;
// unreachable targets against the hand nearest solution and local optimality.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "asmkin/inverse_kinematics.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

// ¹T₅ by the printed matrices of eqs. (2)–(5).
Eigen::Matrix4d paper_T15(const ChainLengths& L, const JointAngles& q) {
    return paper_eq2(L.l1, q.theta_r) * paper_eq3(L.l2, q.phi) * paper_eq4(L.l3, q.psi) * paper_eq5(L.l4, q.theta_f);
}
Eigen::Matrix3d paper_R15(const ChainLengths& L, const JointAngles& q) { return paper_T15(L, q).topLeftCorner<3, 3>(); }
Eigen::Vector3d paper_O5(const ChainLengths& L, const JointAngles& q) { return paper_T15(L, q).block<3, 1>(0, 3); }

bool in_box(const Mechanism& m, const JointAngles& q) {
    const JointRanges& r = m.joint_ranges();
    return r.rear_pitch.contains(q.theta_r) && r.steer.contains(q.phi) && q.psi >= m.roll_limits().lo &&
           q.psi <= m.roll_limits().hi && r.front_pitch.contains(q.theta_f);
}

JointAngles random_joints(const Mechanism& m, Random& rng) {
    const JointRanges& r = m.joint_ranges();
    return {rng.uniform(r.rear_pitch.lo, r.rear_pitch.hi), rng.uniform(r.steer.lo, r.steer.hi),
            rng.uniform(m.roll_limits().lo, m.roll_limits().hi), rng.uniform(r.front_pitch.lo, r.front_pitch.hi)};
}

// The pitch cylinders' stroke margins from the pin coordinates (test_support.hpp), not the library.
double pin_pitch_margin(const Mechanism& m, double theta_r, double theta_f) {
    const double lr = std::sqrt(rear_sq(m.rear_pitch(), theta_r)), lf = std::sqrt(front_sq(m.front_pitch(), theta_f));
    const double lo = m.cylinder().min_length(), hi = m.cylinder().max_length();
    return std::min({lr - lo, hi - lr, lf - lo, hi - lf});
}

double rotation_distance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
    const double c = std::clamp(((A.transpose() * B).trace() - 1.0) / 2.0, -1.0, 1.0);
    return std::acos(c);
}

OrientationIKOptions with_policy(PitchPolicy p, double theta_r = 0.0) {
    OrientationIKOptions o;
    o.policy = p;
    o.theta_r = theta_r;
    return o;
}

}  // namespace

TEST_CASE("orientation_ik: reaches the orientation of any in-range configuration, every searched policy",
          "[ik][orientation]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        Random rng(2024);
        for (int i = 0; i < 200; ++i) {
            const JointAngles q = random_joints(m, rng);
            const Eigen::Matrix3d R = paper_R15(m.chain(), q);
            for (PitchPolicy p : {PitchPolicy::max_margin, PitchPolicy::equal_split}) {
                CAPTURE(i, to_string(p), q.theta_r, q.phi, q.psi, q.theta_f);
                const IKSolution s = orientation_ik(m, R, with_policy(p));
                CHECK(s.reachable);
                CHECK(in_box(m, s.joints));
                CHECK(max_abs_diff(paper_R15(m.chain(), s.joints), R) <= 1e-10);
                CHECK(s.residual <= 1e-9);
                CHECK(std::abs(s.residual - rotation_distance(paper_R15(m.chain(), s.joints), R)) <= 1e-7);
                // Lengths and margins from the pin coordinates.
                CHECK(close_abs(s.lengths.rear_pitch, std::sqrt(rear_sq(m.rear_pitch(), s.joints.theta_r)), 1e-12));
                CHECK(close_abs(s.lengths.front_pitch, std::sqrt(front_sq(m.front_pitch(), s.joints.theta_f)), 1e-12));
                CHECK(close_abs(s.lengths.steer_right, std::sqrt(steer_right_sq(m.steer(), s.joints.phi)), 1e-12));
                CHECK(close_abs(s.lengths.steer_left, std::sqrt(steer_left_sq(m.steer(), s.joints.phi)), 1e-12));
                const double lo = m.cylinder().min_length(), hi = m.cylinder().max_length();
                CHECK(close_abs(s.stroke_margin.front_pitch,
                                std::min(s.lengths.front_pitch - lo, hi - s.lengths.front_pitch), 1e-15));
                CHECK(s.stroke_margin.steer_left >= 0.0);
            }
        }
    }
}

TEST_CASE("orientation_ik: rear_only, front_only and fixed_rear hold their joint", "[ik][orientation]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        Random rng(7);
        for (int i = 0; i < 100; ++i) {
            JointAngles q = random_joints(m, rng);
            CAPTURE(i, q.theta_r, q.phi, q.psi, q.theta_f);
            // rear_only keeps θf = 0 and front_only θr = 0; each recovers the other pitch.
            for (const auto& [policy, recovered, zero] :
                 {std::tuple{PitchPolicy::rear_only, &JointAngles::theta_r, &JointAngles::theta_f},
                  std::tuple{PitchPolicy::front_only, &JointAngles::theta_f, &JointAngles::theta_r}}) {
                CAPTURE(to_string(policy));
                JointAngles q0 = q;
                q0.*zero = 0.0;
                const IKSolution s = orientation_ik(m, paper_R15(m.chain(), q0), with_policy(policy));
                CHECK(s.joints.*zero == 0.0);
                CHECK(close_abs(s.joints.*recovered, q0.*recovered, 1e-10));
                CHECK(max_abs_diff(paper_R15(m.chain(), s.joints), paper_R15(m.chain(), q0)) <= 1e-10);
            }
            {
                const IKSolution s =
                    orientation_ik(m, paper_R15(m.chain(), q), with_policy(PitchPolicy::fixed_rear, q.theta_r));
                CHECK(s.joints.theta_r == q.theta_r);
                CHECK(close_abs(s.joints.phi, q.phi, 1e-10));
                CHECK(close_abs(s.joints.psi, q.psi, 1e-10));
                CHECK(close_abs(s.joints.theta_f, q.theta_f, 1e-10));
            }
        }
    }
}

TEST_CASE("orientation_ik: a pure pitch α is split as each policy says", "[ik][orientation][policy]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const JointRanges& r = m.joint_ranges();
        for (double alpha : {-0.5, -0.2, 0.0, 0.1, 0.35, 0.6}) {
            CAPTURE(alpha);
            const Eigen::Matrix3d R = paper_rot_y(alpha).topLeftCorner<3, 3>();
            // Feasible splits: θr + θf = α with both in range.
            const double t_lo = std::max(r.rear_pitch.lo, alpha - r.front_pitch.hi);
            const double t_hi = std::min(r.rear_pitch.hi, alpha - r.front_pitch.lo);
            REQUIRE(t_lo < t_hi);
            // max_margin against a brute-force search of the pin-geometry margins.
            double best_t = t_lo, best_v = -1.0;
            for (int k = 0; k <= 200000; ++k) {
                const double t = t_lo + (t_hi - t_lo) * k / 200000;
                const double v = pin_pitch_margin(m, t, alpha - t);
                if (v > best_v) {
                    best_v = v;
                    best_t = t;
                }
            }
            const IKSolution s = orientation_ik(m, R);
            CHECK(std::abs(s.joints.phi) <= 1e-12);
            CHECK(std::abs(s.joints.psi) <= 1e-12);
            CHECK(close_abs(s.joints.theta_r + s.joints.theta_f, alpha, 1e-12));
            CHECK(pin_pitch_margin(m, s.joints.theta_r, s.joints.theta_f) >= best_v - 1e-10);
            CHECK(close_abs(s.joints.theta_r, best_t, 1e-4));
            // The grid's maximum lies below the true one by at most slope × spacing (< 1e-6 m).
            CHECK(pin_pitch_margin(m, s.joints.theta_r, s.joints.theta_f) <= best_v + 1e-6);
            CHECK(close_abs(std::min(s.stroke_margin.rear_pitch, s.stroke_margin.front_pitch),
                            pin_pitch_margin(m, s.joints.theta_r, s.joints.theta_f), 1e-12));
            // equal_split: α/2 each when both ranges hold it, else as close as they allow.
            const IKSolution e = orientation_ik(m, R, with_policy(PitchPolicy::equal_split));
            const double half = std::clamp(alpha / 2, t_lo, t_hi);
            CHECK(close_abs(e.joints.theta_r, half, 1e-9));
            CHECK(close_abs(e.joints.theta_f, alpha - half, 1e-9));
            // rear_only / front_only put all of α on one joint.
            if (r.rear_pitch.contains(alpha)) {
                const IKSolution ro = orientation_ik(m, R, with_policy(PitchPolicy::rear_only));
                CHECK(close_abs(ro.joints.theta_r, alpha, 1e-12));
                CHECK(ro.joints.theta_f == 0.0);
            }
            if (r.front_pitch.contains(alpha)) {
                const IKSolution fo = orientation_ik(m, R, with_policy(PitchPolicy::front_only));
                CHECK(close_abs(fo.joints.theta_f, alpha, 1e-12));
                CHECK(fo.joints.theta_r == 0.0);
            }
        }
    }
}

TEST_CASE("orientation_ik: an unreachable target raises with the nearest solution, or returns it",
          "[ik][orientation][unreachable]") {
    const Mechanism m = paper_like_parts().make();
    const JointRanges& r = m.joint_ranges();
    // Pitch beyond both joints' upper ends: the nearest is both at their upper ends.
    const double alpha = r.rear_pitch.hi + r.front_pitch.hi + 0.2;
    const Eigen::Matrix3d R = paper_rot_y(alpha).topLeftCorner<3, 3>();
    OrientationIKOptions nearest;
    nearest.on_unreachable = Unreachable::nearest;
    const IKSolution s = orientation_ik(m, R, nearest);
    CHECK_FALSE(s.reachable);
    CHECK(close_abs(s.residual, 0.2, 1e-9));
    CHECK(close_abs(s.joints.theta_r, r.rear_pitch.hi, 1e-9));
    CHECK(close_abs(s.joints.theta_f, r.front_pitch.hi, 1e-9));
    CHECK(std::abs(s.joints.phi) <= 1e-9);
    CHECK(std::abs(s.joints.psi) <= 1e-9);
    CHECK(close_abs(s.residual, rotation_distance(paper_R15(m.chain(), s.joints), R), 1e-7));
    const auto e = exception_of<UnreachableError>([&] { orientation_ik(m, R); });
    REQUIRE(e.has_value());
    const std::string what = e->what();
    CAPTURE(what);
    CHECK(contains(what, "R ("));
    CHECK(contains(what, "unreachable"));
    CHECK(contains(what, "0.2 rad away"));
    CHECK(contains(what, "policy max_margin"));
    CHECK(e->nearest().joints == s.joints);
    CHECK_FALSE(e->nearest().reachable);
    // UnreachableError is a std::domain_error.
    CHECK_THROWS_AS(orientation_ik(m, R), std::domain_error);
    // front_only keeps θr = 0 in the nearest solution too: θf at its upper end.
    OrientationIKOptions front = with_policy(PitchPolicy::front_only);
    front.on_unreachable = Unreachable::nearest;
    const IKSolution f = orientation_ik(m, R, front);
    CHECK(f.joints.theta_r == 0.0);
    CHECK(close_abs(f.joints.theta_f, r.front_pitch.hi, 1e-9));
    CHECK(close_abs(f.residual, alpha - r.front_pitch.hi, 1e-9));
    // A yaw 0.1 rad beyond the steer range: φ at the range end alone comes within 0.1 rad; pitch and roll
    // together come closer (a scipy search from 50 starts agrees, tests/python). The nearest is a local
    // minimum of the rotation distance over the box.
    const double yaw = r.steer.hi + 0.1;
    const Eigen::Matrix3d Y = paper_rot_z(yaw).topLeftCorner<3, 3>();
    const IKSolution y = orientation_ik(m, Y, nearest);
    CHECK_FALSE(y.reachable);
    CHECK(close_abs(y.joints.phi, r.steer.hi, 1e-8));
    CHECK(y.residual < 0.1);
    CHECK(close_abs(y.residual, rotation_distance(paper_R15(m.chain(), y.joints), Y), 1e-7));
    Random rng(3);
    for (int k = 0; k < 2000; ++k) {
        JointAngles p = y.joints;
        p.theta_r = std::clamp(p.theta_r + rng.uniform(-1e-3, 1e-3), r.rear_pitch.lo, r.rear_pitch.hi);
        p.phi = std::clamp(p.phi + rng.uniform(-1e-3, 1e-3), r.steer.lo, r.steer.hi);
        p.psi = std::clamp(p.psi + rng.uniform(-1e-3, 1e-3), m.roll_limits().lo, m.roll_limits().hi);
        p.theta_f = std::clamp(p.theta_f + rng.uniform(-1e-3, 1e-3), r.front_pitch.lo, r.front_pitch.hi);
        // Compare squared Frobenius distances (monotone in the angle, and precise near the minimum).
        CHECK((paper_R15(m.chain(), p) - Y).squaredNorm() >=
              (paper_R15(m.chain(), y.joints) - Y).squaredNorm() - 1e-14);
    }
}

TEST_CASE("orientation_ik: input validation names the argument", "[ik][orientation][errors]") {
    const Mechanism m = paper_like_parts().make();
    ASMKIN_CHECK_THROWS_CONTAINING(orientation_ik(m, 1.1 * Eigen::Matrix3d::Identity(), {}, "Q"), std::invalid_argument,
                                   "Q: not a rotation matrix");
    // A rotation off by 1e-8 is accepted (and projected onto SO(3)).
    Eigen::Matrix3d near = Eigen::Matrix3d::Identity();
    near(0, 1) = 1e-8;
    CHECK(orientation_ik(m, near).reachable);
    OrientationIKOptions o;
    o.tolerance = 0.0;
    ASMKIN_CHECK_THROWS_CONTAINING(orientation_ik(m, Eigen::Matrix3d::Identity(), o), std::invalid_argument,
                                   "OrientationIKOptions.tolerance = 0");
    o = with_policy(PitchPolicy::fixed_rear, nan_);
    ASMKIN_CHECK_THROWS_CONTAINING(orientation_ik(m, Eigen::Matrix3d::Identity(), o), std::invalid_argument,
                                   "OrientationIKOptions.theta_r = nan");
    CHECK(to_string(PitchPolicy::equal_split) == "equal_split");
    CHECK(to_string(Unreachable::nearest) == "nearest");
}

TEST_CASE("position_ik: reaches O5 of any in-range configuration, nearest the neutral position", "[ik][position]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        Random rng(99);
        for (int i = 0; i < 200; ++i) {
            const JointAngles q = random_joints(m, rng);
            CAPTURE(i, q.theta_r, q.phi, q.psi, q.theta_f);
            const Eigen::Vector3d p = paper_O5(m.chain(), q);
            const IKSolution s = position_ik(m, p);
            CHECK(s.reachable);
            CHECK(in_box(m, s.joints));
            CHECK((paper_O5(m.chain(), s.joints) - p).norm() <= 1e-9);
            CHECK(close_abs(s.residual, (paper_O5(m.chain(), s.joints) - p).norm(), 1e-12));
            // q itself reaches p, so the minimum-norm solution is no farther from neutral.
            const double n_s = s.joints.theta_r * s.joints.theta_r + s.joints.phi * s.joints.phi +
                               s.joints.psi * s.joints.psi + s.joints.theta_f * s.joints.theta_f;
            const double n_q = q.theta_r * q.theta_r + q.phi * q.phi + q.psi * q.psi + q.theta_f * q.theta_f;
            CHECK(n_s <= n_q + 1e-9);
        }
    }
}

TEST_CASE("orientation_ik and position_ik: targets made with joints at their range ends are reached",
          "[ik][orientation][position]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        const JointRanges& r = m.joint_ranges();
        const double lo[4] = {r.rear_pitch.lo, r.steer.lo, m.roll_limits().lo, r.front_pitch.lo};
        const double hi[4] = {r.rear_pitch.hi, r.steer.hi, m.roll_limits().hi, r.front_pitch.hi};
        Random rng(31);
        for (int i = 0; i < 300; ++i) {
            double v[4];
            for (int j = 0; j < 4; ++j) {
                const double c = rng.uniform(0, 1);
                v[j] = c < 0.3 ? lo[j] : c < 0.6 ? hi[j] : c < 0.7 ? 0.0 : rng.uniform(lo[j], hi[j]);
            }
            const JointAngles q{v[0], v[1], v[2], v[3]};
            CAPTURE(i, q.theta_r, q.phi, q.psi, q.theta_f);
            const IKSolution o = orientation_ik(m, paper_R15(m.chain(), q));
            CHECK(in_box(m, o.joints));
            CHECK(max_abs_diff(paper_R15(m.chain(), o.joints), paper_R15(m.chain(), q)) <= 1e-9);
            const IKSolution p = position_ik(m, paper_O5(m.chain(), q));
            CHECK(in_box(m, p.joints));
            CHECK((paper_O5(m.chain(), p.joints) - paper_O5(m.chain(), q)).norm() <= 1e-9);
        }
    }
}

TEST_CASE("position_ik: hand cases", "[ik][position]") {
    const Mechanism m = paper_like_parts().make();
    const ChainLengths& L = m.chain();
    // The neutral O5 (l1 + l2 + l3 + l4, 0, 0): only the neutral position reaches it.
    const IKSolution n = position_ik(m, Eigen::Vector3d(L.l1 + L.l2 + L.l3 + L.l4, 0, 0));
    CHECK(n.reachable);
    CHECK(std::abs(n.joints.theta_r) <= 1e-6);
    CHECK(std::abs(n.joints.phi) <= 1e-9);
    CHECK(std::abs(n.joints.theta_f) <= 1e-6);
    // In the plane y = 0 with φ = ψ = 0 the family is θr + θf pitching: a target below the neutral line.
    const JointAngles q{0.1, 0.0, 0.0, 0.2};
    const IKSolution s = position_ik(m, paper_O5(L, q));
    CHECK(s.reachable);
    CHECK(std::abs(s.joints.phi) <= 1e-9);
    CHECK(std::abs(s.joints.psi) <= 1e-9);
    CHECK((paper_O5(L, s.joints) - paper_O5(L, q)).norm() <= 1e-9);
}

TEST_CASE("position_ik: an unreachable target gives the least-squares point of the workspace",
          "[ik][position][unreachable]") {
    const Mechanism m = paper_like_parts().make();
    const ChainLengths& L = m.chain();
    const Eigen::Vector3d target(L.l1 + L.l2 + L.l3 + L.l4 + 0.5, 0.3, 0.4);
    PositionIKOptions o;
    o.on_unreachable = Unreachable::nearest;
    const IKSolution s = position_ik(m, target, o);
    CHECK_FALSE(s.reachable);
    CHECK(in_box(m, s.joints));
    const double d = (paper_O5(L, s.joints) - target).norm();
    CHECK(close_abs(s.residual, d, 1e-12));
    CHECK(d > 0.3);
    // Local optimality: no feasible perturbation comes closer.
    Random rng(5);
    const JointRanges& r = m.joint_ranges();
    for (int k = 0; k < 2000; ++k) {
        JointAngles p = s.joints;
        p.theta_r = std::clamp(p.theta_r + rng.uniform(-1e-3, 1e-3), r.rear_pitch.lo, r.rear_pitch.hi);
        p.phi = std::clamp(p.phi + rng.uniform(-1e-3, 1e-3), r.steer.lo, r.steer.hi);
        p.psi = std::clamp(p.psi + rng.uniform(-1e-3, 1e-3), m.roll_limits().lo, m.roll_limits().hi);
        p.theta_f = std::clamp(p.theta_f + rng.uniform(-1e-3, 1e-3), r.front_pitch.lo, r.front_pitch.hi);
        CHECK((paper_O5(L, p) - target).norm() >= d - 1e-12);
    }
    const auto e = exception_of<UnreachableError>([&] { position_ik(m, target); });
    REQUIRE(e.has_value());
    const std::string what = e->what();
    CAPTURE(what);
    CHECK(contains(what, "target = ("));
    CHECK(contains(what, "m away"));
    CHECK(e->nearest().joints == s.joints);
}

// Fuzz finding (docs/reliability.md): |O5 − target| squared overflowed past 1e154 m (residual = inf, and
// every candidate tied, so the search kept its first point); from about 1e12 m residuals already rounded
// to ties and the "nearest" solution was the neutral position whatever the direction.
TEST_CASE("position_ik: a target far beyond the reach gets the nearest point for its direction (fuzz)",
          "[ik][position][unreachable]") {
    const Mechanism m = paper_like_parts().make();
    const ChainLengths& L = m.chain();
    PositionIKOptions o;
    o.on_unreachable = Unreachable::nearest;
    // Along +x the nearest point is the neutral O5 = (l1 + l2 + l3 + l4, 0, 0), the only one with that x.
    for (const double d : {1e160, 1e300}) {  // 1e200: errors.md C-270
        CAPTURE(d);
        const IKSolution s = position_ik(m, Eigen::Vector3d(d, 0, 0), o);
        CHECK_FALSE(s.reachable);
        CHECK(std::abs(s.joints.theta_r) <= 1e-6);
        CHECK(std::abs(s.joints.phi) <= 1e-6);
        CHECK(std::abs(s.joints.theta_f) <= 1e-6);
        CHECK(close_rel(s.residual, d, 1e-15));
    }
    // The nearest point s(D) to D·u maximises 2D s·u − |s|², so s(D)·u cannot decrease with D (add the two
    // optimality inequalities of D1 < D2). Against a target 1e3 m away, which the search resolves:
    const Eigen::Vector3d u(0.6, 0.8, 0.0);
    const double near_projection = paper_O5(L, position_ik(m, 1e3 * u, o).joints).dot(u);
    for (const double d : {1e12, 1e20, 1e300}) {
        CAPTURE(d);
        const IKSolution s = position_ik(m, d * u, o);
        CHECK(in_box(m, s.joints));
        CHECK(paper_O5(L, s.joints).dot(u) >= near_projection - 1e-9);
        CHECK(close_rel(s.residual, d, 1e-9));
    }
    // Raised, the nearest solution is as finite.
    const auto e = exception_of<UnreachableError>(
        [&] { position_ik(m, Eigen::Vector3d(-4.1614952638158346e+160, 2.3e-306, 0.0)); });
    REQUIRE(e.has_value());
    CHECK(std::isfinite(e->nearest().residual));
}

TEST_CASE("orientation_ik_batch and position_ik_batch: the scalar call's bits, whatever the thread count",
          "[ik][batch][threads]") {
    for (const auto& [label, m] : test_mechanisms()) {
        INFO(label);
        Random rng(23);
        constexpr std::size_t n = 1600;  // 3 workers of 512 targets at most: threads = 3 splits it
        std::vector<double> R(9 * n), p(3 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const JointAngles q = random_joints(m, rng);
            Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i) = paper_R15(m.chain(), q);
            Eigen::Vector3d::Map(p.data() + 3 * i) = paper_O5(m.chain(), q);
        }
        const auto same = [](const IKSolution& a, const IKSolution& b) {
            return a.joints.theta_r == b.joints.theta_r && a.joints.phi == b.joints.phi &&
                   a.joints.psi == b.joints.psi && a.joints.theta_f == b.joints.theta_f && a.residual == b.residual &&
                   a.reachable == b.reachable && a.stroke_margin.rear_pitch == b.stroke_margin.rear_pitch;
        };
        std::vector<IKSolution> o1(n), q1(n);  // the scalar calls
        for (std::size_t i = 0; i < n; ++i) {
            o1[i] = orientation_ik(m, Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R.data() + 9 * i));
            q1[i] = position_ik(m, Eigen::Vector3d::Map(p.data() + 3 * i));
        }
        for (const unsigned threads : {1u, 2u, 3u, 0u}) {
            INFO("threads = " << threads);
            std::vector<IKSolution> o(n), q(n);
            orientation_ik_batch(m, R.data(), n, {}, o.data(), nullptr, threads);
            position_ik_batch(m, p.data(), n, {}, q.data(), threads);
            std::size_t differ = 0;
            for (std::size_t i = 0; i < n; ++i) differ += (same(o[i], o1[i]) ? 0u : 1u) + (same(q[i], q1[i]) ? 0u : 1u);
            CHECK(differ == 0);
        }
    }
}
