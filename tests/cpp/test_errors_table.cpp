// docs/errors.md, the C++ table, run row by row. Every row's id names a case below; the case makes the
// call the row describes, and the row's outcome is checked against what happened:
//   raises <Type>: "<fragment>"  the call throws exactly <Type> (its dynamic type) and what() contains the
//                                fragment;
//   converted: <what happens>    the call returns, and the case CHECKs what it returned.
// Both directions fail: a row without a case, and a case without a row. A third test lists the public entry
// points of cpp/include/asmkin/*.hpp (not detail/) and requires each to appear in some row's entry-point column.
// Expected values are written from the headers' contracts and by hand (no call to the code under test
// computes an expected value).

#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "asmkin/asmkin.hpp"
#include "asmkin/workspace.hpp"
#include "test_support.hpp"

#ifndef ASMKIN_SOURCE_DIR
#error "tests/cpp/CMakeLists.txt defines ASMKIN_SOURCE_DIR, the source tree that holds docs/errors.md"
#endif

using namespace asmkin;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// An enum value cast from an int outside the enum, as a caller (or a binding) can produce.
template <class Enum>
Enum bad_enum(int value) {
    return static_cast<Enum>(value);
}

// The suite's paper-like design (test_support.hpp), and the same with bore and rod diameters.
Mechanism design() { return asmkin_test::paper_like_parts().make(); }
Mechanism with_diameters() {
    asmkin_test::Parts p = asmkin_test::paper_like_parts();
    p.cylinder.bore_diameter = 0.04;
    p.cylinder.rod_diameter = 0.02;
    return p.make();
}

Eigen::VectorXd vec(std::initializer_list<double> values) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
    Eigen::Index i = 0;
    for (double x : values) v[i++] = x;
    return v;
}

WorkspaceGrid grid(std::size_t n_steer, std::size_t n_rear, std::size_t n_front, std::size_t n_roll = 1) {
    WorkspaceGrid g;
    g.n_steer = n_steer;
    g.n_rear = n_rear;
    g.n_front = n_front;
    g.n_roll = n_roll;
    return g;
}

// Each paper function of geometry g refuses NaN and inf in its angle or Δ, naming the argument `arg`.
template <class Geometry, std::size_t N>
void check_non_finite_refused(const Geometry& g,
                              const std::pair<double (*)(const Geometry&, double), const char*> (&functions)[N]) {
    for (const auto& [function, arg] : functions) {
        const auto f = function;  // a lambda captures no structured binding before C++20
        const std::string name = arg;
        ASMKIN_CHECK_THROWS_CONTAINING(f(g, nan), std::invalid_argument, name + " = nan: must be finite");
        ASMKIN_CHECK_THROWS_CONTAINING(f(g, inf), std::invalid_argument, name + " = inf: must be finite");
    }
}

// n neutral configurations for the batch calls, and room for n 4×4 outputs.
struct Batch {
    explicit Batch(std::size_t n) : theta_r(n, 0.0), phi(n, 0.0), psi(n, 0.0), theta_f(n, 0.0), out(16 * n) {}
    JointArrays q() const { return {theta_r.data(), phi.data(), psi.data(), theta_f.data()}; }
    std::vector<double> theta_r, phi, psi, theta_f, out;
};

// ---- the cases, by row id ----------------------------------------------------------------------------

