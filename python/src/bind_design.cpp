// Design tools: the pin dimensions as one vector, range-end sensitivities, the Monte Carlo tolerance
// analysis (tolerance.hpp), and joint_range() for the synthesis reports (joint_range.hpp). The rich result
// types (RangeSensitivity, ToleranceResult) are Python classes of asmkin.design, built here from arrays.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

#include "arrays.hpp"
#include "asmkin/tolerance.hpp"
#include "bindings.hpp"

namespace asmkin::python {

namespace {

std::string type_name(const py::handle& value) {
    return py::str(value.get_type().attr("__name__")).cast<std::string>();
}

// A Python integer in [lo, hi]; TypeError for a non-integer (bool included), ValueError outside.
unsigned long long to_integer(const py::object& value, const char* name, unsigned long long lo, unsigned long long hi,
                              const std::string& allowed) {
    if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__")) {
        throw py::type_error(std::string(name) + ": expected an integer, got " + type_name(value));
    }
    const py::int_ n = py::module_::import("operator").attr("index")(value);
    const py::int_ py_lo(lo), py_hi(hi);
    if (n < py_lo || n > py_hi) {
        throw py::value_error(std::string(name) + " = " + py::str(n).cast<std::string>() + ": must be " + allowed);
    }
    return n.cast<unsigned long long>();
}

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

unsigned to_threads(const py::object& threads) {
    if (threads.is_none()) return 0;
    return static_cast<unsigned>(
        to_integer(threads, "threads", 1, 1024, "1 to 1024, or None for every hardware thread"));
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

py::object range_samples(const RangeSamples& r) {
    py::array_t<std::uint8_t> status(static_cast<py::ssize_t>(r.status.size()));
    std::uint8_t* s = status.mutable_data();
    for (std::size_t i = 0; i < r.status.size(); ++i) s[i] = static_cast<std::uint8_t>(r.status[i]);
    return py::module_::import("asmkin.design")
        .attr("RangeSamples")(copy_array(r.lo), copy_array(r.hi), limit_codes(r.lo_limit), limit_codes(r.hi_limit),
                              status);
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
        py::arg("mechanism"),
        "The twelve pin dimensions (12,) float64 [m] in the order of PIN_DIMENSION_NAMES: steer ab, cd, ge, gf; "
        "rear_pitch ab, af, bc, cd, de; front_pitch ab, bc, ad.");
    m.def(
        "with_pin_dimensions",
        [](const Mechanism& mech, const py::object& dimensions) {
            return with_pin_dimensions(mech, to_dimensions(dimensions, "dimensions"));
        },
        py::arg("mechanism"), py::arg("dimensions"),
        "A copy of `mechanism` with the twelve pin dimensions (12,) [m] replaced; chain, cylinder and roll limits "
        "kept. ValueError as the Mechanism constructor (a dimension not positive, a neutral length outside a "
        "stroke).");

    m.def(
        "joint_range",
        [](const py::object& cylinders, const CylinderSpec& spec) {
            return joint_range(to_joint_cylinders(cylinders), spec);
        },
        py::arg("cylinders"), py::arg("spec"),
        "The range of a joint driven by `cylinders`, a sequence of (Cylinder, CylinderLinkage) pairs of type `spec` "
        "(section 5): walking out from θ = 0 on each side, the first angle at which a cylinder reaches a stroke limit "
        "or a dead centre. ValueError if a neutral length is not strictly inside the stroke.");

    m.def(
        "range_sensitivity",
        [](const Mechanism& mech) {
            const RangeSensitivity s = range_sensitivity(mech);
            py::array_t<double> values({range_joint_count, range_end_count, pin_dimension_count});
            double* v = values.mutable_data();
            for (std::size_t j = 0; j < range_joint_count; ++j)
                for (std::size_t e = 0; e < range_end_count; ++e)
                    for (std::size_t k = 0; k < pin_dimension_count; ++k)
                        v[(j * range_end_count + e) * pin_dimension_count + k] = s.values[j][e][k];
            return py::module_::import("asmkin.design").attr("RangeSensitivity")(values, mech.joint_ranges());
        },
        py::arg("mechanism"),
        "∂(range end)/∂(pin dimension) [rad/m] of every range end, in closed form (implicit differentiation of the "
        "limiting cylinder's l(θ_end)² = L², with the coefficients of eqs. (11), (12) corrected, (22), (25); "
        "docs/design.md). Returns an asmkin.design.RangeSensitivity: values (3, 2, 12), joints steer, rear_pitch, "
        "front_pitch × ends lo, hi × PIN_DIMENSION_NAMES. ValueError where an end is not differentiable (a stroke "
        "limit at a dead centre).");

    m.def(
        "perturbed_pin_dimensions",
        [](const py::object& nominal, const py::object& tolerances, const py::object& distribution,
           const py::object& seed, const py::object& sample) {
            const PinDimensions d = to_dimensions(nominal, "nominal");
            for (std::size_t j = 0; j < pin_dimension_count; ++j) {  // else a tolerance check would blame the tolerance
                detail::require_positive(d[j], "nominal[" + to_string(static_cast<PinDimension>(j)) + "]");
            }
            const PinTolerances t = to_tolerances(tolerances, distribution);
            const auto s = to_integer(seed, "seed", 0, std::numeric_limits<std::uint64_t>::max(), "0 to 2**64 - 1");
            const auto i = to_integer(sample, "sample", 0, std::numeric_limits<std::uint64_t>::max(), "0 to 2**64 - 1");
            return dimensions_array(perturbed_pin_dimensions(d, t, s, static_cast<std::size_t>(i)));
        },
        py::arg("nominal"), py::arg("tolerances"), py::arg("distribution") = "uniform", py::arg("seed") = 0,
        py::arg("sample") = 0,
        "The pin dimensions (12,) [m] of Monte Carlo sample `sample` drawn about `nominal` (12,): uniform on "
        "±tolerance (abs(d - nominal) <= tolerance holds as computed), or normal with σ = tolerance/3. A function "
        "of (seed, sample) alone (SplitMix64 at a position given by the sample and the dimension), so "
        "monte_carlo_ranges row i equals this for sample=i.");

    m.def(
        "monte_carlo_ranges",
        [](const Mechanism& mech, const py::object& tolerances, const py::object& distribution,
           const py::object& samples, const py::object& seed, const py::object& threads) {
            const PinTolerances t = to_tolerances(tolerances, distribution);
            const auto n = to_integer(samples, "samples", 1, max_monte_carlo_samples,
                                      "1 to " + std::to_string(max_monte_carlo_samples));
            const auto s = to_integer(seed, "seed", 0, std::numeric_limits<std::uint64_t>::max(), "0 to 2**64 - 1");
            const unsigned th = to_threads(threads);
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
            return py::module_::import("asmkin.design")
                .attr("ToleranceResult")(mech, tol, dist, sigma, s, dims, range_samples(mc.steer),
                                         range_samples(mc.rear_pitch), range_samples(mc.front_pitch));
        },
        py::arg("mechanism"), py::arg("tolerances"), py::arg("distribution") = "uniform", py::arg("samples") = 10000,
        py::arg("seed") = 0, py::arg("threads") = py::none(),
        "Monte Carlo tolerance analysis: the joint ranges (section 5) of `samples` designs whose pin dimensions "
        "deviate from those of `mechanism` (chain, cylinder type and roll limits kept). tolerances [m]: one number "
        "for every dimension, a mapping {'steer.ab': 1e-4, ...} (others exact), or 12 numbers in the order of "
        "PIN_DIMENSION_NAMES; each 0 ≤ tolerance < its dimension. distribution: 'uniform' (on ±tolerance) or "
        "'normal' (σ = tolerance/3), for all or as a mapping / 12 values. samples: 1 to 10**7. seed: 0 to 2**64 - 1; "
        "the result is the same bit for bit for a seed whatever `threads` (None: every hardware thread). Returns an "
        "asmkin.design.ToleranceResult; designs without a range for a joint (neutral outside the stroke, a "
        "dimension ≤ 0) are kept, with NaN ends and their status.");
}

}  // namespace asmkin::python
