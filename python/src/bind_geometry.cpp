// Transforms (section 3, eq. (1)), the chain (eqs. (2)–(6)), the cylinder type and the three cylinder
// linkages of section 4.

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <string>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "asmkin/chain.hpp"
#include "asmkin/cylinder_linkage.hpp"
#include "asmkin/cylinder_spec.hpp"
#include "asmkin/front_pitch_linkage.hpp"
#include "asmkin/rear_pitch_linkage.hpp"
#include "asmkin/steer_linkage.hpp"
#include "asmkin/transforms.hpp"
#include "bindings.hpp"
#include "values.hpp"

namespace asmkin::python {

namespace {

Axis to_axis(const py::object& axis) {
    if (py::isinstance<Axis>(axis)) return axis.cast<Axis>();
    if (py::isinstance<py::str>(axis)) {
        const auto s = axis.cast<std::string>();
        if (s == "x") return Axis::x;
        if (s == "y") return Axis::y;
        if (s == "z") return Axis::z;
    }
    throw py::value_error("axis = " + py::repr(axis).cast<std::string>() + ": must be 'x', 'y', 'z' or an asmkin.Axis");
}

// A RearPose, or any sequence (x1, y1, z1, psi1, theta1, phi1); None is the zero pose.
RearPose to_pose(const py::object& pose) {
    if (pose.is_none()) return {};
    if (py::isinstance<RearPose>(pose)) return pose.cast<RearPose>();
    py::array_t<double> a = as_real_array(pose, "rear_pose");
    if (a.ndim() != 1 || a.shape(0) != 6) {
        throw py::value_error("rear_pose: expected a RearPose or 6 values (x1, y1, z1, psi1, theta1, phi1)");
    }
    return {a.at(0), a.at(1), a.at(2), a.at(3), a.at(4), a.at(5)};
}

py::array_t<double> stack(const std::array<Eigen::Matrix4d, 5>& T) {
    py::array_t<double> out({5, 4, 4});
    auto o = out.mutable_unchecked<3>();
    for (py::ssize_t k = 0; k < 5; ++k)
        for (py::ssize_t i = 0; i < 4; ++i)
            for (py::ssize_t j = 0; j < 4; ++j) o(k, i, j) = T[static_cast<std::size_t>(k)](i, j);
    return out;
}

// Applies a scalar member of CylinderLinkage elementwise over any array shape; an error names the element.
template <class F>
py::object elementwise(const CylinderLinkage& L, const py::object& x, const char* name, F f) {
    Broadcast b = broadcast({{name, x}});
    py::array_t<double> out = new_array(b.shape, {});
    double* o = out.mutable_data();
    const double* in = b.data(0);
    {
        py::gil_scoped_release release;
        for (std::size_t i = 0; i < b.count; ++i) {
            o[i] = naming_element(i, b.count, [&] { return (L.*f)(in[i]); });
        }
    }
    return squeeze_scalar(out);
}

// The numpydoc sections of the CylinderLinkage methods that take θ, up to the meaning of their result.
constexpr const char* theta_doc = R"pbdoc(Parameters
----------
theta : array_like of float, any shape
    Joint angle θ [rad].

Returns
-------
numpy.ndarray of float64, shape of `theta`, or numpy.float64 for a scalar
)pbdoc";

// The numpydoc entries of the parameters the chain functions share; each one's Parameters start with chain_doc.
constexpr const char* chain_doc = R"pbdoc(
Parameters
----------
chain : ChainLengths
    The link lengths l1 … l4.
joints : JointAngles
    The joint angles θr, φ, ψ, θf.
)pbdoc";
constexpr const char* point_doc = R"pbdoc(point : array_like of float, shape (3,)
    The point p in frame 5 [m].
)pbdoc";
constexpr const char* rear_pose_doc = R"pbdoc(rear_pose : RearPose or sequence of 6 float or None, optional
    The rear unit's pose (x1, y1, z1, psi1, theta1, phi1) [m, rad] of eq. (1); None is the zero pose.
)pbdoc";

// A double member of a bound struct: its Python name and the docstring of its property.
template <class T>
struct Field {
    const char* name;
    double T::*member;
    const char* doc;
};

template <class T, std::size_t N>
using Fields = std::array<Field<T>, N>;

