// Inverse kinematics (inverse_kinematics.hpp) and the vehicle level (vehicle.hpp): Mechanism methods that
// broadcast over NumPy arrays like the methods of bind_mechanism.cpp, the PitchPolicy enum, PlanarPose,
// orientation_from_ypr and the UnreachableError exception (a ValueError carrying `.nearest`).

#include <cstddef>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "asmkin/detail/check.hpp"
#include "asmkin/inverse_kinematics.hpp"
#include "asmkin/vehicle.hpp"
#include "bindings.hpp"
#include "results.hpp"
#include "values.hpp"

namespace asmkin::python {

namespace {

// A 3×3 matrix stored row-major in a C-contiguous (..., 3, 3) array.
using RowMajor3dMap = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
using ConstRowMajor3dMap = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

py::object lengths_object(const py::object& a, const py::object& b, const py::object& c, const py::object& d) {
    return make_result("CylinderLengths", a, b, c, d);
}

// IK solutions of the broadcast `shape` as an asmkin.IKSolution of arrays (NumPy scalars for shape ()).
py::object solutions_object(const std::vector<IKSolution>& s, const std::vector<py::ssize_t>& shape) {
    std::vector<py::array_t<double>> f;
    f.reserve(13);
    for (int k = 0; k < 13; ++k) f.push_back(new_array(shape, {}));
    py::array_t<bool> reachable(shape);
    std::vector<double*> p;
    p.reserve(f.size());
    for (auto& a : f) p.push_back(a.mutable_data());
    bool* r = reachable.mutable_data();
    for (std::size_t i = 0; i < s.size(); ++i) {
        const IKSolution& x = s[i];
        const double values[13] = {x.joints.theta_r,
                                   x.joints.phi,
                                   x.joints.psi,
                                   x.joints.theta_f,
                                   x.lengths.steer_right,
                                   x.lengths.steer_left,
                                   x.lengths.rear_pitch,
                                   x.lengths.front_pitch,
                                   x.stroke_margin.steer_right,
                                   x.stroke_margin.steer_left,
                                   x.stroke_margin.rear_pitch,
                                   x.stroke_margin.front_pitch,
                                   x.residual};
        for (int k = 0; k < 13; ++k) p[k][i] = values[k];
        r[i] = x.reachable;
    }
    auto q = [&](int k) { return squeeze_scalar(f[k]); };
    py::object joints = make_result("IKJoints", q(0), q(1), q(2), q(3));
    py::object reach = reachable.ndim() == 0 ? py::object(reachable[py::tuple()]) : py::object(reachable);
    return make_result("IKSolution", joints, lengths_object(q(4), q(5), q(6), q(7)),
                       lengths_object(q(8), q(9), q(10), q(11)), q(12), reach);
}

Unreachable to_unreachable(const std::string& unreachable) {
    if (unreachable == "raise") return Unreachable::raise;
    if (unreachable == "nearest") return Unreachable::nearest;
    throw py::value_error("unreachable = '" + unreachable + "': must be 'raise' or 'nearest'");
}

PitchPolicy to_policy(const py::object& policy) {
    if (py::isinstance<PitchPolicy>(policy)) return policy.cast<PitchPolicy>();
    if (py::isinstance<py::str>(policy)) {
        const auto s = policy.cast<std::string>();
        for (PitchPolicy p : {PitchPolicy::max_margin, PitchPolicy::rear_only, PitchPolicy::front_only,
                              PitchPolicy::equal_split, PitchPolicy::fixed_rear}) {
            if (s == to_string(p)) return p;
        }
        throw py::value_error("policy = '" + s +
                              "': must be 'max_margin', 'rear_only', 'front_only', 'equal_split' or 'fixed_rear'");
    }
    throw py::type_error("policy: expected a PitchPolicy or its name (str), got " + type_name(policy));
}

std::string shape_text(const py::array& a) { return py::str(a.attr("shape")).cast<std::string>(); }

// A 1-D float64 array argument as an Eigen vector.
Eigen::VectorXd vector_arg(const py::handle& value, const char* name) {
    py::array_t<double> a = as_real_array(value, name);
    if (a.ndim() != 1) {
        throw py::value_error(std::string(name) + ": expected a 1-D array, got shape " + shape_text(a));
    }
    Eigen::VectorXd v(a.shape(0));
    for (py::ssize_t i = 0; i < a.shape(0); ++i) v[i] = a.at(i);
    return v;
}

// The rear pose of articulated_path(): a PlanarPose or (x, y, heading).
PlanarPose to_pose(const py::object& start) {
    if (py::isinstance<PlanarPose>(start)) return start.cast<PlanarPose>();
    py::array_t<double> a = as_real_array(start, "start");
    if (a.ndim() != 1 || a.shape(0) != 3) {
        throw py::value_error("start: expected a PlanarPose or (x, y, heading), got shape " + shape_text(a));
    }
    return {a.at(0), a.at(1), a.at(2)};  // checked by articulated_path() ("start.x", ...)
}

py::object turning_object(const TurningRadius& r) { return make_result("TurningRadius", r.rear, r.front); }

py::array_t<double> matrix_array(const Eigen::MatrixX3d& m) {
    py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), py::ssize_t{3}});
    double* o = out.mutable_data();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        for (int j = 0; j < 3; ++j) o[3 * i + j] = m(i, j);
    }
    return out;
}

