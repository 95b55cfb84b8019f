// Joint ranges (section 5) and the Mechanism: broadcasting batch calls over NumPy arrays, with the GIL
// released while the C++ core runs.

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "asmkin/batch.hpp"
#include "asmkin/detail/batch_kernels.hpp"
#include "asmkin/detail/vector_trig.hpp"
#include "asmkin/mechanism.hpp"
#include "bindings.hpp"
#include "results.hpp"

namespace asmkin::python {

namespace {

std::string repr(const RangeLimit& l) {
    return "RangeLimit(cylinder=Cylinder." + to_string(l.cylinder) + ", kind=LimitKind." + to_string(l.kind) + ")";
}

std::string repr(const JointRange& r) {
    return "JointRange(lo=" + fmt(r.lo) + ", hi=" + fmt(r.hi) + ", lo_limit=" + repr(r.lo_limit) +
           ", hi_limit=" + repr(r.hi_limit) + ")";
}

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

OutOfRange to_policy(const std::string& out_of_stroke) {
    if (out_of_stroke == "raise") return OutOfRange::raise;
    if (out_of_stroke == "nan") return OutOfRange::return_nan;
    throw py::value_error("out_of_stroke = '" + out_of_stroke + "': must be 'raise' or 'nan'");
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
            throw py::type_error("replace() got an unexpected keyword argument '" + key + "'");
        }
    }
    return Mechanism(get("chain", m.chain()), get("steer", m.steer()), get("rear_pitch", m.rear_pitch()),
                     get("front_pitch", m.front_pitch()), get("cylinder", m.cylinder()), roll);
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
py::object forward_call(const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
                        const py::object& theta_f, const py::object& rear_pose, bool check_limits,
                        const py::object& out, const py::object& threads) {
    const unsigned t = to_thread_count(threads);
    std::vector<ArrayArg> args{{"theta_r", theta_r}, {"phi", phi}, {"psi", psi}, {"theta_f", theta_f}};
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> result = result_array(out, b.shape, {4, 4}, b);
    double* o = result.mutable_data();
    const JointArrays q{b.data(0), b.data(1), b.data(2), b.data(3)};
    const double* pose = rear_pose.is_none() ? nullptr : b.data(4);
    {
        py::gil_scoped_release release;
        detail::forward_batch(self, q, pose, b.count, o, to_check(check_limits), t);
    }
    return std::move(result);
}

// front_center(), point_in_rear(), point_in_world(): (..., 3). `point` and `rear_pose` may be None.
py::object points_call(const Mechanism& self, const py::object& point, const py::object& theta_r, const py::object& phi,
                       const py::object& psi, const py::object& theta_f, const py::object& rear_pose, bool check_limits,
                       const py::object& out, const py::object& threads) {
    const unsigned t = to_thread_count(threads);
    std::vector<ArrayArg> args;  // in the order of the signature, which error messages follow
    if (!point.is_none()) args.push_back({"point", point, 1, 3});
    const std::size_t j = args.size();  // index of theta_r
    args.insert(args.end(), {{"theta_r", theta_r}, {"phi", phi}, {"psi", psi}, {"theta_f", theta_f}});
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> result = result_array(out, b.shape, {3}, b);
    double* o = result.mutable_data();
    const JointArrays q{b.data(j), b.data(j + 1), b.data(j + 2), b.data(j + 3)};
    const double* p = point.is_none() ? nullptr : b.data(0);
    const double* pose = rear_pose.is_none() ? nullptr : b.data(j + 4);
    {
        py::gil_scoped_release release;
        detail::points_batch(self, q, p, pose, b.count, o, to_check(check_limits), t);
    }
    return std::move(result);
}

using TransformBatch = void (*)(const Mechanism&, const JointArrays&, const double*, std::size_t, double*, LimitCheck);

// frames(): broadcast the joints (and pose), run `batch` without the GIL into (..., core).
py::array_t<double> transforms(const Mechanism& self, const py::object& theta_r, const py::object& phi,
                               const py::object& psi, const py::object& theta_f, const py::object& rear_pose,
                               bool check_limits, std::vector<py::ssize_t> core, TransformBatch batch) {
    std::vector<ArrayArg> args{{"theta_r", theta_r}, {"phi", phi}, {"psi", psi}, {"theta_f", theta_f}};
    if (!rear_pose.is_none()) args.push_back({"rear_pose", pose_values(rear_pose), 1, 6});
    Broadcast b = broadcast(args);
    py::array_t<double> out = new_array(b.shape, std::move(core));
    double* o = out.mutable_data();
    const JointArrays q{b.data(0), b.data(1), b.data(2), b.data(3)};
    const double* pose = rear_pose.is_none() ? nullptr : b.data(4);
    py::gil_scoped_release release;
    batch(self, q, pose, b.count, o, to_check(check_limits));
    return out;
}

constexpr const char* out_doc =
    " out: None (a new array) or an existing C-contiguous, writeable float64 numpy.ndarray of exactly the result "
    "shape, which is filled and returned (it may be one of the inputs); anything else raises TypeError (not an "
    "ndarray, not float64) or ValueError (shape, layout). threads: None (every hardware thread for batches of 32768 "
    "configurations or more, one below) or a count; the result is the same bit for bit whatever the count.";

constexpr const char* joints_doc =
    "theta_r, phi, psi, theta_f: joint angles [rad], scalars or arrays that broadcast together (integer and float "
    "dtypes are promoted to float64). check_limits: if True (default), ValueError for an angle outside its joint "
    "range or the roll limits; if False, the chain is evaluated at any finite angle.";

}  // namespace