// One entry per row of docs/errors.md: a table, however long, not a function to split.
// NOLINTNEXTLINE(readability-function-size)
const std::map<std::string, std::function<void()>>& cases() {
    static const std::map<std::string, std::function<void()>> registry = {
        {"C-1", [] { rot(Axis::x, nan); }},
        {"C-2", [] { rot(Axis::y, inf); }},
        {"C-3", [] { rot(bad_enum<Axis>(3), 0.1); }},
        {"C-4",
         [] {
             const Eigen::Matrix4d T = rot(Axis::z, 1e300);
             CHECK(T.allFinite());
             const Eigen::Matrix3d R = T.block<3, 3>(0, 0);
             CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
         }},
        {"C-5", [] { trans(0.0, -inf, 0.0); }},
        {"C-6",
         [] {
             RearPose p;
             p.theta1 = nan;
             T_0_1(p);
         }},
        {"C-7",
         [] {
             RearPose p;
             p.x1 = inf;
             T_0_1(p);
         }},
        {"C-8",
         [] {
             ChainLengths{0.6, 0.1, 0.0, 0.6}.validate();
         }},
        {"C-9",
         [] {
             ChainLengths{-0.6, 0.1, 0.15, 0.6}.validate();
         }},
        {"C-10",
         [] {
             ChainLengths{0.6, 0.1, 0.15, inf}.validate();
         }},
        {"C-11",
         [] {
             JointAngles{0.0, 0.0, nan, 0.0}.validate();
         }},
        {"C-12", [] { T_1_2(nan, 0.1); }},
        {"C-13", [] { T_1_2(-0.5, 0.0); }},
        {"C-14", [] { T_3_4(0.0, 0.1); }},
        {"C-15", [] { T_2_3(0.1, nan); }},
        {"C-16", [] { T_3_4(0.15, -inf); }},
        {"C-17", [] { T_4_5(inf, 0.0); }},
        {"C-18",
         [] {
             frames(design().chain(), JointAngles{0.0, 0.0, 0.0, nan});
         }},
        {"C-19",
         [] {
             frames(ChainLengths{0.6, 0.0, 0.15, 0.6}, JointAngles{});
         }},
        {"C-20",
         [] {
             RearPose p;
             p.phi1 = inf;
             forward(design().chain(), JointAngles{}, p);
         }},
        {"C-21",
         [] {
             const ChainLengths L = design().chain();
             const Eigen::Matrix4d T = forward(L, JointAngles{0.0, 3.0, 0.0, 0.0});
             // O5 at φ = 3 with the other joints 0: eqs. (2)-(5) by hand.
             CHECK(std::abs(T(0, 3) - (L.l1 + L.l2 + (L.l3 + L.l4) * std::cos(3.0))) < 1e-15);
             CHECK(std::abs(T(1, 3) - (L.l3 + L.l4) * std::sin(3.0)) < 1e-15);
         }},
        {"C-22", [] { point_in_rear(design().chain(), JointAngles{}, Eigen::Vector3d(0.0, 0.0, nan)); }},
        {"C-23",
         [] {
             point_in_rear(ChainLengths{0.6, 0.1, 0.15, -0.6}, JointAngles{}, Eigen::Vector3d::Zero());
         }},
        {"C-24",
         [] {
             RearPose p;
             p.z1 = nan;
             point_in_world(design().chain(), JointAngles{}, Eigen::Vector3d::Zero(), p);
         }},
        {"C-25",
         [] {
             front_center(design().chain(), JointAngles{0.0, -inf, 0.0, 0.0});
         }},
        {"C-26", [] { CylinderLinkage(nan, 1.0, 1.0); }},
        {"C-27", [] { CylinderLinkage(1.0, 0.1, inf); }},
        {"C-28", [] { CylinderLinkage(1.0, 3.0, 4.0); }},
        {"C-29", [] { CylinderLinkage(2.0, 1.0, 0.0); }},
        {"C-30", [] { CylinderLinkage::from_pins(Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.0, inf)); }},
        {"C-31", [] { CylinderLinkage::from_pins(Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.2, 0.0)); }},
        {"C-32",
         [] {
             const CylinderLinkage L = design().linkage(Cylinder::rear_pitch);
             ASMKIN_CHECK_THROWS_CONTAINING(L.length_squared(nan), std::invalid_argument,
                                            "theta = nan: must be finite");
             L.length(nan);
         }},
        {"C-33", [] { design().linkage(Cylinder::front_pitch).moment_arm(inf); }},
        {"C-34",
         [] {
             // Both pins 1 m from the axis, a quarter turn apart: l² = 2 + 2 sin θ, zero at θ = −π/2.
             CylinderLinkage::from_pins(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0))
                 .moment_arm(-asmkin_test::pi / 2);
         }},
        {"C-35", [] { design().linkage(Cylinder::steer_right).angle(nan); }},
        {"C-36", [] { design().linkage(Cylinder::steer_right).angle(-0.1); }},
        {"C-37", [] { design().linkage(Cylinder::steer_right).angle(10.0); }},
        {"C-38",
         [] {
             CylinderSpec{0.0, 0.053}.validate();
         }},
        {"C-39",
         [] {
             CylinderSpec{0.15, nan}.validate();
         }},
        {"C-40",
         [] {
             CylinderSpec{0.15, 0.053, -0.04, 0.02}.validate();
         }},
        {"C-41",
         [] {
             CylinderSpec{0.15, 0.053, 0.04, std::nullopt}.validate();
         }},
        {"C-42",
         [] {
             CylinderSpec{0.15, 0.053, 0.04, 0.04}.validate();
         }},
        {"C-43", [] { CylinderSpec::paper().piston_area(); }},
        {"C-44",
         [] {
             CylinderSpec{0.15, 0.053, nan, 0.02}.annulus_area();
         }},
        {"C-45",
         [] {
             CylinderSpec{0.15, 0.053, 0.04, 0.05}.piston_area();
         }},
        {"C-46", [] { CHECK_FALSE(CylinderSpec::paper().contains(nan)); }},
        {"C-47",
         [] {
             SteerGeometry{0.2, 0.08, 0.0, 0.14}.validate();
         }},
        {"C-48",
         [] {
             SteerGeometry{nan, 0.08, 0.02, 0.14}.right_linkage();
         }},
        {"C-49",
         [] {
             SteerGeometry{0.2, 0.08, 0.02, -0.14}.left_linkage();
         }},
        {"C-50",
         [] {
             RearPitchGeometry{0.086, 0.101, 0.175, 0.115, inf}.validate();
         }},
        {"C-51",
         [] {
             RearPitchGeometry{0.086, 0.0, 0.175, 0.115, 0.081}.linkage();
         }},
        {"C-52",
         [] {
             RearPitchGeometry{0.1, 0.1, 0.1, 0.1, 0.2}.linkage();
         }},
        {"C-53",
         [] {
             FrontPitchGeometry{0.052, 0.031, nan}.validate();
         }},
        {"C-54",
         [] {
             FrontPitchGeometry{0.052, -0.031, 0.199}.linkage();
         }},
        {"C-55", [] { CHECK_FALSE(design().joint_ranges().steer.contains(nan)); }},
        {"C-56", [] { joint_range({}, CylinderSpec::paper()); }},
        {"C-57",
         [] {
             // l² = k0 + kc cos θ + ks sin θ with l(0)² = k0 + kc = 0.01.
             joint_range({{Cylinder::front_pitch, CylinderLinkage(0.02, -0.01, 0.005)}}, CylinderSpec::paper());
         }},
        {"C-58",
         [] {
             joint_range({{Cylinder::front_pitch, design().linkage(Cylinder::front_pitch)}},
                         CylinderSpec{0.15, -0.053});
         }},
        {"C-59", [] { to_string(bad_enum<Cylinder>(4)); }},
        {"C-60", [] { to_string(bad_enum<LimitKind>(3)); }},
        {"C-61",
         [] {
             RollLimits{0.1, 0.5}.validate();
         }},
        {"C-62",
         [] {
             RollLimits{-0.5, 4.0}.validate();
         }},
        {"C-63",
         [] {
             RollLimits{0.0, 0.0}.validate();
         }},
        {"C-64",
         [] {
             RollLimits{nan, 0.5}.validate();
         }},
        {"C-65",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.steer.ab = -0.204;
             p.make();
         }},
        {"C-66",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.chain.l2 = nan;
             p.make();
         }},
        {"C-67",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.cylinder.stroke = 0.0;
             p.make();
         }},
        {"C-68",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.cylinder.retracted_length = 0.3;
             p.make();
         }},
        {"C-69",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.steer = {1e200, 1e200, 1e200, 1e200};
             p.make();
         }},
        {"C-70",
         [] {
             asmkin_test::Parts p = asmkin_test::paper_like_parts();
             p.roll = {-0.5, -0.1};
             p.make();
         }},
        {"C-71", [] { design().linkage(bad_enum<Cylinder>(4)); }},
        {"C-72",
         [] {
             CHECK_FALSE(design().within_limits(JointAngles{nan, 0.0, 0.0, 0.0}));
         }},
        {"C-73",
         [] {
             design().check_limits(JointAngles{0.0, 0.9, 0.0, 0.0});
         }},
        {"C-74",
         [] {
             design().check_limits(JointAngles{0.0, 0.0, nan, 0.0});
         }},
        {"C-75",
         [] {
             design().check_limits(JointAngles{0.0, 0.0, 0.0, 1.0}, "[17]");
         }},
        {"C-76",
         [] {
             design().frames(JointAngles{1.0, 0.0, 0.0, 0.0});
         }},
        {"C-77",
         [] {
             design().frames(JointAngles{1.0, 0.0, 0.0, 0.0}, RearPose{}, bad_enum<LimitCheck>(2));
         }},
        {"C-78",
         [] {
             design().forward(JointAngles{0.0, inf, 0.0, 0.0}, RearPose{}, LimitCheck::ignore);
         }},
        {"C-79",
         [] {
             const Mechanism m = design();
             const ChainLengths& L = m.chain();
             const Eigen::Matrix4d T = m.forward(JointAngles{0.0, 3.0, 0.0, 0.0}, RearPose{}, LimitCheck::ignore);
             CHECK(std::abs(T(0, 3) - (L.l1 + L.l2 + (L.l3 + L.l4) * std::cos(3.0))) < 1e-15);
         }},
        {"C-80", [] { design().forward(JointAngles{}, RearPose{}, bad_enum<LimitCheck>(7)); }},
        {"C-81", [] { design().front_center(JointAngles{}, bad_enum<LimitCheck>(-1)); }},
        {"C-82",
         [] {
             design().front_center(JointAngles{0.0, 0.0, 0.7, 0.0});
         }},
        {"C-83", [] { design().point_in_rear(JointAngles{}, Eigen::Vector3d(nan, 0.0, 0.0)); }},
        {"C-84", [] { design().point_in_rear(JointAngles{}, Eigen::Vector3d::Zero(), bad_enum<LimitCheck>(2)); }},
        {"C-85",
         [] {
             RearPose p;
             p.psi1 = nan;
             design().point_in_world(JointAngles{}, Eigen::Vector3d::Zero(), p);
         }},
        {"C-86",
         [] { design().point_in_world(JointAngles{}, Eigen::Vector3d::Zero(), RearPose{}, bad_enum<LimitCheck>(2)); }},
        {"C-87", [] { design().cylinder_lengths(0.0, 0.0, -1.0); }},
        {"C-88", [] { design().cylinder_lengths(0.0, nan, 0.0, LimitCheck::ignore); }},
        {"C-89", [] { design().cylinder_lengths(0.0, 0.0, 0.0, bad_enum<LimitCheck>(3)); }},
        {"C-90", [] { design().joint_angle(Cylinder::front_pitch, nan); }},
        {"C-91", [] { CHECK(std::isnan(design().joint_angle(Cylinder::front_pitch, nan, OutOfRange::return_nan))); }},
        {"C-92", [] { design().joint_angle(Cylinder::rear_pitch, 0.1); }},
        {"C-93", [] { design().joint_angle(Cylinder::rear_pitch, -inf, OutOfRange::raise, "lengths[3]"); }},
        {"C-94",
         [] {
             // The steer range ends where the other steer cylinder is fully retracted (test_support.hpp), before BC
             // reaches full extension.
             design().joint_angle(Cylinder::steer_right, 0.203);
         }},
        {"C-95", [] { design().joint_angle(Cylinder::rear_pitch, 0.5, bad_enum<OutOfRange>(2)); }},
        {"C-96", [] { design().joint_angle(bad_enum<Cylinder>(9), 0.5, OutOfRange::return_nan, "length"); }},
        {"C-97",
         [] {
             Batch b(3);
             b.theta_r[1] = nan;
             forward_batch(design(), b.q(), nullptr, 3, b.out.data());
         }},
        {"C-98",
         [] {
             Batch b(1);
             b.phi[0] = 0.9;
             forward_batch(design(), b.q(), nullptr, 1, b.out.data());
         }},
        {"C-99",
         [] {
             Batch b(200);
             b.theta_f[150] = nan;
             forward_batch(design(), b.q(), nullptr, 200, b.out.data());
         }},
        {"C-100",
         [] {
             Batch b(2);
             std::vector<double> pose(12, 0.0);
             pose[4] = inf;
             forward_batch(design(), b.q(), pose.data(), 2, b.out.data());
         }},
        {"C-101",
         [] {
             Batch b(2);
             JointArrays q = b.q();
             q.theta_r = nullptr;
             forward_batch(design(), q, nullptr, 2, b.out.data());
         }},
        {"C-102",
         [] {
             Batch b(2);
             forward_batch(design(), b.q(), nullptr, 2, nullptr);
         }},
        {"C-103",
         [] {
             CHECK_NOTHROW(
                 forward_batch(design(), JointArrays{nullptr, nullptr, nullptr, nullptr}, nullptr, 0, nullptr));
         }},
        {"C-104",
         [] {
             Batch b(2);
             b.phi = {0.3, -0.2};
             JointArrays q = b.q();
             q.psi = nullptr;
             std::vector<double> out(32);
             forward_batch(design(), q, nullptr, 2, out.data());
             forward_batch(design(), b.q(), nullptr, 2, b.out.data());  // psi all 0
             CHECK(out == b.out);
         }},
        {"C-105",
         [] {
             Batch b(1);
             forward_batch(design(), b.q(), nullptr, 1, b.out.data(), bad_enum<LimitCheck>(5));
         }},
        {"C-106",
         [] {
             Batch b(2);
             b.psi[1] = 0.7;
             std::vector<double> frames(std::size_t{2} * 80);
             frames_batch(design(), b.q(), nullptr, 2, frames.data());
         }},
        {"C-107",
         [] {
             Batch b(2);
             frames_batch(design(), b.q(), nullptr, 2, nullptr);
         }},
        {"C-108",
         [] {
             Batch b(1);
             std::vector<double> frames(80);
             frames_batch(design(), b.q(), nullptr, 1, frames.data(), bad_enum<LimitCheck>(2));
         }},
        {"C-109",
         [] {
             Batch b(2);
             std::vector<double> p(6, 0.0), out(6);
             p[5] = nan;
             points_batch(design(), b.q(), p.data(), nullptr, 2, out.data());
         }},
        {"C-110",
         [] {
             Batch b(2);
             points_batch(design(), b.q(), nullptr, nullptr, 2, nullptr);
         }},
        {"C-111",
         [] {
             Batch b(2);
             JointArrays q = b.q();
             q.phi = nullptr;
             std::vector<double> out(6);
             points_batch(design(), q, nullptr, nullptr, 2, out.data());
         }},
        {"C-112",
         [] {
             Batch b(3);
             b.phi[2] = -0.9;
             std::vector<double> o1(3), o2(3), o3(3), o4(3);
             cylinder_lengths_batch(design(), b.theta_r.data(), b.phi.data(), b.theta_f.data(), 3, o1.data(), o2.data(),
                                    o3.data(), o4.data());
         }},
        {"C-113",
         [] {
             Batch b(3);
             std::vector<double> o1(3), o2(3), o3(3), o4(3);
             cylinder_lengths_batch(design(), b.theta_r.data(), b.phi.data(), nullptr, 3, o1.data(), o2.data(),
                                    o3.data(), o4.data());
         }},
        {"C-114",
         [] {
             Batch b(3);
             std::vector<double> o1(3), o2(3), o3(3);
             cylinder_lengths_batch(design(), b.theta_r.data(), b.phi.data(), b.theta_f.data(), 3, o1.data(), o2.data(),
                                    o3.data(), nullptr);
         }},
        {"C-115",
         [] {
             Batch b(1);
             std::vector<double> o1(1), o2(1), o3(1), o4(1);
             cylinder_lengths_batch(design(), b.theta_r.data(), b.phi.data(), b.theta_f.data(), 1, o1.data(), o2.data(),
                                    o3.data(), o4.data(), bad_enum<LimitCheck>(2));
         }},
        {"C-116",
         [] {
             const std::vector<double> l = {0.17, 0.3};
             std::vector<double> out(2);
             joint_angle_batch(design(), Cylinder::rear_pitch, l.data(), 2, out.data());
         }},
        {"C-117",
         [] {
             const Mechanism m = design();
             const double l0 = m.linkage(Cylinder::rear_pitch).neutral_length();
             const std::vector<double> l = {nan, 0.3, l0};
             std::vector<double> out(3);
             joint_angle_batch(m, Cylinder::rear_pitch, l.data(), 3, out.data(), OutOfRange::return_nan);
             CHECK(std::isnan(out[0]));
             CHECK(std::isnan(out[1]));
             CHECK(std::abs(out[2]) < 1e-12);  // the neutral length is at θr = 0
         }},
        {"C-118",
         [] {
             const std::vector<double> l = {0.3};
             std::vector<double> out(1);
             joint_angle_batch(design(), Cylinder::rear_pitch, l.data(), 1, out.data(), bad_enum<OutOfRange>(3));
         }},
        {"C-119",
         [] {
             const std::vector<double> l = {0.17};
             std::vector<double> out(1);
             joint_angle_batch(design(), bad_enum<Cylinder>(7), l.data(), 1, out.data());
         }},
        {"C-120",
         [] {
             std::vector<double> out(1);
             joint_angle_batch(design(), Cylinder::rear_pitch, nullptr, 1, out.data());
         }},
        {"C-121",
         [] {
             const std::vector<double> l = {0.3};
             std::vector<double> out(1);
             joint_angle_batch(design(), Cylinder::rear_pitch, l.data(), 1, out.data(), OutOfRange::raise, nullptr);
         }},
        {"C-122",
         [] {
             const Mechanism m = design();
             const std::vector<double> right = {m.linkage(Cylinder::steer_right).length(0.2)};
             const std::vector<double> left = {m.linkage(Cylinder::steer_left).length(0.1)};
             std::vector<double> phi(1);
             steer_angle_batch(m, right.data(), left.data(), 1, phi.data());
         }},
        {"C-123",
         [] {
             const Mechanism m = design();
             const std::vector<double> right = {m.linkage(Cylinder::steer_right).length(0.2)};
             const std::vector<double> left = {nan};
             std::vector<double> phi(1);
             steer_angle_batch(m, right.data(), left.data(), 1, phi.data());
         }},
        {"C-124",
         [] {
             const std::vector<double> l = {0.17};
             steer_angle_batch(design(), l.data(), l.data(), 1, nullptr);
         }},
        {"C-125", [] { to_string(bad_enum<Mode>(3)); }},
        {"C-126", [] { to_string(bad_enum<RangeEnd>(2)); }},
        {"C-127", [] { Articulation(design(), bad_enum<Mode>(5)); }},
        {"C-128",
         [] {
             Articulation a(design());
             a.set_mode(bad_enum<Mode>(-1));
         }},
        {"C-129", [] { Articulation(design(), Mode::active).command(Command{}); }},
        {"C-130",
         [] {
             Command c;
             c.phi = 0.1;
             Articulation(design()).command(c);
         }},
        {"C-131",
         [] {
             Command c;
             c.phi = nan;
             Articulation(design(), Mode::active).command(c);
         }},
        {"C-132",
         [] {
             Command c;
             c.theta_f = inf;
             Articulation(design(), Mode::active).command(c);
         }},
        {"C-133",
         [] {
             Command c;
             c.phi = 1.0;
             Articulation(design(), Mode::active).command(c);
         }},
        {"C-134",
         [] {
             Command c;
             c.rear_pitch = 0.3;
             Articulation(design(), Mode::active).command(c);
         }},
        {"C-135",
         [] {
             const Mechanism m = design();
             Command c;
             c.phi = 0.1;
             c.steer_right = m.linkage(Cylinder::steer_right).length(0.2);
             Articulation(m, Mode::active).command(c);
         }},
        {"C-136", [] { Articulation(design(), Mode::float_).impose(ImposedMotion{}); }},
        {"C-137",
         [] {
             ImposedMotion i;
             i.phi = 0.1;
             Articulation(design()).impose(i);
         }},
        {"C-138",
         [] {
             ImposedMotion i;
             i.psi = nan;
             Articulation(design()).impose(i);
         }},
        {"C-139",
         [] {
             const Mechanism m = design();
             Articulation a(m, Mode::float_);
             ImposedMotion i;
             i.theta_r = 2.0;
             const MotionResult r = a.impose(i);
             REQUIRE(r.stops.size() == 1);
             CHECK(r.stops[0].joint == Joint::theta_r);
             CHECK(r.stops[0].end == RangeEnd::hi);
             CHECK(r.stops[0].requested == 2.0);
             CHECK(r.joints.theta_r == m.joint_ranges().rear_pitch.hi);
         }},
        {"C-140",
         [] {
             Articulation a(design());
             ImposedMotion i;
             i.psi = -10.0;
             const MotionResult r = a.impose(i);
             REQUIRE(r.stops.size() == 1);
             CHECK(r.joints.psi == -0.5);
             CHECK_FALSE(r.stops[0].limit.has_value());
         }},
        {"C-141",
         [] {
             OrientationIKOptions o;
             o.policy = bad_enum<PitchPolicy>(9);
             o.validate();
         }},
        {"C-142",
         [] {
             OrientationIKOptions o;
             o.tolerance = 0.0;
             o.validate();
         }},
        {"C-143",
         [] {
             OrientationIKOptions o;
             o.tolerance = nan;
             o.validate();
         }},
        {"C-144",
         [] {
             OrientationIKOptions o;
             o.theta_r = inf;
             o.validate();
         }},
        {"C-145",
         [] {
             OrientationIKOptions o;
             o.on_unreachable = bad_enum<Unreachable>(2);
             o.validate();
         }},
        {"C-146",
         [] {
             PositionIKOptions o;
             o.tolerance = 0.5;
             o.validate();
         }},
        {"C-147",
         [] {
             PositionIKOptions o;
             o.on_unreachable = bad_enum<Unreachable>(-1);
             o.validate();
         }},
        {"C-148", [] { orientation_from_ypr(0.0, nan, 0.0); }},
        {"C-149",
         [] {
             Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
             R(1, 2) = nan;
             orientation_ik(design(), R);
         }},
        {"C-150", [] { orientation_ik(design(), 2.0 * Eigen::Matrix3d::Identity()); }},
        {"C-151", [] { orientation_ik(design(), Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal().toDenseMatrix()); }},
        {"C-152",
         [] {
             OrientationIKOptions o;
             o.policy = PitchPolicy::fixed_rear;
             o.theta_r = 1.0;
             orientation_ik(design(), Eigen::Matrix3d::Identity(), o);
         }},
        {"C-153",
         [] {
             OrientationIKOptions o;
             o.policy = bad_enum<PitchPolicy>(5);
             orientation_ik(design(), Eigen::Matrix3d::Identity(), o);
         }},
        {"C-154", [] { orientation_ik(design(), orientation_from_ypr(asmkin_test::pi / 2, 0.0, 0.0)); }},
        {"C-155",
         [] {
             const Mechanism m = design();
             OrientationIKOptions o;
             o.on_unreachable = Unreachable::nearest;
             const IKSolution s = orientation_ik(m, orientation_from_ypr(asmkin_test::pi / 2, 0.0, 0.0), o);
             CHECK_FALSE(s.reachable);
             CHECK(s.residual > 0.1);
             CHECK(m.within_limits(s.joints));
         }},
        {"C-156", [] { position_ik(design(), Eigen::Vector3d(nan, 0.0, 0.0)); }},
        {"C-157", [] { position_ik(design(), Eigen::Vector3d(1e6, 0.0, 0.0)); }},
        {"C-158",
         [] {
             const Mechanism m = design();
             PositionIKOptions o;
             o.on_unreachable = Unreachable::nearest;
             const IKSolution s = position_ik(m, Eigen::Vector3d(1e300, 0.0, 0.0), o);
             CHECK_FALSE(s.reachable);
             CHECK(m.within_limits(s.joints));
         }},
        {"C-159",
         [] {
             PositionIKOptions o;
             o.tolerance = -1.0;
             position_ik(design(), Eigen::Vector3d(1.0, 0.0, 0.0), o);
         }},
        {"C-160", [] { CHECK(to_string(bad_enum<PitchPolicy>(7)) == "PitchPolicy(7)"); }},
        {"C-161", [] { CHECK(to_string(bad_enum<Unreachable>(5)) == "Unreachable(5)"); }},
        {"C-162",
         [] {
             const SteerGeometry g = design().steer();
             using F = double (*)(const SteerGeometry&, double);
             const std::pair<F, const char*> functions[] = {
                 {paper::printed::eq11_bc_squared, "phi"},   {paper::printed::eq12_ad_squared, "phi"},
                 {paper::printed::eq14_lhs, "delta_bc"},     {paper::printed::eq14_rhs, "phi"},
                 {paper::printed::eq16_lhs, "delta_ad"},     {paper::printed::eq16_rhs, "phi"},
                 {paper::corrected::eq11_bc_squared, "phi"}, {paper::corrected::eq12_ad_squared, "phi"},
                 {paper::corrected::eq14_lhs, "delta_bc"},   {paper::corrected::eq14_rhs, "phi"},
                 {paper::corrected::eq16_lhs, "delta_ad"},   {paper::corrected::eq16_rhs, "phi"}};
             check_non_finite_refused(g, functions);
             paper::printed::eq11_bc_squared(g, nan);
         }},
        {"C-163",
         [] {
             const RearPitchGeometry g = design().rear_pitch();
             using F = double (*)(const RearPitchGeometry&, double);
             const std::pair<F, const char*> functions[] = {{paper::printed::eq23_lhs, "delta_ef"},
                                                            {paper::corrected::eq23_lhs, "delta_ef"},
                                                            {paper::printed::eq23_rhs, "theta_r"},
                                                            {paper::corrected::eq23_rhs, "theta_r"}};
             check_non_finite_refused(g, functions);
             paper::printed::eq23_lhs(g, nan);
         }},
        {"C-164",
         [] {
             const FrontPitchGeometry g = design().front_pitch();
             using F = double (*)(const FrontPitchGeometry&, double);
             const std::pair<F, const char*> functions[] = {{paper::printed::eq27_lhs, "delta_cd"},
                                                            {paper::corrected::eq27_lhs, "delta_cd"},
                                                            {paper::printed::eq27_rhs, "theta_f"},
                                                            {paper::corrected::eq27_rhs, "theta_f"}};
             check_non_finite_refused(g, functions);
             paper::printed::eq27_lhs(g, nan);
         }},
        {"C-165",
         [] {
             SteerGeometry g = design().steer();
             g.ab = 0.0;
             const std::function<void()> calls[] = {[&] { paper::printed::eq11_bc_squared(g, 0.0); },
                                                    [&] { paper::printed::eq12_ad_squared(g, 0.0); },
                                                    [&] { paper::printed::eq14_lhs(g, 0.0); },
                                                    [&] { paper::printed::eq14_rhs(g, 0.0); },
                                                    [&] { paper::printed::eq16_lhs(g, 0.0); },
                                                    [&] { paper::printed::eq16_rhs(g, 0.0); },
                                                    [&] { paper::corrected::eq11_bc_squared(g, 0.0); },
                                                    [&] { paper::corrected::eq12_ad_squared(g, 0.0); },
                                                    [&] { paper::corrected::eq14_lhs(g, 0.0); },
                                                    [&] { paper::corrected::eq14_rhs(g, 0.0); },
                                                    [&] { paper::corrected::eq16_lhs(g, 0.0); },
                                                    [&] { paper::corrected::eq16_rhs(g, 0.0); },
                                                    [&] { paper::printed::eq13_neutral_squared(g); },
                                                    [&] { paper::printed::eq15_beta1(g); },
                                                    [&] { paper::printed::eq17_beta2(g); },
                                                    [&] { paper::corrected::eq13_neutral_squared(g); },
                                                    [&] { paper::corrected::eq15_beta1(g); },
                                                    [&] { paper::corrected::eq17_beta2(g); }};
             for (const auto& call : calls)
                 ASMKIN_CHECK_THROWS_CONTAINING(call(), std::invalid_argument,
                                                "SteerGeometry.ab = 0: must be positive and finite");
             calls[0]();
         }},
        {"C-166",
         [] {
             RearPitchGeometry g = design().rear_pitch();
             g.cd = nan;
             const std::function<void()> calls[] = {
                 [&] { paper::printed::eq23_lhs(g, 0.0); }, [&] { paper::corrected::eq23_lhs(g, 0.0); },
                 [&] { paper::printed::eq23_rhs(g, 0.0); }, [&] { paper::corrected::eq23_rhs(g, 0.0); },
                 [&] { paper::printed::eq24_alpha1(g); },   [&] { paper::corrected::eq24_alpha1(g); }};
             for (const auto& call : calls)
                 ASMKIN_CHECK_THROWS_CONTAINING(call(), std::invalid_argument,
                                                "RearPitchGeometry.cd = nan: must be positive and finite");
             calls[0]();
         }},
        {"C-167",
         [] {
             FrontPitchGeometry g = design().front_pitch();
             g.ab = -0.052;
             const std::function<void()> calls[] = {
                 [&] { paper::printed::eq27_lhs(g, 0.0); }, [&] { paper::corrected::eq27_lhs(g, 0.0); },
                 [&] { paper::printed::eq27_rhs(g, 0.0); }, [&] { paper::corrected::eq27_rhs(g, 0.0); },
                 [&] { paper::corrected::eq27_alpha2(g); }};
             for (const auto& call : calls)
                 ASMKIN_CHECK_THROWS_CONTAINING(call(), std::invalid_argument,
                                                "FrontPitchGeometry.ab = -0.052: must be positive and finite");
             calls[0]();
         }},
        {"C-168", [] { to_string(bad_enum<PinDimension>(12)); }},
        {"C-169",
         [] {
             const Mechanism m = design();
             PinDimensions d = pin_dimensions(m);
             d[0] = 0.0;
             with_pin_dimensions(m, d);
         }},
        {"C-170",
         [] {
             const Mechanism m = design();
             PinDimensions d = pin_dimensions(m);
             d[static_cast<std::size_t>(PinDimension::rear_pitch_af)] = nan;
             with_pin_dimensions(m, d);
         }},
        {"C-171", [] { range_sensitivity(design())(3, 0, PinDimension::steer_ab); }},
        {"C-172", [] { range_sensitivity(design())(0, 2, PinDimension::steer_ab); }},
        {"C-173", [] { range_sensitivity(design())(0, 0, bad_enum<PinDimension>(12)); }},
        {"C-174", [] { to_string(bad_enum<Distribution>(2)); }},
        {"C-175", [] { to_string(bad_enum<SampleStatus>(9)); }},
        {"C-176",
         [] {
             DimensionTolerance{0.001, bad_enum<Distribution>(2)}.standard_deviation();
         }},
        {"C-177",
         [] {
             DimensionTolerance{nan, Distribution::uniform}.standard_deviation();
         }},
        {"C-178",
         [] {
             PinTolerances t{};
             t[0].tolerance = -0.001;
             perturbed_pin_dimensions(pin_dimensions(design()), t, 1, 0);
         }},
        {"C-179",
         [] {
             PinTolerances t{};
             t[static_cast<std::size_t>(PinDimension::front_pitch_bc)].tolerance = 0.031;
             perturbed_pin_dimensions(pin_dimensions(design()), t, 1, 0);
         }},
        {"C-180",
         [] {
             PinTolerances t{};
             t[static_cast<std::size_t>(PinDimension::front_pitch_ad)].distribution = bad_enum<Distribution>(5);
             perturbed_pin_dimensions(pin_dimensions(design()), t, 1, 0);
         }},
        {"C-181",
         [] {
             PinDimensions d = pin_dimensions(design());
             d[0] = nan;
             perturbed_pin_dimensions(d, PinTolerances{}, 1, 0);
         }},
        {"C-182",
         [] {
             const PinDimensions nominal = pin_dimensions(design());
             PinTolerances t{};
             t[0].tolerance = 0.001;
             const PinDimensions d = perturbed_pin_dimensions(nominal, t, 7, std::numeric_limits<std::size_t>::max());
             CHECK(std::abs(d[0] - nominal[0]) <= 0.001);
             CHECK(d[1] == nominal[1]);
         }},
        {"C-183", [] { monte_carlo_ranges(design(), PinTolerances{}, 0, 1); }},
        {"C-184", [] { monte_carlo_ranges(design(), PinTolerances{}, 10000001, 1); }},
        {"C-185", [] { monte_carlo_ranges(design(), PinTolerances{}, 10, 1, 1025); }},
        {"C-186",
         [] {
             PinTolerances t{};
             t[static_cast<std::size_t>(PinDimension::rear_pitch_de)].tolerance = inf;
             monte_carlo_ranges(design(), t, 10, 1);
         }},
        {"C-187", [] { to_string(bad_enum<Joint>(4)); }},
        {"C-188", [] { joint_of(bad_enum<Cylinder>(4)); }},
        {"C-189", [] { cylinders_of(bad_enum<Joint>(4)); }},
        {"C-190", [] { cylinder_count(bad_enum<Cylinder>(-1)); }},
        {"C-191", [] { joint_limits(design(), bad_enum<Joint>(4)); }},
        {"C-192", [] { check_joint_angle(design(), Joint::phi, 1.0, "angle"); }},
        {"C-193", [] { check_joint_angle(design(), Joint::psi, nan, "psi"); }},
        {"C-194", [] { check_joint_angle(design(), bad_enum<Joint>(7), 0.0, "angle"); }},
        {"C-195",
         [] {
             displaced_volume(CylinderSpec{0.15, 0.053, 0.04, 0.02}, nan);
         }},
        {"C-196", [] { displaced_volume(CylinderSpec::paper(), 0.01); }},
        {"C-197",
         [] {
             const CylinderLengths from{0.17, 0.17, 0.17, 0.17};
             CylinderLengths to = from;
             to.front_pitch = inf;
             displaced_volumes(CylinderSpec{0.15, 0.053, 0.04, 0.02}, from, to);
         }},
        {"C-198", [] { cylinder_speed(design(), Cylinder::rear_pitch, 1.0, 0.1); }},
        {"C-199", [] { cylinder_speed(design(), Cylinder::rear_pitch, 0.0, nan); }},
        {"C-200", [] { cylinder_speed(design(), Cylinder::rear_pitch, 1.0, 0.1, bad_enum<LimitCheck>(2)); }},
        {"C-201", [] { cylinder_speed(design(), bad_enum<Cylinder>(4), 0.0, 0.1); }},
        {"C-202",
         [] {
             const Mechanism m = design();
             joint_rate(m, Cylinder::front_pitch, m.linkage(Cylinder::front_pitch).max_length_angle(), 0.01,
                        LimitCheck::ignore);
         }},
        {"C-203", [] { joint_rate(design(), Cylinder::front_pitch, 0.0, inf); }},
        {"C-204",
         [] {
             cylinder_force(CylinderSpec{0.15, 0.053, 0.04, 0.02}, nan, 0.0);
         }},
        {"C-205", [] { cylinder_force(CylinderSpec::paper(), 1e6, 0.0); }},
        {"C-206", [] { joint_torque(design(), Cylinder::rear_pitch, 0.0, -inf); }},
        {"C-207", [] { joint_torque(design(), Cylinder::rear_pitch, nan, 1000.0, LimitCheck::ignore); }},
        {"C-208", [] { steer_torque(design(), 0.0, 1000.0, nan); }},
        {"C-209", [] { steer_torque(design(), 0.9, 1000.0, 1000.0); }},
        {"C-210", [] { pressure_torque(with_diameters(), Joint::psi, 0.0, 1e6, 1); }},
        {"C-211", [] { pressure_torque(with_diameters(), Joint::phi, 0.0, 1e6, 0); }},
        {"C-212", [] { pressure_torque(with_diameters(), Joint::phi, 0.0, -1.0, 1); }},
        {"C-213", [] { pressure_torque(with_diameters(), Joint::phi, 0.0, nan, 1); }},
        {"C-214", [] { pressure_torque(with_diameters(), bad_enum<Joint>(9), 0.0, 1e6, 1); }},
        {"C-215", [] { pressure_torque(design(), Joint::theta_f, 0.0, 1e6, -1); }},
        {"C-216", [] { turning_radius(design(), nan); }},
        {"C-217", [] { turning_radius(design(), 1.0); }},
        {"C-218", [] { turning_radius(design(), 2.0, LimitCheck::ignore); }},
        {"C-219", [] { turning_radius(design(), 1.0, bad_enum<LimitCheck>(3)); }},
        {"C-220",
         [] {
             const TurningRadius r = turning_radius(design(), 0.0);
             CHECK(r.rear == inf);
             CHECK(r.front == inf);
         }},
        {"C-221", [] { articulated_path(design(), vec({0.0}), vec({0.0}), vec({1.0})); }},
        {"C-222", [] { articulated_path(design(), Eigen::VectorXd(), Eigen::VectorXd(), vec({1.0})); }},
        {"C-223",
         [] {
             articulated_path(design(), vec({0.0, 1.0, 1.0}), vec({0.0, 0.0, 0.0}), vec({1.0}));
         }},
        {"C-224",
         [] {
             articulated_path(design(), vec({0.0, nan}), vec({0.0, 0.0}), vec({1.0}));
         }},
        {"C-225",
         [] {
             articulated_path(design(), vec({0.0, 1.0, 2.0}), vec({0.0, 0.0}), vec({1.0}));
         }},
        {"C-226",
         [] {
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.9}), vec({1.0}));
         }},
        {"C-227",
         [] {
             articulated_path(design(), vec({0.0, 1.0, 2.0}), vec({0.0, 0.0, 0.0}), vec({1.0, 1.0}));
         }},
        {"C-228",
         [] {
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.0}), vec({nan}));
         }},
        {"C-229",
         [] {
             PlanarPose s;
             s.heading = inf;
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.0}), vec({1.0}), s);
         }},
        {"C-230",
         [] {
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.0}), vec({1.0}), PlanarPose{}, 0);
         }},
        {"C-231",
         [] {
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.0}), vec({1.0}), PlanarPose{}, -3);
         }},
        {"C-232",
         [] {
             const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(20001, 0.0, 1.0);
             articulated_path(design(), t, Eigen::VectorXd::Zero(20001), vec({1.0}), PlanarPose{}, 10000);
         }},
        {"C-233",
         [] {
             articulated_path(design(), vec({0.0, 10.0}), vec({0.0, 0.0}), vec({1e308}));
         }},
        {"C-234",
         [] {
             articulated_path(design(), vec({0.0, 1.0}), vec({0.0, 0.0}), vec({1.0}), PlanarPose{}, 10,
                              bad_enum<LimitCheck>(4));
         }},
        {"C-235", [] { nose_rise(design(), 1); }},
        {"C-236", [] { nose_rise(design(), -5); }},
        {"C-237", [] { nose_rise(design(), 2000000); }},
        {"C-238", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, nan, 0.0)); }},
        {"C-239", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, 0.0, 0.0), 1.0); }},
        {"C-240", [] { nose_rise(design(), 11, Eigen::Vector3d(0.6, 0.0, 0.0), 0.0, 0.0, nan); }},
        {"C-241", [] { grid(0, 3, 3).size(); }},
        {"C-242", [] { grid(3, 3, 16777217).size(); }},
        {"C-243", [] { grid(16777216, 16777216, 16777216, 16777216).size(); }},
        {"C-244",
         [] {
             WorkspaceGrid g = grid(3, 3, 3);
             g.by = bad_enum<Sampling>(2);
             workspace_axes(design(), g);
         }},
        {"C-245",
         [] {
             WorkspaceGrid g = grid(3, 3, 3);
             g.roll = std::array<double, 2>{0.2, 0.1};
             workspace_axes(design(), g);
         }},
        {"C-246",
         [] {
             WorkspaceGrid g = grid(3, 3, 3);
             g.roll = std::array<double, 2>{nan, 0.1};
             workspace_axes(design(), g);
         }},
        {"C-247",
         [] {
             WorkspaceGrid g = grid(3, 3, 3);
             g.roll = std::array<double, 2>{-1.0, 0.0};
             workspace_axes(design(), g);
         }},
        {"C-248",
         [] {
             CHECK(workspace_bytes(std::numeric_limits<std::size_t>::max(), true, true) ==
                   std::numeric_limits<std::size_t>::max());
         }},
        {"C-249", [] { check_workspace_memory(std::size_t{1000000000} * 1000000000); }},
        {"C-250", [] { workspace(design(), grid(3, 3, 3), nullptr, nullptr, nullptr); }},
        {"C-251",
         [] {
             std::vector<double> p(std::size_t{27} * 3);
             workspace(design(), grid(3, 3, 3), p.data(), nullptr, nullptr, 2000);
         }},
        {"C-252",
         [] {
             std::vector<double> p(std::size_t{27} * 3);
             workspace(design(), grid(3, 3, 3, 0), p.data(), nullptr, nullptr);
         }},
        {"C-253",
         [] {
             std::vector<double> p(std::size_t{27} * 3);
             workspace(design(), grid(3, 3, 3), p.data(), nullptr, nullptr, 1, [](double) { return false; });
         }},
        {"C-254",
         [] {
             std::vector<double> p(std::size_t{27} * 3);
             workspace(design(), grid(3, 3, 3), p.data(), nullptr, nullptr, 1,
                       [](double) -> bool { throw std::runtime_error("from the callback"); });
         }},
        {"C-255", [] { workspace_bounds(design(), grid(16777216, 16777216, 16777216)); }},
        {"C-256", [] { workspace_bounds(design(), grid(3, 3, 3), 1025); }},
        {"C-257", [] { workspace_voxels(design(), grid(3, 3, 3), 0.0); }},
        {"C-258", [] { workspace_voxels(design(), grid(3, 3, 3), nan); }},
        {"C-259", [] { workspace_voxels(design(), grid(3, 3, 3), 1e-9); }},
        {"C-260",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 1e300);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
         }},
        {"C-261",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 1e300);
             CHECK_FALSE(v.occupied(1, 0, 0));
             CHECK_FALSE(v.occupied(0, std::numeric_limits<std::size_t>::max(), 0));
         }},
        {"C-262", [] { CylinderLinkage(2.0, -1.0, 1e-16); }},
        {"C-263", [] { CylinderLinkage(1.7e308, 1e308, 1e308); }},
        {"C-264",
         [] {
             ChainLengths{0.6, 1e308, 0.15, 0.6}.validate();
         }},
        {"C-265", [] { point_in_rear(design().chain(), JointAngles{}, Eigen::Vector3d(1e301, 0.0, 0.0)); }},
        {"C-266",
         [] {
             T_0_1(RearPose{0.0, -1e301, 0.0, 0.0, 0.0, 0.0});
         }},
        {"C-267",
         [] {
             Batch b(2);
             const std::vector<double> pose{0, 0, 0, 0, 0, 0, 1e301, 0, 0, 0, 0, 0};
             forward_batch(design(), b.q(), pose.data(), 2, b.out.data());
         }},
        {"C-268",
         [] {
             Batch b(2);
             const std::vector<double> points{0.0, 1e308, 0.0, 0.0, 0.0, 0.0};
             points_batch(design(), b.q(), points.data(), nullptr, 2, b.out.data());
         }},
        {"C-269", [] { position_ik(design(), Eigen::Vector3d(0.0, 0.0, 1e301)); }},
        {"C-270",
         [] {
             PositionIKOptions o;
             o.on_unreachable = Unreachable::nearest;
             const IKSolution s = position_ik(design(), Eigen::Vector3d(1e200, 0.0, 0.0), o);
             // Along +x the neutral O5 = (l1 + l2 + l3 + l4, 0, 0) is the nearest point.
             CHECK(std::abs(s.joints.theta_r) <= 1e-6);
             CHECK(std::abs(s.joints.phi) <= 1e-6);
             CHECK(std::abs(s.joints.theta_f) <= 1e-6);
             CHECK(asmkin_test::close_rel(s.residual, 1e200, 1e-15));
             CHECK_FALSE(s.reachable);
         }},
        {"C-271",
         [] {
             const TurningRadius left = turning_radius(design(), 5e-324);
             CHECK(left.rear == inf);
             CHECK(left.front == inf);
             const TurningRadius right = turning_radius(design(), -5e-324);
             CHECK(right.rear == -inf);
             CHECK(right.front == -inf);
         }},
        {"C-272",
         [] {
             const Mechanism m = design();
             const std::function<double()> calls[] = {
                 [&] { return paper::printed::eq14_lhs(m.steer(), 1e200); },
                 [&] { return paper::corrected::eq14_lhs(m.steer(), 1e200); },
                 [&] { return paper::printed::eq16_lhs(m.steer(), 1e200); },
                 [&] { return paper::corrected::eq16_lhs(m.steer(), 1e200); },
                 [&] { return paper::printed::eq23_lhs(m.rear_pitch(), 1e200); },
                 [&] { return paper::corrected::eq23_lhs(m.rear_pitch(), 1e200); },
                 [&] { return paper::printed::eq27_lhs(m.front_pitch(), 1e200); },
                 [&] { return paper::corrected::eq27_lhs(m.front_pitch(), 1e200); }};
             for (const auto& call : calls) {
                 ASMKIN_CHECK_THROWS_CONTAINING(call(), std::domain_error, "not finite for these dimensions");
             }
             paper::corrected::eq16_lhs(m.steer(), 1e200);
         }},
        {"C-273",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(3, 3, 3), 7.2e280);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
             CHECK(v.occupied_volume() == inf);
         }},
        {"C-274",
         [] {
             const WorkspaceVoxels v = workspace_voxels(design(), grid(1, 1, 1), 1e-314);
             CHECK(v.shape == std::array<std::size_t, 3>{1, 1, 1});
             CHECK(v.occupied(0, 0, 0));
         }},
        {"C-275", [] { joint_rate(design(), Cylinder::front_pitch, 0.0, 1e308); }},
        {"C-276",
         [] {
             displaced_volumes(with_diameters().cylinder(), CylinderLengths{0.16, 0.16, 0.16, -1e308},
                               CylinderLengths{0.16, 0.16, 0.16, 1e308});
         }},
        {"C-277",
         [] {
             displaced_volume(CylinderSpec{0.150, 0.053, 2.0, 1.0}, 1e308);
         }},
        {"C-278", [] { set_num_threads(1025); }},
        {"C-279", [] { joint_label(static_cast<Joint>(4)); }},
    };
    return registry;
}

