// Tolerance analysis: the range-end sensitivities against central differences of ranges found by walking
// the pin geometry (no library numerics), the Monte Carlo sampler against its definition (bounds, moments,
// reproducibility), the Monte Carlo ranges against Mechanism::joint_ranges() of each sampled design, the
// spread against the linear prediction, and argument validation.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "asmkin/tolerance.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin_test;

namespace {

constexpr double L_MIN = 0.150;
constexpr double L_MAX = 0.150 + 0.053;

using Length = std::function<double(double)>;  // cylinder length at a joint angle [m]

// The pin-to-pin lengths of the cylinders of joint j (0 steer, 1 rear, 2 front) for dimensions d, from the
// pin coordinates of test_support.hpp.
std::vector<Length> cylinders_of(std::size_t j, const PinDimensions& d) {
    if (j == 0) {
        const SteerGeometry g{d[0], d[1], d[2], d[3]};
        return {[g](double t) { return std::sqrt(steer_right_sq(g, t)); },
                [g](double t) { return std::sqrt(steer_left_sq(g, t)); }};
    }
    if (j == 1) {
        const RearPitchGeometry g{d[4], d[5], d[6], d[7], d[8]};
        return {[g](double t) { return std::sqrt(rear_sq(g, t)); }};
    }
    const FrontPitchGeometry g{d[9], d[10], d[11]};
    return {[g](double t) { return std::sqrt(front_sq(g, t)); }};
}

// The range end on `side` (−1, +1): walk out from 0 in steps of 1e-3 rad until some cylinder leaves
// [L_MIN, L_MAX], bisect the crossing of each cylinder that left within that step, and take the nearest to
// 0. (The test designs end at stroke limits, not at dead centres.)
double walk_end(const std::vector<Length>& cylinders, int side) {
    double prev = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        const double t = side * k * 1e-3;
        double end = std::numeric_limits<double>::quiet_NaN();
        for (const Length& l : cylinders) {
            const double v = l(t);
            if (v >= L_MIN && v <= L_MAX) continue;
            const double target = v < L_MIN ? L_MIN : L_MAX;
            double a = prev, b = t;  // l(a) inside the stroke, l(b) outside
            for (int i = 0; i < 200; ++i) {
                const double mid = 0.5 * (a + b);
                ((l(mid) - target) * (v - target) > 0 ? b : a) = mid;
            }
            const double crossing = 0.5 * (a + b);
            if (!(std::abs(crossing) >= std::abs(end))) end = crossing;
        }
        if (!std::isnan(end)) return end;
        prev = t;
    }
    throw std::runtime_error("walk_end: no stroke limit within 3 rad");
}

double walked(std::size_t joint, std::size_t end, const PinDimensions& d) {
    return walk_end(cylinders_of(joint, d), end == 0 ? -1 : +1);
}

const JointRange& joint_of(const JointRanges& r, std::size_t j) {
    return j == 0 ? r.steer : j == 1 ? r.rear_pitch : r.front_pitch;
}

const RangeSamples& samples_of(const MonteCarloRanges& mc, std::size_t j) {
    return j == 0 ? mc.steer : j == 1 ? mc.rear_pitch : mc.front_pitch;
}

PinTolerances all(double t, Distribution dist = Distribution::uniform) {
    PinTolerances out;
    out.fill({t, dist});
    return out;
}

bool owns(std::size_t joint, std::size_t dim) {
    const std::size_t first[] = {0, 4, 9, 12};
    return dim >= first[joint] && dim < first[joint + 1];
}