py::array_t<double> vector_array(const Eigen::VectorXd& v) {
    py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
    double* o = out.mutable_data();
    for (Eigen::Index i = 0; i < v.size(); ++i) o[i] = v[i];
    return out;
}

PlanarPose make_pose(double x, double y, double heading) {
    detail::require_finite(x, "PlanarPose.x");
    detail::require_finite(y, "PlanarPose.y");
    detail::require_finite(heading, "PlanarPose.heading");
    return {x, y, heading};
}

std::string repr(const PlanarPose& p) {
    return "PlanarPose(x=" + fmt(p.x) + ", y=" + fmt(p.y) + ", heading=" + fmt(p.heading) + ")";
}

// The Returns section of both IK calls; each appends what its residual measures.
constexpr const char* solution_doc = R"pbdoc(
Returns
-------
IKSolution
    (joints, lengths, stroke_margin, residual, reachable), arrays of the broadcast shape (NumPy scalars for
    one target): joints an IKJoints(theta_r, phi, psi, theta_f) [rad] within the joint ranges and roll
    limits (so ``m.forward(*sol.joints)`` evaluates them), lengths the pin-to-pin CylinderLengths [m]
    (eqs. (11), (12), (22), (25)), stroke_margin per cylinder min(l - l_min, l_max - l) [m], residual the
    distance from the target, reachable (bool) residual <= tolerance.
)pbdoc";

}  // namespace

