// Joint ranges (section 5) and the Mechanism: broadcasting batch calls over NumPy arrays, with the GIL
// released while the C++ core runs.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "asmkin/batch.hpp"
#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/detail/vector_trig.hpp"
#include "asmkin/jacobian.hpp"
#include "asmkin/mechanism.hpp"
#include "bindings.hpp"
#include "results.hpp"
#include "values.hpp"

namespace asmkin::python {

namespace {

std::string repr(const RangeLimit& l) {
    return "RangeLimit(cylinder=Cylinder." + to_string(l.cylinder) + ", kind=LimitKind." + to_string(l.kind) + ")";
}

std::string repr(const JointRange& r) {
    return "JointRange(lo=" + fmt(r.lo) + ", hi=" + fmt(r.hi) + ", lo_limit=" + repr(r.lo_limit) +
           ", hi_limit=" + repr(r.hi_limit) + ")";
}

// pybind11 enums take any int: a value outside the enumerators would print and compare as garbage.
RangeLimit checked_limit(Cylinder cylinder, LimitKind kind) {
    detail::require_enum(cylinder, Cylinder::steer_right, Cylinder::front_pitch, "cylinder",
                         "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
    detail::require_enum(kind, LimitKind::min_length, LimitKind::dead_centre, "kind",
                         "min_length (0), max_length (1) or dead_centre (2)");
    return RangeLimit{cylinder, kind};
}

RangeLimit to_range_limit(const py::handle& cylinder, const py::handle& kind) {
    return checked_limit(cylinder.cast<Cylinder>(), kind.cast<LimitKind>());
}

// An unpickled JointRange: (lo, hi, lo_limit, hi_limit), checked as joint_range() makes them.
JointRange to_joint_range(const py::tuple& t) {
    JointRange r{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<RangeLimit>(), t[3].cast<RangeLimit>()};
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo < 0.0 && 0.0 < r.hi)) {
        throw py::value_error("JointRange pickle: expected lo < 0 < hi, finite; got (" + fmt(r.lo) + ", " + fmt(r.hi) +
                              ")");
    }
    return r;
}

py::tuple joint_range_state(const JointRange& r) { return py::make_tuple(r.lo, r.hi, r.lo_limit, r.hi_limit); }

RollLimits to_roll_limits(const py::object& value) {
    if (py::isinstance<RollLimits>(value)) return value.cast<RollLimits>();
    py::array_t<double> a = as_real_array(value, "roll_limits");
    if (a.ndim() != 1 || a.shape(0) != 2) throw py::value_error("roll_limits: expected (lo, hi) [rad]");
    RollLimits r{a.at(0), a.at(1)};
    r.validate();
    return r;
}

// A RearPose becomes its 6 values, so that it can stand wherever a (..., 6) pose array can.
py::object pose_values(const py::object& rear_pose) {
    return py::isinstance<RearPose>(rear_pose) ? py::tuple(rear_pose) : rear_pose;
}

// The default roll limits: no stops, the full turn the geometry allows (the paper gives none; docs/workspace.md).
constexpr double pi = 3.14159265358979323846;
const RollLimits no_roll_stops{-pi, pi};

// The constructor's arguments, in order, and the type each takes.
struct Argument {
    const char* name;
    const char* type;
};
constexpr Argument arguments[] = {{"chain", "ChainLengths"},           {"steer", "SteerGeometry"},
                                  {"rear_pitch", "RearPitchGeometry"}, {"front_pitch", "FrontPitchGeometry"},
                                  {"cylinder", "CylinderSpec"},        {"roll_limits", "RollLimits"}};
constexpr std::size_t argument_count = std::size(arguments);

std::vector<std::string> argument_names() {
    std::vector<std::string> out;
    for (const Argument& a : arguments) out.emplace_back(a.name);
    return out;
}

// Why Mechanism(*args, **kwargs) does not match its signature: too many arguments, an unknown or repeated
// one, a missing one, or one of the wrong type (roll_limits: a RollLimits or (lo, hi)).
std::string constructor_error(const py::args& args, const py::kwargs& kwargs) {
    if (args.size() > argument_count) {
        return "Mechanism: takes at most 6 arguments (chain, steer, rear_pitch, front_pitch, cylinder, "
               "roll_limits), got " +
               std::to_string(args.size());
    }
    std::array<py::object, argument_count> given;
    for (std::size_t k = 0; k < args.size(); ++k) given[k] = args[k];
    for (auto item : kwargs) {
        const std::string key = py::str(item.first);
        std::size_t k = 0;
        while (k < argument_count && key != arguments[k].name) ++k;
        if (k == argument_count) {
            return "Mechanism: unexpected argument '" + key + "'" + did_you_mean(key, argument_names()) +
                   "; the arguments are chain, steer, rear_pitch, front_pitch, cylinder, roll_limits";
        }
        if (given[k]) return "Mechanism: argument '" + key + "' given twice (by position and by name)";
        given[k] = py::reinterpret_borrow<py::object>(item.second);
    }
    // The bound classes of the typed arguments, in order (roll_limits takes any (lo, hi)).
    const py::type types[] = {py::type::of<ChainLengths>(), py::type::of<SteerGeometry>(),
                              py::type::of<RearPitchGeometry>(), py::type::of<FrontPitchGeometry>(),
                              py::type::of<CylinderSpec>()};
    for (std::size_t k = 0; k < argument_count; ++k) {
        const Argument& a = arguments[k];
        if (!given[k]) {
            if (k + 1 == argument_count) continue;  // roll_limits has a default
            return std::string("Mechanism: missing argument '") + a.name + "' (a " + a.type + ")";
        }
        if (k + 1 < argument_count && !py::isinstance(given[k], types[k])) {
            return std::string(a.name) + ": expected a " + a.type + ", got " + type_name(given[k]);
        }
    }
    return "Mechanism: incompatible arguments";  // unreachable: the typed overload takes what passes above
}

Mechanism rebuild(const Mechanism& m, const py::dict& changes) {
    auto get = [&](const char* key, auto current) {
        using T = decltype(current);
        if (!changes.contains(key)) return current;
        py::object value = changes[key];
        if (!py::isinstance<T>(value)) {
            throw py::type_error(std::string(key) + ": expected " + type_name(py::cast(current)) + ", got " +
                                 type_name(value));
        }
        return value.cast<T>();
    };
    const RollLimits roll = changes.contains("roll_limits") ? to_roll_limits(changes["roll_limits"]) : m.roll_limits();
    for (auto item : changes) {
        const std::string key = py::str(item.first);
        if (key != "chain" && key != "steer" && key != "rear_pitch" && key != "front_pitch" && key != "cylinder" &&
            key != "roll_limits") {
            throw py::type_error("replace() got an unexpected keyword argument '" + key +
                                 "'; the fields are chain, steer, rear_pitch, front_pitch, cylinder, roll_limits");
        }
    }
    return Mechanism(get("chain", m.chain()), get("steer", m.steer()), get("rear_pitch", m.rear_pitch()),
                     get("front_pitch", m.front_pitch()), get("cylinder", m.cylinder()), roll);
}

// __len__, __getitem__ and __iter__ of a struct that reads as the pair (lo, hi), and its eq_repr.
template <class T, class Repr>
py::class_<T>& lo_hi_pair(py::class_<T>& cls, const char* class_name, Repr&& repr) {
    cls.def("__len__", [](const T&) { return 2; })
        .def("__getitem__",
             [class_name](const T& r, py::ssize_t i) {
                 if (i == 0 || i == -2) return r.lo;
                 if (i == 1 || i == -1) return r.hi;
                 throw py::index_error(std::string(class_name) + " index " + std::to_string(i) +
                                       " out of range: use 0 (lo) or 1 (hi)");
             })
        .def("__iter__", [](const T& r) { return py::iter(py::make_tuple(r.lo, r.hi)); });
    return eq_repr(cls, std::forward<Repr>(repr));
}

std::string shape_text(const std::vector<py::ssize_t>& shape) {
    return py::str(py::tuple(py::cast(shape))).cast<std::string>();
}

// The result array of a batch call: a new float64 array of shape `shape` + `core`, or the caller's
// `out`, which must be exactly that: a numpy.ndarray, float64, of that shape, C-contiguous, aligned and
// writeable. An input that shares memory with `out` is copied first, so that out= may alias an input.
py::array_t<double> result_array(const py::object& out, const std::vector<py::ssize_t>& shape,
                                 const std::vector<py::ssize_t>& core, Broadcast& b) {
    if (out.is_none()) return new_array(shape, core);
    std::vector<py::ssize_t> want = shape;
    want.insert(want.end(), core.begin(), core.end());
    const std::string required =
        "a C-contiguous, writeable numpy.ndarray of dtype float64 and shape " + shape_text(want);
    if (!py::isinstance<py::array>(out)) {
        throw py::type_error("out: expected " + required + ", got " + type_name(out));
    }
    auto a = py::reinterpret_borrow<py::array>(out);
    const std::vector<py::ssize_t> got(a.shape(), a.shape() + a.ndim());
    const std::string what = "out (shape " + shape_text(got) + ", dtype " + py::str(a.dtype()).cast<std::string>();
    if (!a.dtype().equal(py::dtype::of<double>())) throw py::type_error(what + "): expected " + required);
    if (got != want) throw py::value_error(what + "): wrong shape; expected " + required);
    if (!(a.flags() & py::array::c_style)) throw py::value_error(what + ") is not C-contiguous; expected " + required);
    if (!a.writeable()) throw py::value_error(what + ") is read-only; expected " + required);
    if (!out.attr("flags").attr("aligned").cast<bool>()) {
        throw py::value_error(what + ") is not aligned; expected " + required);
    }
    py::module_ np = py::module_::import("numpy");
    for (py::array_t<double>& input : b.arrays) {
        if (np.attr("may_share_memory")(out, input).cast<bool>()) input = np.attr("array")(input, "float64");
    }
    return py::reinterpret_borrow<py::array_t<double>>(out);
}

// forward(): broadcast the joints (and pose), run the kernel without the GIL into (..., 4, 4).
py::object forward_call(const Mechanism& self, const std::array<py::object, 4>& joints, const py::object& rear_pose,
                        Limits limits, const py::object& out, const py::object& threads) {
    const unsigned t = to_thread_count(threads);
    std::vector<ArrayArg> args{{"theta_r", joints[0]}, {"phi", joints[1]}, {"psi", joints[2]}, {"theta_f", joints[3]}};
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> result = result_array(out, b.shape, {4, 4}, b);
    double* o = result.mutable_data();
    const JointArrays q{b.data(0), b.data(1), b.data(2), b.data(3)};
    const double* pose = rear_pose.is_none() ? nullptr : b.data(4);
    {
        py::gil_scoped_release release;
        detail::forward_batch(self, q, pose, b.count, o, limits, t);
    }
    return std::move(result);
}

// wrt=: 'angles' or 'lengths' (JacobianWrt); TypeError for a non-str, ValueError for another string.
JacobianWrt to_wrt(const py::object& wrt) {
    return to_choice(wrt, "wrt", {"angles", "lengths"}) == 0 ? JacobianWrt::angles : JacobianWrt::lengths;
}

// jacobian(): broadcast the joints, run the kernel without the GIL into (..., 6, 4).
py::object jacobian_call(const Mechanism& self, const std::array<py::object, 4>& joints, JacobianWrt wrt, Limits limits,
                         const py::object& out, const py::object& threads) {
    const unsigned t = to_thread_count(threads);
    std::vector<ArrayArg> args{{"theta_r", joints[0]}, {"phi", joints[1]}, {"psi", joints[2]}, {"theta_f", joints[3]}};
    Broadcast b = broadcast(args);
    py::array_t<double> result = result_array(out, b.shape, {6, 4}, b);
    double* o = result.mutable_data();
    const JointArrays q{b.data(0), b.data(1), b.data(2), b.data(3)};
    {
        py::gil_scoped_release release;
        detail::jacobian_batch(self, q, b.count, o, wrt, limits, t);
    }
    return std::move(result);
}

// front_center() (point nullptr: O5), point_in_rear(), point_in_world(): (..., 3). `rear_pose` may be None; a
// given point may not (None is refused by its conversion, as for every other array argument).
py::object points_call(const Mechanism& self, const py::object* point, const std::array<py::object, 4>& joints,
                       const py::object& rear_pose, Limits limits, const py::object& out, const py::object& threads) {
    const unsigned t = to_thread_count(threads);
    std::vector<ArrayArg> args;  // in the order of the signature, which error messages follow
    if (point != nullptr) args.push_back({"point", *point, 1, 3});
    const std::size_t j = args.size();  // index of theta_r
    args.insert(args.end(), {{"theta_r", joints[0]}, {"phi", joints[1]}, {"psi", joints[2]}, {"theta_f", joints[3]}});
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> result = result_array(out, b.shape, {3}, b);
    double* o = result.mutable_data();
    const JointArrays q{b.data(j), b.data(j + 1), b.data(j + 2), b.data(j + 3)};
    const double* p = point == nullptr ? nullptr : b.data(0);
    const double* pose = rear_pose.is_none() ? nullptr : b.data(j + 4);
    {
        py::gil_scoped_release release;
        detail::points_batch(self, q, p, pose, b.count, o, limits, t);
    }
    return std::move(result);
}

using TransformBatch = void (*)(const Mechanism&, const JointArrays&, const double*, std::size_t, double*, Limits);

// frames(): broadcast the joints (and pose), run `batch` without the GIL into (..., core).
py::array_t<double> transforms(const Mechanism& self, const std::array<py::object, 4>& joints,
                               const py::object& rear_pose, Limits limits, std::vector<py::ssize_t> core,
                               TransformBatch batch) {
    std::vector<ArrayArg> args{{"theta_r", joints[0]}, {"phi", joints[1]}, {"psi", joints[2]}, {"theta_f", joints[3]}};
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> out = new_array(b.shape, std::move(core));
    double* o = out.mutable_data();
    const JointArrays q{b.data(0), b.data(1), b.data(2), b.data(3)};
    const double* pose = rear_pose.is_none() ? nullptr : b.data(4);
    py::gil_scoped_release release;
    batch(self, q, pose, b.count, o, limits);
    return out;
}

// The numpydoc pieces the batch methods share, in the order of their signatures.
constexpr const char* joints_doc = R"pbdoc(theta_r, phi, psi, theta_f : array_like of float, broadcast together
    Joint angles θr, φ, ψ, θf [rad]: scalars or arrays that broadcast together by NumPy's rules (integer and
    float dtypes are promoted to float64). Give all four, or `q`.
)pbdoc";