double mean(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST_CASE("pin dimensions: names, order and round trip", "[tolerance]") {
    CHECK(to_string(PinDimension::steer_ab) == "steer.ab");
    CHECK(to_string(PinDimension::rear_pitch_de) == "rear_pitch.de");
    CHECK(to_string(PinDimension::front_pitch_ad) == "front_pitch.ad");
    const Mechanism m = paper_like_parts().make();
    const PinDimensions d = pin_dimensions(m);
    CHECK(d[0] == m.steer().ab);
    CHECK(d[3] == m.steer().gf);
    CHECK(d[4] == m.rear_pitch().ab);
    CHECK(d[8] == m.rear_pitch().de);
    CHECK(d[9] == m.front_pitch().ab);
    CHECK(d[11] == m.front_pitch().ad);
    CHECK(with_pin_dimensions(m, d) == m);
    PinDimensions e = d;
    e[7] += 0.001;
    const Mechanism n = with_pin_dimensions(m, e);
    CHECK(n.rear_pitch().cd == d[7] + 0.001);
    CHECK(n.chain() == m.chain());
    CHECK(n.cylinder() == m.cylinder());
    e[2] = -0.01;
    ASMKIN_CHECK_THROWS_CONTAINING(with_pin_dimensions(m, e), std::invalid_argument, "SteerGeometry.ge");
}

TEST_CASE("range sensitivity: central differences of the walked pin geometry", "[tolerance]") {
    for (const auto& [name, m] : test_mechanisms()) {
        INFO(name);
        const RangeSensitivity s = range_sensitivity(m);
        const PinDimensions d0 = pin_dimensions(m);
        for (std::size_t joint = 0; joint < range_joint_count; ++joint) {
            for (std::size_t end = 0; end < range_end_count; ++end) {
                // The walk finds the library's range end (to the bisection's precision).
                const JointRange& r = joint_of(m.joint_ranges(), joint);
                CHECK(close_abs(walked(joint, end, d0), end == 0 ? r.lo : r.hi, 1e-12));
                for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                    INFO("joint " << joint << " end " << end << " " << to_string(static_cast<PinDimension>(j)));
                    const double got = s(joint, end, static_cast<PinDimension>(j));
                    if (!owns(joint, j)) {
                        CHECK(got == 0.0);
                        continue;
                    }
                    const double h = 1e-6;
                    PinDimensions up = d0, down = d0;
                    up[j] += h;
                    down[j] -= h;
                    const double fd = (walked(joint, end, up) - walked(joint, end, down)) / (2 * h);
                    INFO("analytic " << got << " rad/m, central difference " << fd << " rad/m");
                    CHECK(close_abs(got, fd, 1e-6 + 1e-6 * std::abs(fd)));
                }
            }
        }
    }
}

TEST_CASE("range sensitivity: the front pitch by hand", "[tolerance]") {
    // Eq. (25) at an end where l² = L²: F = ab² + ad² + bc² − 2 ad bc cos θ − 2 ab ad sin θ − L² = 0,
    // ∂F/∂θ = 2 ad bc sin θ − 2 ab ad cos θ, and ∂θ/∂d = −(∂F/∂d)/(∂F/∂θ) with
    // ∂F/∂ab = 2 ab − 2 ad sin θ, ∂F/∂bc = 2 bc − 2 ad cos θ, ∂F/∂ad = 2 ad − 2 bc cos θ − 2 ab sin θ.
    const Mechanism m = paper_like_parts().make();
    const FrontPitchGeometry& f = m.front_pitch();
    const RangeSensitivity s = range_sensitivity(m);
    for (std::size_t end = 0; end < 2; ++end) {
        const double t = end == 0 ? m.joint_ranges().front_pitch.lo : m.joint_ranges().front_pitch.hi;
        const double den = 2 * f.ad * f.bc * std::sin(t) - 2 * f.ab * f.ad * std::cos(t);
        CHECK(s(2, end, PinDimension::front_pitch_ad) ==
              Approx(-(2 * f.ad - 2 * f.bc * std::cos(t) - 2 * f.ab * std::sin(t)) / den).epsilon(1e-12));
        CHECK(s(2, end, PinDimension::front_pitch_ab) ==
              Approx(-(2 * f.ab - 2 * f.ad * std::sin(t)) / den).epsilon(1e-12));
        CHECK(s(2, end, PinDimension::front_pitch_bc) ==
              Approx(-(2 * f.bc - 2 * f.ad * std::cos(t)) / den).epsilon(1e-12));
    }
}

