#include "asmkin/tolerance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "asmkin/detail/check.hpp"
#include "asmkin/detail/parallel.hpp"

namespace asmkin {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ---- dimensions --------------------------------------------------------------------------------------

SteerGeometry steer_of(const PinDimensions& d) { return {d[0], d[1], d[2], d[3]}; }
RearPitchGeometry rear_of(const PinDimensions& d) { return {d[4], d[5], d[6], d[7], d[8]}; }
FrontPitchGeometry front_of(const PinDimensions& d) { return {d[9], d[10], d[11]}; }

// The dimensions of each linkage: [first, first + count) of PinDimension.
struct Span {
    std::size_t first, count;
};
constexpr std::array<Span, range_joint_count> joint_dimensions{{{0, 4}, {4, 5}, {9, 3}}};

// ---- coefficient derivatives -------------------------------------------------------------------------

// ∂(k0, kc, ks)/∂d of one cylinder for one dimension [m].
struct CoefficientRate {
    double k0 = 0.0, kc = 0.0, ks = 0.0;
};

using CoefficientGradient = std::array<CoefficientRate, pin_dimension_count>;

// The derivatives of the coefficient formulas of the geometry headers, term by term; zero for the
// dimensions of the other linkages.
CoefficientGradient coefficient_gradient(const Mechanism& m, Cylinder cylinder) {
    CoefficientGradient g{};
    switch (cylinder) {
        case Cylinder::steer_right:
        case Cylinder::steer_left: {
            // Eq. (11): k0 = ab²/4 + cd²/4 + ge² + gf², kc = 2 ge gf − ab cd/2, ks = ab ge + cd gf;
            // eq. (12) corrected (errata E1): the same k0 and kc, and −ks.
            const SteerGeometry& s = m.steer();
            const double sign = cylinder == Cylinder::steer_right ? 1.0 : -1.0;
            g[0] = {s.ab / 2, -s.cd / 2, sign * s.ge};
            g[1] = {s.cd / 2, -s.ab / 2, sign * s.gf};
            g[2] = {2 * s.ge, 2 * s.gf, sign * s.ab};
            g[3] = {2 * s.gf, 2 * s.ge, sign * s.cd};
            break;
        }
        case Cylinder::rear_pitch: {
            // Eq. (22) expanded with (18)–(20), u = bc − de: k0 = u² + cd² + ab² + af²,
            // kc = 2 (ab u − af cd), ks = −2 (af u + ab cd); ∂u/∂bc = 1, ∂u/∂de = −1.
            const RearPitchGeometry& r = m.rear_pitch();
            const double u = r.bc - r.de;
            g[4] = {2 * r.ab, 2 * u, -2 * r.cd};
            g[5] = {2 * r.af, -2 * r.cd, -2 * u};
            g[6] = {2 * u, 2 * r.ab, -2 * r.af};
            g[7] = {2 * r.cd, -2 * r.af, -2 * r.ab};
            g[8] = {-2 * u, -2 * r.ab, 2 * r.af};
            break;
        }
        case Cylinder::front_pitch: {
            // Eq. (25): k0 = ab² + ad² + bc², kc = −2 ad bc, ks = −2 ab ad.
            const FrontPitchGeometry& f = m.front_pitch();
            g[9] = {2 * f.ab, 0.0, -2 * f.ad};
            g[10] = {2 * f.bc, -2 * f.ad, 0.0};
            g[11] = {2 * f.ad, -2 * f.bc, -2 * f.ab};
            break;
        }
    }
    return g;
}

const JointRange& range_at(const JointRanges& r, std::size_t joint) {
    return joint == 0 ? r.steer : joint == 1 ? r.rear_pitch : r.front_pitch;
}

const char* joint_name(std::size_t joint) { return joint == 0 ? "steer" : joint == 1 ? "rear_pitch" : "front_pitch"; }

// ---- random numbers ----------------------------------------------------------------------------------

constexpr std::uint64_t golden_gamma = 0x9E3779B97F4A7C15ull;

// The SplitMix64 output function (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
// OOPSLA 2014): a bijective mix of the 64-bit state.
std::uint64_t mix64(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

// Output number `position` (0-based) of the SplitMix64 stream whose state starts at `key`.
std::uint64_t splitmix_at(std::uint64_t key, std::uint64_t position) {
    return mix64(key + (position + 1) * golden_gamma);
}

// The top 53 bits as a double in [0, 1).
double unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

void check_tolerances(const PinDimensions& nominal, const PinTolerances& tolerances) {
    for (std::size_t j = 0; j < pin_dimension_count; ++j) {
        const DimensionTolerance& t = tolerances[j];
        const std::string name = "tolerances[" + to_string(static_cast<PinDimension>(j)) + "]";
        if (!(std::isfinite(t.tolerance) && t.tolerance >= 0.0)) {
            throw std::invalid_argument(name + " = " + detail::format(t.tolerance) +
                                        ": must be non-negative and finite [m]");
        }
        if (!(t.tolerance < nominal[j])) {
            throw std::invalid_argument(name + " = " + detail::format(t.tolerance) +
                                        ": must be less than the nominal dimension " + detail::format(nominal[j]) +
                                        " m");
        }
        if (t.distribution != Distribution::uniform && t.distribution != Distribution::normal) {
            throw std::invalid_argument(name + ".distribution: unknown value " +
                                        std::to_string(static_cast<int>(t.distribution)));
        }
    }
}

PinDimensions draw(const PinDimensions& nominal, const PinTolerances& tolerances, std::uint64_t key,
                   std::size_t sample) {
    PinDimensions d = nominal;
    for (std::size_t j = 0; j < pin_dimension_count; ++j) {
        const DimensionTolerance& t = tolerances[j];
        if (t.tolerance == 0.0) continue;  // exactly nominal
        const std::uint64_t position = (static_cast<std::uint64_t>(sample) * pin_dimension_count + j) * 2;
        const double u0 = unit(splitmix_at(key, position));
        if (t.distribution == Distribution::uniform) {
            // nominal + t·(2u − 1) rounds to the nearest double, which can lie up to half an ulp of the
            // dimension beyond ±t when t is below that ulp (t = 1.2e-17 on 0.1 m, found by hypothesis). The
            // double next to it towards the nominal lies between the nominal and the exact sum, so inside;
            // a loop rather than one step keeps |d − nominal| ≤ t true as computed even where d − nominal
            // rounds (t > nominal/2). Draws that round inside are untouched.
            d[j] = nominal[j] + t.tolerance * (2.0 * u0 - 1.0);
            while (std::abs(d[j] - nominal[j]) > t.tolerance) d[j] = std::nextafter(d[j], nominal[j]);
        } else {
            // Box–Muller with u0 moved into (0, 1] so that the logarithm is finite.
            const double u1 = unit(splitmix_at(key, position + 1));
            const double z = std::sqrt(-2.0 * std::log(1.0 - u0)) * std::cos(2.0 * pi * u1);
            d[j] = nominal[j] + t.standard_deviation() * z;
        }
    }
    return d;
}

// ---- one sample --------------------------------------------------------------------------------------

// The range of one joint of a perturbed design, or why it has none.
struct Evaluated {
    SampleStatus status;
    JointRange range;
};

Evaluated evaluate_joint(std::size_t joint, const PinDimensions& d, const CylinderSpec& spec) {
    const Span span = joint_dimensions[joint];
    for (std::size_t j = span.first; j < span.first + span.count; ++j) {
        if (!(d[j] > 0.0)) return {SampleStatus::nonpositive_dimension, {}};
    }
    std::vector<JointCylinder> cylinders;
    try {
        if (joint == 0) {
            const SteerGeometry g = steer_of(d);
            cylinders = {{Cylinder::steer_right, g.right_linkage()}, {Cylinder::steer_left, g.left_linkage()}};
        } else if (joint == 1) {
            cylinders = {{Cylinder::rear_pitch, rear_of(d).linkage()}};
        } else {
            cylinders = {{Cylinder::front_pitch, front_of(d).linkage()}};
        }
    } catch (const std::invalid_argument&) {
        // Positive dimensions give real pins, so k0 ≥ R; the linkage refuses only ks = 0.
        return {SampleStatus::neutral_dead_centre, {}};
    }
    for (const JointCylinder& c : cylinders) {
        const double l0 = c.linkage.neutral_length();
        if (!(l0 > spec.min_length() && l0 < spec.max_length())) return {SampleStatus::neutral_outside_stroke, {}};
    }
    try {
        return {SampleStatus::valid, joint_range(cylinders, spec)};
    } catch (const std::invalid_argument&) {
        // Inside the stroke by rounding only: a range end computes as 0 (joint_range.cpp, fuzz F10).
        return {SampleStatus::neutral_outside_stroke, {}};
    }
}

void resize(RangeSamples& r, std::size_t n) {
    r.lo.assign(n, nan);
    r.hi.assign(n, nan);
    r.lo_limit.assign(n, std::nullopt);
    r.hi_limit.assign(n, std::nullopt);
    r.status.assign(n, SampleStatus::valid);
}

// The three joints' ranges of n designs, design i's pins dimensions_of(i), into `joints` (steer, rear
// pitch, front pitch): the one evaluation of monte_carlo_ranges and batch_ranges. Each design writes only
// its own slots and dimensions_of(i) depends on i alone, so the split into blocks cannot change a result.
template <class DimensionsOf>
void evaluate_designs(std::size_t n, unsigned wanted, const CylinderSpec& spec,
                      const std::array<RangeSamples*, range_joint_count>& joints, DimensionsOf dimensions_of) {
    for (RangeSamples* r : joints) resize(*r, n);
    auto work = [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const PinDimensions d = dimensions_of(i);
            for (std::size_t joint = 0; joint < range_joint_count; ++joint) {
                const Evaluated e = evaluate_joint(joint, d, spec);
                RangeSamples& r = *joints[joint];
                r.status[i] = e.status;
                if (e.status != SampleStatus::valid) continue;
                r.lo[i] = e.range.lo;
                r.hi[i] = e.range.hi;
                r.lo_limit[i] = e.range.lo_limit;
                r.hi_limit[i] = e.range.hi_limit;
            }
        }
    };
    // Below ~1000 designs a thread costs more than it saves.
    const std::size_t count = std::clamp<std::size_t>(wanted, 1, std::max<std::size_t>(1, n / 1000));
    detail::parallel_for(n, count, (n + count - 1) / count,
                         [&](std::size_t, std::size_t begin, std::size_t end) { work(begin, end); });
}

}  // namespace