void bind_mechanism(py::module_& m) {
    m.def(
        "_simd_backend", [] { return std::string(detail::to_string(detail::simd_backend())); },
        "The sin/cos path of the batch kernels (Mechanism.forward, front_center, point_in_rear, point_in_world): "
        "'avx512' or 'avx2' (vectorised FDLIBM kernels, chosen at run time from the CPU) or 'scalar' (libm). The "
        "environment variable "
        "ASMKIN_SIMD, read once at the first batch call, can choose a narrower one. docs/performance.md.");

    py::enum_<Cylinder>(m, "Cylinder",
                        "The cylinders: two steer (BC right, AD left), rear pitch (a pair), front pitch.")
        .value("steer_right", Cylinder::steer_right, "Steer cylinder BC, right side (y < 0), Fig. 4(b).")
        .value("steer_left", Cylinder::steer_left, "Steer cylinder AD, left side (y > 0), Fig. 4(b).")
        .value("rear_pitch", Cylinder::rear_pitch, "The two rear pitch cylinders EF, Fig. 6.")
        .value("front_pitch", Cylinder::front_pitch, "The front pitch cylinder CD, Fig. 7.");

    py::enum_<LimitKind>(m, "LimitKind", "What stops a joint at one end of its range.")
        .value("min_length", LimitKind::min_length, "The cylinder is fully retracted.")
        .value("max_length", LimitKind::max_length, "The cylinder is fully extended.")
        .value("dead_centre", LimitKind::dead_centre, "dl/dθ = 0: the cylinder cannot drive the joint further.");

    py::class_<RangeLimit>(m, "RangeLimit", "The cylinder and the kind of limit that end a joint range.")
        .def(py::init([](Cylinder cylinder, LimitKind kind) {
                 // pybind11 enums take any int: a value outside the enumerators would print and compare as garbage.
                 detail::require_enum(cylinder, Cylinder::steer_right, Cylinder::front_pitch, "cylinder",
                                      "steer_right (0), steer_left (1), rear_pitch (2) or front_pitch (3)");
                 detail::require_enum(kind, LimitKind::min_length, LimitKind::dead_centre, "kind",
                                      "min_length (0), max_length (1) or dead_centre (2)");
                 return RangeLimit{cylinder, kind};
             }),
             py::arg("cylinder"), py::arg("kind"))
        .def_readonly("cylinder", &RangeLimit::cylinder, "The Cylinder that ends the range.")
        .def_readonly("kind", &RangeLimit::kind, "The LimitKind: a stroke end or a dead centre.")
        .def(self_eq)
        .def(self_ne)
        .def("__repr__", [](const RangeLimit& l) { return repr(l); });

    py::class_<JointRange>(m, "JointRange",
                           "A joint range [lo, hi] ∋ 0 [rad] and what limits each end; indexable as (lo, hi).")
        .def_readonly("lo", &JointRange::lo, "Lower end [rad].")
        .def_readonly("hi", &JointRange::hi, "Upper end [rad].")
        .def_readonly("lo_limit", &JointRange::lo_limit, "What stops the joint at lo.")
        .def_readonly("hi_limit", &JointRange::hi_limit, "What stops the joint at hi.")
        .def("contains", &JointRange::contains, py::arg("angle"), "lo ≤ angle ≤ hi.")
        .def("__len__", [](const JointRange&) { return 2; })
        .def("__getitem__",
             [](const JointRange& r, py::ssize_t i) {
                 if (i == 0 || i == -2) return r.lo;
                 if (i == 1 || i == -1) return r.hi;
                 throw py::index_error("JointRange index " + std::to_string(i) + " out of range: use 0 (lo) or 1 (hi)");
             })
        .def("__iter__", [](const JointRange& r) { return py::iter(py::make_tuple(r.lo, r.hi)); })
        .def(self_eq)
        .def(self_ne)
        .def("__repr__", [](const JointRange& r) { return repr(r); });

    py::class_<JointRanges>(m, "JointRanges", "Ranges of the steer φ, rear pitch θr and front pitch θf (section 5).")
        .def_readonly("steer", &JointRanges::steer, "Range of φ [rad].")
        .def_readonly("rear_pitch", &JointRanges::rear_pitch, "Range of θr [rad].")
        .def_readonly("front_pitch", &JointRanges::front_pitch, "Range of θf [rad].")
        .def("__repr__", [](const JointRanges& r) {
            return "JointRanges(steer=" + repr(r.steer) + ", rear_pitch=" + repr(r.rear_pitch) +
                   ", front_pitch=" + repr(r.front_pitch) + ")";
        });

    py::class_<RollLimits>(m, "RollLimits", "Stops of the passive roll ψ [rad], lo ≤ 0 ≤ hi; indexable as (lo, hi).")
        .def(py::init([](double lo, double hi) {
                 RollLimits r{lo, hi};
                 r.validate();
                 return r;
             }),
             py::arg("lo"), py::arg("hi"))
        .def_readonly("lo", &RollLimits::lo, "Lower roll stop [rad], ≤ 0.")
        .def_readonly("hi", &RollLimits::hi, "Upper roll stop [rad], ≥ 0.")
        .def("__len__", [](const RollLimits&) { return 2; })
        .def("__getitem__",
             [](const RollLimits& r, py::ssize_t i) {
                 if (i == 0 || i == -2) return r.lo;
                 if (i == 1 || i == -1) return r.hi;
                 throw py::index_error("RollLimits index " + std::to_string(i) + " out of range: use 0 (lo) or 1 (hi)");
             })
        .def("__iter__", [](const RollLimits& r) { return py::iter(py::make_tuple(r.lo, r.hi)); })
        .def(self_eq)
        .def(self_ne)
        .def("__repr__", [](const RollLimits& r) { return "RollLimits(lo=" + fmt(r.lo) + ", hi=" + fmt(r.hi) + ")"; })
        .def(py::pickle([](const RollLimits& r) { return py::make_tuple(r.lo, r.hi); },
                        [](const py::tuple& t) { return to_roll_limits(t); }));

    py::class_<Mechanism> mech(m, "Mechanism",
                               "The articulated steering mechanism: chain (section 3), steer and pitch cylinder "
                               "linkages (section 4), one cylinder type for all five cylinders, and roll stops. "
                               "The neutral position must lie inside every stroke. Fields return copies; assign a "
                               "whole new value (m.steer = SteerGeometry(...)) or use replace() to change one. "
                               "Threads: one Mechanism may serve calls from any number of threads at once (the batch "
                               "calls release the GIL; results are those of serial calls, bit for bit), but do not "
                               "assign a field while another thread is calling it: share a replace()d copy instead "
                               "(docs/threads.md).");
    mech.def(py::init([](const ChainLengths& chain, const SteerGeometry& steer, const RearPitchGeometry& rear_pitch,
                         const FrontPitchGeometry& front_pitch, const CylinderSpec& cylinder, const py::object& roll) {
                 return Mechanism(chain, steer, rear_pitch, front_pitch, cylinder, to_roll_limits(roll));
             }),
             py::arg("chain"), py::arg("steer"), py::arg("rear_pitch"), py::arg("front_pitch"), py::arg("cylinder"),
             py::arg("roll_limits"))
        .def_static("reference", &Mechanism::reference,
                    "The reference design (docs/reference-design.md), which reproduces the paper's ranges.")
        .def(
            "replace", [](const Mechanism& self, const py::kwargs& changes) { return rebuild(self, changes); },
            "A copy with the given fields (chain=, steer=, rear_pitch=, front_pitch=, cylinder=, roll_limits=) "
            "replaced, validated like a new Mechanism.");

    auto field = [&mech](const char* name, const char* doc, auto getter) {
        mech.def_property(
            name, [getter](const Mechanism& self) { return (self.*getter)(); },
            [name](Mechanism& self, const py::object& value) { self = rebuild(self, py::dict(py::arg(name) = value)); },
            doc);
    };
    field("chain", "ChainLengths (copy).", &Mechanism::chain);
    field("steer", "SteerGeometry (copy).", &Mechanism::steer);
    field("rear_pitch", "RearPitchGeometry (copy).", &Mechanism::rear_pitch);
    field("front_pitch", "FrontPitchGeometry (copy).", &Mechanism::front_pitch);
    field("cylinder", "CylinderSpec shared by all five cylinders (copy).", &Mechanism::cylinder);
    field("roll_limits", "RollLimits (lo, hi) of the passive roll [rad] (copy).", &Mechanism::roll_limits);

    mech.def("linkage", &Mechanism::linkage, py::arg("cylinder"), "The CylinderLinkage of one cylinder.")
        .def("joint_ranges", &Mechanism::joint_ranges,
             "Ranges of φ, θr, θf: the interval around 0 in which every cylinder of the joint is within its stroke "
             "and its relation monotone, with what limits each end (section 5).")
        .def(
            "forward",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& rear_pose, bool check_limits, const py::object& out,
               const py::object& threads) {
                return forward_call(self, theta_r, phi, psi, theta_f, rear_pose, check_limits, out, threads);
            },
            py::arg("theta_r"), py::arg("phi"), py::arg("psi"), py::arg("theta_f"), py::arg("rear_pose") = py::none(),
            py::arg("check_limits").noconvert() = true, py::kw_only(), py::arg("out") = py::none(),
            py::arg("threads") = py::none(),
            (std::string("⁰T₅, eq. (6): float64 array (..., 4, 4). ") + joints_doc +
             " rear_pose: (..., 6) as (x1, y1, z1, psi1, theta1, phi1) [m, rad] or a RearPose, zeros if None." +
             out_doc)
                .c_str())
        .def(
            "frames",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, const py::object& rear_pose, bool check_limits) {
                return transforms(self, theta_r, phi, psi, theta_f, rear_pose, check_limits, {5, 4, 4}, frames_batch);
            },
            py::arg("theta_r"), py::arg("phi"), py::arg("psi"), py::arg("theta_f"), py::arg("rear_pose") = py::none(),
            py::arg("check_limits").noconvert() = true,
            (std::string("⁰T₁ … ⁰T₅, eq. (6): float64 array (..., 5, 4, 4). ") + joints_doc).c_str())
        .def(
            "front_center",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& psi,
               const py::object& theta_f, bool check_limits, const py::object& out, const py::object& threads) {
                return points_call(self, py::none(), theta_r, phi, psi, theta_f, py::none(), check_limits, out,
                                   threads);
            },
            py::arg("theta_r"), py::arg("phi"), py::arg("psi"), py::arg("theta_f"),
            py::arg("check_limits").noconvert() = true, py::kw_only(), py::arg("out") = py::none(),
            py::arg("threads") = py::none(),
            (std::string("O5, the front unit's centre, in the rear frame 1: float64 array (..., 3) [m]. ") +
             joints_doc + out_doc)
                .c_str())
        .def(
            "point_in_rear",
            [](const Mechanism& self, const py::object& point, const py::object& theta_r, const py::object& phi,
               const py::object& psi, const py::object& theta_f, bool check_limits, const py::object& out,
               const py::object& threads) {
                return points_call(self, point, theta_r, phi, psi, theta_f, py::none(), check_limits, out, threads);
            },
            py::arg("point"), py::arg("theta_r"), py::arg("phi"), py::arg("psi"), py::arg("theta_f"),
            py::arg("check_limits").noconvert() = true, py::kw_only(), py::arg("out") = py::none(),
            py::arg("threads") = py::none(),
            (std::string("A point of the front unit, point (..., 3) in frame 5 [m] (e.g. its nose), in the rear "
                         "frame 1: ¹T₅ p, float64 array (..., 3) [m]. ") +
             joints_doc + out_doc)
                .c_str())
        .def(
            "point_in_world",
            [](const Mechanism& self, const py::object& point, const py::object& theta_r, const py::object& phi,
               const py::object& psi, const py::object& theta_f, const py::object& rear_pose, bool check_limits,
               const py::object& out, const py::object& threads) {
                // With no pose, the world is the rear frame.
                return points_call(self, point, theta_r, phi, psi, theta_f, rear_pose, check_limits, out, threads);
            },
            py::arg("point"), py::arg("theta_r"), py::arg("phi"), py::arg("psi"), py::arg("theta_f"),
            py::arg("rear_pose") = py::none(), py::arg("check_limits").noconvert() = true, py::kw_only(),
            py::arg("out") = py::none(), py::arg("threads") = py::none(),
            (std::string("A point of the front unit, point (..., 3) in frame 5 [m], in the world frame 0: ⁰T₅ p, "
                         "float64 array (..., 3) [m]. rear_pose: (..., 6), zeros if None. ") +
             joints_doc + out_doc)
                .c_str())
        .def(
            "cylinder_lengths",
            [](const Mechanism& self, const py::object& theta_r, const py::object& phi, const py::object& theta_f,
               bool check_limits) {
                Broadcast b = broadcast({{"theta_r", theta_r}, {"phi", phi}, {"theta_f", theta_f}});
                py::array_t<double> right = new_array(b.shape, {}), left = new_array(b.shape, {}),
                                    rear = new_array(b.shape, {}), front = new_array(b.shape, {});
                {
                    double *r = right.mutable_data(), *l = left.mutable_data(), *re = rear.mutable_data(),
                           *f = front.mutable_data();
                    py::gil_scoped_release release;
                    cylinder_lengths_batch(self, b.data(0), b.data(1), b.data(2), b.count, r, l, re, f,
                                           to_check(check_limits));
                }
                return make_result("CylinderLengths", squeeze_scalar(right), squeeze_scalar(left), squeeze_scalar(rear),
                                   squeeze_scalar(front));
            },
            py::arg("theta_r"), py::arg("phi"), py::arg("theta_f"), py::arg("check_limits").noconvert() = true,
            "Pin-to-pin cylinder lengths [m] at (θr, φ, θf), broadcast together: a CylinderLengths with "
            "steer_right (BC, eq. (11)), steer_left (AD, eq. (12) corrected), rear_pitch (EF, eq. (22)) and "
            "front_pitch (CD, eq. (25)), each float64 of the broadcast shape. check_limits as for forward().")
        .def(
            "joint_angles",
            [](const Mechanism& self, const py::object& steer_right, const py::object& steer_left,
               const py::object& rear_pitch, const py::object& front_pitch, const std::string& out_of_stroke) {
                const OutOfRange policy = to_policy(out_of_stroke);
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
            py::arg("front_pitch") = py::none(), py::arg("out_of_stroke") = "raise",
            "Joint angles from pin-to-pin cylinder lengths [m] (closed-form inverse on the neutral branch, "
            "eqs. (11), (12), (22), (25)): an ActuatedAngles(theta_r, phi, theta_f) [rad], each float64 of the shape "
            "of "
            "its length (the two steer lengths broadcast together), None where no length was given. Both steer lengths "
            "may be given; they must describe one φ. A length outside the stroke, or one "
            "that maps outside the joint range, raises ValueError, or gives NaN with out_of_stroke='nan'.")
        .def(self_eq)
        .def(self_ne)
        .def("__repr__",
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