void bind_kinematics(py::module_& m) {
    py::enum_<PitchPolicy>(m, "PitchPolicy",
                           R"pbdoc(
How orientation_ik() resolves the pitch redundancy (theta_r and theta_f both pitch the front unit).

docs/inverse-kinematics.md.
)pbdoc")
        .value("max_margin", PitchPolicy::max_margin,
               "Default: maximise the smaller stroke margin of the rear and front pitch cylinders.")
        .value("rear_only", PitchPolicy::rear_only, "theta_f = 0: the rear pitch joint alone pitches.")
        .value("front_only", PitchPolicy::front_only, "theta_r = 0: the front pitch joint alone pitches.")
        .value("equal_split", PitchPolicy::equal_split, "theta_r as close to theta_f as the ranges allow.")
        .value("fixed_rear", PitchPolicy::fixed_rear, "theta_r given by the caller (theta_r=...).");

    bind_exception<UnreachableError>(m, "UnreachableError", PyExc_ValueError, R"pbdoc(
An IK target outside the reach of the mechanism within its joint ranges (docs/inverse-kinematics.md).

A ValueError; the message names the argument (and element), the distance to the nearest reachable target and
the ranges. Pass unreachable='nearest' to get that solution instead of the exception.

Attributes
----------
nearest : IKSolution
    The nearest reachable solution, an IKSolution of scalars, reachable False.
)pbdoc",
                                     [](const UnreachableError& e, py::object& error) {
                                         error.attr("nearest") = solutions_object({e.nearest()}, {});
                                     });

    py::class_<PlanarPose> planar(m, "PlanarPose",
                                  R"pbdoc(
The rear unit's pose in the ground plane (docs/vehicle.md).

Parameters
----------
x, y : float, default 0.0
    O1 along x and y [m].
heading : float, default 0.0
    The rear unit's heading from the x axis [rad].

Raises
------
ValueError
    If a component is not finite.
)pbdoc");
    planar.def(py::init(&make_pose), py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("heading") = 0.0)
        .def_readonly("x", &PlanarPose::x, "O1 along x [m].")
        .def_readonly("y", &PlanarPose::y, "O1 along y [m].")
        .def_readonly("heading", &PlanarPose::heading, "The rear unit's heading from the x axis [rad].")
        .def(
            "__eq__",
            [](const PlanarPose& a, const PlanarPose& b) { return a.x == b.x && a.y == b.y && a.heading == b.heading; },
            py::is_operator())
        .def("__repr__", [](const PlanarPose& p) { return repr(p); })
        .def(py::pickle([](const PlanarPose& p) { return py::make_tuple(p.x, p.y, p.heading); },
                        [](const py::tuple& t) {
                            return make_pose(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
                        }));
    immutable_value(planar, {"PlanarPose", "p", nullptr, {"x", "y", "heading"}});

    m.def(
        "orientation_from_ypr",
        [](const py::object& yaw, const py::object& pitch, const py::object& roll) {
            Broadcast b = broadcast({{"yaw", yaw}, {"pitch", pitch}, {"roll", roll}});
            py::array_t<double> out = new_array(b.shape, {3, 3});
            double* o = out.mutable_data();
            {
                py::gil_scoped_release release;
                for (std::size_t i = 0; i < b.count; ++i) {
                    const auto name = [&](const char* n) { return detail::element_name(n, i, b.count); };
                    detail::require_finite(b.data(0)[i], name("yaw"));
                    detail::require_finite(b.data(1)[i], name("pitch"));
                    detail::require_finite(b.data(2)[i], name("roll"));
                    RowMajor3dMap(o + 9 * i) = orientation_from_ypr(b.data(0)[i], b.data(1)[i], b.data(2)[i]);
                }
            }
            return out;
        },
        py::arg("yaw"), py::arg("pitch"), py::arg("roll"),
        R"pbdoc(
Rz(yaw) Ry(pitch) Rx(roll): rotation matrices from yaw, pitch and roll.

The yaw-pitch-roll convention of eq. (1); pitch > 0 turns the nose down, as theta_r and theta_f do.

Parameters
----------
yaw, pitch, roll : array_like of float, broadcast together
    The angles [rad], scalars or arrays that broadcast together.

Returns
-------
numpy.ndarray of float64, shape (..., 3, 3)
    One rotation matrix for each element of the broadcast shape ....

Raises
------
ValueError
    For a non-finite angle (the message names the element) or shapes that do not broadcast.
)pbdoc");

    py::object cls = m.attr("Mechanism");

    method(
        cls, "orientation_ik",
        [](const Mechanism& self, const py::object& R, const py::object& yaw, const py::object& pitch,
           const py::object& roll, const py::object& policy, const py::object& theta_r, const std::string& unreachable,
           double tolerance, const py::object& threads) {
            const bool ypr = !yaw.is_none() || !pitch.is_none() || !roll.is_none();
            if (ypr && !R.is_none()) throw py::value_error("orientation_ik(): give R or yaw/pitch/roll, not both");
            if (!ypr && R.is_none()) throw py::type_error("orientation_ik(): give R (..., 3, 3) or yaw, pitch, roll");
            OrientationIKOptions options;
            options.policy = policy.is_none() ? (theta_r.is_none() ? PitchPolicy::max_margin : PitchPolicy::fixed_rear)
                                              : to_policy(policy);
            if (options.policy == PitchPolicy::fixed_rear && theta_r.is_none()) {
                throw py::value_error("policy = 'fixed_rear' needs theta_r [rad]");
            }
            if (options.policy != PitchPolicy::fixed_rear && !theta_r.is_none()) {
                throw py::value_error("theta_r is given only with policy 'fixed_rear' (got policy '" +
                                      to_string(options.policy) + "')");
            }
            options.on_unreachable = to_unreachable(unreachable);
            options.tolerance = tolerance;
            options.validate();
            std::vector<ArrayArg> args;  // ArrayArg holds handles: the objects below outlive it
            const py::object zero = py::float_(0.0);
            const py::object yaw_arg = yaw.is_none() ? zero : yaw, pitch_arg = pitch.is_none() ? zero : pitch,
                             roll_arg = roll.is_none() ? zero : roll;
            py::object flat;
            if (ypr) {
                args = {{"yaw", yaw_arg}, {"pitch", pitch_arg}, {"roll", roll_arg}};
            } else {
                py::array_t<double> a = as_real_array(R, "R");
                if (a.ndim() < 2 || a.shape(a.ndim() - 1) != 3 || a.shape(a.ndim() - 2) != 3) {
                    throw py::value_error("R: expected shape (..., 3, 3), got " + shape_text(a));
                }
                py::list shape;
                for (py::ssize_t d = 0; d + 2 < a.ndim(); ++d) shape.append(a.shape(d));
                shape.append(9);
                flat = a.attr("reshape")(py::tuple(shape));
                args = {{"R", flat, 1, 9}};
            }
            if (!theta_r.is_none()) args.push_back({"theta_r", theta_r});
            Broadcast b = broadcast(args);
            const double* theta_rs = theta_r.is_none() ? nullptr : b.data(args.size() - 1);
            const unsigned t = to_thread_count(threads);
            std::vector<IKSolution> solutions(b.count);
            {
                py::gil_scoped_release release;
                // The rotations, row-major: R's own data, or the yaw/pitch/roll made into matrices (eq. (1)).
                std::vector<double> rotations;
                if (ypr) {
                    rotations.resize(9 * b.count);
                    for (std::size_t i = 0; i < b.count; ++i) {
                        const auto name = [&](const char* n) { return detail::element_name(n, i, b.count); };
                        detail::require_finite(b.data(0)[i], name("yaw"));
                        detail::require_finite(b.data(1)[i], name("pitch"));
                        detail::require_finite(b.data(2)[i], name("roll"));
                        Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rotations.data() + 9 * i) =
                            orientation_from_ypr(b.data(0)[i], b.data(1)[i], b.data(2)[i]);
                    }
                }
                for (std::size_t i = 0; theta_rs != nullptr && i < b.count; ++i) {
                    detail::require_finite(theta_rs[i], detail::element_name("theta_r", i, b.count));
                }
                orientation_ik_batch(self, ypr ? rotations.data() : b.data(0), b.count, options, solutions.data(),
                                     theta_rs, t, ypr ? "yaw/pitch/roll" : "R");
            }
            return solutions_object(solutions, b.shape);
        },
        py::arg("R") = py::none(), py::kw_only(), py::arg("yaw") = py::none(), py::arg("pitch") = py::none(),
        py::arg("roll") = py::none(), py::arg("policy") = py::none(), py::arg("theta_r") = py::none(),
        py::arg("unreachable") = "raise", py::arg("tolerance") = 1e-9, py::arg("threads") = py::none(),
        (std::string(R"pbdoc(
Orientation IK: joints with ¹R₅ = Ry(theta_r) Rz(phi) Rx(psi) Ry(theta_f) equal to the target.

The rotation of eqs. (2)–(5), within the joint ranges. Give either R or yaw/pitch/roll. Not in the paper;
docs/inverse-kinematics.md.

Parameters
----------
R : array_like of float, shape (..., 3, 3), optional
    Rotation matrices of the front unit relative to the rear: finite, max abs(RᵀR − I) ≤ 1e-6, det > 0.
yaw, pitch, roll : array_like of float, optional
    The target as angles [rad] (Rz Ry Rx as in eq. (1); missing ones are 0), broadcast together.
policy : PitchPolicy or str, optional
    A PitchPolicy or its name; default 'max_margin' (or 'fixed_rear' when theta_r is given).
theta_r : array_like of float, optional
    The rear pitch [rad] of policy 'fixed_rear', which broadcasts with the targets.
unreachable : {'raise', 'nearest'}, default 'raise'
    'raise' (UnreachableError, whose .nearest is the nearest reachable solution) or 'nearest' (return it,
    reachable False).
tolerance : float, default 1e-9
    The largest residual [rad] that counts as reached.
threads : int, optional
    None (the default thread count, at most one per 512 targets) or a count from 1 to 1024; the targets are
    solved in parallel with the GIL released, and the result is the same bit for bit whatever the count
    (docs/threads.md).
)pbdoc") +
         solution_doc + R"pbdoc(    Here residual is the rotation angle between ¹R₅(joints) and the target [rad].

Raises
------
UnreachableError
    A ValueError, for a target out of reach with unreachable='raise'.
ValueError
    For R and yaw/pitch/roll both given, R not a rotation or of the wrong shape, a non-finite angle,
    theta_r without policy 'fixed_rear' (or 'fixed_rear' without theta_r), or an unknown policy or
    `unreachable`.
TypeError
    For neither R nor yaw/pitch/roll given, or a policy that is neither a PitchPolicy nor a str.
)pbdoc")
            .c_str());

    method(
        cls, "position_ik",
        [](const Mechanism& self, const py::object& target, const std::string& unreachable, double tolerance,
           const py::object& threads) {
            PositionIKOptions options;
            options.on_unreachable = to_unreachable(unreachable);
            options.tolerance = tolerance;
            options.validate();
            Broadcast b = broadcast({{"target", target, 1, 3}});
            const unsigned t = to_thread_count(threads);
            std::vector<IKSolution> solutions(b.count);
            {
                py::gil_scoped_release release;
                position_ik_batch(self, b.data(0), b.count, options, solutions.data(), t, "target");
            }
            return solutions_object(solutions, b.shape);
        },
        py::arg("target"), py::kw_only(), py::arg("unreachable") = "raise", py::arg("tolerance") = 1e-9,
        py::arg("threads") = py::none(),
        (std::string(R"pbdoc(
Position IK: joints that put O5 (front_center) at a target in the rear frame, within the joint ranges.

Of the one-parameter family of solutions, the one nearest the neutral position (smallest
theta_r² + phi² + psi² + theta_f²). Not in the paper; docs/inverse-kinematics.md.

Parameters
----------
target : array_like of float, shape (..., 3)
    Targets for O5 in the rear frame 1 [m].
unreachable : {'raise', 'nearest'}, default 'raise'
    'raise' (UnreachableError with .nearest, the least-squares point) or 'nearest' (return it, reachable
    False).
tolerance : float, default 1e-9
    The largest residual [m] that counts as reached.
threads : int, optional
    None (the default thread count, at most one per 512 targets) or a count from 1 to 1024; the targets are
    solved in parallel with the GIL released, and the result is the same bit for bit whatever the count
    (docs/threads.md).
)pbdoc") +
         solution_doc + R"pbdoc(    Here residual is the distance between O5(joints) and the target [m].

Raises
------
UnreachableError
    A ValueError, for a target out of reach with unreachable='raise'.
ValueError
    For a target not of shape (..., 3) or not finite (the message names the element), or an unknown
    `unreachable` or a bad tolerance.
)pbdoc")
            .c_str());

    method(
        cls, "turning_radius",
        [](const Mechanism& self, const py::object& phi, const py::object& limits) {
            const Limits policy = to_limits(limits);
            Broadcast b = broadcast({{"phi", phi}});
            py::array_t<double> rear = new_array(b.shape, {}), front = new_array(b.shape, {});
            double *r = rear.mutable_data(), *f = front.mutable_data();
            const double* phis = b.data(0);
            {
                // Without the GIL: py::value_error is a C++ exception, translated once the GIL is back.
                py::gil_scoped_release release;
                for (std::size_t i = 0; i < b.count; ++i) {
                    const TurningRadius t =
                        naming_element(i, b.count, [&] { return turning_radius(self, phis[i], policy); });
                    r[i] = t.rear;
                    f[i] = t.front;
                }
            }
            return make_result("TurningRadius", squeeze_scalar(rear), squeeze_scalar(front));
        },
        py::arg("phi"), py::kw_only(), py::arg("limits") = "raise",
        (std::string(R"pbdoc(
Steady turning radii at a steer angle: R_rear = (a cos φ + b) / sin φ, R_front = (a + b cos φ) / sin φ.

The signed radii of the paths of O1 and O5, with a = l1 + l2 and b = l3 + l4 (planar model, no track slip;
not in the paper, docs/vehicle.md).

Parameters
----------
phi : array_like of float, any shape
    The steer angle φ [rad].
)pbdoc") +
         limits_doc + R"pbdoc(
Returns
-------
TurningRadius
    (rear, front) [m], each float64 of the shape of `phi` (NumPy scalars for a scalar): positive for a left
    turn (phi > 0), negative for a right turn, inf for phi = 0; both NaN where limits='nan' masks.

Raises
------
ValueError
    With limits='raise', for phi outside the steer range or not finite; with 'ignore', for abs(phi) ≥ π/2
    or phi not finite; for `limits` not 'raise', 'nan' or 'ignore'. A batch names the element (phi[3]).
TypeError
    For `limits` not a str.
)pbdoc")
            .c_str());

    method(
        cls, "min_turning_radius",
        [](const Mechanism& self) {
            const MinTurningRadius r = min_turning_radius(self);
            return make_result("MinTurningRadius", r.phi_left, turning_object(r.left), r.phi_right,
                               turning_object(r.right));
        },
        R"pbdoc(
The tightest turns, at the ends of the steer range (docs/vehicle.md).

Returns
-------
MinTurningRadius
    (phi_left, left, phi_right, right): phi_left = steer range hi and phi_right = lo [rad], left and right
    their TurningRadius [m] (see turning_radius).
)pbdoc");

    method(
        cls, "articulated_path",
        [](const Mechanism& self, const py::object& t, const py::object& phi, const py::object& speed,
           const py::object& start, const py::object& substeps_arg, const py::object& limits) {
            const Limits policy = to_limits(limits);
            const int substeps = to_integer(substeps_arg, "substeps", 1, 10000);
            const Eigen::VectorXd times = vector_arg(t, "t");
            py::object phi_values = phi;
            if (PyCallable_Check(phi.ptr())) {
                py::array_t<double> ta = vector_array(times);
                py::array_t<double> values = as_real_array(phi(ta), "phi(t)");
                if (values.ndim() == 0) {
                    values = as_real_array(py::module_::import("numpy").attr("full")(times.size(), values), "phi(t)");
                } else if (values.ndim() != 1 || values.shape(0) != times.size()) {
                    throw py::value_error("phi(t): the callable returned shape " + shape_text(values) +
                                          " for t of shape (" + std::to_string(times.size()) + ",)");
                }
                phi_values = values;
            }
            const Eigen::VectorXd angles = vector_arg(phi_values, "phi");
            py::array_t<double> sa = as_real_array(speed, "speed");
            const Eigen::VectorXd speeds =
                sa.ndim() == 0 ? Eigen::VectorXd::Constant(1, sa.at()) : vector_arg(sa, "speed");
            const PlanarPose pose = to_pose(start);
            VehiclePath path;
            {
                py::gil_scoped_release release;
                path = articulated_path(self, times, angles, speeds, pose, substeps, policy);
            }
            return make_result("VehiclePath", vector_array(path.t), vector_array(path.phi), matrix_array(path.rear),
                               matrix_array(path.front), vector_array(path.offtracking));
        },
        py::arg("t"), py::arg("phi"), py::arg("speed") = 1.0, py::kw_only(), py::arg("start") = PlanarPose{},
        py::arg("substeps") = 10, py::arg("limits") = "raise",
        R"pbdoc(
Paths of both units for a steering profile (planar kinematic model, no track slip).

O1 moves at `speed` along the rear heading χ, χ' = (v sin φ − b φ') / (a cos φ + b),
O5 = O1 + a e(χ) + b e(χ + φ), a = l1 + l2, b = l3 + l4. Not in the paper; docs/vehicle.md.