// ---- public ------------------------------------------------------------------------------------------

// Each table follows its enum's order in tolerance.hpp.

std::string to_string(PinDimension dimension) {
    static constexpr std::array<const char*, pin_dimension_count> names{
        "steer.ab",      "steer.cd",      "steer.ge",      "steer.gf",       "rear_pitch.ab",  "rear_pitch.af",
        "rear_pitch.bc", "rear_pitch.cd", "rear_pitch.de", "front_pitch.ab", "front_pitch.bc", "front_pitch.ad"};
    return detail::enum_lookup(names, dimension, "dimension");
}

std::string to_string(Distribution distribution) {
    static constexpr std::array<const char*, 2> names{"uniform", "normal"};
    return detail::enum_lookup(names, distribution, "distribution");
}

std::string to_string(SampleStatus status) {
    static constexpr std::array<const char*, 4> names{"valid", "nonpositive_dimension", "neutral_outside_stroke",
                                                      "neutral_dead_centre"};
    return detail::enum_lookup(names, status, "status");
}

PinDimensions pin_dimensions(const Mechanism& m) {
    const SteerGeometry& s = m.steer();
    const RearPitchGeometry& r = m.rear_pitch();
    const FrontPitchGeometry& f = m.front_pitch();
    return {s.ab, s.cd, s.ge, s.gf, r.ab, r.af, r.bc, r.cd, r.de, f.ab, f.bc, f.ad};
}

