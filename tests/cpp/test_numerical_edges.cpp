// Numerical edges (docs/errors.md, "Numerical edges"): the inverse exactly at, and an ulp around, a
// stroke end; the inverse near a dead centre; angles at ±π; rear-unit poses far from the origin and
// yaws of many turns. Expected values come from pin geometry, dyadic linkages whose roots are exact,
// rotations written out by hand from the binary value of π, and an independent reduction of the yaw;
// the error bounds are derived in the comments.

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "asmkin/chain.hpp"
#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/transforms.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();  // 2^-52
// fl(π), and π − fl(π): sin(fl(π)) = sin(π − d) = d − d³/6 = d to 1e-48.
constexpr double pi_d = 3.141592653589793;
constexpr double pi_gap = 1.2246467991473532e-16;

// The local design of tests/python/oracles.py (LOCAL_*): its rear pitch range ends, at lo, at the
// max-length dead centre, F' opposite E: |E| + |BF| = 0.0985 + 0.1 = 0.1985 m < 0.203 m.
Parts dead_centre_parts() {
    return {{0.55, 0.11, 0.17, 0.62}, {0.100, 0.060, 0.080, 0.090}, {0.080, 0.060, 0.150, 0.040, 0.060},
            {0.160, 0.120, 0.060},    CylinderSpec{0.150, 0.053},   {-0.5, 0.4}};
}

std::vector<std::pair<std::string, Mechanism>> edge_mechanisms() {
    auto out = test_mechanisms();  // the paper-like test design and Mechanism::reference()
    out.emplace_back("dead-centre design", dead_centre_parts().make());
    return out;
}

const JointRange& range_of(const Mechanism& m, Cylinder c) {
    switch (c) {
        case Cylinder::rear_pitch: return m.joint_ranges().rear_pitch;
        case Cylinder::front_pitch: return m.joint_ranges().front_pitch;
        default: return m.joint_ranges().steer;
    }
}

// sin of a double a within a few ulp of ±π, by hand: sin(a) = sign(a)·(π − |a|), and
// π − |a| = pi_gap − (|a| − fl(π)), where |a| − fl(π) is exact (Sterbenz). cos(a) = −1 + O(1e-31) = −1.
double sin_near_pi(double a) { return (a > 0 ? 1.0 : -1.0) * (pi_gap - (std::abs(a) - pi_d)); }

// The 3×3 rotations of eq. (1)'s factors from a given cosine and sine.
Eigen::Matrix3d rz(double c, double s) { return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished(); }
Eigen::Matrix3d ry(double c, double s) { return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished(); }
Eigen::Matrix3d rx(double c, double s) { return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished(); }

// |RᵀR − I| and |det R − 1|: a product of k rotations of rounded entries is orthonormal to ~k ε.
double orthonormality_error(const Eigen::Matrix3d& R) {
    return std::max((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(),
                    std::abs(R.determinant() - 1.0));
}

// x reduced to [−π, π] by Cody–Waite with 2π = hi + lo (to 106 bits) and one FMA: x − n·hi is rounded
// once (|result| ≤ 4, so by ≤ 2^-51), n·lo is ~n·2.4e-16 with a negligible rounding; the result is within
// 5e-16 of x mod 2π for |x| ≤ 2^40. A second formulation of the reduction std::cos/std::sin do inside.
double reduce(double x) {
    constexpr double hi = 6.283185307179586, lo = 2.4492935982947064e-16;
    const double n = std::nearbyint(x / hi);
    return std::fma(-n, hi, x) - n * lo;
}

}  // namespace

// ---- the inverse at a stroke end ------------------------------------------------------------------------