// ---- docs/errors.md ----------------------------------------------------------------------------------

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Row {
    std::string id, entry, input, outcome;
};

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The rows of the "## C++" section: lines "| C-<n> | entry | input | outcome |" up to the next "## ".
std::vector<Row> cpp_rows() {
    std::istringstream text(read_text(std::filesystem::path(ASMKIN_SOURCE_DIR) / "docs" / "errors.md"));
    std::vector<Row> rows;
    bool in_section = false;
    for (std::string line; std::getline(text, line);) {
        if (line.rfind("## ", 0) == 0) in_section = line.rfind("## C++", 0) == 0;
        if (!in_section || line.rfind("| C-", 0) != 0) continue;
        std::vector<std::string> cells;
        std::istringstream row(line.substr(1));
        for (std::string cell; std::getline(row, cell, '|');) cells.push_back(trim(cell));
        if (!cells.empty() && cells.back().empty()) cells.pop_back();
        if (cells.size() != 4) throw std::runtime_error("docs/errors.md: not 4 cells: " + line);
        rows.push_back({cells[0], cells[1], cells[2], cells[3]});
    }
    return rows;
}

const std::vector<Row>& rows() {
    static const std::vector<Row> r = cpp_rows();
    return r;
}

// The names an outcome column may give, by the exception's dynamic type.
std::string type_name(const std::exception& e) {
    static const std::map<std::type_index, std::string> names = {
        {typeid(std::invalid_argument), "std::invalid_argument"},
        {typeid(std::domain_error), "std::domain_error"},
        {typeid(std::out_of_range), "std::out_of_range"},
        {typeid(std::length_error), "std::length_error"},
        {typeid(std::overflow_error), "std::overflow_error"},
        {typeid(std::logic_error), "std::logic_error"},
        {typeid(std::runtime_error), "std::runtime_error"},
        {typeid(ModeError), "asmkin::ModeError"},
        {typeid(UnreachableError), "asmkin::UnreachableError"},
        {typeid(WorkspaceTooLarge), "asmkin::WorkspaceTooLarge"},
        {typeid(WorkspaceCancelled), "asmkin::WorkspaceCancelled"},
    };
    const auto it = names.find(typeid(e));
    return it == names.end() ? std::string("unlisted type ") + typeid(e).name() : it->second;
}