template <class T, std::size_t N, std::size_t... I>
auto field_tuple(const T& v, const Fields<T, N>& fields, std::index_sequence<I...> /*unused*/) {
    return py::make_tuple(v.*fields[I].member...);  // typed as tuple[float, ...] in the signature
}

// ==, !=, a repr "Name(field=value, ...)" and pickling by the field values, for a struct of doubles; an
// unpickled value is validated as a constructed one is.
template <class T, std::size_t N>
void value_methods(py::class_<T>& cls, const char* class_name, const Field<T> (&list)[N]) {
    Fields<T, N> fields;
    std::copy(std::begin(list), std::end(list), fields.begin());
    eq_repr(cls,
            [class_name, fields](const T& v) {
                std::string out = std::string(class_name) + "(";
                for (std::size_t i = 0; i < N; ++i) {
                    out += (i == 0 ? "" : ", ") + std::string(fields[i].name) + "=" + fmt(v.*fields[i].member);
                }
                return out + ")";
            })
        .def(py::pickle([fields](const T& v) { return field_tuple(v, fields, std::make_index_sequence<N>{}); },
                        [fields](const py::tuple& state) {
                            T v{};
                            for (std::size_t i = 0; i < N; ++i) v.*fields[i].member = state[i].cast<double>();
                            v.validate();
                            return v;
                        }));
}

// The docstring of a struct of positive lengths: the summary, then Parameters from the fields' docs (the
// same text as their properties'), then what validate() raises.
template <class T, std::size_t N>
std::string lengths_doc(const char* summary, const Field<T> (&fields)[N]) {
    std::string doc = std::string(summary) + "\nParameters\n----------\n";
    for (const Field<T>& f : fields) doc += std::string(f.name) + " : float\n    " + f.doc + "\n";
    return doc + "\nRaises\n------\nValueError\n    If a length is not finite and positive.\n" +
           "\nWarns\n-----\nAsmkinUnitWarning\n    If a length is above 10 m: millimetres passed for metres?\n";
}

// Warns (AsmkinUnitWarning) for the first of the {name, value} above detail::plausible_length: "SteerGeometry.ab
// = 177 m is more than 10 m; asmkin uses metres: did you pass mm?". A warning, not an error: a large vehicle
// is a valid geometry, and the core computes it.
void warn_if_millimetres(const char* class_name, std::initializer_list<std::pair<const char*, double>> values) {
    for (const auto& [name, value] : values) {
        if (value > detail::plausible_length) {
            warn_units(std::string(class_name) + "." + name + " = " + fmt(value) + " m is more than " +
                       fmt(detail::plausible_length) + " m; " + detail::metres_advice);
            return;
        }
    }
}

template <class T, std::size_t N, std::size_t... I>
void bind_length_init(py::class_<T>& cls, const char* class_name, const Field<T> (&fields)[N],
                      std::index_sequence<I...> /*unused*/) {
    cls.def(py::init([class_name, names = std::array<const char*, N>{fields[I].name...}](decltype(I, 0.0)... lengths) {
                T v{lengths...};
                v.validate();
                warn_if_millimetres(class_name, {{names[I], lengths}...});
                return v;
            }),
            py::arg(fields[I].name)...);
}

// Read-only properties of the fields, and the class an immutable value (values.hpp) whose messages write
// `var` and, for a Mechanism field, `mechanism_field`.
template <class T, std::size_t N>
void readonly_fields(py::class_<T>& cls, const char* class_name, const Field<T> (&fields)[N], const char* var,
                     const char* mechanism_field) {
    ValueInfo info{class_name, var, mechanism_field, {}};
    for (const Field<T>& f : fields) {
        cls.def_readonly(f.name, f.member, f.doc);
        info.fields.emplace_back(f.name);
    }
    immutable_value(cls, std::move(info));
}

// A struct of positive lengths, bound with its docstring, its constructor taking the fields in order, a
// read-only property for each field, replace() and its value_methods.
template <class T, std::size_t N>
py::class_<T> bind_lengths(py::module_& m, const char* class_name, const char* summary, const Field<T> (&fields)[N],
                           const char* var, const char* mechanism_field) {
    py::class_<T> cls(m, class_name, lengths_doc(summary, fields).c_str());
    bind_length_init(cls, class_name, fields, std::make_index_sequence<N>{});
    readonly_fields(cls, class_name, fields, var, mechanism_field);
    value_methods(cls, class_name, fields);
    return cls;
}