TEST_CASE("perturbed pin dimensions: zero tolerance, bounds, moments, reproducibility", "[tolerance]") {
    const PinDimensions d0 = pin_dimensions(Mechanism::reference());
    CHECK(perturbed_pin_dimensions(d0, all(0.0), 7, 12345) == d0);
    CHECK(perturbed_pin_dimensions(d0, all(0.0, Distribution::normal), 7, 3) == d0);

    const double t = 0.001;
    const std::size_t n = 20000;
    for (Distribution dist : {Distribution::uniform, Distribution::normal}) {
        INFO(to_string(dist));
        std::vector<std::vector<double>> x(pin_dimension_count);
        for (std::size_t i = 0; i < n; ++i) {
            const PinDimensions d = perturbed_pin_dimensions(d0, all(t, dist), 42, i);
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                x[j].push_back(d[j] - d0[j]);
                if (dist == Distribution::uniform) {
                    CHECK(std::abs(d[j] - d0[j]) <= t);
                }
            }
        }
        const double sigma = dist == Distribution::uniform ? t / std::sqrt(3.0) : t / 3.0;
        CHECK(DimensionTolerance{t, dist}.standard_deviation() == Approx(sigma).epsilon(1e-15));
        for (std::size_t j = 0; j < pin_dimension_count; ++j) {
            // Standard errors: σ/√n for the mean, about σ/√(2n) for the standard deviation.
            CHECK(std::abs(mean(x[j])) < 5 * sigma / std::sqrt(static_cast<double>(n)));
            CHECK(std::abs(stddev(x[j]) / sigma - 1) < 5 / std::sqrt(2.0 * static_cast<double>(n)));
        }
        // Independent draws: the correlation of two dimensions is within 5 standard errors of 0.
        double c = 0;
        for (std::size_t i = 0; i < n; ++i) c += x[0][i] * x[1][i];
        CHECK(std::abs(c / static_cast<double>(n) / (sigma * sigma)) < 5 / std::sqrt(static_cast<double>(n)));
    }
    CHECK(perturbed_pin_dimensions(d0, all(t), 1, 99) == perturbed_pin_dimensions(d0, all(t), 1, 99));
    CHECK(perturbed_pin_dimensions(d0, all(t), 1, 99) != perturbed_pin_dimensions(d0, all(t), 2, 99));
    CHECK(perturbed_pin_dimensions(d0, all(t), 1, 99) != perturbed_pin_dimensions(d0, all(t), 1, 100));
}

TEST_CASE("perturbed pin dimensions: uniform tolerances below an ulp stay within the tolerance (N-6)", "[tolerance]") {
    // d + t·(2u − 1) rounds to the nearest double, up to half an ulp past ±t when t is below an ulp. With t
    // under the gap to both neighbours, d is the only double in [d − t, d + t]: every sample is d itself.
    for (const auto& [name, m] : test_mechanisms()) {
        INFO(name);
        const PinDimensions d0 = pin_dimensions(m);
        for (double f : {0.3, 0.51, 0.85, 0.999999}) {
            INFO("tolerance " << f << " of the gap");
            PinTolerances tol{};
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                const double gap = std::min(std::nextafter(d0[j], 1.0) - d0[j], d0[j] - std::nextafter(d0[j], 0.0));
                tol[j] = {f * gap, Distribution::uniform};
            }
            for (std::size_t i = 0; i < 500; ++i) {
                if (perturbed_pin_dimensions(d0, tol, 0, i) != d0) FAIL("sample " << i << " left the nominal");
            }
            const MonteCarloRanges mc = monte_carlo_ranges(m, tol, 50, 0, 1);
            for (std::size_t k = 0; k < mc.dimensions.size(); ++k) {
                if (mc.dimensions[k] != d0[k % pin_dimension_count]) FAIL("monte carlo value " << k << " moved");
            }
        }
        // From 1.5 gaps on, both neighbours appear, and still nothing lies outside.
        PinTolerances tol{};
        for (std::size_t j = 0; j < pin_dimension_count; ++j) {
            const double gap = std::max(std::nextafter(d0[j], 1.0) - d0[j], d0[j] - std::nextafter(d0[j], 0.0));
            tol[j] = {1.5 * gap, Distribution::uniform};
        }
        std::array<int, pin_dimension_count> above{}, below{};
        for (std::size_t i = 0; i < 500; ++i) {
            const PinDimensions d = perturbed_pin_dimensions(d0, tol, 3, i);
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                if (std::abs(d[j] - d0[j]) > tol[j].tolerance) FAIL("sample " << i << " dimension " << j);
                above[j] += d[j] > d0[j];
                below[j] += d[j] < d0[j];
            }
        }
        for (std::size_t j = 0; j < pin_dimension_count; ++j) CHECK((above[j] > 0 && below[j] > 0));
    }
}