TEST_CASE("Numerical edges: a length exactly at a stroke end gives the range end it sets",
          "[numerical_edges][mechanism]") {
    // Section 5: a range end is where the first cylinder reaches a stroke limit (or a dead centre).
    // joint_range() solves the stroke limit with CylinderLinkage::angle (the closed-form inverse of
    // eqs. (11), (12), (22), (25)); joint_angle() at that length runs the same expression on the same
    // double, so the range end comes back bit for bit. Each stroke end of each cylinder either sets a
    // range end or maps outside the joint range (on its far side, another cylinder or a dead centre ends
    // the range first).
    for (const auto& entry : edge_mechanisms()) {
        const std::string& name = entry.first;
        const Mechanism& m = entry.second;  // a named reference: lambdas cannot capture structured bindings in C++17
        CAPTURE(name);
        const CylinderSpec& s = m.cylinder();
        int stroke_ends = 0;
        for (Cylinder c : all_cylinders) {
            const JointRange& r = range_of(m, c);
            for (LimitKind kind : {LimitKind::min_length, LimitKind::max_length}) {
                const double stroke_end = kind == LimitKind::min_length ? s.min_length() : s.max_length();
                const double outward = kind == LimitKind::min_length ? -1.0 : 1.0;  // away from the stroke
                const bool sets_lo = r.lo_limit == RangeLimit{c, kind}, sets_hi = r.hi_limit == RangeLimit{c, kind};
                CAPTURE(to_string(c), to_string(kind), stroke_end, sets_lo, sets_hi);
                if (!sets_lo && !sets_hi) {
                    ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, stroke_end), std::domain_error,
                                                   "maps outside the joint range");
                    CHECK(std::isnan(m.joint_angle(c, stroke_end, Limits::nan)));
                    continue;
                }
                ++stroke_ends;
                const double end = sets_hi ? r.hi : r.lo;
                // Exactly at the stroke end: the range end, bit for bit.
                CHECK(m.joint_angle(c, stroke_end) == end);
                CHECK(m.joint_angle(c, stroke_end, Limits::nan) == end);
                // It is the stroke end by the pin geometry: |Δl| ≤ |dl/dθ|·Δθ + rounding ≤ 0.2·5e-15 m.
                CHECK(close_abs(pin_length(m, c, end), stroke_end, 1e-15));
                // One ulp, and the documented 1e-12 m (mechanism.hpp), past the stroke end: at the end.
                CHECK(m.joint_angle(c, std::nextafter(stroke_end, outward * inf_)) == end);
                CHECK(m.joint_angle(c, stroke_end + outward * 1e-12) == end);
                // One ulp inside: inside the range, by |Δl| / |dl/dθ| ≤ 5.6e-17 / 0.03 ≈ 2e-15 rad.
                const double inside = m.joint_angle(c, std::nextafter(stroke_end, -outward * inf_));
                CHECK(r.contains(inside));
                CHECK(close_abs(inside, end, 1e-14));
                // Beyond the tolerance: std::domain_error naming the stroke, or NaN.
                const double beyond = stroke_end + outward * 2e-12;
                ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, beyond), std::domain_error, to_string(c) + " = ");
                ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(c, beyond), std::domain_error, "outside the stroke");
                CHECK(std::isnan(m.joint_angle(c, beyond, Limits::nan)));
                // The forward length at the range end (cylinder_lengths) inverts to the range end: it is
                // within ~1e-17 m of the stroke end, so within both tolerances.
                const CylinderLengths at =
                    m.cylinder_lengths(c == Cylinder::rear_pitch ? end : 0.0, c <= Cylinder::steer_left ? end : 0.0,
                                       c == Cylinder::front_pitch ? end : 0.0);
                const double l_at = c == Cylinder::steer_right  ? at.steer_right
                                    : c == Cylinder::steer_left ? at.steer_left
                                    : c == Cylinder::rear_pitch ? at.rear_pitch
                                                                : at.front_pitch;
                CHECK(close_abs(l_at, stroke_end, 1e-15));
                const double back = m.joint_angle(c, l_at);
                CHECK(r.contains(back));
                CHECK(close_abs(back, end, 1e-14));
            }
        }
        // Every joint range end of these designs but the dead-centre design's rear lo is a stroke limit.
        CHECK(stroke_ends == (name == "dead-centre design" ? 5 : 6));
    }
}

// ---- the inverse near a dead centre ---------------------------------------------------------------------

