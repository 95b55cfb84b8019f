#pragma once
// Shared helpers of the Catch2 suite. Everything here is written from the paper and from the pin
// coordinates of the mechanism, never from the library's own formulas, so that the tests check the
// library against an independent formulation.

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#if defined(ASMKIN_CATCH2_V3)
#include <catch2/catch_all.hpp>
#else
#include <catch2/catch.hpp>
#endif

#include <utility>
#include <vector>

#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"

namespace asmkin_test {

#if defined(ASMKIN_CATCH2_V3)
using Approx = Catch::Approx;
#else
using Approx = Catch::Detail::Approx;
#endif

constexpr double pi = 3.14159265358979323846;
constexpr double nan_ = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_ = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Comparisons

// |a − b| / max(|a|, |b|); 0 if both are 0.
inline double rel_residual(double a, double b) {
    const double s = std::max(std::abs(a), std::abs(b));
    return s == 0.0 ? 0.0 : std::abs(a - b) / s;
}

// |a − b| ≤ rel · max(|a|, |b|, scale): relative agreement, with `scale` the magnitude of the terms
// the quantities are built from (so that a difference of large terms that happens to be near 0 is
// judged against the size of those terms).
inline bool close_rel(double a, double b, double rel, double scale = 0.0) {
    return std::abs(a - b) <= rel * std::max({std::abs(a), std::abs(b), scale});
}

inline bool close_abs(double a, double b, double tol) { return std::abs(a - b) <= tol; }

template <class Derived1, class Derived2>
double max_abs_diff(const Eigen::MatrixBase<Derived1>& a, const Eigen::MatrixBase<Derived2>& b) {
    return (a - b).cwiseAbs().maxCoeff();
}

// The what() of the exception of type Ex thrown by f, "<no exception>" if none, "<other exception: …>"
// if one of another type.
template <class Ex>
std::string what_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Ex& e) {
        return e.what();
    } catch (const std::exception& e) {
        return std::string("<other exception: ") + e.what() + ">";
    } catch (...) {
        return "<other exception>";
    }
    return "<no exception>";
}

// The exception of type Ex thrown by f, to check its fields; nullopt if none, or one of another type.
template <class Ex>
std::optional<Ex> exception_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const Ex& e) {
        return e;
    } catch (...) {
    }
    return std::nullopt;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace asmkin_test