TEST_CASE("monte carlo: zero tolerance gives the nominal ranges exactly", "[tolerance]") {
    for (const auto& [name, m] : test_mechanisms()) {
        INFO(name);
        const MonteCarloRanges mc = monte_carlo_ranges(m, all(0.0), 2500, 5, 2);
        REQUIRE(mc.samples == 2500);
        for (std::size_t j = 0; j < range_joint_count; ++j) {
            const RangeSamples& r = samples_of(mc, j);
            const JointRange& nominal = joint_of(m.joint_ranges(), j);
            CHECK(r.valid_count() == 2500);
            for (std::size_t i = 0; i < mc.samples; ++i) {
                if (r.lo[i] != nominal.lo || r.hi[i] != nominal.hi || r.lo_limit[i] != nominal.lo_limit ||
                    r.hi_limit[i] != nominal.hi_limit) {
                    FAIL("sample " << i << " of joint " << j << " differs from the nominal range");
                }
            }
        }
    }
}

TEST_CASE("monte carlo: each sample is its design's Mechanism::joint_ranges()", "[tolerance]") {
    const Mechanism m = Mechanism::reference();
    const PinTolerances tol = all(0.0005, Distribution::normal);
    const MonteCarloRanges mc = monte_carlo_ranges(m, tol, 300, 11, 1);
    for (std::size_t i = 0; i < mc.samples; i += 7) {
        const PinDimensions d = perturbed_pin_dimensions(pin_dimensions(m), tol, 11, i);
        for (std::size_t j = 0; j < pin_dimension_count; ++j) CHECK(mc.dimensions[i * pin_dimension_count + j] == d[j]);
        const JointRanges r = with_pin_dimensions(m, d).joint_ranges();
        for (std::size_t j = 0; j < range_joint_count; ++j) {
            const RangeSamples& s = samples_of(mc, j);
            CHECK(s.status[i] == SampleStatus::valid);
            CHECK(s.lo[i] == joint_of(r, j).lo);
            CHECK(s.hi[i] == joint_of(r, j).hi);
            CHECK(s.lo_limit[i] == joint_of(r, j).lo_limit);
            CHECK(s.hi_limit[i] == joint_of(r, j).hi_limit);
        }
    }
}

TEST_CASE("monte carlo: the same bit for bit whatever the thread count", "[tolerance]") {
    const Mechanism m = Mechanism::reference();
    PinTolerances tol = all(0.0003);
    tol[5] = {0.0004, Distribution::normal};
    tol[10] = {0.0, Distribution::uniform};
    const MonteCarloRanges one = monte_carlo_ranges(m, tol, 9001, 2024, 1);
    for (unsigned threads : {2u, 3u, 8u, 0u}) {
        INFO("threads " << threads);
        const MonteCarloRanges other = monte_carlo_ranges(m, tol, 9001, 2024, threads);
        CHECK(other.dimensions == one.dimensions);
        for (std::size_t j = 0; j < range_joint_count; ++j) {
            const RangeSamples &a = samples_of(one, j), &b = samples_of(other, j);
            CHECK(std::equal(a.lo.begin(), a.lo.end(), b.lo.begin()));  // no NaN here: all valid
            CHECK(a.hi == b.hi);
            CHECK(a.lo_limit == b.lo_limit);
            CHECK(a.hi_limit == b.hi_limit);
            CHECK(a.status == b.status);
        }
    }
    CHECK(monte_carlo_ranges(m, tol, 100, 2025, 1).dimensions != monte_carlo_ranges(m, tol, 100, 2024, 1).dimensions);
}

