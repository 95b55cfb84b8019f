// Design tools: the pin dimensions as one vector, range-end sensitivities, the Monte Carlo tolerance
// analysis (tolerance.hpp), joint_range() for the synthesis reports (joint_range.hpp), and the private
// batched linkage kernels of the synthesis. The kernels return plain arrays: the result types
// (RangeSensitivity, ToleranceResult) are Python classes of asmkin.design, built there.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "arrays.hpp"
#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"
#include "asmkin/tolerance.hpp"
#include "bindings.hpp"

namespace asmkin::python {

namespace {

std::string names_list() {
    std::string out;
    for (std::size_t j = 0; j < pin_dimension_count; ++j)
        out += (j ? ", " : "") + to_string(static_cast<PinDimension>(j));
    return out;
}

// A key of a per-dimension mapping: a PinDimension or its name ("steer.ab").
std::size_t dimension_index(const py::handle& key, const char* arg) {
    if (py::isinstance<PinDimension>(key)) return static_cast<std::size_t>(key.cast<PinDimension>());
    if (py::isinstance<py::str>(key)) {
        const auto k = key.cast<std::string>();
        for (std::size_t j = 0; j < pin_dimension_count; ++j) {
            if (to_string(static_cast<PinDimension>(j)) == k) return j;
        }
        throw py::value_error(std::string(arg) + ": unknown pin dimension '" + k + "'; the dimensions are " +
                              names_list());
    }
    throw py::type_error(std::string(arg) + ": keys must be PinDimension values or names such as 'steer.ab', got " +
                         type_name(key));
}

bool is_mapping(const py::handle& value) {
    return py::isinstance(value, py::module_::import("collections.abc").attr("Mapping"));
}

double to_real(const py::handle& value, const std::string& name) {
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) || py::hasattr(value, "__float__"))) {
        throw py::type_error(name + ": expected a number [m], got " + type_name(value));
    }
    return value.cast<double>();
}

Distribution to_distribution(const py::handle& value, const std::string& name) {
    if (py::isinstance<Distribution>(value)) return value.cast<Distribution>();
    if (py::isinstance<py::str>(value)) {
        const auto s = value.cast<std::string>();
        if (s == "uniform") return Distribution::uniform;
        if (s == "normal") return Distribution::normal;
        throw py::value_error(name + " = '" + s + "': must be 'uniform' or 'normal'");
    }
    throw py::type_error(name + ": expected 'uniform', 'normal' or a Distribution, got " + type_name(value));
}

// tolerances: one number for every dimension, a mapping {dimension: tolerance} (others 0), or 12 numbers.
// distribution: one value for every dimension, a mapping (others uniform), or 12 values.
PinTolerances to_tolerances(const py::object& tolerances, const py::object& distribution) {
    PinTolerances out;
    if (is_mapping(tolerances)) {
        for (auto item : tolerances.cast<py::dict>()) {
            const std::size_t j = dimension_index(item.first, "tolerances");
            out[j].tolerance = to_real(item.second, "tolerances[" + to_string(static_cast<PinDimension>(j)) + "]");
        }
    } else {
        const py::array_t<double> a = as_real_array(tolerances, "tolerances");
        if (a.ndim() == 0) {
            for (DimensionTolerance& d : out) d.tolerance = *a.data();
        } else if (a.ndim() == 1 && a.shape(0) == static_cast<py::ssize_t>(pin_dimension_count)) {
            for (std::size_t j = 0; j < pin_dimension_count; ++j) out[j].tolerance = a.at(static_cast<py::ssize_t>(j));
        } else {
            throw py::value_error(
                "tolerances: expected a number, a mapping {dimension: tolerance} or 12 numbers in the "
                "order " +
                names_list() + "; got shape " + py::str(a.attr("shape")).cast<std::string>());
        }
    }
    if (is_mapping(distribution)) {
        for (auto item : distribution.cast<py::dict>()) {
            const std::size_t j = dimension_index(item.first, "distribution");
            out[j].distribution =
                to_distribution(item.second, "distribution[" + to_string(static_cast<PinDimension>(j)) + "]");
        }
    } else if (py::isinstance<py::str>(distribution) || py::isinstance<Distribution>(distribution)) {
        const Distribution d = to_distribution(distribution, "distribution");
        for (DimensionTolerance& t : out) t.distribution = d;
    } else {
        if (!py::isinstance<py::sequence>(distribution)) {
            throw py::type_error("distribution: expected 'uniform', 'normal', a mapping or 12 values, got " +
                                 type_name(distribution));
        }
        const auto s = distribution.cast<py::sequence>();
        if (s.size() != pin_dimension_count) {
            throw py::value_error("distribution: expected 12 values in the order " + names_list() + ", got " +
                                  std::to_string(s.size()));
        }
        for (std::size_t j = 0; j < pin_dimension_count; ++j) {
            out[j].distribution = to_distribution(s[j], "distribution[" + std::to_string(j) + "]");
        }
    }
    return out;
}