constexpr const char* rear_pose_doc = R"pbdoc(rear_pose : array_like of float, shape (..., 6), or RearPose, optional
    The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad] of eq. (1), broadcast with
    the angles; zeros if None.
)pbdoc";

constexpr const char* out_doc = R"pbdoc(out : numpy.ndarray of float64, optional
    None (a new array), or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result
    shape, which is filled and returned (it may be one of the inputs).
threads : int, optional
    None (the default thread count for batches of 32768 configurations or more, one below) or a count
    from 1 to 1024; the result is the same bit for bit whatever the count (docs/threads.md).
)pbdoc";

// The Raises section of the batch methods up to the end of the ValueError sentence; each completes it.
constexpr const char* raises_doc = R"pbdoc(
Raises
------
ValueError
    With limits='raise', for an angle outside its joint range or the roll limits, or not finite (with
    'ignore': not finite); for a non-finite rear pose or point (whatever `limits`), shapes that do not
    broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'. A batch names the
    element (phi[17]).)pbdoc";

constexpr const char* out_raises_doc = R"pbdoc( For `threads` outside 1 … 1024.
    Also for `out` of the wrong shape or layout (not C-contiguous, read-only, not aligned).
TypeError
    For an input of bool, complex, object or string dtype; for `out` not an ndarray or not float64; for
    `threads` not None or an integer; for both `q` and an angle, or neither; for `limits` not a str.
)pbdoc";