void check_row(const Row& row, const std::function<void()>& run) {
    static const std::regex raises(R"re(^raises ([A-Za-z_:]+): "(.+)"$)re");
    std::smatch m;
    if (std::regex_match(row.outcome, m, raises)) {
        const std::string type = m[1], fragment = m[2];
        try {
            run();
        } catch (const std::exception& e) {
            INFO("what(): " << e.what());
            CHECK(type_name(e) == type);
            CHECK(asmkin_test::contains(e.what(), fragment));
            return;
        }
        FAIL("no exception; the row expects " << type << " containing \"" << fragment << "\"");
    } else if (row.outcome.rfind("converted: ", 0) == 0) {
        run();  // the case CHECKs the conversion; any exception fails the row
    } else {
        FAIL("outcome column neither `raises <Type>: \"<fragment>\"` nor `converted: ...`: " << row.outcome);
    }
}

// ---- the public entry points of the headers ----------------------------------------------------------
//
// A line-based parse of cpp/include/asmkin/*.hpp (not detail/), enough for this code base's one-declaration-
// a-line style: `//` comments are dropped; a stack follows the braces, recording for each `{` whether it
// opens a namespace, a class or struct (public part only: `private:` up to `public:` is skipped), an enum
// or anything else (a function body, an initialiser). At namespace or class scope, a line that starts
// with an optional `static`/`explicit`/`inline`, an optional type and then `name(` declares the
// function, constructor or member `name`; `operator()` is taken, the comparison operators are not (they
// take no bad input). Names are qualified by the enclosing classes and by the namespaces inside asmkin:
// `Mechanism::joint_angle`, `paper::corrected::eq27_alpha2`. Overloads share a name, so one row for a
// name satisfies all its overloads (the table still lists each overload's own inputs).
std::set<std::string> public_entry_points() {
    static const std::regex namespace_open(R"(^\s*namespace\s+([\w:]+)\s*\{)");
    static const std::regex class_open(R"(^\s*(?:class|struct)\s+(\w+)\b[^;]*\{)");
    static const std::regex enum_open(R"(^\s*enum\b)");
    static const std::regex access(R"(^\s*(public|private|protected)\s*:)");
    static const std::regex declaration(
        R"(^\s*(?:(?:static|explicit|inline|constexpr|virtual)\s+)*(?:(?:const\s+)?[\w:<>,]+(?:<[^()]*>)?[\s*&]+)?(operator\(\)|\w+)\s*\()");
    static const std::set<std::string> keywords = {"if", "for", "while", "switch", "return", "sizeof", "throw"};
    struct Scope {
        enum Kind { ns, cls, other } kind;
        std::string name;
        bool is_public;
    };
    std::set<std::string> names;
    const std::filesystem::path dir = std::filesystem::path(ASMKIN_SOURCE_DIR) / "cpp" / "include" / "asmkin";
    for (const auto& file : std::filesystem::directory_iterator(dir)) {
        if (!file.is_regular_file() || file.path().extension() != ".hpp") continue;  // skips detail/
        std::istringstream text(read_text(file.path()));
        std::vector<Scope> stack;
        for (std::string line; std::getline(text, line);) {
            if (const auto c = line.find("//"); c != std::string::npos) line.erase(c);
            std::smatch m;
            const bool at_decl_scope = stack.empty() || stack.back().kind == Scope::ns ||
                                       (stack.back().kind == Scope::cls && stack.back().is_public);
            if (!stack.empty() && stack.back().kind == Scope::cls && std::regex_search(line, m, access)) {
                stack.back().is_public = m[1] == "public";
                continue;
            }
            std::optional<Scope> opens;
            if (std::regex_search(line, m, namespace_open)) {
                opens = Scope{Scope::ns, m[1], true};
            } else if (std::regex_search(line, m, class_open)) {
                opens = Scope{Scope::cls, m[1], line.find("struct") != std::string::npos};  // class: private first
            } else if (std::regex_search(line, enum_open)) {
                opens = Scope{Scope::other, "", false};
            } else if (at_decl_scope && std::regex_search(line, m, declaration) && !keywords.count(m[1])) {
                std::string qualified;
                for (const Scope& s : stack) {
                    if (s.kind == Scope::cls || (s.kind == Scope::ns && s.name != "asmkin")) {
                        std::string n = s.name;
                        if (n.rfind("asmkin::", 0) == 0) n.erase(0, 8);
                        qualified += n + "::";
                    }
                }
                names.insert(qualified + std::string(m[1]));
            }
            for (char ch : line) {
                if (ch == '{') {
                    stack.push_back(opens ? *opens : Scope{Scope::other, "", false});
                    opens.reset();
                } else if (ch == '}' && !stack.empty()) {
                    stack.pop_back();
                }
            }
        }
    }
    return names;
}