TEST_CASE("monte carlo: designs whose neutral leaves the stroke are reported, not dropped", "[tolerance]") {
    // Rear pitch of the reference: at θr = 0, E − F = (bc − de + ab, cd − af), so l(0) moves with ab at
    // about (bc − de + ab)/l(0) ≈ 0.98; ±30 mm on ab carries it past 0.203 m in some samples.
    const Mechanism m = Mechanism::reference();
    PinTolerances tol = all(0.0);
    tol[4] = {0.030, Distribution::uniform};
    const MonteCarloRanges mc = monte_carlo_ranges(m, tol, 4000, 3, 2);
    std::size_t outside = 0;
    for (std::size_t i = 0; i < mc.samples; ++i) {
        const double* d = &mc.dimensions[i * pin_dimension_count];
        const double ex = d[6] - d[8] + d[4], ey = d[7] - d[5];  // E − F at θr = 0
        const double l0 = std::hypot(ex, ey);
        const bool inside = l0 > L_MIN && l0 < L_MAX;
        outside += inside ? 0 : 1;
        CHECK(mc.rear_pitch.status[i] == (inside ? SampleStatus::valid : SampleStatus::neutral_outside_stroke));
        CHECK(std::isnan(mc.rear_pitch.lo[i]) == !inside);
        CHECK(std::isnan(mc.rear_pitch.hi[i]) == !inside);
        CHECK(mc.rear_pitch.lo_limit[i].has_value() == inside);
        CHECK(mc.steer.status[i] == SampleStatus::valid);  // the other joints are untouched
        CHECK(mc.front_pitch.status[i] == SampleStatus::valid);
    }
    CHECK(outside > 100);
    CHECK(mc.rear_pitch.valid_count() == mc.samples - outside);
}

TEST_CASE("batch ranges: each design is its own Mechanism's joint_ranges(), whatever the threads", "[tolerance]") {
    // The designs: the reference's pins spread by ±1 mm and the rear pitch ab by ±30 mm (uniform), which
    // carries its neutral length out of the stroke in some (as in the test above); each row against the
    // Mechanism constructor itself (it throws for the designs it refuses), and the Monte Carlo samples of
    // the same designs.
    const Mechanism m = Mechanism::reference();
    PinTolerances tol = all(0.001);
    tol[4] = {0.030, Distribution::uniform};
    const MonteCarloRanges mc = monte_carlo_ranges(m, tol, 3000, 9, 1);
    const DesignRanges one = batch_ranges(m, mc.dimensions.data(), mc.samples, InvalidDesign::return_nan, 1);
    REQUIRE(one.designs == mc.samples);
    std::size_t refused = 0;
    for (std::size_t i = 0; i < one.designs; ++i) {
        const double* d = &mc.dimensions[i * pin_dimension_count];
        bool built = true;
        JointRanges r{};
        try {
            r = Mechanism(m.chain(), SteerGeometry{d[0], d[1], d[2], d[3]},
                          RearPitchGeometry{d[4], d[5], d[6], d[7], d[8]}, FrontPitchGeometry{d[9], d[10], d[11]},
                          m.cylinder(), m.roll_limits())
                    .joint_ranges();
        } catch (const std::invalid_argument&) {
            built = false;
        }
        refused += built ? 0 : 1;
        CHECK(one.valid(i) == built);
        for (std::size_t j = 0; j < range_joint_count; ++j) {
            const RangeSamples& s = j == 0 ? one.steer : j == 1 ? one.rear_pitch : one.front_pitch;
            CHECK(s.status[i] == samples_of(mc, j).status[i]);
            if (!built) continue;
            if (s.lo[i] != joint_of(r, j).lo || s.hi[i] != joint_of(r, j).hi ||
                s.lo_limit[i] != joint_of(r, j).lo_limit || s.hi_limit[i] != joint_of(r, j).hi_limit) {
                FAIL("design " << i << ", joint " << j << ": not the Mechanism's range");
            }
        }
    }
    CHECK(refused > 100);
    CHECK(refused < one.designs / 2);
    for (unsigned threads : {2u, 3u, 0u}) {
        INFO("threads " << threads);
        const DesignRanges other =
            batch_ranges(m, mc.dimensions.data(), mc.samples, InvalidDesign::return_nan, threads);
        for (const auto& [a, b] : {std::pair{&one.steer, &other.steer}, std::pair{&one.rear_pitch, &other.rear_pitch},
                                   std::pair{&one.front_pitch, &other.front_pitch}}) {
            CHECK(a->status == b->status);
            CHECK(a->lo_limit == b->lo_limit);
            CHECK(a->hi_limit == b->hi_limit);
            for (std::size_t i = 0; i < one.designs; ++i) {
                if (!(a->lo[i] == b->lo[i] || (std::isnan(a->lo[i]) && std::isnan(b->lo[i])))) FAIL("lo of " << i);
                if (!(a->hi[i] == b->hi[i] || (std::isnan(a->hi[i]) && std::isnan(b->hi[i])))) FAIL("hi of " << i);
            }
        }
    }
}