py::array_t<double> dimensions_array(const PinDimensions& d) { return copy_array(d); }

PinDimensions to_dimensions(const py::object& value, const char* name) {
    py::array_t<double> a = as_real_array(value, name);
    if (a.ndim() != 1 || a.shape(0) != static_cast<py::ssize_t>(pin_dimension_count)) {
        throw py::value_error(std::string(name) + ": expected 12 dimensions [m] in the order " + names_list());
    }
    PinDimensions d;
    for (std::size_t j = 0; j < pin_dimension_count; ++j) d[j] = a.at(static_cast<py::ssize_t>(j));
    return d;
}

// Limit codes: 3·cylinder + kind, −1 where the sample has no range.
py::array_t<std::int8_t> limit_codes(const std::vector<std::optional<RangeLimit>>& limits) {
    py::array_t<std::int8_t> out(static_cast<py::ssize_t>(limits.size()));
    std::int8_t* o = out.mutable_data();
    for (std::size_t i = 0; i < limits.size(); ++i) {
        o[i] = limits[i] ? static_cast<std::int8_t>(3 * static_cast<int>(limits[i]->cylinder) +
                                                    static_cast<int>(limits[i]->kind))
                         : std::int8_t{-1};
    }
    return out;
}

// (lo, hi, lo_limit, hi_limit, status): the fields of asmkin.design.RangeSamples, in its order.
py::tuple range_samples(const RangeSamples& r) {
    py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(r.status.size()));
    std::uint8_t* s = status.mutable_data();
    for (std::size_t i = 0; i < r.status.size(); ++i) s[i] = static_cast<std::uint8_t>(r.status[i]);
    return py::make_tuple(copy_array(r.lo), copy_array(r.hi), limit_codes(r.lo_limit), limit_codes(r.hi_limit), status);
}

std::vector<JointCylinder> to_joint_cylinders(const py::object& cylinders) {
    if (!py::isinstance<py::sequence>(cylinders) || py::isinstance<py::str>(cylinders)) {
        throw py::type_error("cylinders: expected a sequence of (Cylinder, CylinderLinkage) pairs, got " +
                             type_name(cylinders));
    }
    std::vector<JointCylinder> out;
    const auto s = cylinders.cast<py::sequence>();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const py::object item = s[i];
        const std::string name = "cylinders[" + std::to_string(i) + "]";
        if (!py::isinstance<py::sequence>(item) || py::len(item) != 2 || !py::isinstance<Cylinder>(item[py::int_(0)]) ||
            !py::isinstance<CylinderLinkage>(item[py::int_(1)])) {
            throw py::type_error(name + ": expected a (Cylinder, CylinderLinkage) pair, got " + type_name(item));
        }
        const auto c = item[py::int_(0)].cast<Cylinder>();
        detail::require_enum(c, Cylinder::steer_right, Cylinder::front_pitch, (name + "[0]").c_str(),
                             "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
        out.push_back({c, item[py::int_(1)].cast<CylinderLinkage>()});
    }
    return out;
}

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The linkage of cylinder `c` of one candidate geometry, its pin dimensions `d` in the order of the
// geometry's fields; throws std::invalid_argument as the geometry and CylinderLinkage do.
CylinderLinkage candidate_linkage(Cylinder c, const double* d) {
    switch (c) {
        case Cylinder::steer_right: return SteerGeometry{d[0], d[1], d[2], d[3]}.right_linkage();
        case Cylinder::steer_left: return SteerGeometry{d[0], d[1], d[2], d[3]}.left_linkage();
        case Cylinder::rear_pitch: return RearPitchGeometry{d[0], d[1], d[2], d[3], d[4]}.linkage();
        case Cylinder::front_pitch: return FrontPitchGeometry{d[0], d[1], d[2]}.linkage();
    }
    throw std::invalid_argument("cylinder: unknown");
}

