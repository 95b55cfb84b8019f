#include "asmkin/detail/orientation_family.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace asmkin::detail {

namespace {

constexpr double pi = 3.14159265358979323846;
// An angle this close past a range end counts as at the end, as in inverse_kinematics.cpp.
constexpr double range_tolerance = 1e-12;  // [rad]
// Below this |R₁₁| = |cos φ cos ψ| the decomposition can meet cos ψ = 0 inside the range (|cos ψ| ≥ |R₁₁|).
constexpr double degenerate_r11 = 1e-6;

// At most 2 roots of each of the 11 equations below in a rear pitch range narrower than π (the range lies
// on the rear linkage's neutral branch, of width π), plus the ends and the mid-stroke angle.
struct Breakpoints {
    std::array<double, 32> t{};
    int n = 0;
    void add(double x) { t[static_cast<std::size_t>(n++)] = x; }
};

// The roots t ∈ [lo, hi] of g(t) = a sin t + b cos t − k = 0, i.e. r sin(t + γ) = k with r = √(a² + b²),
// γ = atan2(b, a): t = asin(k/r) − γ and π − asin(k/r) − γ, modulo 2π. The range is narrower than π, so
// g′ = a cos t − b sin t vanishes at most once in it: where g′ keeps its sign at both ends and g does too,
// there is no root, and the trigonometry is skipped (most equations, most targets).
void sinusoid_roots(double a, double b, double k, const OrientationFamily::Constants& range, Breakpoints& out) {
    const double g_lo = a * range.s_lo + b * range.c_lo - k, g_hi = a * range.s_hi + b * range.c_hi - k;
    const double d_lo = a * range.c_lo - b * range.s_lo, d_hi = a * range.c_hi - b * range.s_hi;
    if (d_lo * d_hi > 0.0 && g_lo * g_hi > 0.0) return;
    const double r = std::sqrt(a * a + b * b);  // a, b are sums of products of rotation elements: no overflow
    if (!(r > 0.0) || std::abs(k) > r) return;
    const double gamma = std::atan2(b, a), d = std::asin(std::clamp(k / r, -1.0, 1.0));
    for (const double base : {d - gamma, pi - d - gamma}) {
        double t = base + 2.0 * pi * std::ceil((range.lo[0] - base) / (2.0 * pi));
        for (; t <= range.hi[0] && out.n < static_cast<int>(out.t.size()); t += 2.0 * pi) out.add(t);
    }
}

// One point of the family on branch σ (the sign of cos ψ).
struct Sample {
    double t = 0.0;
    bool valid = false;
    double f1 = 0.0, f2 = 0.0;  // the objective's two parts (valid samples only)
};

// The family of one target R on branch σ, over the constants of the mechanism.
struct Family {
    const OrientationFamily::Constants& k;
    const Eigen::Matrix3d& R;
    double sigma;
    FamilyObjective objective;

    // M = Ry(−θr) R = Rz(φ) Rx(ψ) Ry(θf); with s, c of θr its rows are M₀ = c R₀ − s R₂, M₁ = R₁,
    // M₂ = s R₀ + c R₂, and (inverse_kinematics.cpp, decompose_orientation)
    //     ψ = atan2(M₂₁, σ √(M₂₀² + M₂₂²)), φ = atan2(−σ M₀₁, σ M₁₁), θf = atan2(−σ M₂₀, σ M₂₂).
    JointAngles joints(double t) const {
        const double s = std::sin(t), c = std::cos(t);
        const double m20 = s * R(0, 0) + c * R(2, 0), m22 = s * R(0, 2) + c * R(2, 2);
        const double m01 = c * R(0, 1) - s * R(2, 1), m21 = s * R(0, 1) + c * R(2, 1);
        return {t, std::atan2(-sigma * m01, sigma * R(1, 1)), std::atan2(m21, sigma * std::sqrt(m20 * m20 + m22 * m22)),
                std::atan2(-sigma * m20, sigma * m22)};
    }

