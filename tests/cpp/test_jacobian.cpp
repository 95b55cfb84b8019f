// The Jacobian against central differences of Mechanism::forward (a second formulation: the matrix
// products of eq. (6) rather than the axes and cross products), per angle and per cylinder length;
// threads, limits and error messages.

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/jacobian.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

constexpr double sentinel_value = -12345.0;

// Random configurations strictly inside the limits (a margin for the difference steps).
std::vector<JointAngles> samples(const Mechanism& m, std::size_t n) {
    std::mt19937_64 rng(12);
    auto inside = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo + 0.01, hi - 0.01)(rng);
    };
    const JointRanges& r = m.joint_ranges();
    std::vector<JointAngles> q(n);
    for (auto& qi : q) {
        qi = {inside(r.rear_pitch.lo, r.rear_pitch.hi), inside(r.steer.lo, r.steer.hi),
              inside(m.roll_limits().lo, m.roll_limits().hi), inside(r.front_pitch.lo, r.front_pitch.hi)};
    }
    return q;
}

double& angle(JointAngles& q, int k) { return k == 0 ? q.theta_r : k == 1 ? q.phi : k == 2 ? q.psi : q.theta_f; }

// [dp; ω] from two poses a step 2h apart: dp/dq and the axial vector of (dR/dq) Rᵀ.
Eigen::Matrix<double, 6, 1> twist(const Eigen::Matrix4d& plus, const Eigen::Matrix4d& minus, const Eigen::Matrix4d& at,
                                  double h) {
    const Eigen::Matrix3d W =
        (plus.block<3, 3>(0, 0) - minus.block<3, 3>(0, 0)) / (2 * h) * at.block<3, 3>(0, 0).transpose();
    Eigen::Matrix<double, 6, 1> t;
    t.head<3>() = (plus.block<3, 1>(0, 3) - minus.block<3, 1>(0, 3)) / (2 * h);
    t.tail<3>() << (W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2, (W(1, 0) - W(0, 1)) / 2;
    return t;
}

}  // namespace

TEST_CASE("jacobian: each column is the central difference of forward", "[jacobian]") {
    const Mechanism m = Mechanism::reference();
    const double h = 1e-6;
    double worst = 0.0;
    for (const JointAngles& q : samples(m, 200)) {
        const Jacobian J = jacobian(m, q);
        const Eigen::Matrix4d T = m.forward(q);
        for (int k = 0; k < 4; ++k) {
            JointAngles p = q, n = q;
            angle(p, k) += h, angle(n, k) -= h;
            worst = std::max(worst, max_abs_diff(J.col(k), twist(m.forward(p), m.forward(n), T, h)));
        }
    }
    CHECK(worst < 1e-8);
}

TEST_CASE("jacobian: hand values at neutral", "[jacobian]") {
    // At q = 0 every axis is a frame axis: θr about y at O2 = (l1, 0, 0), O5 = (l1+l2+l3+l4, 0, 0), so
    // d O5/dθr = ŷ × (l2+l3+l4, 0, 0) = (0, 0, −(l2+l3+l4)); φ about z at O3: (0, l3+l4, 0); ψ about x
    // through O5: 0; θf about y at O4: (0, 0, −l4).
    const Mechanism m = Mechanism::reference();
    const ChainLengths L = m.chain();
    Jacobian want = Jacobian::Zero();
    want(2, 0) = -(L.l2 + L.l3 + L.l4), want(4, 0) = 1;
    want(1, 1) = L.l3 + L.l4, want(5, 1) = 1;
    want(3, 2) = 1;
    want(2, 3) = -L.l4, want(4, 3) = 1;
    CHECK(max_abs_diff(jacobian(m, JointAngles{}), want) < 1e-15);
}

TEST_CASE("jacobian: wrt lengths is the central difference over each cylinder's length", "[jacobian]") {
    const Mechanism m = Mechanism::reference();
    const double h = 1e-7;  // [m]
    const struct {
        int column;
        Cylinder cylinder;
    } actuated[3] = {{0, Cylinder::rear_pitch}, {1, Cylinder::steer_right}, {3, Cylinder::front_pitch}};
    double worst = 0.0;
    for (const JointAngles& q : samples(m, 100)) {
        const Jacobian J = jacobian(m, q, JacobianWrt::lengths);
        const Eigen::Matrix4d T = m.forward(q);
        for (const auto& a : actuated) {
            JointAngles p = q, n = q;
            const double l = m.linkage(a.cylinder).length(angle(p, a.column));
            angle(p, a.column) = m.joint_angle(a.cylinder, l + h);
            angle(n, a.column) = m.joint_angle(a.cylinder, l - h);
            worst = std::max(worst, max_abs_diff(J.col(a.column), twist(m.forward(p), m.forward(n), T, h)));
        }
        CHECK(J.col(2) == jacobian(m, q).col(2));  // ψ stays per radian
    }
    CHECK(worst < 1e-5);
}