// The docstring of a batch method with out= and threads=, from its q parameter on: it returns an array of
// `shape`, `what` for each configuration.
std::string out_tail_doc(const char* shape, const char* what) {
    return std::string(q_doc) + limits_doc + out_doc + "\nReturns\n-------\nnumpy.ndarray of float64, shape " + shape +
           "\n    " + what + " for each configuration (... is the broadcast shape); `out` if given.\n" + raises_doc +
           out_raises_doc;
}

}  // namespace

void bind_mechanism(py::module_& m) {
    m.def(
        "_joint_angles",
        [](const py::object& theta_r, const py::object& phi, const py::object& psi, const py::object& theta_f,
           const py::object& q, bool neutral) {
            const std::array<py::object, 4> a = joint_arguments(theta_r, phi, psi, theta_f, q, neutral);
            return py::make_tuple(a[0], a[1], a[2], a[3]);
        },
        py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
        py::arg("theta_f") = py::none(), py::kw_only(), py::arg("q") = py::none(), py::arg("neutral") = false,
        R"pbdoc(
The joint angles (theta_r, phi, psi, theta_f) of a call from its separate angles or from q (..., 4).

The one splitter of the bindings (joint_arguments in python/src/arrays.cpp), for the Python layers that
take the joints (pins.mechanism_pins).

Parameters
----------
theta_r, phi, psi, theta_f : array_like of float or None
    The separate angles [rad].
q : array_like of float, shape (..., 4), optional
    The four angles as one array, instead.
neutral : bool, default False
    If True, a missing angle is 0; if False, it is an error.

Returns
-------
tuple of 4 array_like
    The angles; q's columns (views) when q is given.

Raises
------
TypeError
    For both `q` and an angle, a missing angle (not `neutral`), `q` of a non-real dtype.
ValueError
    For `q` not of shape (..., 4).
)pbdoc");
    m.attr("_docs") = py::dict(py::arg("limits") = limits_doc, py::arg("q") = q_doc);
    m.def(
        "_simd_backend", [] { return std::string(detail::to_string(detail::simd_backend())); },
        R"pbdoc(
The sin/cos path of the batch kernels (Mechanism.forward, front_center, point_in_rear, point_in_world).

The environment variable ASMKIN_SIMD, read once at the first batch call, can choose a narrower one
(docs/performance.md).

Returns
-------
str
    'avx512' or 'avx2' (vectorised FDLIBM kernels, chosen at run time from the CPU) or 'scalar' (libm).
)pbdoc");

    py::enum_<Cylinder> cylinder_enum(m, "Cylinder",
                                      "The cylinders: two steer (BC right, AD left), rear pitch (a pair), front pitch; "
                                      "taken by name too (\"rear_pitch\").");
    cylinder_enum.value("steer_right", Cylinder::steer_right, "Steer cylinder BC, right side (y < 0), Fig. 4(b).")
        .value("steer_left", Cylinder::steer_left, "Steer cylinder AD, left side (y > 0), Fig. 4(b).")
        .value("rear_pitch", Cylinder::rear_pitch, "The two rear pitch cylinders EF, Fig. 6.")
        .value("front_pitch", Cylinder::front_pitch, "The front pitch cylinder CD, Fig. 7.");
    accept_names(cylinder_enum);

    py::enum_<LimitKind>(m, "LimitKind", "What stops a joint at one end of its range.")
        .value("min_length", LimitKind::min_length, "The cylinder is fully retracted.")
        .value("max_length", LimitKind::max_length, "The cylinder is fully extended.")
        .value("dead_centre", LimitKind::dead_centre, "dl/dθ = 0: the cylinder cannot drive the joint further.");

    py::class_<RangeLimit> limit(m, "RangeLimit", R"pbdoc(
The cylinder and the kind of limit that end a joint range (section 5).

Parameters
----------
cylinder : Cylinder
    The Cylinder that ends the range.
kind : LimitKind
    A stroke end or a dead centre.

Raises
------
ValueError
    If `cylinder` or `kind` is an integer outside the enumerators.
)pbdoc");
    limit
        .def(py::init([](Cylinder cylinder, LimitKind kind) { return checked_limit(cylinder, kind); }),
             py::arg("cylinder"), py::arg("kind"))
        .def_readonly("cylinder", &RangeLimit::cylinder, "The Cylinder that ends the range.")
        .def_readonly("kind", &RangeLimit::kind, "The LimitKind: a stroke end or a dead centre.");
    eq_repr(limit, [](const RangeLimit& l) { return repr(l); })
        .def(py::pickle([](const RangeLimit& l) { return py::make_tuple(l.cylinder, l.kind); },
                        [](const py::tuple& t) { return to_range_limit(t[0], t[1]); }));
    immutable_value(limit, {"RangeLimit", "l", nullptr, {"cylinder", "kind"}});

    py::class_<JointRange> range(m, "JointRange",
                                 R"pbdoc(
A joint range [lo, hi] ∋ 0 [rad] and what limits each end (section 5).

Indexable and iterable as (lo, hi). Mechanism.joint_ranges() makes them.
)pbdoc");
    range.def_readonly("lo", &JointRange::lo, "Lower end [rad].")
        .def_readonly("hi", &JointRange::hi, "Upper end [rad].")
        .def_readonly("lo_limit", &JointRange::lo_limit, "What stops the joint at lo.")
        .def_readonly("hi_limit", &JointRange::hi_limit, "What stops the joint at hi.")
        .def("contains", &JointRange::contains, py::arg("angle"), R"pbdoc(
Whether an angle lies in the range.

Parameters
----------
angle : float
    A joint angle [rad].

Returns
-------
bool
    True if lo ≤ angle ≤ hi.
)pbdoc");
    lo_hi_pair(range, "JointRange", [](const JointRange& r) {
        return repr(r);
    }).def(py::pickle(&joint_range_state, &to_joint_range));
    immutable_value(range, {"JointRange", "r", nullptr, {"lo", "hi", "lo_limit", "hi_limit"}, false});

    py::class_<JointRanges> ranges(m, "JointRanges", R"pbdoc(
Ranges of the steer φ, rear pitch θr and front pitch θf (section 5).

Mechanism.joint_ranges() makes them; the roll ψ has RollLimits instead.
)pbdoc");
    ranges.def_readonly("steer", &JointRanges::steer, "Range of φ [rad].")
        .def_readonly("rear_pitch", &JointRanges::rear_pitch, "Range of θr [rad].")
        .def_readonly("front_pitch", &JointRanges::front_pitch, "Range of θf [rad].")
        .def(py::pickle(
            [](const JointRanges& r) {
                return py::make_tuple(joint_range_state(r.steer), joint_range_state(r.rear_pitch),
                                      joint_range_state(r.front_pitch));
            },
            [](const py::tuple& t) {
                return JointRanges{to_joint_range(t[0]), to_joint_range(t[1]), to_joint_range(t[2])};
            }));
    eq_repr(ranges, [](const JointRanges& r) {
        return "JointRanges(steer=" + repr(r.steer) + ", rear_pitch=" + repr(r.rear_pitch) +
               ", front_pitch=" + repr(r.front_pitch) + ")";
    });
    immutable_value(ranges, {"JointRanges", "r", nullptr, {"steer", "rear_pitch", "front_pitch"}, false});

    py::class_<RollLimits> roll(m, "RollLimits", R"pbdoc(
Stops of the passive roll ψ, lo ≤ 0 ≤ hi; indexable and iterable as (lo, hi).

Parameters
----------
lo : float
    Lower roll stop [rad], ≤ 0.
hi : float
    Upper roll stop [rad], ≥ 0.

Raises
------
ValueError
    If a stop is not finite, lo > 0 or hi < 0.
)pbdoc");
    roll.def(py::init([](double lo, double hi) {
                 RollLimits r{lo, hi};
                 r.validate();
                 return r;
             }),
             py::arg("lo"), py::arg("hi"))
        .def_readonly("lo", &RollLimits::lo, "Lower roll stop [rad], ≤ 0.")
        .def_readonly("hi", &RollLimits::hi, "Upper roll stop [rad], ≥ 0.");
    lo_hi_pair(roll, "RollLimits",
               [](const RollLimits& r) { return "RollLimits(lo=" + fmt(r.lo) + ", hi=" + fmt(r.hi) + ")"; })
        .def(py::pickle([](const RollLimits& r) { return py::make_tuple(r.lo, r.hi); },
                        [](const py::tuple& t) { return to_roll_limits(t); }));
    immutable_value(roll, {"RollLimits", "r", "roll_limits", {"lo", "hi"}});

    py::class_<Mechanism> mech(m, "Mechanism",
                               R"pbdoc(
The articulated steering mechanism: chain, cylinder linkages, cylinder type and roll stops.

The chain is that of section 3, the steer and pitch cylinder linkages those of section 4; one cylinder type
serves all five cylinders. The neutral position must lie inside every stroke. A Mechanism and its fields are
immutable values (hashable, picklable): assigning a field raises AttributeError; write
m = m.replace(steer=m.steer.replace(ab=0.2)) instead. Mechanism.reference() is the reference design
(docs/reference-design.md).

Threads: one Mechanism may serve calls from any number of threads at once (the batch calls release the GIL;
results are those of serial calls, bit for bit); being immutable, it never changes under them
(docs/threads.md).

Parameters
----------
chain : ChainLengths
    The link lengths l1 … l4 (section 3).
steer : SteerGeometry
    The steer trapezoid (Fig. 4(b)).
rear_pitch : RearPitchGeometry
    The rear pitch mechanism (Fig. 6).
front_pitch : FrontPitchGeometry
    The front pitch mechanism (Fig. 7).
cylinder : CylinderSpec
    The cylinder type of all five cylinders.
roll_limits : RollLimits or sequence of 2 float, default RollLimits(-π, π)
    The roll stops (lo, hi) [rad]. The paper gives none, so the default is no stops: the full turn the
    geometry allows, over which the workspace then samples ψ (docs/workspace.md). Give the real stops of a
    built machine.

Raises
------
TypeError
    If an argument is missing, unknown or given twice, or is not of its type; the message names it
    ("Mechanism: missing argument 'steer' (a SteerGeometry)", "steer: expected a SteerGeometry, got dict").
ValueError
    If the neutral position lies outside a stroke, or `roll_limits` is not (lo, hi) with lo ≤ 0 ≤ hi.
)pbdoc");
    mech.def(py::init([](const ChainLengths& chain, const SteerGeometry& steer, const RearPitchGeometry& rear_pitch,
                         const FrontPitchGeometry& front_pitch, const CylinderSpec& cylinder, const py::object& roll) {
                 return Mechanism(chain, steer, rear_pitch, front_pitch, cylinder, to_roll_limits(roll));
             }),
             py::arg("chain"), py::arg("steer"), py::arg("rear_pitch"), py::arg("front_pitch"), py::arg("cylinder"),
             py::arg("roll_limits") = no_roll_stops);
    {
        // The typed constructor, wrapped: arguments it refuses get a TypeError that names the argument in place
        // of pybind11's "incompatible constructor arguments". The wrapper keeps the typed constructor's
        // docstring, signature line included (so the stub and the docs show the typed signature), and passes
        // on the TypeErrors raised inside it (roll_limits: expected real numbers).
        const py::object typed = mech.attr("__init__");
        static const auto doc = typed.attr("__doc__").cast<std::string>();
        py::options options;
        options.disable_function_signatures();
        mech.attr("__init__") = py::cpp_function(
            [typed](const py::object& self, const py::args& args, const py::kwargs& kwargs) {
                try {
                    typed(self, *args, **kwargs);
                } catch (py::error_already_set& e) {
                    const std::string what = e.what();
                    if (!e.matches(PyExc_TypeError) ||
                        what.find("incompatible constructor arguments") == std::string::npos) {
                        throw;
                    }
                    throw py::type_error(constructor_error(args, kwargs));
                }
            },
            py::name("__init__"), py::is_method(mech), py::doc(doc.c_str()));
    }
    mech.def_static("reference", &Mechanism::reference,
                    R"pbdoc(
The reference design (docs/reference-design.md), which reproduces the paper's ranges (section 5).

Returns
-------
Mechanism
    A new Mechanism of the reference design.
)pbdoc")
        .def(
            "replace", [](const Mechanism& self, const py::kwargs& changes) { return rebuild(self, changes); },
            R"pbdoc(
A copy with the given fields replaced, validated like a new Mechanism.

Parameters
----------
\*\*kwargs
    The fields to replace, by name: chain=, steer=, rear_pitch=, front_pitch=, cylinder=, roll_limits=, each
    of the type of that field (roll_limits also as (lo, hi)).

Returns
-------
Mechanism
    The new Mechanism; this one is unchanged.

Raises
------
TypeError
    For another keyword, or a value of the wrong type.
ValueError
    If the new design is invalid, as for Mechanism().
)pbdoc");

    auto field = [&mech](const char* name, const char* doc, auto getter) {
        mech.def_property_readonly(
            name, [getter](const Mechanism& self) { return (self.*getter)(); }, doc);
    };
    field("chain", "ChainLengths (immutable).", &Mechanism::chain);
    field("steer", "SteerGeometry (immutable).", &Mechanism::steer);
    field("rear_pitch", "RearPitchGeometry (immutable).", &Mechanism::rear_pitch);
    field("front_pitch", "FrontPitchGeometry (immutable).", &Mechanism::front_pitch);
    field("cylinder", "CylinderSpec shared by all five cylinders (immutable).", &Mechanism::cylinder);
    field("roll_limits", "RollLimits (lo, hi) of the passive roll [rad] (immutable).", &Mechanism::roll_limits);
    seal(mech, std::make_shared<const ValueInfo>(ValueInfo{"Mechanism", "m", nullptr, argument_names()}));

    mech.def("linkage", &Mechanism::linkage, py::arg("cylinder"), R"pbdoc(
The CylinderLinkage of one cylinder (eqs. (11), (12), (22), (25)).

Parameters
----------
cylinder : Cylinder
    The cylinder.

Returns
-------
CylinderLinkage
    Its length l(θ) as a function of its joint's angle.
)pbdoc")
        .def("joint_ranges", &Mechanism::joint_ranges,
             R"pbdoc(
Ranges of φ, θr, θf (section 5).

Each is the interval around 0 in which every cylinder of the joint is within its stroke and its relation
monotone, with what limits each end.

Returns
-------
JointRanges
    The steer, rear_pitch and front_pitch JointRange.
)pbdoc")
        .def(
            "forward",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& rear_pose, const py::object& q, const py::object& limits,
               const py::object& out, const py::object& threads) {
                return forward_call(self, joint_arguments(theta_r, phi, psi, theta_f, q), rear_pose, to_limits(limits),
                                    out, threads);
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::arg("rear_pose") = py::none(), py::kw_only(),
            py::arg("q") = py::none(), py::arg("limits") = "raise", py::arg("out") = py::none(),
            py::arg("threads") = py::none(),
            (std::string(R"pbdoc(
⁰T₅, eq. (6): the front unit in the world, for every broadcast configuration.

Parameters
----------
)pbdoc") + joints_doc +
             rear_pose_doc + out_tail_doc("(..., 4, 4)", "⁰T₅ (all NaN where limits='nan' masks)"))
                .c_str())
        .def(
            "frames",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& rear_pose, const py::object& q, const py::object& limits) {
                return transforms(self, joint_arguments(theta_r, phi, psi, theta_f, q), rear_pose, to_limits(limits),
                                  {5, 4, 4}, frames_batch);
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::arg("rear_pose") = py::none(), py::kw_only(),
            py::arg("q") = py::none(), py::arg("limits") = "raise",
            (std::string(R"pbdoc(
⁰T₁ … ⁰T₅, eq. (6): every frame of the chain, for every broadcast configuration.

Parameters
----------
)pbdoc") + joints_doc +
             rear_pose_doc + q_doc + limits_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (..., 5, 4, 4)
    ⁰T₁, ⁰T₂, ⁰T₃, ⁰T₄, ⁰T₅ for each configuration (... is the broadcast shape); all five NaN where
    limits='nan' masks.
)pbdoc" + raises_doc +
             R"pbdoc(
TypeError
    For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither; for
    `limits` not a str.
)pbdoc")
                .c_str())
        .def(
            "front_center",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& q, const py::object& limits, const py::object& out,
               const py::object& threads) {
                return points_call(self, nullptr, joint_arguments(theta_r, phi, psi, theta_f, q), py::none(),
                                   to_limits(limits), out, threads);
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::kw_only(), py::arg("q") = py::none(), py::arg("limits") = "raise",
            py::arg("out") = py::none(), py::arg("threads") = py::none(),
            (std::string(R"pbdoc(
O5, the front unit's centre, in the rear frame 1 (eqs. (2)–(5)).

Parameters
----------
)pbdoc") + joints_doc +
             out_tail_doc("(..., 3)", "O5 [m] (NaN where limits='nan' masks)"))
                .c_str())
        .def(
            "jacobian",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& q, const py::object& wrt, const py::object& limits,
               const py::object& out, const py::object& threads) {
                return jacobian_call(self, joint_arguments(theta_r, phi, psi, theta_f, q), to_wrt(wrt),
                                     to_limits(limits), out, threads);
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::kw_only(), py::arg("q") = py::none(), py::arg("wrt") = "angles",
            py::arg("limits") = "raise", py::arg("out") = py::none(), py::arg("threads") = py::none(),
            (std::string(R"pbdoc(
The geometric Jacobian of the front unit in the rear frame 1, analytic from eqs. (2)–(6) (docs/jacobian.md).

Rows: the velocity (vx, vy, vz) of O5 and the angular velocity (ωx, ωy, ωz) of frame 5, both in frame 1
(the frame of `front_center`, and of `forward` with the zero rear pose). Columns, in joint order: θr, φ,
ψ, θf. Column i is [z_i × (O5 − o_i); z_i], with z_i the joint's axis and o_i a point on it, from the frames
of eq. (6). With wrt='lengths' the actuated columns are divided by the moment arm dl/dθ of their linkage
(`CylinderLinkage.moment_arm`): θr per metre of the rear pitch cylinder EF (eq. (22)), φ per metre of the
steer cylinder BC (eq. (11); AD moves with it, push-pull), θf per metre of the front pitch cylinder CD
(eq. (25)); ψ, passive, stays per radian.

Parameters
----------
)pbdoc") + joints_doc +
             q_doc + R"pbdoc(wrt : {'angles', 'lengths'}, default 'angles'
    The columns' variables: the joint angles [rad], or the cylinder lengths EF, BC, CD [m] and ψ [rad].
)pbdoc" + limits_doc +
             out_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (..., 6, 4)
    The Jacobian for each configuration (... is the broadcast shape); `out` if given. Units: rows 0–2 in m
    and rows 3–5 in rad per radian (wrt='angles') or per metre (wrt='lengths', ψ's column per radian). All
    NaN where limits='nan' masks.
)pbdoc" + raises_doc +
             R"pbdoc( With wrt='lengths', for a configuration at a dead centre of a linkage
    (dl/dθ within 1e-12 m/rad of 0; only reachable with limits='ignore'). For `wrt` not 'angles' or 'lengths'.)pbdoc" +
             out_raises_doc + R"pbdoc(    Also for `wrt` not a str.
)pbdoc")
                .c_str())
        .def(
            "point_in_rear",
            [](const Mechanism& self, const py::object& point, const py::object& theta_r, const py::object& phi,
               const py::object& psi, const py::object& theta_f, const py::object& q, const py::object& limits,
               const py::object& out, const py::object& threads) {
                return points_call(self, &point, joint_arguments(theta_r, phi, psi, theta_f, q), py::none(),
                                   to_limits(limits), out, threads);
            },
            py::arg("point"), py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::kw_only(), py::arg("q") = py::none(), py::arg("limits") = "raise",
            py::arg("out") = py::none(), py::arg("threads") = py::none(),
            (std::string(R"pbdoc(
A point of the front unit given in frame 5 (e.g. its nose), in the rear frame 1: ¹T₅ p (eqs. (2)–(5)).

Parameters
----------
point : array_like of float, shape (..., 3)
    The point p in frame 5 [m], broadcast with the angles.
)pbdoc") + joints_doc +
             out_tail_doc("(..., 3)", "¹T₅ p [m] (NaN where limits='nan' masks)"))
                .c_str())
        .def(
            "point_in_world",
            [](const Mechanism& self, const py::object& point, const py::object& theta_r, const py::object& phi,
               const py::object& psi, const py::object& theta_f, const py::object& rear_pose, const py::object& q,
               const py::object& limits, const py::object& out, const py::object& threads) {
                // With no pose, the world is the rear frame.
                return points_call(self, &point, joint_arguments(theta_r, phi, psi, theta_f, q), rear_pose,
                                   to_limits(limits), out, threads);
            },
            py::arg("point"), py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::arg("rear_pose") = py::none(), py::kw_only(),
            py::arg("q") = py::none(), py::arg("limits") = "raise", py::arg("out") = py::none(),
            py::arg("threads") = py::none(),
            (std::string(R"pbdoc(
A point of the front unit given in frame 5, in the world frame 0: ⁰T₅ p (eq. (6)).

With no rear pose, the world is the rear frame.

Parameters
----------
point : array_like of float, shape (..., 3)
    The point p in frame 5 [m], broadcast with the angles.
)pbdoc") + joints_doc +
             rear_pose_doc + out_tail_doc("(..., 3)", "⁰T₅ p [m] (NaN where limits='nan' masks)"))
                .c_str())
        .def(
            "within_limits",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& q) {
                const std::array<py::object, 4> joints = joint_arguments(theta_r, phi, psi, theta_f, q);
                Broadcast b =
                    broadcast({{"theta_r", joints[0]}, {"phi", joints[1]}, {"psi", joints[2]}, {"theta_f", joints[3]}});
                py::array_t<bool> inside(b.shape);
                bool* o = inside.mutable_data();
                {
                    py::gil_scoped_release release;
                    for (std::size_t i = 0; i < b.count; ++i) {
                        o[i] = self.within_limits({b.data(0)[i], b.data(1)[i], b.data(2)[i], b.data(3)[i]});
                    }
                }
                if (inside.ndim() == 0) return py::object(inside[py::tuple()]);
                return py::object(std::move(inside));
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(), py::kw_only(), py::arg("q") = py::none(),
            (std::string(R"pbdoc(
Whether each configuration lies within the joint ranges and the roll limits (section 5).

The mask that limits='nan' applies: False where an angle is outside its range or not finite.

Parameters
----------
)pbdoc") + joints_doc +
             q_doc + R"pbdoc(
Returns
-------
numpy.ndarray of bool, broadcast shape, or ``numpy.bool_`` for scalar angles
    True where lo ≤ angle ≤ hi for every joint (ψ: the roll limits).

Raises
------
ValueError
    For shapes that do not broadcast, or `q` not of shape (..., 4).
TypeError
    For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither.
)pbdoc")
                .c_str())
        .def(
            "cylinder_lengths",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& theta_f,
               const py::object& q, const py::object& limits) {
                const std::array<py::object, 4> joints =
                    joint_arguments(theta_r, phi, py::none(), theta_f, q, false, false);
                const Limits policy = to_limits(limits);
                Broadcast b = broadcast({{"theta_r", joints[0]}, {"phi", joints[1]}, {"theta_f", joints[3]}});
                py::array_t<double> right = new_array(b.shape, {}), left = new_array(b.shape, {}),
                                    rear = new_array(b.shape, {}), front = new_array(b.shape, {});
                {
                    double *r = right.mutable_data(), *l = left.mutable_data(), *re = rear.mutable_data(),
                           *f = front.mutable_data();
                    py::gil_scoped_release release;
                    cylinder_lengths_batch(self, b.data(0), b.data(1), b.data(2), b.count, r, l, re, f, policy);
                }
                return make_result("CylinderLengths", squeeze_scalar(right), squeeze_scalar(left), squeeze_scalar(rear),
                                   squeeze_scalar(front));
            },
            py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("theta_f") = py::none(),
            py::kw_only(), py::arg("q") = py::none(), py::arg("limits") = "raise",
            (std::string(R"pbdoc(
Pin-to-pin cylinder lengths at (θr, φ, θf).

Parameters
----------
theta_r, phi, theta_f : array_like of float, broadcast together
    Rear pitch θr, steer φ and front pitch θf [rad], scalars or arrays that broadcast together (integer and
    float dtypes are promoted to float64). Give all three, or `q`.
)pbdoc") + q_doc +
             R"pbdoc(    The roll ψ has no cylinder: q[..., 2] is ignored (not even checked).
)pbdoc" + limits_doc +
             R"pbdoc(    With 'nan', each length is NaN where its own joint (φ for the steer, θr, θf) is outside.

