#pragma once
// Tolerance analysis of the pin dimensions (not in the paper, which gives no dimensions): how far each end
// of the joint ranges of section 5 moves when the twelve pin dimensions of the three linkages deviate from
// their nominal values.
//
//   * range_sensitivity: ∂(range end)/∂(dimension) [rad/m] in closed form, by implicit differentiation of
//     the limiting cylinder's l(θ_end; d)² = L² (docs/design.md derives it);
//   * monte_carlo_ranges: the ranges of N randomly perturbed designs in one call, threaded, the same bit
//     for bit for a given seed whatever the thread count (a counter-based generator: every random number
//     is a function of the seed, the sample and the dimension alone);
//   * batch_ranges: the ranges of N given designs (a design sweep), on the same evaluation as the Monte
//     Carlo samples.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asmkin/joint_range.hpp"
#include "asmkin/mechanism.hpp"
#include "asmkin/threads.hpp"

namespace asmkin {

// The pin dimensions of the three linkages, in the order of their fields (steer_linkage.hpp,
// rear_pitch_linkage.hpp, front_pitch_linkage.hpp).
enum class PinDimension {
    steer_ab,        // SteerGeometry::ab, l_AB of Fig. 4(b)
    steer_cd,        // SteerGeometry::cd
    steer_ge,        // SteerGeometry::ge
    steer_gf,        // SteerGeometry::gf
    rear_pitch_ab,   // RearPitchGeometry::ab, l_AB of Fig. 6
    rear_pitch_af,   // RearPitchGeometry::af
    rear_pitch_bc,   // RearPitchGeometry::bc
    rear_pitch_cd,   // RearPitchGeometry::cd
    rear_pitch_de,   // RearPitchGeometry::de
    front_pitch_ab,  // FrontPitchGeometry::ab, l_AB of Fig. 7
    front_pitch_bc,  // FrontPitchGeometry::bc
    front_pitch_ad,  // FrontPitchGeometry::ad
};

inline constexpr std::size_t pin_dimension_count = 12;  // the number of PinDimension values

// "steer.ab", "rear_pitch.af", "front_pitch.ad", ...: the Mechanism field and the geometry field.
std::string to_string(PinDimension dimension);

// The twelve pin dimensions [m], indexed by PinDimension.
using PinDimensions = std::array<double, pin_dimension_count>;

// The pin dimensions of `mechanism` [m].
PinDimensions pin_dimensions(const Mechanism& mechanism);

// `mechanism` with its pins replaced by `dimensions` (chain, cylinder and roll limits kept). Throws
// std::invalid_argument as the Mechanism constructor does (a dimension not positive, a neutral length
// outside a stroke).
Mechanism with_pin_dimensions(const Mechanism& mechanism, const PinDimensions& dimensions);

// ---- sensitivity -------------------------------------------------------------------------------------

// The actuated joints in the order of JointRanges, and the ends of a range.
inline constexpr std::size_t range_joint_count = 3;  // 0 steer φ, 1 rear pitch θr, 2 front pitch θf
inline constexpr std::size_t range_end_count = 2;    // 0 lo, 1 hi

// d(range end)/d(pin dimension) [rad/m]: values[joint][end][dimension], joint and end as above, dimension
// by PinDimension. An end depends only on the dimensions of its own linkage (the others give exactly 0).
struct RangeSensitivity {
    std::array<std::array<PinDimensions, range_end_count>, range_joint_count> values;  // [rad/m]

    // values[joint][end][dimension]. Throws std::out_of_range naming a joint, end or dimension out of range.
    double operator()(std::size_t joint, std::size_t end, PinDimension dimension) const;
};

// The sensitivity of every range end of `mechanism`. At an end reached by a cylinder at a stroke limit L,
// F(θ, d) = k0(d) + kc(d) cos θ + ks(d) sin θ − L² = 0 gives
//     ∂θ/∂d = −(∂k0/∂d + ∂kc/∂d cos θ + ∂ks/∂d sin θ) / (ks cos θ − kc sin θ);
// at a dead centre θ = δ + const with δ = atan2(ks, kc), ∂θ/∂d = (kc ∂ks/∂d − ks ∂kc/∂d) / (kc² + ks²).
// The coefficient derivatives are those of eqs. (11), (12) corrected, (22) and (25). Where two cylinders
// reach their limits at one angle (a kink of the range end), this is the derivative for the cylinder
// joint_range() reports. Throws std::domain_error if an end is a stroke limit at a dead centre at once,
// where the end is not differentiable.
RangeSensitivity range_sensitivity(const Mechanism& mechanism);

// ---- Monte Carlo -------------------------------------------------------------------------------------

// The distribution of a pin dimension about its nominal value.
enum class Distribution {
    uniform,  // uniform on [d − tolerance, d + tolerance]: standard deviation tolerance/√3
    normal,   // normal about d with standard deviation tolerance/3 (±tolerance holds 99.73 % of parts)
};

// "uniform", "normal".
std::string to_string(Distribution distribution);

// How one pin dimension d deviates from its nominal value.
struct DimensionTolerance {
    double tolerance = 0.0;  // [m], 0 ≤ tolerance < d
    Distribution distribution = Distribution::uniform;