py::ssize_t field_count(Cylinder c) {
    switch (c) {
        case Cylinder::steer_right:
        case Cylinder::steer_left: return 4;
        case Cylinder::rear_pitch: return 5;
        case Cylinder::front_pitch: return 3;
    }
    return 0;
}

// (…, 3) coefficients (k0, kc, ks) [m²] of cylinder `c` of every candidate geometry in `dims` (…, fields)
// [m]; NaN where the geometry has no linkage (a dimension not positive, the neutral position a dead centre).
py::array_t<double> linkage_coefficients(Cylinder c, const py::object& dims) {
    detail::require_enum(c, Cylinder::steer_right, Cylinder::front_pitch, "cylinder",
                         "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
    const py::ssize_t fields = field_count(c);
    const Broadcast b = broadcast({{"dims", dims, 1, fields}});
    py::array_t<double> out = new_array(b.shape, {3});
    const double* d = b.data(0);
    double* o = out.mutable_data();
    {
        py::gil_scoped_release release;
        for (std::size_t i = 0; i < b.count; ++i) {
            try {
                const CylinderLinkage L = candidate_linkage(c, d + i * static_cast<std::size_t>(fields));
                o[3 * i] = L.k0(), o[3 * i + 1] = L.kc(), o[3 * i + 2] = L.ks();
            } catch (const std::invalid_argument&) {
                o[3 * i] = o[3 * i + 1] = o[3 * i + 2] = nan;
            }
        }
    }
    return out;
}

// f(linkage, x, out) over the broadcast of the coefficients k (…, 3) [m²] and x (…), `width` values each;
// NaN where k is not a linkage or f refuses x (std::domain_error, std::invalid_argument). A linkage is built
// once for a run of equal coefficients, as broadcasting k (n, 1, 3) against x (m,) gives.
template <class F>
py::array_t<double> linkage_map(const py::object& k, const py::object& x, const char* x_name, py::ssize_t width, F f) {
    const Broadcast b = broadcast({{"k", k, 1, 3}, {x_name, x}});
    py::array_t<double> out = width == 1 ? new_array(b.shape, {}) : new_array(b.shape, {width});
    const double* kp = b.data(0);
    const double* xp = b.data(1);
    double* o = out.mutable_data();
    {
        py::gil_scoped_release release;
        std::optional<CylinderLinkage> L;
        const double* last = nullptr;
        for (std::size_t i = 0; i < b.count; ++i) {
            const double* ki = kp + 3 * i;
            if (last == nullptr || !std::equal(ki, ki + 3, last)) {
                L.reset();
                if (std::isfinite(ki[0]) && std::isfinite(ki[1]) && std::isfinite(ki[2])) {  // NaN: no linkage
                    try {
                        L.emplace(ki[0], ki[1], ki[2]);
                    } catch (const std::invalid_argument&) {
                    }
                }
                last = ki;
            }
            double* oi = o + static_cast<std::size_t>(width) * i;
            // A value f would refuse is marked before the call where that is cheap (f returns false, or
            // non-finite x): a throw for each of many candidates costs more than the rest of the loop.
            if (!L || !std::isfinite(xp[i])) {
                std::fill(oi, oi + width, nan);
                continue;
            }
            try {
                if (!f(*L, xp[i], oi)) std::fill(oi, oi + width, nan);
            } catch (const std::domain_error&) {
                std::fill(oi, oi + width, nan);
            } catch (const std::invalid_argument&) {
                std::fill(oi, oi + width, nan);
            }
        }
    }
    return out;
}

// linkage_map of a CylinderLinkage method of θ: one value for each linkage and angle.
template <double (CylinderLinkage::*F)(double) const>
py::array_t<double> theta_map(const py::object& k, const py::object& theta) {
    return linkage_map(k, theta, "theta", 1, [](const CylinderLinkage& L, double t, double* o) {
        *o = (L.*F)(t);
        return true;
    });
}

}  // namespace