TEST_CASE("Numerical edges: near a dead centre CylinderLinkage::angle stays on its branch within 1.75 eps/sqrt(x)",
          "[numerical_edges][cylinder_linkage]") {
    // l² = k0 + kc cos θ + ks sin θ (the form of eqs. (11)–(27)) with k0 = 15/256, kc = 1/32, ks = 3/128,
    // all exact in binary: R = √(kc² + ks²) = 5/128, the max-length dead centre δ = atan(3/4) ends the
    // branch (δ − π, δ) (ks > 0), l_dc = √(k0 + R) = 5/16 and l(0) = √(23/256), all exact.
    const double k0 = 15.0 / 256, kc = 1.0 / 32, ks = 3.0 / 128, R = 5.0 / 128, l_dc = 5.0 / 16;
    const CylinderLinkage L(k0, kc, ks);
    const double dc = std::atan(0.75);
    REQUIRE(L.max_length() == l_dc);
    CHECK(close_abs(L.max_length_angle(), dc, eps));
    CHECK(close_abs(L.branch().hi, dc, eps));
    // At the dead-centre length c = (l² − k0)/R = 1 exactly: the dead centre.
    CHECK(L.angle(l_dc) == L.max_length_angle());
    // An ulp above: c = 1 + 5ε, within the 8ε slack for rounding at a dead centre: still the dead centre.
    CHECK(L.angle(std::nextafter(l_dc, 1.0)) == L.max_length_angle());
    // 1e-15 m above (c − 1 = 72ε): a length this linkage never reaches.
    ASMKIN_CHECK_THROWS_CONTAINING(L.angle(l_dc + 1e-15), std::domain_error, "outside the lengths this linkage");

    // Lengths ε = 2^-k below l_dc (l = l_dc − ε exact). Exactly, 1 − c = (l_dc² − l²)/R = ε(2 l_dc − ε)/R =: x
    // and θ = δ − acos(1 − x) = δ − 2 asin(√(x/2)): no cancellation, x to one rounding.
    // The library forms c = (l·l − k0)/R: l·l rounds by ≤ ε/2·l², the subtraction is exact (Sterbenz:
    // k0 ≤ l² ≤ 2 k0), the division rounds by ≤ ε/2, so |Δc| ≤ ε/2 (l²/R + 1) ≤ 1.75 ε. acos amplifies Δc by
    // 1/sin(acos c) = 1/√(x(2 − x)) ≤ 1/√x' (x' between x and x + Δc); δ − acos and the reference add
    // ≤ 4ε. For x ≫ ε: |Δθ| ≤ 1.75 ε/√(x − 1.75 ε) + 4ε; for any x ≥ 0 (concave 2 asin √(x/2)):
    // |Δθ| ≤ 2 asin √(Δc/2) + 4ε ≈ √(3.5 ε) = 2.8e-8 rad.
    const double dc_c = 1.75 * eps;
    const double uniform_bound = 2 * std::asin(std::sqrt(dc_c / 2)) + 4 * eps;
    double previous = L.max_length_angle();
    for (int k = 54; k >= 20; --k) {  // ε = 2^-54 (one ulp of l_dc) … 2^-20 ≈ 9.5e-7 m
        const double e = std::ldexp(1.0, -k);
        const double l = l_dc - e;
        const double x = e * (2 * l_dc - e) / R;
        const double exact = dc - 2 * std::asin(std::sqrt(x / 2));
        const double theta = L.angle(l);
        CAPTURE(k, e, x, theta, exact);
        // On the branch, between the neutral position and the dead centre, leaving it as ε grows.
        CHECK(theta > 0.0);
        CHECK(theta <= previous);
        if (k <= 44) CHECK(theta < previous);  // from 2^-44 on the steps are far above the rounding
        previous = theta;
        const double bound = x > 4 * dc_c ? dc_c / std::sqrt(x - dc_c) + 4 * eps : uniform_bound;
        CHECK(std::abs(theta - exact) <= bound);
        // The conditioning: l_dc − l = ε moves θ by δ − θ = √(4 l_dc ε/R)·(1 + ε (l_dc/(6R) − 1/(4 l_dc)) + …):
        // dθ/dl → ∞ at a dead centre, so an error ε in the length is an error ~√ε in the angle
        // (1e-12 m ↔ 5.7e-6 rad here).
        const double first_order = std::sqrt(4 * l_dc * e / R);
        CHECK(close_abs(dc - theta, first_order, 2 * e * (l_dc / (6 * R) + 1 / (4 * l_dc)) * first_order + bound));
    }
    // The other dead centre: l_min = √(k0 − R) = √(5/256) is not exact, so only the uniform bound holds.
    CHECK(close_abs(L.angle(L.min_length()), dc - pi_d, 2 * std::asin(std::sqrt(4 * eps)) + 8 * eps));
}