    // The sample at θr: whether its joints lie in the box (to range_tolerance), and the objective's parts.
    Sample at(double t) const {
        Sample p;
        p.t = t;
        const double s = std::sin(t), c = std::cos(t);
        const double m20 = s * R(0, 0) + c * R(2, 0), m22 = s * R(0, 2) + c * R(2, 2);
        const double m01 = c * R(0, 1) - s * R(2, 1), m21 = s * R(0, 1) + c * R(2, 1);
        if (k.tangent_checks && sigma > 0.0 && R(1, 1) > 0.0) {
            // Ranges within ±π/2 and cos φ, cos ψ > 0: φ, θf and ψ lie in their ranges when their tangents
            // (−M₀₁ / R₁₁, −M₂₀ / M₂₂) and sine (M₂₁) do, since tan and sin increase there. No atan2.
            p.valid = -m01 >= R(1, 1) * k.tan_steer[0] && -m01 <= R(1, 1) * k.tan_steer[1] && m22 > 0.0 &&
                      -m20 >= m22 * k.tan_front[0] && -m20 <= m22 * k.tan_front[1] && m21 >= k.sin_roll[0] &&
                      m21 <= k.sin_roll[1];
        } else {
            const auto inside = [&](double x, std::size_t i) {
                return x >= k.lo[i] - range_tolerance && x <= k.hi[i] + range_tolerance;
            };
            p.valid = inside(std::atan2(-sigma * m20, sigma * m22), 3) &&
                      inside(std::atan2(-sigma * m01, sigma * R(1, 1)), 1) &&
                      inside(std::atan2(m21, sigma * std::sqrt(m20 * m20 + m22 * m22)), 2);
        }
        if (p.valid) parts(s, c, m20, m22, std::sqrt(m20 * m20 + m22 * m22), p);
        return p;
    }

    // The objective's two parts at θr (sin s, cos c) with M₂₀, M₂₂ and h = √(M₂₀² + M₂₂²).
    void parts(double s, double c, double m20, double m22, double h, Sample& p) const {
        if (objective == FamilyObjective::pitch_margin) {
            // The lengths of eqs. (22) and (25), l² = k0 + kc cos θ + ks sin θ, with cos θf = σ M₂₂ / h and
            // sin θf = −σ M₂₀ / h.
            const double lr = std::sqrt(k.rear[0] + k.rear[1] * c + k.rear[2] * s);
            const double lf = std::sqrt(k.front[0] + sigma * (k.front[1] * m22 - k.front[2] * m20) / h);
            p.f1 = std::min(lr - k.l_min, k.l_max - lr);
            p.f2 = std::min(lf - k.l_min, k.l_max - lf);
        } else {
            p.f1 = p.t - std::atan2(-sigma * m20, sigma * m22);
            p.f2 = -p.f1;
        }
    }

    // f1 − f2 at θr, for a θr known to give a valid solution.
    double difference(double t) const {
        Sample p;
        p.t = t;
        const double s = std::sin(t), c = std::cos(t);
        const double m20 = s * R(0, 0) + c * R(2, 0), m22 = s * R(0, 2) + c * R(2, 2);
        parts(s, c, m20, m22, std::sqrt(m20 * m20 + m22 * m22), p);
        return p.f1 - p.f2;
    }
};

double value_of(const Sample& p) { return std::min(p.f1, p.f2); }

// The crossing f1 = f2 between two valid samples a < b where f1 − f2 changes sign, by regula falsi with the
// Illinois modification (the retained end's value halved when the same end is kept twice), to the last bit
// of θr or 60 steps. Every θr between a and b gives a valid solution (the joints are monotone between
// breakpoints), so only f1 − f2 is evaluated on the way; returns the sample at the crossing.
Sample crossing(const Family& f, const Sample& a, const Sample& b) {
    double ta = a.t, tb = b.t, ha = a.f1 - a.f2, hb = b.f1 - b.f2;
    int kept = 0;  // +1: a was kept last time, −1: b
    double t = ta;
    for (int iteration = 0; iteration < 60; ++iteration) {
        t = (ta * hb - tb * ha) / (hb - ha);
        if (!(t > ta && t < tb)) t = 0.5 * (ta + tb);
        const double ht = f.difference(t);
        if (ht == 0.0 || tb - ta <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t))) break;
        if ((ht > 0.0) == (ha > 0.0)) {
            ta = t;
            ha = ht;
            if (kept == -1) hb *= 0.5;
            kept = -1;
        } else {
            tb = t;
            hb = ht;
            if (kept == +1) ha *= 0.5;
            kept = +1;
        }
    }
    return f.at(t);
}

}  // namespace