Parameters
----------
t : array_like of float, shape (n,)
    Strictly increasing times [s], n ≥ 2.
phi : array_like of float, shape (n,), or callable
    Steer angles [rad], or a callable called once with the array t (returning (n,) or a scalar); linear
    between samples.
speed : float or array_like of float, shape (n,), default 1.0
    The speed of O1 [m/s], linear between samples.
start : PlanarPose or sequence of 3 float, default PlanarPose()
    (x, y, heading) of O1 at t[0] [m, m, rad].
substeps : int, default 10
    RK4 steps per interval, 1 … 10000.
limits : {'raise', 'ignore'}, default 'raise'
    A steer angle outside the steer range: 'raise', a ValueError naming the sample; 'ignore', integrated
    anyway (abs(phi) < π/2 still). 'nan' raises ValueError: the integration would carry one masked sample's
    NaN into every later pose.

Returns
-------
VehiclePath
    (t, phi, rear (n, 3), front (n, 3), offtracking (n,)): rows (x, y, heading) of O1 and O5 [m, m, rad],
    and the signed distance of O1 from the path O5 has traced [m], positive to the right of it, NaN where O1
    has no foot on it yet.

Raises
------
ValueError
    With limits='raise', for phi outside the steer range; for arrays of the wrong shape, times not strictly
    increasing, non-finite values, substeps outside 1 … 10000, or `limits` not 'raise' or 'ignore'.