// CHECK that `expr` throws Ex whose what() contains `text`.
#define ASMKIN_CHECK_THROWS_CONTAINING(expr, Ex, text)                                                             \
    do {                                                                                                           \
        const std::string asmkin_what_ = ::asmkin_test::what_of<Ex>([&] { (void)(expr); });                        \
        INFO("expression: " #expr "\nexpected " #Ex " containing \"" << (text) << "\"\nwhat(): " << asmkin_what_); \
        CHECK(::asmkin_test::contains(asmkin_what_, text));                                                        \
        CHECK_FALSE(::asmkin_test::contains(asmkin_what_, "<no exception>"));                                      \
        CHECK_FALSE(::asmkin_test::contains(asmkin_what_, "<other exception"));                                    \
    } while (false)

namespace asmkin_test {

// Values no length takes: zero, negative, NaN and ±inf.
inline const std::vector<double> non_lengths{0.0, -0.05, nan_, inf_, -inf_};

// Each field of `good` in turn set to each of `bad`: every call(copy) throws std::invalid_argument naming the
// field (its first, as messages call it).
template <class T, class... Calls>
void check_bad_fields(const T& good, std::initializer_list<std::pair<const char*, double T::*>> fields,
                      const std::vector<double>& bad, const Calls&... calls) {
    for (const auto& field : fields) {
        for (const double value : bad) {
            CAPTURE(field.first, value);
            T copy = good;
            copy.*field.second = value;
            const auto check = [&](const auto& call) {
                ASMKIN_CHECK_THROWS_CONTAINING(std::invoke(call, copy), std::invalid_argument, field.first);
            };
            (check(calls), ...);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The matrices of eqs. (1)–(5) exactly as printed in the paper, element by element.

// Eq. (1), last line: the expanded ⁰T₁ (c* = cos *, s* = sin *).
inline Eigen::Matrix4d paper_eq1(double x1, double y1, double z1, double psi1, double theta1, double phi1) {
    const double cf = std::cos(phi1), sf = std::sin(phi1);
    const double ct = std::cos(theta1), st = std::sin(theta1);
    const double cp = std::cos(psi1), sp = std::sin(psi1);
    Eigen::Matrix4d T;
    T(0, 0) = cf * ct;
    T(0, 1) = cf * st * sp - sf * cp;
    T(0, 2) = cf * st * cp + sf * sp;
    T(0, 3) = x1;
    T(1, 0) = sf * ct;
    T(1, 1) = sf * st * sp + cf * cp;
    T(1, 2) = sf * st * cp - cf * sp;
    T(1, 3) = y1;
    T(2, 0) = -st;
    T(2, 1) = ct * sp;
    T(2, 2) = ct * cp;
    T(2, 3) = z1;
    T(3, 0) = 0;
    T(3, 1) = 0;
    T(3, 2) = 0;
    T(3, 3) = 1;
    return T;
}

// Eq. (1), middle line: the four printed factors Trans(x1, y1, z1), Rot(z, φ1), Rot(y, θ1), Rot(x, ψ1).
inline Eigen::Matrix4d paper_trans(double x, double y, double z) {
    Eigen::Matrix4d T;
    T << 1, 0, 0, x, 0, 1, 0, y, 0, 0, 1, z, 0, 0, 0, 1;
    return T;
}
inline Eigen::Matrix4d paper_rot_z(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix4d T;
    T << c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    return T;
}
inline Eigen::Matrix4d paper_rot_y(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix4d T;
    T << c, 0, s, 0, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1;
    return T;
}
inline Eigen::Matrix4d paper_rot_x(double a) {
    const double c = std::cos(a), s = std::sin(a);
    Eigen::Matrix4d T;
    T << 1, 0, 0, 0, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1;
    return T;
}

// Eq. (2): ¹T₂.
inline Eigen::Matrix4d paper_eq2(double l1, double theta_r) {
    const double c = std::cos(theta_r), s = std::sin(theta_r);
    Eigen::Matrix4d T;
    T << c, 0, s, l1, 0, 1, 0, 0, -s, 0, c, 0, 0, 0, 0, 1;
    return T;
}
// Eq. (3): ²T₃.
inline Eigen::Matrix4d paper_eq3(double l2, double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    Eigen::Matrix4d T;
    T << c, -s, 0, l2, s, c, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    return T;
}
// Eq. (4): ³T₄.
inline Eigen::Matrix4d paper_eq4(double l3, double psi) {
    const double c = std::cos(psi), s = std::sin(psi);
    Eigen::Matrix4d T;
    T << 1, 0, 0, l3, 0, c, -s, 0, 0, s, c, 0, 0, 0, 0, 1;
    return T;
}
// Eq. (5): ⁴T₅.
inline Eigen::Matrix4d paper_eq5(double l4, double theta_f) {
    const double c = std::cos(theta_f), s = std::sin(theta_f);
    Eigen::Matrix4d T;
    T << c, 0, s, l4 * c, 0, 1, 0, 0, -s, 0, c, -l4 * s, 0, 0, 0, 1;
    return T;
}

// ---------------------------------------------------------------------------------------------
// Pin geometry of the three linkages (the coordinates the paper's definitional equations imply).

inline Eigen::Vector2d rotate2(double angle, const Eigen::Vector2d& v) {
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// A cylinder's two pins in the plane of its linkage: `fixed`, and `moving`, which turns with the joint about
// the origin (the model of CylinderLinkage).
struct Pins {
    Eigen::Vector2d fixed;
    Eigen::Vector2d moving;
};

// Steer, Fig. 4(b): B = (−gf, −ab/2), A = (−gf, ab/2); C' = R(φ)(ge, −cd/2), D' = R(φ)(ge, cd/2).
inline double steer_right_sq(const asmkin::SteerGeometry& g, double phi) {
    const Eigen::Vector2d B(-g.gf, -g.ab / 2);
    const Eigen::Vector2d C = rotate2(phi, Eigen::Vector2d(g.ge, -g.cd / 2));
    return (C - B).squaredNorm();
}
inline double steer_left_sq(const asmkin::SteerGeometry& g, double phi) {
    const Eigen::Vector2d A(-g.gf, g.ab / 2);
    const Eigen::Vector2d D = rotate2(phi, Eigen::Vector2d(g.ge, g.cd / 2));
    return (D - A).squaredNorm();
}
// |B|² + |C|²: the size of the terms of l_BC² (and of l_AD²).
inline double steer_scale(const asmkin::SteerGeometry& g) {
    return g.gf * g.gf + g.ab * g.ab / 4 + g.ge * g.ge + g.cd * g.cd / 4;
}

// Rear pitch, Fig. 6: F' = (−bf cos(θ + γ), bf sin(θ + γ)), γ = atan(af/ab), bf = √(ab² + af²);
// E = (bc − de, cd).
inline Eigen::Vector2d rear_moving_pin(const asmkin::RearPitchGeometry& g, double u /* θr + γ */) {
    const double bf = std::sqrt(g.ab * g.ab + g.af * g.af);
    return {-bf * std::cos(u), bf * std::sin(u)};
}
inline double rear_gamma(const asmkin::RearPitchGeometry& g) { return std::atan(g.af / g.ab); }
inline double rear_sq_of_u(const asmkin::RearPitchGeometry& g, double u) {
    const Eigen::Vector2d E(g.bc - g.de, g.cd);
    return (E - rear_moving_pin(g, u)).squaredNorm();
}
inline double rear_sq(const asmkin::RearPitchGeometry& g, double theta_r) {
    return rear_sq_of_u(g, theta_r + rear_gamma(g));
}
inline double rear_scale(const asmkin::RearPitchGeometry& g) {
    const double e = g.bc - g.de;
    return e * e + g.cd * g.cd + g.ab * g.ab + g.af * g.af;
}

// Front pitch, Fig. 7: D' = (ad sin θ, ad cos θ), C = (ab, bc).
inline double front_sq(const asmkin::FrontPitchGeometry& g, double theta_f) {
    const Eigen::Vector2d C(g.ab, g.bc);
    const Eigen::Vector2d D(g.ad * std::sin(theta_f), g.ad * std::cos(theta_f));
    return (C - D).squaredNorm();
}

// The four cylinders, in the order of asmkin::Cylinder.
inline const std::vector<asmkin::Cylinder> all_cylinders = {asmkin::Cylinder::steer_right, asmkin::Cylinder::steer_left,
                                                            asmkin::Cylinder::rear_pitch,
                                                            asmkin::Cylinder::front_pitch};

// The pin-to-pin length of cylinder `c` of `m` at its joint angle t, from the pin coordinates above.
inline double pin_length(const asmkin::Mechanism& m, asmkin::Cylinder c, double t) {
    switch (c) {
        case asmkin::Cylinder::steer_right: return std::sqrt(steer_right_sq(m.steer(), t));
        case asmkin::Cylinder::steer_left: return std::sqrt(steer_left_sq(m.steer(), t));
        case asmkin::Cylinder::rear_pitch: return std::sqrt(rear_sq(m.rear_pitch(), t));
        case asmkin::Cylinder::front_pitch: return std::sqrt(front_sq(m.front_pitch(), t));
    }
    return std::numeric_limits<double>::quiet_NaN();
}
inline double front_scale(const asmkin::FrontPitchGeometry& g) { return g.ab * g.ab + g.bc * g.bc + g.ad * g.ad; }

// f(t) = k + a cos t + b sin t, sampled at t = 0, ±π/2: returns (a, b).
inline Eigen::Vector2d harmonic_coefficients(const std::function<double(double)>& f) {
    const double f0 = f(0.0), fp = f(pi / 2), fm = f(-pi / 2);
    return {f0 - (fp + fm) / 2, (fp - fm) / 2};
}

// ---------------------------------------------------------------------------------------------
// Random geometries: dimensions 0.02–0.3 m, angles in ±1 rad, from a fixed seed.

class Random {
public:
    explicit Random(unsigned seed = 20240517u) : gen_(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
    double dim() { return uniform(0.02, 0.3); }
    double angle() { return uniform(-1.0, 1.0); }
    // An angle in ±1 rad at least `margin` away from 0.
    double angle_off_zero(double margin = 0.05) {
        const double a = uniform(margin, 1.0);
        return uniform(0.0, 1.0) < 0.5 ? -a : a;
    }

    asmkin::SteerGeometry steer() { return {dim(), dim(), dim(), dim()}; }
    asmkin::RearPitchGeometry rear_pitch() { return {dim(), dim(), dim(), dim(), dim()}; }
    asmkin::FrontPitchGeometry front_pitch() { return {dim(), dim(), dim()}; }

    std::mt19937& engine() { return gen_; }

private:
    std::mt19937 gen_;
};

// ---------------------------------------------------------------------------------------------
// Mechanisms to test with.

// The arguments of a Mechanism, to build variants of one.
struct Parts {
    asmkin::ChainLengths chain;
    asmkin::SteerGeometry steer;
    asmkin::RearPitchGeometry rear;
    asmkin::FrontPitchGeometry front;
    asmkin::CylinderSpec cylinder;
    asmkin::RollLimits roll;

    asmkin::Mechanism make() const { return asmkin::Mechanism(chain, steer, rear, front, cylinder, roll); }
    static Parts of(const asmkin::Mechanism& m) {
        return {m.chain(), m.steer(), m.rear_pitch(), m.front_pitch(), m.cylinder(), m.roll_limits()};
    }
};

// A design found for this suite by a random search over whole millimetres (NOT the library's reference
// design, which is tested only through Mechanism::reference()). It meets the paper's section 5 targets:
// steer ±0.593 rad (ended by each steer cylinder fully retracted), rear pitch (−0.2196, 0.2704) and front
// pitch (−0.4522, 0.5014) rad (each fully extended at the low end, fully retracted at the high end), and
// |dl/dθ| ≥ 0.035, 0.097, 0.041 m over the ranges. The kinematic tests run on it whether or not the
// reference design currently constructs.
inline Parts paper_like_parts() {
    return {{0.600, 0.100, 0.150, 0.600}, {0.204, 0.079, 0.023, 0.142},  {0.086, 0.101, 0.175, 0.115, 0.081},
            {0.052, 0.031, 0.199},        asmkin::CylinderSpec::paper(), {-0.5, 0.5}};
}

// The designs the generic Mechanism tests run on: the paper-like test design, and the reference
// design if it constructs (a separate test case fails if it does not).
inline std::vector<std::pair<std::string, asmkin::Mechanism>> test_mechanisms() {
    std::vector<std::pair<std::string, asmkin::Mechanism>> out;
    out.emplace_back("paper-like test design", paper_like_parts().make());
    try {
        out.emplace_back("Mechanism::reference()", asmkin::Mechanism::reference());
    } catch (const std::exception&) {
    }
    return out;
}

}  // namespace asmkin_test