// The entry points named in the rows' entry-point column: every `name` or `Class::name(...)` in backticks.
std::set<std::string> covered_entry_points() {
    static const std::regex quoted("`([^`]+)`");
    static const std::regex name(R"(^((?:\w+::)*(?:operator\(\)|~?\w+)))");
    std::set<std::string> out;
    for (const Row& row : rows()) {
        for (std::sregex_iterator it(row.entry.begin(), row.entry.end(), quoted), end; it != end; ++it) {
            const std::string text = (*it)[1];
            std::smatch m;
            if (std::regex_search(text, m, name)) out.insert(m[1]);
        }
    }
    return out;
}

// Public names that take no input that could be bad: accessors of validated objects, the constructors of
// the exception types (built by the library), and calls on a Mechanism alone (valid by construction).
const std::set<std::string> no_input = {
    "CylinderLinkage::k0",
    "CylinderLinkage::kc",
    "CylinderLinkage::ks",
    "CylinderLinkage::branch",
    "CylinderLinkage::max_length_angle",
    "CylinderLinkage::min_length_angle",
    "CylinderLinkage::min_length",
    "CylinderLinkage::max_length",
    "CylinderLinkage::neutral_length",
    "CylinderLinkage::direction",
    "CylinderSpec::paper",
    "CylinderSpec::min_length",
    "CylinderSpec::max_length",
    "CylinderSpec::has_areas",
    "Mechanism::reference",
    "Mechanism::chain",
    "Mechanism::steer",
    "Mechanism::rear_pitch",
    "Mechanism::front_pitch",
    "Mechanism::cylinder",
    "Mechanism::roll_limits",
    "Mechanism::joint_ranges",
    "ModeError::ModeError",
    "ModeError::mode",
    "ModeError::joint",
    "Articulation::mechanism",
    "Articulation::mode",
    "Articulation::joints",
    "Articulation::cylinder_lengths",
    "UnreachableError::UnreachableError",
    "UnreachableError::nearest",
    "OilVolume::net",
    "OilVolumes::rear_pitch_total",
    "OilVolumes::total",
    "RangeSamples::valid_count",
    "WorkspaceBounds::extent",
    "WorkspaceVoxels::occupied_count",
    "WorkspaceVoxels::occupied_volume",
    "pin_dimensions",      // any Mechanism's pins
    "min_turning_radius",  // at the ends of a Mechanism's steer range
    // A stroke limit exactly at a dead centre is its only error (std::domain_error, tested in
    // test_tolerance.cpp); no bad argument can be passed.
    "range_sensitivity",
    // No argument; its one error, a malformed ASMKIN_NUM_THREADS, is read once a process: tested in
    // test_parallel.cpp in processes of its own (ctest threads_env_bad).
    "num_threads",
};

}  // namespace