TypeError
    For substeps not an integer; for `limits` not a str.
)pbdoc");

    method(
        cls, "nose_rise",
        [](const Mechanism& self, const py::object& samples_arg, const py::object& nose, double theta_r, double phi,
           double psi) {
            const int samples = to_integer(samples_arg, "samples", 2, 1000000);
            Eigen::Vector3d point(self.chain().l4, 0.0, 0.0);
            if (!nose.is_none()) {
                py::array_t<double> a = as_real_array(nose, "nose");
                if (a.ndim() != 1 || a.shape(0) != 3) {
                    throw py::value_error("nose: expected a point (3,) in frame 5 [m], got shape " + shape_text(a));
                }
                point = Eigen::Vector3d(a.at(0), a.at(1), a.at(2));
            }
            NoseRise r;
            {
                py::gil_scoped_release release;
                r = nose_rise(self, samples, point, theta_r, phi, psi);
            }
            return make_result("NoseRise", vector_array(r.front_pitch), vector_array(r.theta_f), matrix_array(r.nose),
                               vector_array(r.dz_dl));
        },
        py::arg("samples") = 101, py::kw_only(), py::arg("nose") = py::none(), py::arg("theta_r") = 0.0,
        py::arg("phi") = 0.0, py::arg("psi") = 0.0,
        R"pbdoc(
The front unit's nose as the front pitch cylinder strokes (active control mode, section 2; docs/vehicle.md).

With the library's conventions dz_dl > 0: retracting the cylinder lowers the nose (docs/errata.md).

Parameters
----------
samples : int, default 101
    Cylinder lengths sampled across the range of theta_f, 2 … 1000000.
nose : array_like of float, shape (3,), optional
    A point of the front unit in frame 5 [m]; default (l4, 0, 0), the front end of its centre line.
theta_r, phi, psi : float, default 0.0
    The other joints, held [rad].

Returns
-------
NoseRise
    (front_pitch, theta_f, nose, dz_dl): front_pitch (samples,) cylinder lengths [m] increasing across the
    range of theta_f, theta_f (samples,) [rad] (inverse of eq. (25)), nose (samples, 3) the point in the rear
    frame [m] (nose[:, 2] its height), dz_dl (samples,) slope of the height over the length [m/m].

Raises
------
ValueError
    For samples outside 2 … 1000000, `nose` not of shape (3,), or held joints outside their ranges.
TypeError
    For samples not an integer.
)pbdoc");
}

}  // namespace asmkin::python