Returns
-------
CylinderLengths
    steer_right (BC, eq. (11)), steer_left (AD, eq. (12) corrected, docs/errata.md), rear_pitch (EF,
    eq. (22)) and front_pitch (CD, eq. (25)) [m], each float64 of the broadcast shape (a NumPy scalar for
    scalar angles).

Raises
------
ValueError
    With limits='raise', for an angle outside its joint range, or not finite (with 'ignore': not finite);
    for shapes that do not broadcast, `q` not of shape (..., 4), or `limits` not 'raise', 'nan' or 'ignore'.
    A batch names the element (phi[17]).
TypeError
    For an input of bool, complex, object or string dtype; for both `q` and an angle, or neither; for
    `limits` not a str.
)pbdoc")
                .c_str())
        .def(
            "joint_angles",
            [](const Mechanism& self, const py::object& steer_right, const py::object& steer_left,
               const py::object& rear_pitch, const py::object& front_pitch, const py::object& limits) {
                const Limits policy = to_limits(limits);
                auto solve = [&](Cylinder c, const char* name, const py::object& lengths) -> py::object {
                    if (lengths.is_none()) return py::none();
                    Broadcast b = broadcast({{name, lengths}});
                    py::array_t<double> out = new_array(b.shape, {});
                    double* o = out.mutable_data();
                    {
                        py::gil_scoped_release release;
                        joint_angle_batch(self, c, b.data(0), b.count, o, policy, name);
                    }
                    return squeeze_scalar(out);
                };
                py::object phi;
                if (!steer_right.is_none() && !steer_left.is_none()) {
                    Broadcast b = broadcast({{"steer_right", steer_right}, {"steer_left", steer_left}});
                    py::array_t<double> out = new_array(b.shape, {});
                    double* o = out.mutable_data();
                    {
                        py::gil_scoped_release release;
                        steer_angle_batch(self, b.data(0), b.data(1), b.count, o, policy);
                    }
                    phi = squeeze_scalar(out);
                } else if (!steer_right.is_none()) {
                    phi = solve(Cylinder::steer_right, "steer_right", steer_right);
                } else {
                    phi = solve(Cylinder::steer_left, "steer_left", steer_left);
                }
                return make_result("ActuatedAngles", solve(Cylinder::rear_pitch, "rear_pitch", rear_pitch), phi,
                                   solve(Cylinder::front_pitch, "front_pitch", front_pitch));
            },
            py::arg("steer_right") = py::none(), py::arg("steer_left") = py::none(), py::arg("rear_pitch") = py::none(),
            py::arg("front_pitch") = py::none(), py::kw_only(), py::arg("limits") = "raise",
            R"pbdoc(
Joint angles from pin-to-pin cylinder lengths: the closed-form inverse on the neutral branch.

The inverse of eqs. (11), (12), (22), (25). Both steer lengths may be given; they must describe one φ.

Parameters
----------
steer_right, steer_left : array_like of float, optional
    Lengths of the steer cylinders BC and AD [m]; broadcast together when both are given.
rear_pitch : array_like of float, optional
    Length of the rear pitch cylinders EF [m], any shape.
front_pitch : array_like of float, optional
    Length of the front pitch cylinder CD [m], any shape.
limits : {'raise', 'nan', 'ignore'}, default 'raise'
    What a length outside the stroke, or one that maps outside the joint range, gets: 'raise', a ValueError
    naming it, its value and the stroke or range; 'nan', NaN (as a NaN length does); 'ignore', the angle on
    the linkage's neutral branch wherever the linkage reaches the length (between its lengths at its two
    dead centres), whatever the stroke and the joint range, and ValueError for a length it cannot reach.