void bind_design(py::module_& m) {
    py::enum_<PinDimension> dim(
        m, "PinDimension", "The twelve pin dimensions of the three linkages, in the order of their geometry fields.");
    for (std::size_t j = 0; j < pin_dimension_count; ++j) {
        const auto d = static_cast<PinDimension>(j);
        std::string name = to_string(d);
        name.replace(name.find('.'), 1, "_");
        dim.value(name.c_str(), d);
    }
    py::tuple names(pin_dimension_count);
    for (std::size_t j = 0; j < pin_dimension_count; ++j) names[j] = to_string(static_cast<PinDimension>(j));
    m.attr("PIN_DIMENSION_NAMES") = names;

    py::enum_<Distribution>(m, "Distribution", "How a pin dimension deviates from its nominal value d.")
        .value("uniform", Distribution::uniform, "Uniform on [d − tolerance, d + tolerance]: σ = tolerance/√3.")
        .value("normal", Distribution::normal, "Normal about d, σ = tolerance/3 (±tolerance holds 99.73 % of parts).");

    py::enum_<SampleStatus>(m, "SampleStatus", "Why a Monte Carlo design has no range for a joint.")
        .value("valid", SampleStatus::valid, "The joint has a range.")
        .value("nonpositive_dimension", SampleStatus::nonpositive_dimension,
               "A perturbed dimension of the joint's linkage is ≤ 0 (normal draws only).")
        .value("neutral_outside_stroke", SampleStatus::neutral_outside_stroke,
               "A cylinder of the joint has its neutral length l(0) outside the open stroke.")
        .value("neutral_dead_centre", SampleStatus::neutral_dead_centre, "A cylinder of the joint has ks = 0.");

    m.def(
        "pin_dimensions", [](const Mechanism& mech) { return dimensions_array(pin_dimensions(mech)); },
        py::arg("mechanism"), R"pbdoc(The twelve pin dimensions of a design as one vector.

Parameters
----------
mechanism : Mechanism
    The design.

Returns
-------
numpy.ndarray
    (12,) float64 [m] in the order of PIN_DIMENSION_NAMES: steer ab, cd, ge, gf (Fig. 4(b)); rear_pitch
    ab, af, bc, cd, de (Fig. 6); front_pitch ab, bc, ad (Fig. 7).

Raises
------
TypeError
    `mechanism` is not a Mechanism ("incompatible function arguments").
)pbdoc");
    m.def(
        "with_pin_dimensions",
        [](const Mechanism& mech, const py::object& dimensions) {
            return with_pin_dimensions(mech, to_dimensions(dimensions, "dimensions"));
        },
        py::arg("mechanism"), py::arg("dimensions"), R"pbdoc(A copy of a design with its twelve pin dimensions replaced.

Parameters
----------
mechanism : Mechanism
    The design; its chain, cylinder type and roll limits are kept.
dimensions : array_like
    (12,) pin dimensions [m] in the order of PIN_DIMENSION_NAMES (integer or floating dtype).

Returns
-------
Mechanism
    The new design.

Raises
------
TypeError
    `mechanism` not a Mechanism; `dimensions` of a bool, complex, object or string dtype.
ValueError
    `dimensions` not of shape (12,); as the Mechanism constructor: a dimension not positive and finite, a
    neutral length outside a stroke.
)pbdoc");

    m.def(
        "joint_range",
        [](const py::object& cylinders, const CylinderSpec& spec) {
            return joint_range(to_joint_cylinders(cylinders), spec);
        },
        py::arg("cylinders"), py::arg("spec"), R"pbdoc(The range of a joint driven by some cylinders (section 5).

Walking out from θ = 0 on each side, the first angle at which a cylinder reaches a stroke limit or a dead
centre of its l(θ)² = k0 + kc cos θ + ks sin θ (eqs. (11), (12), (22), (25)).

Parameters
----------
cylinders : sequence of (Cylinder, CylinderLinkage)
    The joint's cylinders, each with its linkage; at least one.
spec : CylinderSpec
    The type of every cylinder (stroke limits [m]).

Returns
-------
JointRange
    The range (lo, hi) [rad] and the RangeLimit (cylinder, kind) ending each side.

Raises
------
TypeError
    `cylinders` not a sequence of (Cylinder, CylinderLinkage) pairs; `spec` not a CylinderSpec.
ValueError
    No cylinders; a neutral length not strictly inside the stroke.
)pbdoc");

    m.def(
        "_range_sensitivity",
        [](const Mechanism& mech) {
            const RangeSensitivity s = range_sensitivity(mech);
            py::array_t<double> values({range_joint_count, range_end_count, pin_dimension_count});
            double* v = values.mutable_data();
            for (std::size_t j = 0; j < range_joint_count; ++j)
                for (std::size_t e = 0; e < range_end_count; ++e)
                    for (std::size_t k = 0; k < pin_dimension_count; ++k)
                        v[(j * range_end_count + e) * pin_dimension_count + k] = s.values[j][e][k];
            return values;
        },
        py::arg("mechanism"), "Private kernel of asmkin.design.range_sensitivity: the (3, 2, 12) values [rad/m].");

    m.def(
        "perturbed_pin_dimensions",
        [](const py::object& nominal, const py::object& tolerances, const py::object& distribution,
           const py::object& seed, const py::object& sample) {
            const PinDimensions d = to_dimensions(nominal, "nominal");
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {  // else a tolerance check would blame the tolerance
                detail::require_positive(d[j], "nominal[" + to_string(static_cast<PinDimension>(j)) + "]");
            }
            const PinTolerances t = to_tolerances(tolerances, distribution);
            const auto s = to_integer<std::uint64_t>(seed, "seed", 0, std::numeric_limits<std::uint64_t>::max());
            const auto i = to_integer<std::uint64_t>(sample, "sample", 0, std::numeric_limits<std::uint64_t>::max());
            return dimensions_array(perturbed_pin_dimensions(d, t, s, static_cast<std::size_t>(i)));
        },
        py::arg("nominal"), py::arg("tolerances"), py::arg("distribution") = "uniform", py::arg("seed") = 0,
        py::arg("sample") = 0, R"pbdoc(The pin dimensions of one Monte Carlo sample.

A function of (seed, sample) alone (SplitMix64 at a position given by the sample and the dimension), so
row i of ``monte_carlo_ranges(...).dimensions`` equals this for ``sample=i``.

Parameters
----------
nominal : array_like
    (12,) nominal pin dimensions [m] in the order of PIN_DIMENSION_NAMES, each positive and finite.
tolerances : float, mapping or array_like (12,)
    Tolerance of each dimension [m]: one number for all, a mapping ``{"steer.ab": 1e-4, ...}`` (others
    exact), or 12 numbers; each 0 <= tolerance < its dimension.
distribution : {"uniform", "normal"}, Distribution, mapping or sequence of 12, default "uniform"
    Uniform on ±tolerance (``abs(d - nominal) <= tolerance`` holds as computed), or normal with
    σ = tolerance/3; for all dimensions, as a mapping (others uniform) or as 12 values.
seed : int, default 0
    0 to 2**64 - 1.
sample : int, default 0
    The sample's index, 0 to 2**64 - 1.

Returns
-------
numpy.ndarray
    (12,) float64 perturbed dimensions [m].

Raises
------
TypeError
    `seed` or `sample` not an integer; a tolerance not a number, a key not a dimension; a distribution of
    the wrong type.
ValueError
    `nominal` not (12,) or a dimension not positive; a tolerance NaN, negative, infinite or not less than
    its dimension; tolerances or distribution of the wrong shape or an unknown name; `seed` or `sample` out
    of range.
)pbdoc");

    m.def(
        "_monte_carlo_ranges",
        [](const Mechanism& mech, const py::object& tolerances, const py::object& distribution,
           const py::object& samples, const py::object& seed, const py::object& threads) {
            const PinTolerances t = to_tolerances(tolerances, distribution);
            const auto n = to_integer<std::size_t>(samples, "samples", 1, max_monte_carlo_samples);
            const auto s = to_integer<std::uint64_t>(seed, "seed", 0, std::numeric_limits<std::uint64_t>::max());
            const unsigned th = to_thread_count(threads);
            MonteCarloRanges mc;
            {
                py::gil_scoped_release release;
                mc = monte_carlo_ranges(mech, t, static_cast<std::size_t>(n), s, th);
            }
            py::array_t<double> dims({mc.samples, pin_dimension_count});
            std::copy(mc.dimensions.begin(), mc.dimensions.end(), dims.mutable_data());
            py::array_t<double> tol(pin_dimension_count), sigma(pin_dimension_count);
            py::tuple dist(pin_dimension_count);
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {
                tol.mutable_at(j) = t[j].tolerance;
                sigma.mutable_at(j) = t[j].standard_deviation();
                dist[j] = to_string(t[j].distribution);
            }
            return py::make_tuple(tol, dist, sigma, py::int_(s), dims, range_samples(mc.steer),
                                  range_samples(mc.rear_pitch), range_samples(mc.front_pitch));
        },
        py::arg("mechanism"), py::arg("tolerances"), py::arg("distribution"), py::arg("samples"), py::arg("seed"),
        py::arg("threads"),
        "Private kernel of asmkin.design.monte_carlo_ranges: (tolerances (12,), distribution (12 names), sigma "
        "(12,), seed, dimensions (N, 12), then (lo, hi, lo_limit, hi_limit, status) of steer, rear_pitch and "
        "front_pitch).");

    m.def(
        "_batch_ranges",
        [](const Mechanism& base, const py::object& dimensions, const std::string& invalid, const py::object& threads) {
            const unsigned th = to_thread_count(threads);
            if (invalid != "raise" && invalid != "nan") {
                throw py::value_error("invalid = '" + invalid + "': must be 'raise' or 'nan'");
            }
            // C-contiguous: the core reads the rows in place.
            const py::array_t<double, py::array::c_style | py::array::forcecast> d =
                as_real_array(dimensions, "dimensions");
            if (d.ndim() != 2 || d.shape(1) != static_cast<py::ssize_t>(pin_dimension_count) || d.shape(0) == 0) {
                throw py::value_error(
                    "dimensions: expected shape (N, 12), N ≥ 1, the pin dimensions [m] in the order " + names_list() +
                    "; got shape " + py::str(d.attr("shape")).cast<std::string>());
            }
            DesignRanges r;
            {
                py::gil_scoped_release release;
                r = batch_ranges(base, d.data(), static_cast<std::size_t>(d.shape(0)),
                                 invalid == "raise" ? InvalidDesign::raise : InvalidDesign::return_nan, th);
            }
            return py::make_tuple(range_samples(r.steer), range_samples(r.rear_pitch), range_samples(r.front_pitch));
        },
        py::arg("base"), py::arg("dimensions"), py::arg("invalid"), py::arg("threads"),
        "Private kernel of asmkin.design.batch_ranges: (lo, hi, lo_limit, hi_limit, status) of steer, rear_pitch "
        "and front_pitch for the designs `dimensions` (N, 12) [m].");

    // The synthesis's linkage kernels: N candidate designs at once, the loop in C++ without the GIL.
    m.def("_linkage_coefficients", &linkage_coefficients, py::arg("cylinder"), py::arg("dims"),
          "Private: (..., 3) coefficients (k0, kc, ks) [m^2] of `cylinder` of the geometries `dims` (..., fields) [m] "
          "(eqs. (11), (12) corrected, (22), (25)); NaN rows where a geometry has no linkage.");
    m.def("_linkage_lengths", &theta_map<&CylinderLinkage::length>, py::arg("k"), py::arg("theta"),
          "Private: l(theta) [m] of the linkages k (..., 3) broadcast against theta (...) [rad]; NaN where refused.");
    m.def("_linkage_moment_arms", &theta_map<&CylinderLinkage::moment_arm>, py::arg("k"), py::arg("theta"),
          "Private: dl/dtheta [m/rad] of the linkages k (..., 3) broadcast against theta (...) [rad]; NaN where "
          "refused.");
    m.def(
        "_linkage_angles",
        [](const py::object& k, const py::object& length) {
            return linkage_map(k, length, "length", 1, [](const CylinderLinkage& L, double l, double* o) {
                // Past the reach by more than 1e-6 of the longest length: refused without a
                // throw; nearer, angle() decides (it allows for rounding at the dead centres).
                const double margin = 1e-6 * L.max_length();
                if (l < L.min_length() - margin || l > L.max_length() + margin) return false;
                *o = L.angle(l);
                return true;
            });
        },
        py::arg("k"), py::arg("length"),
        "Private: the angle [rad] on the neutral branch at which each linkage k (..., 3) has `length` (...) [m]; "
        "NaN where it does not reach it.");
    m.def(
        "_linkage_branches",
        [](const py::object& k) {
            return linkage_map(k, py::float_(0.0), "k", 2, [](const CylinderLinkage& L, double, double* o) {
                const AngleInterval b = L.branch();
                o[0] = b.lo, o[1] = b.hi;
                return true;
            });
        },
        py::arg("k"),
        "Private: (..., 2) neutral branch (lo, hi) [rad] between the dead centres of each linkage k (..., 3); NaN "
        "where k is not a linkage.");
}

}  // namespace asmkin::python
