#pragma once
// A hydraulic cylinder pinned to two bodies that turn about one revolute joint.
//
// Every relation of section 4 is of this kind: pin a on one body, pin b on the other, both in the plane
// normal to the joint axis. The pin-to-pin length then satisfies
//     l(θ)² = k0 + kc·cos θ + ks·sin θ,
// the common form of eqs. (11)–(12), (22) and (25). Writing R = √(kc² + ks²) and δ = atan2(ks, kc),
//     l(θ)² = k0 + R·cos(θ − δ),
// so l is largest at θ = δ and smallest at θ = δ ± π: the two dead centres, where dl/dθ = 0. Between them
// l is monotone; the branch that contains the neutral position θ = 0 is the one the mechanism works on.

#include <Eigen/Core>

namespace asmkin {

// An open interval of joint angle (lo, hi) [rad].
struct AngleInterval {
    double lo;  // lower end [rad]
    double hi;  // upper end [rad]
};

// One cylinder between two bodies joined by a revolute joint: its pin-to-pin length l(θ) over the joint
// angle θ, l² = k0 + kc·cos θ + ks·sin θ (the form of eqs. (11), (12), (22) and (25)), and its inverse.
class CylinderLinkage {
public:
    // From the coefficients of l² = k0 + kc·cos θ + ks·sin θ [m²].
    // Throws std::invalid_argument if a coefficient is not finite, if k0 < √(kc² + ks²) (l² would turn
    // negative: no pair of pins gives that), if ks = 0 (the neutral position θ = 0 is a dead centre,
    // so the cylinder cannot drive the joint from there) or so small against kc that θ = 0 is a dead
    // centre to rounding, or if k0 + R overflows (above 8.9e307 m²).
    CylinderLinkage(double k0, double kc, double ks);

    // From pin positions in the plane of the joint, with the joint axis at the origin:
    // `fixed_pin` on the body taken as fixed, `moving_pin` on the other body at θ = 0, which turns
    // counter-clockwise by θ. Then l² = |a|² + |b|² − 2 a·R(θ) b gives k0 = |a|² + |b|², kc = −2 a·b,
    // ks = 2 a×b.
    static CylinderLinkage from_pins(const Eigen::Vector2d& fixed_pin, const Eigen::Vector2d& moving_pin);

    // The coefficients of l² [m²].
    double k0() const { return k0_; }
    double kc() const { return kc_; }
    double ks() const { return ks_; }

    // l(θ)² [m²] and l(θ) [m] for any finite θ. Throws std::invalid_argument if θ is not finite.
    double length_squared(double theta) const;
    double length(double theta) const;

    // dl/dθ [m/rad], the moment arm of the cylinder force about the joint:
    // dl/dθ = (ks·cos θ − kc·sin θ) / (2 l). Throws std::invalid_argument if θ is not finite.
    double moment_arm(double theta) const;

    // The joint angle on the neutral branch at which the length is `length` [m], in closed form:
    // θ = δ − s·acos((l² − k0)/R), s = sign(ks). Throws std::domain_error if `length` is outside
    // [min_length(), max_length()] and std::invalid_argument if it is not finite.
    double angle(double length) const;

    // The neutral branch (lo, hi) bounded by the two dead centres; lo < 0 < hi and hi − lo = π.
    AngleInterval branch() const;

    // Dead centres on the neutral branch: where l is largest and smallest [rad].
    double max_length_angle() const;
    double min_length_angle() const;

    // The extreme lengths, at the dead centres [m]: √(k0 ∓ R).
    double min_length() const;
    double max_length() const;

    // l(0) [m].
    double neutral_length() const;

    // +1 if the cylinder lengthens as θ grows through 0, −1 if it shortens.
    int direction() const { return ks_ > 0.0 ? 1 : -1; }

    bool operator==(const CylinderLinkage& other) const;
    bool operator!=(const CylinderLinkage& other) const { return !(*this == other); }

private:
    double k0_;
    double kc_;
    double ks_;
    double r_;      // √(kc² + ks²)
    double delta_;  // atan2(ks, kc)
};

}  // namespace asmkin