TEST_CASE("Numerical edges: Mechanism::joint_angle near a dead-centre range end stays in the range",
          "[numerical_edges][mechanism]") {
    const Mechanism m = dead_centre_parts().make();
    const JointRange& r = m.joint_ranges().rear_pitch;
    REQUIRE(r.lo_limit == RangeLimit{Cylinder::rear_pitch, LimitKind::dead_centre});
    const RearPitchGeometry& g = m.rear_pitch();
    // Fig. 6 pins: E = (bc − de, cd) fixed, F' at radius bf = |BF| and angle θr + γ (test_support.hpp).
    // The dead centre is F' opposite E: θ_dc = atan2(−E_y, E_x) − γ, l_dc = |E| + bf. By the law of
    // cosines, l_dc² − l² = 4|E| bf sin²(u/2) with u = θ − θ_dc, so θ = θ_dc + 2 asin √((l_dc² − l²)/(4|E| bf)).
    const double ex = g.bc - g.de, ey = g.cd, E = std::hypot(ex, ey), bf = std::hypot(g.ab, g.af);
    const double theta_dc = std::atan2(-ey, ex) - std::atan(g.af / g.ab), l_dc = E + bf;
    CHECK(close_abs(r.lo, theta_dc, 4 * eps));
    CHECK(close_rel(m.linkage(Cylinder::rear_pitch).max_length(), l_dc, 2 * eps));
    // Error bound as in the dyadic test, with x = (l_dc² − l²)/R, R = 2|E| bf: here k0, R and l_dc are
    // rounded too, so |Δx| ≤ 8 ε (k0 + R)/R = 8 ε l_dc²/R.
    const double Rk = 2 * E * bf, dx = 8 * eps * l_dc * l_dc / Rk;
    double previous = r.lo;
    for (double e : {1e-12, 3e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6}) {
        const double l = l_dc - e;
        const double x = (l_dc - l) * (l_dc + l) / Rk;
        const double exact = theta_dc + 2 * std::asin(std::sqrt(x / 2));
        const double theta = m.joint_angle(Cylinder::rear_pitch, l);
        CAPTURE(e, x, theta, exact);
        CHECK(r.contains(theta));
        CHECK(theta < 0.0);
        CHECK(theta > previous);
        previous = theta;
        CHECK(std::abs(theta - exact) <= dx / std::sqrt(x - dx) + 4 * eps);
    }
    // At the dead-centre length and within the 1e-12 m tolerance beyond it: within √(2Δx) of the range end,
    // inside the range; beyond the tolerance (still inside the stroke): outside the joint range, whose
    // end is named a dead centre.
    const double l_max = m.linkage(Cylinder::rear_pitch).max_length();
    for (double l : {l_dc, l_max, std::nextafter(l_max, 1.0), l_max + 1e-12}) {
        CAPTURE(l);
        const double theta = m.joint_angle(Cylinder::rear_pitch, l);
        CHECK(r.contains(theta));
        CHECK(theta - r.lo <= 2 * std::asin(std::sqrt(dx)) + 4 * eps);
    }
    REQUIRE(l_max + 2e-12 < m.cylinder().max_length());
    ASMKIN_CHECK_THROWS_CONTAINING(m.joint_angle(Cylinder::rear_pitch, l_max + 2e-12), std::domain_error,
                                   "rear_pitch (dead_centre)");
}

// ---- angles at ±π ---------------------------------------------------------------------------------------