    // The standard deviation of the dimension [m].
    double standard_deviation() const;
};

// The tolerances of the twelve pin dimensions, indexed by PinDimension.
using PinTolerances = std::array<DimensionTolerance, pin_dimension_count>;

// Why a sampled design has no range for a joint.
enum class SampleStatus : std::uint8_t {
    valid,                   // the joint has a range
    nonpositive_dimension,   // a perturbed dimension of the joint's linkage is ≤ 0 (normal draws only)
    neutral_outside_stroke,  // a cylinder of the joint has l(0) outside the open stroke, or at its end to
                             // rounding (joint_range refuses it): no range around 0
    neutral_dead_centre,     // a cylinder of the joint has ks = 0: θ = 0 is a dead centre
};

// "valid", "nonpositive_dimension", "neutral_outside_stroke", "neutral_dead_centre".
std::string to_string(SampleStatus status);

// The range of one joint over the samples. Where status[i] != valid: lo[i] = hi[i] = NaN and the limits are
// empty.
struct RangeSamples {
    std::vector<double> lo;                           // lower ends [rad], one per sample
    std::vector<double> hi;                           // upper ends [rad]
    std::vector<std::optional<RangeLimit>> lo_limit;  // what ends each range at lo
    std::vector<std::optional<RangeLimit>> hi_limit;  // what ends each range at hi
    std::vector<SampleStatus> status;                 // valid, or why there is no range

    // The number of samples with status valid.
    std::size_t valid_count() const;
};

// The result of monte_carlo_ranges: the perturbed pins and the three joints' ranges of every sample.
struct MonteCarloRanges {
    std::size_t samples = 0;         // the number of samples
    std::vector<double> dimensions;  // samples × pin_dimension_count, row-major: the perturbed pins [m]
    RangeSamples steer;              // φ
    RangeSamples rear_pitch;         // θr
    RangeSamples front_pitch;        // θf
};

// The most samples one call takes: beyond it a request is a mistake (about 2 GB of results), not a job.
inline constexpr std::size_t max_monte_carlo_samples = 10'000'000;

// The pin dimensions of sample `sample`: dimension j is nominal[j] + tolerances[j].tolerance·u with u
// uniform on [−1, 1), or nominal[j] + standard_deviation·z with z standard normal (Box–Muller). The random
// numbers are SplitMix64 (Steele, Lea & Flood 2014) evaluated at position (sample·12 + j)·2 + k, k ∈ {0, 1},
// of the stream keyed by `seed`: a function of (seed, sample, j) alone. A zero tolerance gives the nominal
// value exactly, and a uniform draw always satisfies |d[j] − nominal[j]| ≤ tolerance as computed in doubles
// (a sum rounded past the bound moves to the next double inward; docs/design.md). Throws
// std::invalid_argument as monte_carlo_ranges for bad tolerances.
PinDimensions perturbed_pin_dimensions(const PinDimensions& nominal, const PinTolerances& tolerances,
                                       std::uint64_t seed, std::size_t sample);

// The joint ranges (joint_range(), as Mechanism computes them) of `samples` designs with the pins of
// perturbed_pin_dimensions(pin_dimensions(mechanism), tolerances, seed, i), i = 0 … samples − 1; the chain,
// cylinder type and roll limits are those of `mechanism`. Sample i is the same whatever `threads` (0:
// num_threads(), threads.hpp). Throws std::invalid_argument naming the argument for samples outside
// [1, max_monte_carlo_samples], threads above max_threads, or a tolerance that is negative, not finite or not less
// than its nominal dimension ("tolerances[steer.ab] = -0.001: ...").
MonteCarloRanges monte_carlo_ranges(const Mechanism& mechanism, const PinTolerances& tolerances, std::size_t samples,
                                    std::uint64_t seed, unsigned threads = 0);

// ---- design sweeps -----------------------------------------------------------------------------------

// The ranges of a batch of given designs (batch_ranges), one RangeSamples per joint, as monte_carlo_ranges
// gives its samples'.
struct DesignRanges {
    std::size_t designs = 0;   // the number of designs
    RangeSamples steer;        // φ
    RangeSamples rear_pitch;   // θr
    RangeSamples front_pitch;  // θf

    // Whether design i has all three ranges, i.e. Mechanism accepts its pins (with the chain, cylinder and
    // roll limits of the base). Throws std::out_of_range for i ≥ designs.
    bool valid(std::size_t i) const;
};

// What batch_ranges does with a design that has no range for a joint.
enum class InvalidDesign {
    raise,       // throw std::invalid_argument for the first such design, naming its row
    return_nan,  // keep it: NaN ends, empty limits and its SampleStatus
};

// The most designs one batch_ranges call takes, as for monte_carlo_ranges.
inline constexpr std::size_t max_batch_designs = max_monte_carlo_samples;

// The joint ranges of `designs` designs whose pins are the rows of `dimensions` (designs × 12, row-major, in
// the order of PinDimension [m]); the chain, cylinder type and roll limits are those of `base`. Design i's
// ranges are those of with_pin_dimensions(base, row i).joint_ranges(), bit for bit, whatever `threads` (0:
// num_threads()). With InvalidDesign::raise, a design Mechanism refuses throws std::invalid_argument
// "dimensions[17]: " followed by the Mechanism's message. Throws std::invalid_argument naming the argument
// for designs outside [1, max_batch_designs], threads above max_threads, or a dimension that is not finite
// ("dimensions[17, 3] = inf: must be finite").
DesignRanges batch_ranges(const Mechanism& base, const double* dimensions, std::size_t designs,
                          InvalidDesign invalid = InvalidDesign::raise, unsigned threads = 0);

}  // namespace asmkin