OrientationFamily::OrientationFamily(const Mechanism& m) {
    const JointRanges& ranges = m.joint_ranges();
    k_.lo = {ranges.rear_pitch.lo, ranges.steer.lo, m.roll_limits().lo, ranges.front_pitch.lo};
    k_.hi = {ranges.rear_pitch.hi, ranges.steer.hi, m.roll_limits().hi, ranges.front_pitch.hi};
    k_.s_lo = std::sin(k_.lo[0]);
    k_.c_lo = std::cos(k_.lo[0]);
    k_.s_hi = std::sin(k_.hi[0]);
    k_.c_hi = std::cos(k_.hi[0]);
    const CylinderLinkage& rear = m.linkage(Cylinder::rear_pitch);
    const CylinderLinkage& front = m.linkage(Cylinder::front_pitch);
    k_.rear = {rear.k0(), rear.kc(), rear.ks()};
    k_.front = {front.k0(), front.kc(), front.ks()};
    k_.l_min = m.cylinder().min_length();
    k_.l_max = m.cylinder().max_length();
    for (std::size_t i = 0; i < 2; ++i) {
        const double phi = i == 0 ? k_.lo[1] : k_.hi[1], psi = i == 0 ? k_.lo[2] : k_.hi[2];
        k_.steer_end[i] = {std::cos(phi), std::sin(phi)};
        k_.roll_end[i] = {std::abs(psi) < pi, std::sin(psi)};
    }
    // θf = c where a breakpoint can lie: the front pitch range ends, π (where θf wraps) and, for the margins,
    // the front cylinder's mid-stroke angle; the rear one's likewise for θr.
    const double l_mid = 0.5 * (k_.l_min + k_.l_max);
    const auto mid = [&](const CylinderLinkage& l) {
        return l_mid >= l.min_length() && l_mid <= l.max_length() ? std::optional<double>(l.angle(l_mid))
                                                                  : std::nullopt;
    };
    const std::optional<double> front_mid = mid(front);
    const std::array<double, 4> theta_f{k_.lo[3], k_.hi[3], pi, front_mid.value_or(pi)};
    for (std::size_t i = 0; i < 4; ++i) k_.theta_f[i] = {std::cos(theta_f[i]), std::sin(theta_f[i])};
    k_.has_front_mid = front_mid.has_value();
    const std::optional<double> rear_mid = mid(rear);
    k_.rear_mid = rear_mid && *rear_mid > k_.lo[0] && *rear_mid < k_.hi[0] ? *rear_mid : pi;
    // The tangent and sine bounds of Family::at, for ranges well inside ±π/2 (the ends widened by
    // range_tolerance, as the atan2 checks do).
    const auto within = [](double a, double z) { return a > -1.5 && z < 1.5; };
    k_.tangent_checks = within(k_.lo[1], k_.hi[1]) && within(k_.lo[3], k_.hi[3]);
    k_.tan_steer = {std::tan(k_.lo[1] - range_tolerance), std::tan(k_.hi[1] + range_tolerance)};
    k_.tan_front = {std::tan(k_.lo[3] - range_tolerance), std::tan(k_.hi[3] + range_tolerance)};
    k_.sin_roll = {std::sin(std::max(k_.lo[2] - range_tolerance, -pi / 2)),
                   std::sin(std::min(k_.hi[2] + range_tolerance, pi / 2))};
}