TEST_CASE("Numerical edges: rot and T_0_1 and the chain at angles of exactly +-pi and an ulp either side",
          "[numerical_edges][transforms][chain]") {
    const std::vector<double> angles = {pi_d,
                                        -pi_d,
                                        std::nextafter(pi_d, 4.0),
                                        std::nextafter(pi_d, 0.0),
                                        -std::nextafter(pi_d, 4.0),
                                        -std::nextafter(pi_d, 0.0)};
    for (double a : angles) {
        CAPTURE(a);
        const double s = sin_near_pi(a);
        // Rot(axis, a), section 3: the hand matrices with c = −1, s = ±(π − |a|) ≈ 1e-16, to 1e-31 (an ulp of s).
        const std::array<Eigen::Matrix3d, 3> hand = {rx(-1.0, s), ry(-1.0, s), rz(-1.0, s)};
        const std::array<Axis, 3> axes = {Axis::x, Axis::y, Axis::z};
        for (std::size_t i = 0; i < 3; ++i) {
            const Eigen::Matrix4d T = rot(axes[i], a);
            CHECK(T.allFinite());
            CHECK(max_abs_diff(T.block<3, 3>(0, 0), hand[i]) <= 1e-31);
            CHECK(T.block<3, 1>(0, 3).isZero(0.0));
            CHECK(orthonormality_error(T.block<3, 3>(0, 0)) <= 2 * eps);
        }
        // Eq. (1): Rz(φ1) Ry(θ1) Rx(ψ1), every angle at this edge, against the hand factors.
        for (const RearPose& pose :
             {RearPose{1, 2, 3, a, a, a}, RearPose{1, 2, 3, a, 0.3, -a}, RearPose{0, 0, 0, 0, a, 0}}) {
            auto factor = [&](double t, auto make) {
                return t == 0.3   ? make(std::cos(0.3), std::sin(0.3))
                       : t == 0.0 ? make(1.0, 0.0)
                                  : make(-1.0, sin_near_pi(t));
            };
            const Eigen::Matrix3d expected = factor(pose.phi1, rz) * factor(pose.theta1, ry) * factor(pose.psi1, rx);
            const Eigen::Matrix4d T = T_0_1(pose);
            CHECK(T.allFinite());
            CHECK(max_abs_diff(T.block<3, 3>(0, 0), expected) <= 4 * eps);
            CHECK(orthonormality_error(T.block<3, 3>(0, 0)) <= 8 * eps);
            CHECK(T(0, 3) == pose.x1);
        }
        // Eq. (6) with every joint at the edge (no joint range has such angles: Limits::ignore).
        // Ry(π) Rz(π) Rx(π) Ry(π) = diag(−1, 1, −1), and O5 = (l1 − l2 + l3 − l4, 0, 0) up to terms s·l;
        // to ~ε against the product of the hand factors with eq. (2)–(5)'s translations.
        const Mechanism m = paper_like_parts().make();
        const ChainLengths& L = m.chain();
        const JointAngles q{a, a, a, a};
        Eigen::Matrix3d Rh = ry(-1, s) * rz(-1, s) * rx(-1, s) * ry(-1, s);
        const Eigen::Vector3d ex(1, 0, 0);
        const Eigen::Vector3d o5 =
            L.l1 * ex + ry(-1, s) * (L.l2 * ex + rz(-1, s) * (L.l3 * ex + rx(-1, s) * (ry(-1, s) * (L.l4 * ex))));
        const double scale = L.l1 + L.l2 + L.l3 + L.l4;
        for (const Eigen::Matrix4d& T : {m.forward(q, {}, Limits::ignore), forward(L, q)}) {
            CHECK(T.allFinite());
            CHECK(max_abs_diff(T.block<3, 3>(0, 0), Rh) <= 4 * eps);
            CHECK(orthonormality_error(T.block<3, 3>(0, 0)) <= 16 * eps);
            CHECK(max_abs_diff(T.block<3, 1>(0, 3), o5) <= 8 * eps * scale);
            CHECK(max_abs_diff(T.block<3, 3>(0, 0), Eigen::Vector3d(-1, 1, -1).asDiagonal().toDenseMatrix()) <=
                  4 * std::abs(s) + 4 * eps);
            CHECK(close_abs(T(0, 3), L.l1 - L.l2 + L.l3 - L.l4, 4 * (std::abs(s) + eps) * scale));
        }
        CHECK(max_abs_diff(m.front_center(q, Limits::ignore), o5) <= 8 * eps * scale);
        // CylinderLinkage::length (eqs. (11)–(27)): |R(a) b − a_pin| with R(a) = [[−1, −s], [s, −1]].
        const Eigen::Vector2d fixed(-0.15, 0.02), moving(0.03, 0.05);
        const CylinderLinkage C = CylinderLinkage::from_pins(fixed, moving);
        const Eigen::Vector2d turned(-moving.x() - s * moving.y(), s * moving.x() - moving.y());
        CHECK(close_rel(C.length(a), (turned - fixed).norm(), 4 * eps));
        CHECK(close_rel(C.length_squared(a), (turned - fixed).squaredNorm(), 4 * eps, C.k0()));
        CHECK(std::isfinite(C.moment_arm(a)));
    }
}

