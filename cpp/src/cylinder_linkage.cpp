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
}

CylinderLinkage CylinderLinkage::from_pins(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    for (int i = 0; i < 2; ++i) {
        detail::require_finite(a[i], "fixed_pin[" + std::to_string(i) + "]");
        detail::require_finite(b[i], "moving_pin[" + std::to_string(i) + "]");
    }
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

double CylinderLinkage::neutral_length() const { return std::sqrt(k0_ + kc_); }

bool CylinderLinkage::operator==(const CylinderLinkage& o) const {
    return k0_ == o.k0_ && kc_ == o.kc_ && ks_ == o.ks_;
}

}  // namespace asmkin