FamilyResult OrientationFamily::search(const Eigen::Matrix3d& R, FamilyObjective objective) const {
    FamilyResult result;
    if (!(std::abs(R(1, 1)) >= degenerate_r11)) {
        result.status = FamilyResult::Status::degenerate;
        return result;
    }
    const bool margins = objective == FamilyObjective::pitch_margin;

    // The breakpoints. With M₀₁ = c R₀₁ − s R₂₁ and M₂₁ = s R₀₁ + c R₂₁, along the family
    //     dθf/dθr = −R₁₁ / cos²ψ,  dφ/dθr = R₁₁ M₂₁ / (R₁₁² + M₀₁²),  dψ/dθr = σ M₀₁ / |cos ψ|
    // (from dM₂/dθr = M₀, dM₀/dθr = −M₂ and the rows' cross product M₂ × M₀ = M₁), so θf is monotone, φ
    // turns where M₂₁ = 0 (ψ = 0) and ψ where M₀₁ = 0 (φ = 0 or π, where φ also wraps).
    Breakpoints b;
    b.add(k_.lo[0]);
    b.add(k_.hi[0]);
    sinusoid_roots(R(0, 1), R(2, 1), 0.0, k_, b);   // M₂₁ = 0
    sinusoid_roots(-R(2, 1), R(0, 1), 0.0, k_, b);  // M₀₁ = 0
    // φ at a steer range end c: tan φ = −M₀₁ / R₁₁, so M₀₁ cos c + R₁₁ sin c = 0.
    for (const auto& [cc, sc] : k_.steer_end) sinusoid_roots(-R(2, 1) * cc, R(0, 1) * cc, -R(1, 1) * sc, k_, b);
    // ψ at a roll limit c: sin ψ = M₂₁ = sin c (none where the limits are ±π, the default).
    for (const auto& [active, sc] : k_.roll_end) {
        if (active) sinusoid_roots(R(0, 1), R(2, 1), sc, k_, b);
    }
    // θf = c: tan θf = −M₂₀ / M₂₂, so M₂₀ cos c + M₂₂ sin c = 0.
    for (std::size_t i = 0; i < (margins && k_.has_front_mid ? 4 : 3); ++i) {
        const auto [cc, sc] = k_.theta_f[i];
        sinusoid_roots(R(0, 0) * cc + R(0, 2) * sc, R(2, 0) * cc + R(2, 2) * sc, 0.0, k_, b);
    }
    // The rear pitch cylinder at mid-stroke, where its margin turns.
    if (margins && k_.rear_mid < pi) b.add(k_.rear_mid);
    std::sort(b.t.begin(), b.t.begin() + b.n);
    const int n = static_cast<int>(std::unique(b.t.begin(), b.t.begin() + b.n) - b.t.begin());

    // Branch σ has cos φ of the sign of σ R₁₁ (R₁₁ = cos φ cos ψ): it needs a steer angle of that sign of
    // cosine in range, and a roll of the sign σ of cos ψ.
    const auto has_cos_sign = [](double a, double z, double sign) {
        return sign > 0.0 ? a < pi / 2 && z > -pi / 2 : a < -pi / 2 || z > pi / 2;
    };
    bool found = false;
    Sample best;
    double best_sigma = 1.0;
    std::array<Sample, 32> samples;
    for (const double sigma : {1.0, -1.0}) {
        if (!has_cos_sign(k_.lo[1], k_.hi[1], sigma * R(1, 1)) || !has_cos_sign(k_.lo[2], k_.hi[2], sigma)) continue;
        const Family f{k_, R, sigma, objective};
        for (int i = 0; i < n; ++i) samples[static_cast<std::size_t>(i)] = f.at(b.t[static_cast<std::size_t>(i)]);
        for (int i = 0; i < n; ++i) {
            const Sample& p = samples[static_cast<std::size_t>(i)];
            if (!p.valid) continue;
            if (!found || value_of(p) > value_of(best)) best = p, best_sigma = sigma, found = true;
            if (i + 1 >= n) continue;
            // Between two valid breakpoints every sample is valid; min(f1, f2) of two monotone functions
            // exceeds its end values only at their crossing.
            const Sample& r = samples[static_cast<std::size_t>(i) + 1];
            if (!r.valid || !((p.f1 - p.f2 > 0.0) != (r.f1 - r.f2 > 0.0))) continue;
            if (std::min(std::max(p.f1, r.f1), std::max(p.f2, r.f2)) <= value_of(best)) continue;
            const Sample c = crossing(f, p, r);
            if (c.valid && value_of(c) > value_of(best)) best = c, best_sigma = sigma;
        }
    }
    if (!found) return result;
    result.status = FamilyResult::Status::found;
    const Family best_family{k_, R, best_sigma, objective};
    const JointAngles q = best_family.joints(best.t);
    const auto clamped = [&](double x, std::size_t i) { return std::clamp(x, k_.lo[i], k_.hi[i]); };
    result.q = {clamped(q.theta_r, 0), clamped(q.phi, 1), clamped(q.psi, 2), clamped(q.theta_f, 3)};
    return result;
}

}  // namespace asmkin::detail