// The docstring of a geometry's method that returns the CylinderLinkage of one of its cylinders.
std::string linkage_doc(const char* summary, const char* length) {
    return std::string("\n") + summary + "\n\nReturns\n-------\nCylinderLinkage\n    " + length + ".\n";
}

// A CylinderLinkage method of θ, elementwise; its docstring is `summary`, theta_doc, then what it gives.
void theta_method(py::class_<CylinderLinkage>& cls, const char* name, double (CylinderLinkage::*f)(double) const,
                  const char* summary, const char* result) {
    cls.def(
        name, [f](const CylinderLinkage& L, const py::object& theta) { return elementwise(L, theta, "theta", f); },
        py::arg("theta"), (std::string("\n") + summary + "\n\n" + theta_doc + "    " + result + "\n").c_str());
}

}  // namespace

void bind_geometry(py::module_& m) {
    // ---- transforms.hpp ------------------------------------------------------------------------------
    py::enum_<Axis>(m, "Axis", "The axis of an elementary rotation Rot(axis, θ).")
        .value("x", Axis::x)
        .value("y", Axis::y)
        .value("z", Axis::z);

    m.def(
        "rot", [](const py::object& axis, double angle) { return rot(to_axis(axis), angle); }, py::arg("axis"),
        py::arg("angle"),
        R"pbdoc(
Rot(axis, θ): the homogeneous rotation by `angle` about one axis (section 3).

Parameters
----------
axis : {'x', 'y', 'z'} or Axis
    The axis of rotation.
angle : float
    The angle θ [rad].

Returns
-------
numpy.ndarray of float64, shape (4, 4)
    The homogeneous transform Rot(axis, θ).

Raises
------
ValueError
    If `axis` is not 'x', 'y', 'z' or an asmkin.Axis.
)pbdoc");
    m.def("trans", &trans, py::arg("x"), py::arg("y"), py::arg("z"),
          R"pbdoc(
Trans(x, y, z): the homogeneous translation by (x, y, z) (section 3).

Parameters
----------
x, y, z : float
    The translation along each axis [m].

Returns
-------
numpy.ndarray of float64, shape (4, 4)
    The homogeneous transform Trans(x, y, z).
)pbdoc");

    py::class_<RearPose> pose(m, "RearPose",
                              R"pbdoc(
Pose of the rear unit in the world, (x1, y1, z1, psi1, theta1, phi1) of section 3.

The position of O1 and the roll ψ1, pitch θ1 and yaw φ1 of the rear unit, the inputs of eq. (1).
Iterable as the six values, in that order.

Parameters
----------
x1, y1, z1 : float, default 0.0
    Position of O1 along x0, y0, z0 [m].
psi1 : float, default 0.0
    Roll ψ1 about x [rad].
theta1 : float, default 0.0
    Pitch θ1 about y [rad].
phi1 : float, default 0.0
    Yaw φ1 about z [rad].

Raises
------
ValueError
    If a component is not finite.
)pbdoc");
    pose.def(py::init([](double x1, double y1, double z1, double psi1, double theta1, double phi1) {
                 const RearPose p{x1, y1, z1, psi1, theta1, phi1};
                 T_0_1(p);  // validates every component
                 return p;
             }),
             py::arg("x1") = 0.0, py::arg("y1") = 0.0, py::arg("z1") = 0.0, py::arg("psi1") = 0.0,
             py::arg("theta1") = 0.0, py::arg("phi1") = 0.0);
    const Field<RearPose> pose_fields[] = {
        {"x1", &RearPose::x1, "Position of O1 along x0 [m]."},    {"y1", &RearPose::y1, "Position of O1 along y0 [m]."},
        {"z1", &RearPose::z1, "Position of O1 along z0 [m]."},    {"psi1", &RearPose::psi1, "Roll ψ1 about x [rad]."},
        {"theta1", &RearPose::theta1, "Pitch θ1 about y [rad]."}, {"phi1", &RearPose::phi1, "Yaw φ1 about z [rad]."},
    };
    readonly_fields(pose, "RearPose", pose_fields, "p", nullptr);
    pose.def("__iter__",
             [](const RearPose& p) { return py::iter(py::make_tuple(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1)); });
    eq_repr(pose,
            [](const RearPose& p) {
                return "RearPose(x1=" + fmt(p.x1) + ", y1=" + fmt(p.y1) + ", z1=" + fmt(p.z1) +
                       ", psi1=" + fmt(p.psi1) + ", theta1=" + fmt(p.theta1) + ", phi1=" + fmt(p.phi1) + ")";
            })
        .def(py::pickle([](const RearPose& p) { return py::make_tuple(p.x1, p.y1, p.z1, p.psi1, p.theta1, p.phi1); },
                        [](const py::tuple& t) {
                            const RearPose p = to_pose(t);
                            T_0_1(p);  // validates every component
                            return p;
                        }));

    m.def(
        "T_0_1", [](const py::object& rear_pose) { return T_0_1(to_pose(rear_pose)); }, py::arg("rear_pose"),
        R"pbdoc(
⁰T₁ = Trans(x1, y1, z1) Rot(z, φ1) Rot(y, θ1) Rot(x, ψ1), eq. (1): the rear unit in the world.

Parameters
----------
rear_pose : RearPose or sequence of 6 float or None
    The pose (x1, y1, z1, psi1, theta1, phi1) [m, m, m, rad, rad, rad]; None is the zero pose.

Returns
-------
numpy.ndarray of float64, shape (4, 4)
    The homogeneous transform ⁰T₁.

Raises
------
ValueError
    If `rear_pose` is neither a RearPose nor 6 values, or a component is not finite.
)pbdoc");

    // ---- chain.hpp -----------------------------------------------------------------------------------
    const Field<ChainLengths> chain_fields[] = {
        {"l1", &ChainLengths::l1, "O1 to the rear pitch axis; 2·l1 is the rear unit's length [m]."},
        {"l2", &ChainLengths::l2, "Rear pitch axis to steer axis [m]."},
        {"l3", &ChainLengths::l3, "Steer axis to front pitch axis [m]."},
        {"l4", &ChainLengths::l4, "Front pitch axis to O5; 2·l4 is the front unit's length [m]."},
    };
    bind_lengths(m, "ChainLengths", R"pbdoc(
Link lengths l1 … l4 of the chain (section 3, eqs. (2)–(5)).
)pbdoc",
                 chain_fields, "c", "chain");

    py::class_<JointAngles> joints(m, "JointAngles", R"pbdoc(
The four joint angles (theta_r, phi, psi, theta_f) of the chain (section 3).

No joint range applies here: a Mechanism checks the ranges.

Parameters
----------
theta_r : float, default 0.0
    θr, rear pitch about y [rad]; > 0 turns the front down.
phi : float, default 0.0
    φ, steer about z [rad]; > 0 turns the front unit left.
psi : float, default 0.0
    ψ, passive roll about x [rad].
theta_f : float, default 0.0
    θf, front pitch about y [rad].

Raises
------
ValueError
    If an angle is not finite.
)pbdoc");
    joints.def(py::init([](double theta_r, double phi, double psi, double theta_f) {
                   JointAngles q{theta_r, phi, psi, theta_f};
                   q.validate();
                   return q;
               }),
               py::arg("theta_r") = 0.0, py::arg("phi") = 0.0, py::arg("psi") = 0.0, py::arg("theta_f") = 0.0);
    const Field<JointAngles> joint_fields[] = {
        {"theta_r", &JointAngles::theta_r, "θr, rear pitch about y [rad]; > 0 turns the front down."},
        {"phi", &JointAngles::phi, "φ, steer about z [rad]; > 0 turns the front unit left."},
        {"psi", &JointAngles::psi, "ψ, passive roll about x [rad]."},
        {"theta_f", &JointAngles::theta_f, "θf, front pitch about y [rad]."},
    };
    readonly_fields(joints, "JointAngles", joint_fields, "q", nullptr);
    value_methods(joints, "JointAngles", joint_fields);

    // The four joint transforms, eqs. (2)-(5): one binding and one docstring shape for each.
    struct JointTransform {
        const char* name;
        Eigen::Matrix4d (*function)(double, double);
        const char* link;
        const char* angle;
        const char* formula;  // the product, with its equation
        const char* angle_doc;
        const char* symbol;  // the transform, as in ¹T₂
    };
    const JointTransform joint_transforms[] = {
        {"T_1_2", &T_1_2, "l1", "theta_r", "¹T₂ = Trans(l1, 0, 0) Rot(y, θr), eq. (2).", "Rear pitch θr [rad].", "¹T₂"},
        {"T_2_3", &T_2_3, "l2", "phi", "²T₃ = Trans(l2, 0, 0) Rot(z, φ), eq. (3).", "Steer φ [rad].", "²T₃"},
        {"T_3_4", &T_3_4, "l3", "psi", "³T₄ = Trans(l3, 0, 0) Rot(x, ψ), eq. (4).", "Roll ψ [rad].", "³T₄"},
        {"T_4_5", &T_4_5, "l4", "theta_f", "⁴T₅ = Rot(y, θf) Trans(l4, 0, 0), eq. (5).", "Front pitch θf [rad].",
         "⁴T₅"},
    };
    for (const JointTransform& t : joint_transforms) {
        const std::string doc = std::string("\n") + t.formula + "\n\nParameters\n----------\n" + t.link +
                                " : float\n    The link length " + t.link + " [m].\n" + t.angle + " : float\n    " +
                                t.angle_doc + "\n\nReturns\n-------\nnumpy.ndarray of float64, shape (4, 4)\n" +
                                "    The homogeneous transform " + t.symbol + ".\n";
        m.def(t.name, t.function, py::arg(t.link), py::arg(t.angle), doc.c_str());
    }
    m.def(
        "frames",
        [](const ChainLengths& c, const JointAngles& q, const py::object& pose) {
            return stack(frames(c, q, to_pose(pose)));
        },
        py::arg("chain"), py::arg("joints"), py::arg("rear_pose") = py::none(),
        (std::string(R"pbdoc(
⁰T₁ … ⁰T₅ of one configuration, eq. (6).

No joint limits apply: use Mechanism.frames for broadcasting and range checks.
)pbdoc") +
         chain_doc + rear_pose_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (5, 4, 4)
    The frames ⁰T₁, ⁰T₂, ⁰T₃, ⁰T₄, ⁰T₅, in that order.
)pbdoc")
            .c_str());
    m.def(
        "forward",
        [](const ChainLengths& c, const JointAngles& q, const py::object& pose) {
            return forward(c, q, to_pose(pose));
        },
        py::arg("chain"), py::arg("joints"), py::arg("rear_pose") = py::none(),
        (std::string(R"pbdoc(
⁰T₅ of one configuration, eq. (6): the front unit in the world.

No joint limits apply: use Mechanism.forward for broadcasting and range checks.
)pbdoc") +
         chain_doc + rear_pose_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (4, 4)
    The homogeneous transform ⁰T₅ = ⁰T₁ ¹T₂ ²T₃ ³T₄ ⁴T₅.
)pbdoc")
            .c_str());
    m.def("point_in_rear", &point_in_rear, py::arg("chain"), py::arg("joints"), py::arg("point"),
          (std::string(R"pbdoc(
A point of the front unit given in frame 5, in the rear frame 1: ¹T₅ p (eqs. (2)–(6)).
)pbdoc") + chain_doc +
           point_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (3,)
    ¹T₅ p in frame 1 [m].
)pbdoc")
              .c_str());
    m.def(
        "point_in_world",
        [](const ChainLengths& c, const JointAngles& q, const Eigen::Vector3d& p, const py::object& pose) {
            return point_in_world(c, q, p, to_pose(pose));
        },
        py::arg("chain"), py::arg("joints"), py::arg("point"), py::arg("rear_pose") = py::none(),
        (std::string(R"pbdoc(
A point of the front unit given in frame 5, in the world frame 0: ⁰T₅ p (eq. (6)).
)pbdoc") +
         chain_doc + point_doc + rear_pose_doc + R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (3,)
    ⁰T₅ p in frame 0 [m].
)pbdoc")
            .c_str());
    m.def("front_center", &front_center, py::arg("chain"), py::arg("joints"),
          (std::string(R"pbdoc(
O5, the centre of the front unit, in the rear frame 1 (eqs. (2)–(5)).
)pbdoc") + chain_doc +
           R"pbdoc(
Returns
-------
numpy.ndarray of float64, shape (3,)
    O5 in frame 1 [m].
)pbdoc")
              .c_str());

    // ---- cylinder_spec.hpp ---------------------------------------------------------------------------
    py::class_<CylinderSpec> spec(m, "CylinderSpec",
                                  R"pbdoc(
A cylinder type: its pin-to-pin length range and, optionally, its diameters.

The pin-to-pin length runs from retracted_length to retracted_length + stroke (section 5: mounting distance
150 mm, stroke 53 mm; CylinderSpec.paper()). The bore and rod diameters are not in the paper; the oil volumes
and pressure torques need them (docs/modes.md).

Parameters
----------
retracted_length : float
    Pin-to-pin length fully retracted, the mounting distance [m]; positive.
stroke : float
    Extension from retracted to extended [m]; positive.
bore_diameter : float or None, optional
    Piston (bore) diameter D [m], or None.
rod_diameter : float or None, optional
    Piston rod diameter d < D [m], or None.

Raises
------
ValueError
    If a length or diameter is not finite and positive, only one diameter is given, a diameter is not less
    than retracted_length (a value in mm?), or rod ≥ bore.

Warns
-----
AsmkinUnitWarning
    If retracted_length or stroke is above 10 m: millimetres passed for metres?
)pbdoc");
    spec.def(py::init([](double retracted_length, double stroke, std::optional<double> bore_diameter,
                         std::optional<double> rod_diameter) {
                 CylinderSpec s{retracted_length, stroke, bore_diameter, rod_diameter};
                 s.validate();
                 warn_if_millimetres("CylinderSpec", {{"retracted_length", retracted_length}, {"stroke", stroke}});
                 return s;
             }),
             py::arg("retracted_length"), py::arg("stroke"), py::arg("bore_diameter") = py::none(),
             py::arg("rod_diameter") = py::none());
    spec.def_readonly("retracted_length", &CylinderSpec::retracted_length,
                      "Pin-to-pin length fully retracted, the mounting distance [m].")
        .def_readonly("stroke", &CylinderSpec::stroke, "Extension from retracted to extended [m].")
        .def_readonly("bore_diameter", &CylinderSpec::bore_diameter,
                      "Piston (bore) diameter D [m], or None; not in the paper.")
        .def_readonly("rod_diameter", &CylinderSpec::rod_diameter,
                      "Piston rod diameter d < D [m], or None; not in the paper.");
    immutable_value(spec,
                    {"CylinderSpec", "s", "cylinder", {"retracted_length", "stroke", "bore_diameter", "rod_diameter"}});
    spec.def_property_readonly("min_length", &CylinderSpec::min_length, "retracted_length [m].")
        .def_property_readonly("max_length", &CylinderSpec::max_length, "retracted_length + stroke [m].")
        .def("contains", &CylinderSpec::contains, py::arg("length"), R"pbdoc(
Whether a pin-to-pin length lies within the stroke: min_length ≤ length ≤ max_length.

Parameters
----------
length : float
    A pin-to-pin length [m].

Returns
-------
bool
    True if min_length ≤ length ≤ max_length.
)pbdoc")
        .def("has_areas", &CylinderSpec::has_areas, R"pbdoc(
Whether the type has its diameters, which piston_area and annulus_area need.

Returns
-------
bool
    True if bore_diameter and rod_diameter are given.
)pbdoc")
        .def_property_readonly("piston_area", &CylinderSpec::piston_area,
                               "π/4·D² [m²], where the cap-side pressure acts; ValueError without diameters.")
        .def_property_readonly("annulus_area", &CylinderSpec::annulus_area,
                               "π/4·(D² − d²) [m²], where the rod-side pressure acts; ValueError without diameters.")
        .def_static("paper", &CylinderSpec::paper, R"pbdoc(
The paper's cylinder type (section 5).

Returns
-------
CylinderSpec
    0.150 m retracted, 0.053 m stroke, no diameters.
)pbdoc");
    eq_repr(spec,
            [](const CylinderSpec& s) {
                std::string text =
                    "CylinderSpec(retracted_length=" + fmt(s.retracted_length) + ", stroke=" + fmt(s.stroke);
                if (s.has_areas()) {  // valid specs have both diameters or neither
                    text += ", bore_diameter=" + fmt(*s.bore_diameter) + ", rod_diameter=" + fmt(*s.rod_diameter);
                }
                return text + ")";
            })
        .def(py::pickle(
            [](const CylinderSpec& s) {
                return py::make_tuple(s.retracted_length, s.stroke, s.bore_diameter, s.rod_diameter);
            },
            [](const py::tuple& t) {
                // (retracted_length, stroke) as pickled before the diameters existed, or all four.
                if (t.size() != 2 && t.size() != 4) {
                    throw py::value_error("CylinderSpec pickle: expected 2 or 4 values, got " +
                                          std::to_string(t.size()));
                }
                CylinderSpec s{t[0].cast<double>(), t[1].cast<double>()};
                if (t.size() == 4) {
                    s.bore_diameter = t[2].cast<std::optional<double>>();
                    s.rod_diameter = t[3].cast<std::optional<double>>();
                }
                s.validate();
                return s;
            }));

    // ---- cylinder_linkage.hpp ------------------------------------------------------------------------
    py::class_<CylinderLinkage> linkage(m, "CylinderLinkage",
                                        R"pbdoc(
A cylinder pinned across one revolute joint: l(θ)² = k0 + kc·cos θ + ks·sin θ.

The common form of eqs. (11), (12), (22) and (25). The methods taking θ or a length take scalars or
float arrays of any shape and work elementwise; an error names the element (theta[3]).

Parameters
----------
k0 : float
    Constant term [m²].
kc : float
    cos θ coefficient [m²].
ks : float
    sin θ coefficient [m²].
)pbdoc");
    linkage.def(py::init<double, double, double>(), py::arg("k0"), py::arg("kc"), py::arg("ks"))
        .def_static("from_pins", &CylinderLinkage::from_pins, py::arg("fixed_pin"), py::arg("moving_pin"),
                    R"pbdoc(
The linkage of two pins in the plane of the joint, the joint axis at the origin.

Parameters
----------
fixed_pin : array_like of float, shape (2,)
    The pin on the body that does not turn [m].
moving_pin : array_like of float, shape (2,)
    The pin on the turning body at θ = 0 [m]; it turns counter-clockwise by θ.

Returns
-------
CylinderLinkage
    The linkage with l(θ) the distance between the pins.
)pbdoc")
        .def_property_readonly("k0", &CylinderLinkage::k0, "Constant term [m²].")
        .def_property_readonly("kc", &CylinderLinkage::kc, "cos θ coefficient [m²].")
        .def_property_readonly("ks", &CylinderLinkage::ks, "sin θ coefficient [m²].");
    immutable_value(linkage, {"CylinderLinkage", "L", nullptr, {"k0", "kc", "ks"}});
    theta_method(linkage, "length", &CylinderLinkage::length, "Pin-to-pin length l(θ), elementwise.", "l(θ) [m].");
    theta_method(linkage, "length_squared", &CylinderLinkage::length_squared,
                 "Squared length l(θ)² = k0 + kc cos θ + ks sin θ, elementwise.", "l(θ)² [m²].");
    theta_method(linkage, "moment_arm", &CylinderLinkage::moment_arm,
                 "Moment arm dl/dθ = (ks cos θ − kc sin θ) / (2 l), elementwise.", "dl/dθ [m/rad].");
    linkage
        .def(
            "angle",
            [](const CylinderLinkage& L, const py::object& length) {
                return elementwise(L, length, "length", &CylinderLinkage::angle);
            },
            py::arg("length"),
            R"pbdoc(
The joint angle of a length: the closed-form inverse of l(θ) on the neutral branch, elementwise.

Parameters
----------
length : array_like of float, any shape
    Pin-to-pin length l [m].

Returns
-------
numpy.ndarray of float64, shape of `length`, or numpy.float64 for a scalar
    θ on the neutral branch() [rad].

Raises
------
ValueError
    If a length lies outside [min_length(), max_length()]; the message names the element.
)pbdoc")
        .def(
            "branch",
            [](const CylinderLinkage& L) {
                const AngleInterval b = L.branch();
                return py::make_tuple(b.lo, b.hi);
            },
            R"pbdoc(
The neutral branch: the interval between the dead centres that holds θ = 0, on which l(θ) is monotone.

Returns
-------
tuple of (float, float)
    (lo, hi) [rad], lo < 0 < hi, hi − lo = π.
)pbdoc")
        .def("max_length_angle", &CylinderLinkage::max_length_angle, R"pbdoc(
The dead centre of greatest length (dl/dθ = 0).

Returns
-------
float
    Its angle [rad].
)pbdoc")
        .def("min_length_angle", &CylinderLinkage::min_length_angle, R"pbdoc(
The dead centre of least length (dl/dθ = 0).

Returns
-------
float
    Its angle [rad].
)pbdoc")
        .def("min_length", &CylinderLinkage::min_length, R"pbdoc(
The least length √(k0 − R), R = √(kc² + ks²), at the min-length dead centre.

Returns
-------
float
    √(k0 − R) [m].
)pbdoc")
        .def("max_length", &CylinderLinkage::max_length, R"pbdoc(
The greatest length √(k0 + R), R = √(kc² + ks²), at the max-length dead centre.

Returns
-------
float
    √(k0 + R) [m].
)pbdoc")
        .def("neutral_length", &CylinderLinkage::neutral_length, R"pbdoc(
The length at the neutral position, l(0).

Returns
-------
float
    l(0) [m].
)pbdoc")
        .def("direction", &CylinderLinkage::direction, R"pbdoc(
Whether l grows or shrinks with θ through 0.

Returns
-------
int
    +1 if l grows with θ through 0, else −1.
)pbdoc");
    eq_repr(linkage,
            [](const CylinderLinkage& L) {
                return "CylinderLinkage(k0=" + fmt(L.k0()) + ", kc=" + fmt(L.kc()) + ", ks=" + fmt(L.ks()) + ")";
            })
        .def(py::pickle([](const CylinderLinkage& L) { return py::make_tuple(L.k0(), L.kc(), L.ks()); },
                        [](const py::tuple& t) {
                            return CylinderLinkage(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>());
                        }));

    // ---- steer / rear pitch / front pitch linkages ---------------------------------------------------
    const Field<SteerGeometry> steer_fields[] = {
        {"ab", &SteerGeometry::ab, "l_AB, between the pins A and B [m]."},
        {"cd", &SteerGeometry::cd, "l_CD, between the pins C and D [m]."},
        {"ge", &SteerGeometry::ge, "l_GE, steer axis G to the line CD [m]."},
        {"gf", &SteerGeometry::gf, "l_GF, steer axis G to the line AB [m]."},
    };
    bind_lengths(m, "SteerGeometry", R"pbdoc(
Steer trapezoid of Fig. 4(b), eqs. (7)–(13).

The pins A, B are on one body, C, D on the other, which turns by φ about the steer axis G. Cylinder BC is
the right one (y < 0), AD the left one (y > 0).
)pbdoc",
                 steer_fields, "g", "steer")
        .def("right_linkage", &SteerGeometry::right_linkage,
             linkage_doc("The linkage of cylinder BC (right, y < 0), eq. (11).", "l_BC'(φ)").c_str())
        .def("left_linkage", &SteerGeometry::left_linkage,
             linkage_doc("The linkage of cylinder AD (left, y > 0), eq. (12) corrected (docs/errata.md, E1).",
                         "l_AD'(φ)")
                 .c_str());

    const Field<RearPitchGeometry> rear_fields[] = {
        {"ab", &RearPitchGeometry::ab, "l_AB, A to the pitch axis B along AC [m]."},
        {"af", &RearPitchGeometry::af, "l_AF, line AC to the moving pin F [m]."},
        {"bc", &RearPitchGeometry::bc, "l_BC, B to C along AC [m]."},
        {"cd", &RearPitchGeometry::cd, "l_CD, line AC to D [m]."},
        {"de", &RearPitchGeometry::de, "l_DE, D to the fixed pin E [m]."},
    };
    bind_lengths(m, "RearPitchGeometry", R"pbdoc(
Rear pitch mechanism of Fig. 6, eqs. (18)–(22): pitch axis at B, moving pin F, fixed pin E.
)pbdoc",
                 rear_fields, "g", "rear_pitch")
        .def("linkage", &RearPitchGeometry::linkage,
             linkage_doc("The linkage of the rear pitch cylinder EF, eq. (22).", "l_EF'(θr)").c_str());

    const Field<FrontPitchGeometry> front_fields[] = {
        {"ab", &FrontPitchGeometry::ab, "l_AB, pitch axis A to B [m]."},
        {"bc", &FrontPitchGeometry::bc, "l_BC, B to the fixed pin C [m]."},
        {"ad", &FrontPitchGeometry::ad, "l_AD, pitch axis A to the moving pin D [m]."},
    };
    bind_lengths(m, "FrontPitchGeometry", R"pbdoc(
Front pitch mechanism of Fig. 7, eqs. (25)–(26): pitch axis at A, moving pin D, fixed pin C.
)pbdoc",
                 front_fields, "g", "front_pitch")
        .def("linkage", &FrontPitchGeometry::linkage,
             linkage_doc("The linkage of the front pitch cylinder CD, eq. (25).", "l_C'D(θf)").c_str());
}

}  // namespace asmkin::python