Returns
-------
ActuatedAngles
    (theta_r, phi, theta_f) [rad], each float64 of the shape of its length (the two steer lengths broadcast
    together), None where no length was given.

Raises
------
ValueError
    With limits='raise', for a length outside the stroke or one that maps outside the joint range, or not
    finite; with 'ignore', for a length the linkage cannot reach, or not finite; for steer lengths that
    describe two φ; for `limits` not 'raise', 'nan' or 'ignore'.
TypeError
    For `limits` not a str.
)pbdoc");
    eq_repr(mech,
            [](const Mechanism& self) {
                auto r = [](const py::object& o) { return py::repr(o).cast<std::string>(); };
                return "Mechanism(chain=" + r(py::cast(self.chain())) + ", steer=" + r(py::cast(self.steer())) +
                       ", rear_pitch=" + r(py::cast(self.rear_pitch())) +
                       ", front_pitch=" + r(py::cast(self.front_pitch())) +
                       ", cylinder=" + r(py::cast(self.cylinder())) +
                       ", roll_limits=" + r(py::cast(self.roll_limits())) + ")";
            })
        .def(py::pickle(
            [](const Mechanism& self) {
                return py::make_tuple(self.chain(), self.steer(), self.rear_pitch(), self.front_pitch(),
                                      self.cylinder(), self.roll_limits());
            },
            [](const py::tuple& t) {
                return Mechanism(t[0].cast<ChainLengths>(), t[1].cast<SteerGeometry>(), t[2].cast<RearPitchGeometry>(),
                                 t[3].cast<FrontPitchGeometry>(), t[4].cast<CylinderSpec>(), to_roll_limits(t[5]));
            }));
}

}  // namespace asmkin::python