TEST_CASE("monte carlo: the spread of each pitch range end follows the linear sensitivity", "[tolerance]") {
    // std(θ_end) ≈ √Σ (∂θ/∂d σ_d)² for small independent deviations. 0.1 mm on every dimension; the
    // statistical margin is 5 standard errors of a standard deviation from n samples, √(1/(2n)) ≈ 0.35 %.
    const Mechanism m = Mechanism::reference();
    const std::size_t n = 40000;
    for (Distribution dist : {Distribution::uniform, Distribution::normal}) {
        INFO(to_string(dist));
        const PinTolerances tol = all(0.0001, dist);
        const MonteCarloRanges mc = monte_carlo_ranges(m, tol, n, 77);
        const RangeSensitivity s = range_sensitivity(m);
        for (std::size_t j = 1; j < range_joint_count; ++j) {
            for (std::size_t end = 0; end < 2; ++end) {
                double var = 0;
                for (std::size_t k = 0; k < pin_dimension_count; ++k) {
                    const double term = s.values[j][end][k] * tol[k].standard_deviation();
                    var += term * term;
                }
                const RangeSamples& r = samples_of(mc, j);
                const double got = stddev(end == 0 ? r.lo : r.hi);
                INFO("joint " << j << " end " << end << ": std " << got << ", linear " << std::sqrt(var));
                CHECK(std::abs(got / std::sqrt(var) - 1) < 5 / std::sqrt(2.0 * n) + 0.005);
                const double nominal = end == 0 ? joint_of(m.joint_ranges(), j).lo : joint_of(m.joint_ranges(), j).hi;
                CHECK(std::abs(mean(end == 0 ? r.lo : r.hi) - nominal) < 5 * std::sqrt(var / n) + 1e-6);
            }
        }
    }
}

TEST_CASE("monte carlo: bad input names the argument", "[tolerance]") {
    const Mechanism m = Mechanism::reference();
    PinTolerances bad = all(0.001);
    bad[6].tolerance = -0.001;
    ASMKIN_CHECK_THROWS_CONTAINING(monte_carlo_ranges(m, bad, 10, 1), std::invalid_argument,
                                   "tolerances[rear_pitch.bc] = -0.001: must be non-negative");
    bad[6].tolerance = std::numeric_limits<double>::quiet_NaN();
    ASMKIN_CHECK_THROWS_CONTAINING(monte_carlo_ranges(m, bad, 10, 1), std::invalid_argument,
                                   "tolerances[rear_pitch.bc] = nan");
    bad[6].tolerance = 0.020;  // the reference rear bc is 20 mm
    ASMKIN_CHECK_THROWS_CONTAINING(monte_carlo_ranges(m, bad, 10, 1), std::invalid_argument,
                                   "less than the nominal dimension 0.02 m");
}