TEST_CASE("errors.md: every C++ row gets its outcome", "[errors]") {
    REQUIRE(rows().size() > 100);
    for (const Row& row : rows()) {
        DYNAMIC_SECTION(row.id << ": " << row.entry << ", " << row.input) {
            INFO("outcome column: " << row.outcome);
            const auto it = cases().find(row.id);
            if (it == cases().end()) FAIL("no case registered for " << row.id);
            check_row(row, it->second);
        }
    }
}

TEST_CASE("errors.md: every case has a row, and the ids are unique", "[errors]") {
    std::set<std::string> ids;
    for (const Row& row : rows()) {
        INFO(row.id);
        CHECK(ids.insert(row.id).second);
    }
    for (const auto& [id, run] : cases()) {
        INFO("case " << id << " has no row in docs/errors.md");
        CHECK(ids.count(id) == 1);
    }
}

TEST_CASE("errors.md: every public entry point of the headers has a row", "[errors]") {
    const std::set<std::string> names = public_entry_points();
    // The parse finds what it must (members, constructors, nested namespaces, operator()) and skips
    // private members, so that an empty or broken parse cannot pass.
    for (const char* known : {"Mechanism::joint_angle", "Articulation::Articulation", "paper::corrected::eq27_alpha2",
                              "RangeSensitivity::operator()", "forward_batch", "WorkspaceGrid::size", "to_string"}) {
        INFO(known);
        CHECK(names.count(known) == 1);
    }
    CHECK(names.count("Articulation::move_to") == 0);
    const std::set<std::string> covered = covered_entry_points();
    for (const std::string& name : names) {
        if (no_input.count(name)) continue;
        INFO(name << " is public in cpp/include/asmkin but named in no row of docs/errors.md (or add it to no_input)");
        CHECK(covered.count(name) == 1);
    }
    for (const std::string& name : no_input) {
        INFO(name << " is in no_input but not a public entry point");
        CHECK(names.count(name) == 1);
    }
}
