#include "asmkin/cylinder_linkage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "asmkin/detail/check.hpp"

namespace asmkin {

namespace {
constexpr double pi = 3.14159265358979323846;
}

CylinderLinkage::CylinderLinkage(double k0, double kc, double ks) : k0_(k0), kc_(kc), ks_(ks) {
    detail::require_finite(k0, "k0");
    detail::require_finite(kc, "kc");
    detail::require_finite(ks, "ks");
    r_ = std::hypot(kc, ks);
    delta_ = std::atan2(ks, kc);
    // For real pins k0 − R = (|a| − |b|)² ≥ 0; allow for rounding when |a| = |b|.
    if (k0 < r_ * (1.0 - 1e-12)) {
        throw std::invalid_argument("k0 = " + detail::format(k0) + ": must be at least sqrt(kc^2 + ks^2) = " +
                                    detail::format(r_) + ", or the squared length turns negative");
    }
    if (ks == 0.0) {
        throw std::invalid_argument(
            "ks = 0: the neutral position is a dead centre (dl/dtheta = 0 at theta = 0), so the cylinder "
            "cannot drive the joint from there");
    }
    // The longest length squared, k0 + R, with room for the rounding of k0 + kc cos θ + ks sin θ.
    if (!std::isfinite(2.0 * (k0 + r_))) {
        throw std::invalid_argument("k0 = " + detail::format(k0) + ", sqrt(kc^2 + ks^2) = " + detail::format(r_) +
                                    ": the squared lengths overflow; k0 + sqrt(kc^2 + ks^2) must stay below 8.9e307");
    }
    // A ks so small against kc that δ = atan2(ks, kc) rounds to 0 or ±π: θ = 0 is a dead centre to rounding,
    // and the neutral branch would not contain it.
    const AngleInterval b = branch();
    if (!(b.lo < 0.0 && 0.0 < b.hi)) {
        throw std::invalid_argument("ks = " + detail::format(ks) + ": negligible against kc = " + detail::format(kc) +
                                    ", so the neutral position is a dead centre to rounding");
    }
}

CylinderLinkage CylinderLinkage::from_pins(const Eigen::Vector2d& fixed_pin, const Eigen::Vector2d& moving_pin) {
    for (int i = 0; i < 2; ++i) {
        detail::require_finite(fixed_pin[i], "fixed_pin[" + std::to_string(i) + "]");
        detail::require_finite(moving_pin[i], "moving_pin[" + std::to_string(i) + "]");
    }
    const Eigen::Vector2d& a = fixed_pin;
    const Eigen::Vector2d& b = moving_pin;
    return {a.squaredNorm() + b.squaredNorm(), -2.0 * a.dot(b), 2.0 * (a.x() * b.y() - a.y() * b.x())};
}

double CylinderLinkage::length_squared(double theta) const {
    detail::require_finite(theta, "theta");
    return std::max(0.0, k0_ + kc_ * std::cos(theta) + ks_ * std::sin(theta));
}

double CylinderLinkage::length(double theta) const { return std::sqrt(length_squared(theta)); }

double CylinderLinkage::moment_arm(double theta) const {
    // d(l²)/dθ = 2 l dl/dθ = ks cos θ − kc sin θ.
    const double l = length(theta);
    if (l == 0.0) {
        // Possible only when both pins lie at one distance from the axis (k0 = R): they meet, and l(θ) has
        // a corner there, with dl/dθ = ±sqrt(k0/2) on either side.
        throw std::domain_error("theta = " + detail::format(theta) +
                                ": the pins coincide there (length 0), where dl/dtheta is undefined");
    }
    return (ks_ * std::cos(theta) - kc_ * std::sin(theta)) / (2.0 * l);
}

double CylinderLinkage::angle(double length) const {
    detail::require_finite(length, "length");
    if (length < 0.0) {
        throw std::domain_error("length = " + detail::format(length) + ": must be non-negative");
    }
    double c = (length * length - k0_) / r_;
    // Lengths at the dead centres themselves may round just past ±1.
    constexpr double slack = 8 * std::numeric_limits<double>::epsilon();
    if (c < -1.0 - slack || c > 1.0 + slack) {
        throw std::domain_error("length = " + detail::format(length) + ": outside the lengths this linkage reaches, " +
                                detail::interval(min_length(), max_length()));
    }
    c = std::clamp(c, -1.0, 1.0);
    return delta_ - direction() * std::acos(c);
}

AngleInterval CylinderLinkage::branch() const {
    if (direction() > 0) return {delta_ - pi, delta_};
    return {delta_, delta_ + pi};
}

double CylinderLinkage::max_length_angle() const { return delta_; }

double CylinderLinkage::min_length_angle() const { return direction() > 0 ? delta_ - pi : delta_ + pi; }

double CylinderLinkage::min_length() const { return std::sqrt(std::max(0.0, k0_ - r_)); }

double CylinderLinkage::max_length() const { return std::sqrt(k0_ + r_); }

// l(0), clamped at 0 as length_squared() is: where the pins meet at θ = 0 (k0 = −kc) the sum can round below 0.
double CylinderLinkage::neutral_length() const { return std::sqrt(std::max(0.0, k0_ + kc_)); }

bool CylinderLinkage::operator==(const CylinderLinkage& o) const {
    return k0_ == o.k0_ && kc_ == o.kc_ && ks_ == o.ks_;
}

}  // namespace asmkin