Mechanism with_pin_dimensions(const Mechanism& m, const PinDimensions& d) {
    return {m.chain(), steer_of(d), rear_of(d), front_of(d), m.cylinder(), m.roll_limits()};
}

RangeSensitivity range_sensitivity(const Mechanism& m) {
    RangeSensitivity out{};
    for (std::size_t joint = 0; joint < range_joint_count; ++joint) {
        const JointRange& range = range_at(m.joint_ranges(), joint);
        for (std::size_t end = 0; end < range_end_count; ++end) {
            const RangeLimit& limit = end == 0 ? range.lo_limit : range.hi_limit;
            const double theta = end == 0 ? range.lo : range.hi;
            const CylinderLinkage& L = m.linkage(limit.cylinder);
            const CoefficientGradient g = coefficient_gradient(m, limit.cylinder);
            const double c = std::cos(theta), s = std::sin(theta);
            // ∂F/∂θ = ks cos θ − kc sin θ = 2 l dl/dθ.
            const double rate = L.ks() * c - L.kc() * s;
            const double r2 = L.kc() * L.kc() + L.ks() * L.ks();
            if (limit.kind != LimitKind::dead_centre && !(std::abs(rate) > 1e-12 * L.k0())) {
                throw std::domain_error("range_sensitivity: the " + std::string(joint_name(joint)) +
                                        (end == 0 ? " lo" : " hi") + " end (" + detail::format(theta) +
                                        " rad) is a stroke limit of " + to_string(limit.cylinder) +
                                        " at its dead centre, where the end is not differentiable");
            }
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                const CoefficientRate& k = g[j];
                out.values[joint][end][j] = limit.kind == LimitKind::dead_centre ? (L.kc() * k.ks - L.ks() * k.kc) / r2
                                                                                 : -(k.k0 + k.kc * c + k.ks * s) / rate;
            }
        }
    }
    return out;
}