// ---- large rear-unit poses ------------------------------------------------------------------------------

TEST_CASE("Numerical edges: rear poses of 1e3 to 1e9 m and yaws of many turns keep the front unit's relative position",
          "[numerical_edges][chain][mechanism]") {
    // ⁰p = ⁰R₁ ¹p + t (eq. (1)): of the roundings, only the additions of t scale with |t|, each by
    // ≤ ε/2·|⁰p_i|; subtracting t again is exact (Sterbenz). The rest is ≤ a few ε·|¹p|: the library's
    // cos, sin (≤ 1 ulp), the reference's reduced yaw (≤ 5e-16, reduce()), the 3-term products. So per
    // component |(⁰p − t) − Rz(yaw) ¹p| ≤ k·ε/2·|⁰p_i| + 16 ε |¹p|₁, k the additions of t: 1 for
    // point_in_world (⁰T₁ ¹p), 4 for forward (⁰T₁ ¹T₂ ²T₃ ³T₄ ⁴T₅, eq. (6), one addition per product):
    // an absolute error of |x1|·ε, 2.2e-7 m at 1e9 m, and none at all in the orientation.
    const Mechanism m = paper_like_parts().make();
    const JointRanges& r = m.joint_ranges();
    const JointAngles q{0.6 * r.rear_pitch.hi, 0.7 * r.steer.lo, 0.3, 0.8 * r.front_pitch.hi};
    const Eigen::Vector3d nose(0.3, -0.1, 0.2);
    const Eigen::Vector3d p1 = m.point_in_rear(q, nose);
    const Eigen::Vector3d o5 = m.front_center(q);
    CHECK((m.point_in_world(q, nose) == p1));  // the zero pose is the identity, exactly
    const Eigen::Matrix4d T15 = m.forward(q);
    double worst = 0.0;  // the largest error in units of ε·|⁰p_i|
    for (double X : {1e3, 1e6, 1e9}) {
        for (double yaw : {0.0, pi_d, -pi_d, 2.5, 1e6, -1e6, 1e6 + 0.5, 1e9}) {
            for (const Eigen::Vector3d& t : {Eigen::Vector3d(X, 0, 0), Eigen::Vector3d(-X, 0.7 * X, 0.3 * X)}) {
                CAPTURE(X, yaw, t.transpose());
                const RearPose pose{t.x(), t.y(), t.z(), 0.0, 0.0, yaw};
                const double y = reduce(yaw);
                const Eigen::Matrix3d Rz = rz(std::cos(y), std::sin(y));
                const Eigen::Matrix4d T01 = T_0_1(pose);
                CHECK(max_abs_diff(T01.block<3, 3>(0, 0), Rz) <= 4 * eps);
                CHECK(orthonormality_error(T01.block<3, 3>(0, 0)) <= 4 * eps);
                const Eigen::Vector3d w = m.point_in_world(q, nose, pose);
                const Eigen::Matrix4d T = m.forward(q, pose);
                const Eigen::Vector3d e_point = Rz * p1, e_centre = Rz * o5;
                for (int i = 0; i < 3; ++i) {
                    const double d = std::abs((w[i] - t[i]) - e_point[i]);
                    CHECK(d <= 0.5 * eps * std::abs(w[i]) + 16 * eps * p1.lpNorm<1>());
                    CHECK(std::abs((T(i, 3) - t[i]) - e_centre[i]) <=
                          2 * eps * std::abs(T(i, 3)) + 16 * eps * o5.lpNorm<1>());
                    if (w[i] != 0.0) worst = std::max(worst, d / (eps * std::abs(w[i])));
                }
                // The orientation does not see t (eq. (6)'s bottom rows are (0 0 0 1)): bit for bit that of
                // the same angles at the origin, and ⁰R₁ ¹R₅ to a few ε.
                const RearPose at_origin{0.0, 0.0, 0.0, 0.0, 0.0, yaw};
                CHECK((T.block<3, 3>(0, 0) == m.forward(q, at_origin).block<3, 3>(0, 0)));
                CHECK(max_abs_diff(T.block<3, 3>(0, 0), Rz * T15.block<3, 3>(0, 0)) <= 8 * eps);
            }
        }
    }
    WARN("largest error of (point_in_world - t) at poses of 1e3..1e9 m: " << worst << " eps·|p|");
}