TEST_CASE("jacobian_batch: the same bits as one call, for any thread count", "[jacobian]") {
    const Mechanism m = Mechanism::reference();
    const std::size_t n = 70000;
    const std::vector<JointAngles> q = samples(m, n);
    std::vector<double> tr(n), ph(n), ps(n), tf(n);
    for (std::size_t i = 0; i < n; ++i) tr[i] = q[i].theta_r, ph[i] = q[i].phi, ps[i] = q[i].psi, tf[i] = q[i].theta_f;
    const JointArrays a{tr.data(), ph.data(), ps.data(), tf.data()};
    for (const JacobianWrt wrt : {JacobianWrt::angles, JacobianWrt::lengths}) {
        std::vector<double> one(24 * n), two(24 * n);
        detail::jacobian_batch(m, a, n, one.data(), wrt, Limits::raise, 1);
        detail::jacobian_batch(m, a, n, two.data(), wrt, Limits::raise, 2);
        CHECK(one == two);
        for (const std::size_t i : {std::size_t{0}, std::size_t{63}, std::size_t{64}, n - 1}) {
            const Jacobian J = jacobian(m, q[i], wrt);
            for (int r = 0; r < 6; ++r) {
                for (int c = 0; c < 4; ++c) CHECK(one[24 * i + static_cast<std::size_t>(4 * r + c)] == J(r, c));
            }
        }
    }
}

TEST_CASE("jacobian: limits and errors name the element", "[jacobian]") {
    const Mechanism m = Mechanism::reference();
    const double out_of_range = m.joint_ranges().steer.hi + 0.1;
    std::vector<double> tr{0.0, 0.0, 0.0}, ph{0.1, out_of_range, 0.0}, tf{0.0, 0.0, 0.0};
    const JointArrays a{tr.data(), ph.data(), nullptr, tf.data()};
    std::vector<double> J(72, sentinel_value);
    const std::string what = what_of<std::domain_error>([&] { jacobian_batch(m, a, 3, J.data()); });
    CHECK(contains(what, "phi[1] = "));
    CHECK(contains(what, "steer range"));
    CHECK(J[0] == sentinel_value);  // one block: nothing written
    jacobian_batch(m, a, 3, J.data(), JacobianWrt::angles, Limits::nan);
    CHECK(std::isnan(J[24]));
    CHECK(std::isnan(J[47]));
    CHECK(J[0] == jacobian(m, JointAngles{0.0, 0.1, 0.0, 0.0})(0, 0));
    jacobian_batch(m, a, 3, J.data(), JacobianWrt::angles, Limits::ignore);
    CHECK(std::isfinite(J[24]));
    CHECK_THROWS_AS(jacobian(m, JointAngles{nan_, 0, 0, 0}, JacobianWrt::angles, Limits::ignore),
                    std::invalid_argument);
    CHECK(contains(what_of<std::invalid_argument>([&] { jacobian(m, JointAngles{}, static_cast<JacobianWrt>(7)); }),
                   "wrt"));
    CHECK(contains(what_of<std::invalid_argument>(
                       [&] { jacobian(m, JointAngles{}, JacobianWrt::angles, static_cast<Limits>(7)); }),
                   "limits"));
    CHECK(contains(what_of<std::invalid_argument>([&] {
                       jacobian_batch(m, JointArrays{nullptr, ph.data(), nullptr, tf.data()}, 3, J.data());
                   }),
                   "theta_r: null pointer"));
    // A dead centre of the steer linkage, reachable with Limits::ignore only.
    const CylinderLinkage& bc = m.linkage(Cylinder::steer_right);
    const double dead = bc.branch().hi;
    CHECK(std::abs(bc.moment_arm(dead)) < 1e-9);
    const std::string dc = what_of<std::domain_error>([&] {
        jacobian(m, JointAngles{0.0, dead, 0.0, 0.0}, JacobianWrt::lengths, Limits::ignore);
    });
    CHECK(contains(dc, "phi = "));
    CHECK(contains(dc, "dead centre of steer_right"));
}