double RangeSensitivity::operator()(std::size_t joint, std::size_t end, PinDimension dimension) const {
    const auto d = static_cast<std::size_t>(dimension);
    if (joint >= range_joint_count) {
        throw std::out_of_range("joint = " + std::to_string(joint) +
                                ": must be 0 (steer), 1 (rear pitch) or 2 (front pitch)");
    }
    if (end >= range_end_count) throw std::out_of_range("end = " + std::to_string(end) + ": must be 0 (lo) or 1 (hi)");
    if (d >= pin_dimension_count) {
        throw std::out_of_range("dimension = " + std::to_string(static_cast<long long>(dimension)) +
                                ": unknown value; allowed 0 to " + std::to_string(pin_dimension_count - 1));
    }
    return values[joint][end][d];
}

double DimensionTolerance::standard_deviation() const {
    if (!(std::isfinite(tolerance) && tolerance >= 0.0)) {
        throw std::invalid_argument("tolerance = " + detail::format(tolerance) +
                                    ": must be non-negative and finite [m]");
    }
    detail::require_enum(distribution, Distribution::uniform, Distribution::normal, "distribution",
                         "uniform (0) or normal (1)");
    return distribution == Distribution::uniform ? tolerance / std::sqrt(3.0) : tolerance / 3.0;
}

std::size_t RangeSamples::valid_count() const {
    return static_cast<std::size_t>(std::count(status.begin(), status.end(), SampleStatus::valid));
}

PinDimensions perturbed_pin_dimensions(const PinDimensions& nominal, const PinTolerances& tolerances,
                                       std::uint64_t seed, std::size_t sample) {
    check_tolerances(nominal, tolerances);
    return draw(nominal, tolerances, mix64(seed), sample);
}

MonteCarloRanges monte_carlo_ranges(const Mechanism& m, const PinTolerances& tolerances, std::size_t samples,
                                    std::uint64_t seed, unsigned threads) {
    if (samples == 0 || samples > max_monte_carlo_samples) {
        throw std::invalid_argument("samples = " + std::to_string(samples) + ": must be 1 to " +
                                    std::to_string(max_monte_carlo_samples));
    }
    const unsigned wanted = detail::resolve_threads(threads);
    const PinDimensions nominal = pin_dimensions(m);
    check_tolerances(nominal, tolerances);
    const std::uint64_t key = mix64(seed);
    const CylinderSpec spec = m.cylinder();

    MonteCarloRanges out;
    out.samples = samples;
    out.dimensions.resize(samples * pin_dimension_count);
    double* dims = out.dimensions.data();
    evaluate_designs(samples, wanted, spec, {&out.steer, &out.rear_pitch, &out.front_pitch}, [&](std::size_t i) {
        const PinDimensions d = draw(nominal, tolerances, key, i);
        std::copy(d.begin(), d.end(), dims + i * pin_dimension_count);
        return d;
    });
    return out;
}

bool DesignRanges::valid(std::size_t i) const {
    if (i >= steer.status.size()) {
        throw std::out_of_range("design = " + std::to_string(i) +
                                ": must be below designs = " + std::to_string(steer.status.size()));
    }
    return steer.status.at(i) == SampleStatus::valid && rear_pitch.status.at(i) == SampleStatus::valid &&
           front_pitch.status.at(i) == SampleStatus::valid;
}

DesignRanges batch_ranges(const Mechanism& base, const double* dimensions, std::size_t designs, InvalidDesign invalid,
                          unsigned threads) {
    if (designs == 0 || designs > max_batch_designs) {
        throw std::invalid_argument("designs = " + std::to_string(designs) + ": must be 1 to " +
                                    std::to_string(max_batch_designs));
    }
    const unsigned wanted = detail::resolve_threads(threads);
    detail::require_enum(invalid, InvalidDesign::raise, InvalidDesign::return_nan, "invalid",
                         "raise (0) or return_nan (1)");
    for (std::size_t k = 0; k < designs * pin_dimension_count; ++k) {
        if (!std::isfinite(dimensions[k])) {
            detail::require_finite(dimensions[k], "dimensions[" + std::to_string(k / pin_dimension_count) + ", " +
                                                      std::to_string(k % pin_dimension_count) + "]");
        }
    }
    auto row = [dimensions](std::size_t i) {
        PinDimensions d;
        std::copy(dimensions + i * pin_dimension_count, dimensions + (i + 1) * pin_dimension_count, d.begin());
        return d;
    };
    DesignRanges out;
    out.designs = designs;
    evaluate_designs(designs, wanted, base.cylinder(), {&out.steer, &out.rear_pitch, &out.front_pitch}, row);
    if (invalid == InvalidDesign::raise) {
        for (std::size_t i = 0; i < designs; ++i) {
            if (out.valid(i)) continue;
            // The Mechanism's own message says what is wrong with the design.
            const std::string name = "dimensions[" + std::to_string(i) + "]: ";
            try {
                with_pin_dimensions(base, row(i));
            } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(name + e.what());
            }
            throw std::invalid_argument(name + "the design has no joint range around the neutral position");
        }
    }
    return out;
}

}  // namespace asmkin
