// Operating modes (section 2) and the Articulation (articulation.hpp); the hydraulic transmission
// (transmission.hpp): oil volumes, velocity and force, broadcasting over NumPy arrays like the Mechanism
// methods.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "asmkin/articulation.hpp"
#include "asmkin/transmission.hpp"
#include "bindings.hpp"
#include "results.hpp"
#include "values.hpp"

namespace asmkin::python {

namespace {

py::object to_python(const CylinderLengths& l) {
    return make_result("CylinderLengths", l.steer_right, l.steer_left, l.rear_pitch, l.front_pitch);
}

py::object to_python(const OilVolume& v) { return make_result("OilVolume", v.cap, v.rod); }

py::object to_python(const OilVolumes& o) {
    return make_result("OilVolumes", to_python(o.steer_right), to_python(o.steer_left), to_python(o.rear_pitch),
                       to_python(o.rear_pitch_total()), to_python(o.front_pitch), to_python(o.total()));
}

std::string repr_of(const py::object& o) { return py::repr(o).cast<std::string>(); }

std::string repr(const JointStop& s) {
    return "JointStop(joint=Joint." + to_string(s.joint) + ", end=RangeEnd." + to_string(s.end) +
           ", requested=" + fmt(s.requested) + ", reached=" + fmt(s.reached) +
           ", limit=" + (s.limit ? repr_of(py::cast(*s.limit)) : std::string("None")) + ")";
}

// Broadcasts `args` and fills one float64 output of the broadcast shape with f(inputs, i), without the
// GIL; an error of element i names it.
template <class F>
py::object elementwise(const std::vector<ArrayArg>& args, F f) {
    Broadcast b = broadcast(args);
    py::array_t<double> out = new_array(b.shape, {});
    double* o = out.mutable_data();
    std::vector<const double*> in;
    for (std::size_t k = 0; k < args.size(); ++k) in.push_back(b.data(k));
    {
        py::gil_scoped_release release;
        for (std::size_t i = 0; i < b.count; ++i) {
            o[i] = naming_element(i, b.count, [&] { return f(in, i); });
        }
    }
    return squeeze_scalar(out);
}

// The core names the steer angle of steer_torque() "angle"; the Python argument is phi.
std::string as_phi(const std::string& message) {
    return message.rfind("angle", 0) == 0 ? "phi" + message.substr(5) : message;
}

// f(mechanism, cylinder, angle, x) of one cylinder as `name`(mechanism, cylinder, angle, `x_name`,
// *, limits='raise'), elementwise over the broadcast angle and x.
void def_cylinder_call(py::module_& m, const char* name,
                       double (*f)(const Mechanism&, Cylinder, double, double, Limits), const char* x_name,
                       const std::string& doc) {
    m.def(
        name,
        [f, x_name](const Mechanism& mech, Cylinder c, const py::object& angle, const py::object& x,
                    const py::object& limits) {
            const Limits check = to_limits(limits);
            return elementwise({{"angle", angle}, {x_name, x}},
                               [&](const std::vector<const double*>& v, std::size_t i) {
                                   return f(mech, c, v[0][i], v[1][i], check);
                               });
        },
        py::arg("mechanism"), py::arg("cylinder"), py::arg("angle"), py::arg(x_name), py::kw_only(),
        py::arg("limits") = "raise", doc.c_str());
}

int to_direction(double d) {
    if (d == 1.0) return 1;
    if (d == -1.0) return -1;
    throw std::invalid_argument("direction = " + detail::format(d) +
                                ": must be +1 (towards +theta) or -1 (towards -theta)");
}

// The numpydoc pieces the broadcasting functions share.
constexpr const char* arrays_doc = R"pbdoc(
Numeric arguments are scalars or arrays that broadcast together by NumPy's rules (integer and float dtypes
are promoted to float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments).
Not in the paper; docs/modes.md.

Parameters
----------
mechanism : Mechanism
    The mechanism.
)pbdoc";

constexpr const char* result_doc = R"pbdoc(
Returns
-------
numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
)pbdoc";

constexpr const char* raises_doc = R"pbdoc(
Raises
------
ValueError
    With limits='raise', for an angle outside the joint range or not finite (with 'ignore': not finite);
    for another non-finite value, shapes that do not broadcast, or `limits` not 'raise', 'nan' or
    'ignore'. An error names the element (angle[3]). With 'nan' a masked result is NaN.
)pbdoc";

}  // namespace

void bind_modes(py::module_& m) {
    // ---- joints ----------------------------------------------------------------------------------------
    py::enum_<Joint> joint_enum(
        m, "Joint",
        "The four joints of the chain (section 3), named as JointRanges and Cylinder name them; "
        "taken by name too (\"steer\").");
    joint_enum.value("rear_pitch", Joint::rear_pitch, "Rear pitch θr, driven by the two rear pitch cylinders.")
        .value("steer", Joint::steer, "Steer φ, driven by the two steer cylinders.")
        .value("roll", Joint::roll, "Roll ψ, passive: no cylinder.")
        .value("front_pitch", Joint::front_pitch, "Front pitch θf, driven by the front pitch cylinder.");
    accept_names(joint_enum);

    m.def("joint_of", &joint_of, py::arg("cylinder"), R"pbdoc(
The Joint a Cylinder drives.

Parameters
----------
cylinder : Cylinder
    The cylinder.

Returns
-------
Joint
    theta_r for rear_pitch, phi for the steer cylinders, theta_f for front_pitch.
)pbdoc");
    m.def("cylinders_of", &cylinders_of, py::arg("joint"), R"pbdoc(
The Cylinders that drive a Joint.

Parameters
----------
joint : Joint
    The joint.

Returns
-------
list of Cylinder
    Empty for the passive roll psi.
)pbdoc");
    m.def("cylinder_count", &cylinder_count, py::arg("cylinder"), R"pbdoc(
How many identical cylinders of this kind act side by side (section 2).

Parameters
----------
cylinder : Cylinder
    The cylinder kind.

Returns
-------
int
    2 for rear_pitch, else 1.
)pbdoc");
    m.def(
        "joint_limits",
        [](const Mechanism& mech, Joint joint) {
            const AngleInterval a = joint_limits(mech, joint);
            return py::make_tuple(a.lo, a.hi);
        },
        py::arg("mechanism"), py::arg("joint"),
        R"pbdoc(
The interval of a joint: its joint range (theta_r, phi, theta_f) or the roll limits (psi).

Parameters
----------
mechanism : Mechanism
    The mechanism.
joint : Joint
    The joint.

Returns
-------
tuple of (float, float)
    (lo, hi) [rad].
)pbdoc");

    // ---- operating modes -------------------------------------------------------------------------------
    py::enum_<Mode> mode_enum(m, "Mode",
                              R"pbdoc(
The operating modes of section 2 (docs/modes.md); taken by name too ("active").

float (oil flows freely, every joint follows an imposed motion), lock (oil stopped: steer and pitches held),
active (the valves drive the cylinders). The roll is passive in all three.
)pbdoc");
    mode_enum.value("float", Mode::float_, "\"Float\": the oil flows into and out of the cylinders freely.")
        .value("lock", Mode::lock, "\"Lock\": the oil movement is completely stopped.")
        .value("active", Mode::active, "\"Active control\": the valves extend and retract the cylinders.");
    accept_names(mode_enum);

    py::enum_<RangeEnd>(m, "RangeEnd", "Which end of a joint's interval.")
        .value("lo", RangeEnd::lo)
        .value("hi", RangeEnd::hi);

    // ModeError, a RuntimeError: the call is wrong for the mode, not for its values. Its `mode` (Mode) and
    // `joint` (Joint) attributes say which.
    bind_exception<ModeError>(m, "ModeError", PyExc_RuntimeError, R"pbdoc(
An action the current operating mode forbids (section 2, docs/modes.md).

command() outside active, or a motion imposed on a hydraulic joint (theta_r, phi, theta_f) outside float.
A RuntimeError; the message names the mode and the joint.

Attributes
----------
mode : Mode
    The operating mode that forbids the action.
joint : Joint
    The joint concerned.
)pbdoc",
                              [](const ModeError& e, py::object& error) {
                                  error.attr("mode") = py::cast(e.mode());
                                  error.attr("joint") = py::cast(e.joint());
                              });

    py::class_<JointStop> stop(m, "JointStop",
                               R"pbdoc(
A joint an imposed motion drove past an end of its interval, and where it stopped.

joint (Joint), end (RangeEnd), requested and reached angles [rad], and limit, the RangeLimit (cylinder and
stroke end or dead centre) of that end, None for the roll stop. MotionResult.stops holds them.
)pbdoc");
    stop.def_readonly("joint", &JointStop::joint, "The Joint that was stopped.")
        .def_readonly("end", &JointStop::end, "The RangeEnd (lo or hi) where it stopped.")
        .def_readonly("requested", &JointStop::requested, "The angle imposed [rad].")
        .def_readonly("reached", &JointStop::reached, "The end where the joint stopped [rad].")
        .def_readonly("limit", &JointStop::limit, "RangeLimit of that end, or None for the roll stop.");
    eq_repr(stop, [](const JointStop& s) { return repr(s); })
        .def(py::pickle(
            [](const JointStop& s) { return py::make_tuple(s.joint, s.end, s.requested, s.reached, s.limit); },
            [](const py::tuple& t) {
                return JointStop{t[0].cast<Joint>(), t[1].cast<RangeEnd>(), t[2].cast<double>(), t[3].cast<double>(),
                                 t[4].cast<std::optional<RangeLimit>>()};
            }));
    immutable_value(stop, {"JointStop", "s", nullptr, {"joint", "end", "requested", "reached", "limit"}, false});

    py::class_<MotionResult> motion(m, "MotionResult",
                                    R"pbdoc(
The outcome of Articulation.command() or impose().

joints (JointAngles) and cylinder_lengths (CylinderLengths [m]) after the motion, stops (list of JointStop)
and oil_volumes (OilVolumes [m³] of the motion, None unless the cylinder type has bore and rod diameters).
)pbdoc");
    motion
        .def_property_readonly(
            "joints", [](const MotionResult& r) { return r.joints; }, "JointAngles after the motion (copy).")
        .def_property_readonly(
            "cylinder_lengths", [](const MotionResult& r) { return to_python(r.cylinder_lengths); },
            "CylinderLengths [m] after the motion.")
        .def_readonly("stops", &MotionResult::stops, "JointStop of each joint stopped at an end (list, maybe empty).")
        .def_property_readonly(
            "oil_volumes",
            [](const MotionResult& r) -> py::object {
                if (!r.oil_volumes) return py::none();
                return to_python(*r.oil_volumes);
            },
            "OilVolumes [m³] displaced by the motion; None unless the cylinder type has bore and rod diameters.")
        .def("__repr__",
             [](const MotionResult& r) {
                 std::string stops = "[";
                 for (std::size_t i = 0; i < r.stops.size(); ++i) stops += (i ? ", " : "") + repr(r.stops[i]);
                 stops += "]";
                 return "MotionResult(joints=" + repr_of(py::cast(r.joints)) +
                        ", cylinder_lengths=" + repr_of(to_python(r.cylinder_lengths)) + ", stops=" + stops +
                        ", oil_volumes=" + (r.oil_volumes ? repr_of(to_python(*r.oil_volumes)) : std::string("None")) +
                        ")";
             })
        .def(
            "__eq__",
            [](const MotionResult& a, const MotionResult& b) {
                const CylinderLengths &x = a.cylinder_lengths, &y = b.cylinder_lengths;
                auto volumes = [](const std::optional<OilVolumes>& u, const std::optional<OilVolumes>& v) {
                    if (!u || !v) return !u && !v;
                    return u->steer_right == v->steer_right && u->steer_left == v->steer_left &&
                           u->rear_pitch == v->rear_pitch && u->front_pitch == v->front_pitch;
                };
                return a.joints == b.joints && x.steer_right == y.steer_right && x.steer_left == y.steer_left &&
                       x.rear_pitch == y.rear_pitch && x.front_pitch == y.front_pitch && a.stops == b.stops &&
                       volumes(a.oil_volumes, b.oil_volumes);
            },
            py::is_operator())
        .def(py::pickle(
            [](const MotionResult& r) {
                const CylinderLengths& l = r.cylinder_lengths;
                py::object oil = py::none();
                if (r.oil_volumes) {
                    const OilVolumes& o = *r.oil_volumes;
                    oil = py::make_tuple(o.steer_right.cap, o.steer_right.rod, o.steer_left.cap, o.steer_left.rod,
                                         o.rear_pitch.cap, o.rear_pitch.rod, o.front_pitch.cap, o.front_pitch.rod);
                }
                return py::make_tuple(
                    r.joints, py::make_tuple(l.steer_right, l.steer_left, l.rear_pitch, l.front_pitch), r.stops, oil);
            },
            [](const py::tuple& t) {
                const auto l = t[1].cast<std::array<double, 4>>();
                MotionResult r{t[0].cast<JointAngles>(),
                               {l[0], l[1], l[2], l[3]},
                               t[2].cast<std::vector<JointStop>>(),
                               std::nullopt};
                if (!t[3].is_none()) {
                    const auto o = t[3].cast<std::array<double, 8>>();
                    r.oil_volumes = OilVolumes{{o[0], o[1]}, {o[2], o[3]}, {o[4], o[5]}, {o[6], o[7]}};
                }
                return r;
            }));
    immutable_value(
        motion, {"MotionResult", "r", nullptr, {"joints", "cylinder_lengths", "stops", "oil_volumes"}, false, false});

    py::class_<Articulation>(m, "Articulation",
                             R"pbdoc(
The mechanism in operation: its joint state and operating mode (section 2, docs/modes.md).

Starts at the neutral position (all joint angles 0). `mode` can be read and set at any time; setting it
keeps the state.

Stateful: each call holds the GIL, so a shared Articulation is never corrupted, but the motions of several
threads interleave in no set order; give each thread its own Articulation (docs/threads.md).

Parameters
----------
mechanism : Mechanism
    The mechanism (copied).
mode : Mode, default Mode.lock
    The operating mode; lock is the safe one (oil stopped).
)pbdoc")
        .def(py::init<Mechanism, Mode>(), py::arg("mechanism"), py::arg("mode") = Mode::lock)
        .def_property_readonly(
            "mechanism", [](const Articulation& a) { return a.mechanism(); }, "The Mechanism (copy).")
        .def_property("mode", &Articulation::mode, &Articulation::set_mode,
                      "The operating Mode; setting it keeps the state.")
        .def_property_readonly(
            "joints", [](const Articulation& a) { return a.joints(); },
            "The joint angles (theta_r, phi, psi, theta_f) [rad], a JointAngles (copy).")
        .def_property_readonly(
            "cylinder_lengths", [](const Articulation& a) { return to_python(a.cylinder_lengths()); },
            "The pin-to-pin lengths at the current joints, a CylinderLengths [m].")
        .def(
            "command",
            [](Articulation& a, std::optional<double> theta_r, std::optional<double> phi, std::optional<double> theta_f,
               std::optional<double> rear_pitch, std::optional<double> steer_right, std::optional<double> steer_left,
               std::optional<double> front_pitch) {
                return a.command({theta_r, phi, theta_f, rear_pitch, steer_right, steer_left, front_pitch});
            },
            py::kw_only(), py::arg("theta_r") = py::none(), py::arg("phi") = py::none(),
            py::arg("theta_f") = py::none(), py::arg("rear_pitch") = py::none(), py::arg("steer_right") = py::none(),
            py::arg("steer_left") = py::none(), py::arg("front_pitch") = py::none(),
            R"pbdoc(
Drive the cylinders with the valves (active mode only).

Each actuated joint is driven by its angle or by a cylinder length. Targets of one joint must agree within
1e-9 m (steer_right and steer_left together must describe one phi). Joints not named keep their angle; all
targets apply or none. docs/modes.md.

Parameters
----------
theta_r, phi, theta_f : float, optional
    Target joint angles [rad].
rear_pitch : float, optional
    Target length of the rear pitch cylinders, both cylinders of the pair [m].
steer_right, steer_left : float, optional
    Target lengths of the steer cylinders BC and AD [m].
front_pitch : float, optional
    Target length of the front pitch cylinder CD [m].

Returns
-------
MotionResult
    The joints and cylinder lengths after the motion, and its oil volumes.

Raises
------
ModeError
    Outside active.
ValueError
    For a target outside its joint range or stroke, a non-finite value, disagreeing targets, or no target.
)pbdoc")
        .def(
            "impose",
            [](Articulation& a, std::optional<double> theta_r, std::optional<double> phi, std::optional<double> psi,
               std::optional<double> theta_f) {
                return a.impose({theta_r, phi, psi, theta_f});
            },
            py::kw_only(), py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(),
            R"pbdoc(
Apply a motion from outside (terrain, load).

float: every joint follows; an angle past an end of its range stops there (a stroke end, or a dead centre)
and the roll at the roll limits, each reported in MotionResult.stops. lock and active: only the passive roll
psi follows (stopping at the roll limits likewise). All or nothing. docs/modes.md.

Parameters
----------
theta_r, phi, psi, theta_f : float, optional
    Imposed joint angles [rad]; joints not named keep their angle.

Returns
-------
MotionResult
    The joints and cylinder lengths after the motion, the stops, and its oil volumes.

Raises
------
ModeError
    For a motion on theta_r, phi or theta_f in lock or active.
ValueError
    For a non-finite angle or no motion.
)pbdoc")
        .def("__repr__", [](const Articulation& a) {
            return "<asmkin.Articulation mode=Mode." + to_string(a.mode()) +
                   " joints=" + repr_of(py::cast(a.joints())) + ">";
        });

    // ---- oil volumes -----------------------------------------------------------------------------------
    m.def(
        "displaced_volume",
        [](const CylinderSpec& spec, const py::object& delta_length) {
            spec.piston_area();  // ValueError now if the type has no diameters
            Broadcast b = broadcast({{"delta_length", delta_length}});
            py::array_t<double> cap = new_array(b.shape, {}), rod = new_array(b.shape, {});
            {
                double *c = cap.mutable_data(), *r = rod.mutable_data();
                const double* dl = b.data(0);
                py::gil_scoped_release release;
                for (std::size_t i = 0; i < b.count; ++i) {
                    const OilVolume v = naming_element(i, b.count, [&] { return displaced_volume(spec, dl[i]); });
                    c[i] = v.cap;
                    r[i] = v.rod;
                }
            }
            return make_result("OilVolume", squeeze_scalar(cap), squeeze_scalar(rod));
        },
        py::arg("spec"), py::arg("delta_length"),
        R"pbdoc(
The oil one cylinder displaces when its length changes: cap = π/4·D²·Δl, rod = −π/4·(D² − d²)·Δl.

Linear, so a speed [m/s] gives the flows [m³/s]. Not in the paper; docs/modes.md.

Parameters
----------
spec : CylinderSpec
    The cylinder type, with its bore and rod diameters D, d.
delta_length : array_like of float, any shape
    The change of length Δl [m], elementwise.

Returns
-------
OilVolume
    (cap, rod) [m³], each float64 of the shape of `delta_length` (a NumPy scalar for a scalar), signed > 0
    into the chamber.

Raises
------
ValueError
    If `spec` has no diameters, or for a non-finite value (the message names the element).
)pbdoc");

    // ---- velocity --------------------------------------------------------------------------------------
    def_cylinder_call(m, "cylinder_speed", &cylinder_speed, "joint_rate", std::string(R"pbdoc(
The speed of a cylinder when its joint turns: dl/dt = (dl/dθ)·dθ/dt, dl/dθ the CylinderLinkage moment arm.
)pbdoc") + arrays_doc + R"pbdoc(cylinder : Cylinder
    The cylinder.
angle : array_like of float
    Its joint's angle θ [rad].
joint_rate : array_like of float
    The joint rate dθ/dt [rad/s].
)pbdoc" + limits_doc + result_doc + R"pbdoc(    The cylinder speed dl/dt [m/s], > 0 extending.
)pbdoc" + raises_doc);
    def_cylinder_call(m, "joint_rate", &joint_rate, "cylinder_speed",
                      std::string(R"pbdoc(
The joint rate that a cylinder speed gives: dθ/dt = (dl/dt)/(dl/dθ).
)pbdoc") + arrays_doc + R"pbdoc(cylinder : Cylinder
    The cylinder.
angle : array_like of float
    Its joint's angle θ [rad].
cylinder_speed : array_like of float
    The cylinder speed dl/dt [m/s], > 0 extending.
)pbdoc" + limits_doc + result_doc +
                          R"pbdoc(    The joint rate dθ/dt [rad/s].
)pbdoc" + raises_doc +
                          R"pbdoc(    Also at a dead centre (abs(dl/dθ) ≤ 1e-12 m/rad).
)pbdoc");

    // ---- force -----------------------------------------------------------------------------------------
    m.def(
        "cylinder_force",
        [](const CylinderSpec& spec, const py::object& cap_pressure, const py::object& rod_pressure) {
            spec.piston_area();  // ValueError now if the type has no diameters
            return elementwise({{"cap_pressure", cap_pressure}, {"rod_pressure", rod_pressure}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return cylinder_force(spec, x[0][i], x[1][i]);
                               });
        },
        py::arg("spec"), py::arg("cap_pressure"), py::arg("rod_pressure"),
        R"pbdoc(
The axial force of one cylinder: cap_pressure·π/4·D² − rod_pressure·π/4·(D² − d²).

The pressures are scalars or arrays that broadcast together. Not in the paper; docs/modes.md.

Parameters
----------
spec : CylinderSpec
    The cylinder type, with its bore and rod diameters D, d.
cap_pressure, rod_pressure : array_like of float, broadcast together
    Gauge pressures in the cap and rod chambers [Pa].

Returns
-------
numpy.ndarray of float64, broadcast shape, or numpy.float64 for scalars
    The force [N], > 0 pushing.

Raises
------
ValueError
    If `spec` has no diameters, or for a non-finite value or shapes that do not broadcast.
)pbdoc");
    def_cylinder_call(m, "joint_torque", &joint_torque, "force", std::string(R"pbdoc(
The torque about the joint when each cylinder of a kind pushes with a force, by virtual work: τ = n·F·dl/dθ.

n = cylinder_count(cylinder) (2 for the rear pitch pair).
)pbdoc") + arrays_doc + R"pbdoc(cylinder : Cylinder
    The cylinder kind.
angle : array_like of float
    Its joint's angle θ [rad].
force : array_like of float
    The force F of each cylinder [N], > 0 pushing, < 0 pulling.
)pbdoc" + limits_doc + result_doc + R"pbdoc(    The torque τ [N·m], > 0 towards +θ.
)pbdoc" + raises_doc);
    m.def(
        "steer_torque",
        [](const Mechanism& mech, const py::object& phi, const py::object& force_right, const py::object& force_left,
           const py::object& limits) {
            const Limits check = to_limits(limits);
            return elementwise({{"phi", phi}, {"force_right", force_right}, {"force_left", force_left}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   try {
                                       return steer_torque(mech, x[0][i], x[1][i], x[2][i], check);
                                   } catch (const std::domain_error& e) {
                                       throw std::domain_error(as_phi(e.what()));
                                   } catch (const std::invalid_argument& e) {
                                       throw std::invalid_argument(as_phi(e.what()));
                                   }
                               });
        },
        py::arg("mechanism"), py::arg("phi"), py::arg("force_right"), py::arg("force_left"), py::kw_only(),
        py::arg("limits") = "raise",
        (std::string(R"pbdoc(
The steer torque of both steer cylinders: F_right·dl_BC/dφ + F_left·dl_AD/dφ.

BC lengthens as AD shortens, so a left turn (> 0) has the right cylinder pushing and the left one pulling.
)pbdoc") +
         arrays_doc + R"pbdoc(phi : array_like of float
    The steer angle φ [rad].
force_right, force_left : array_like of float
    The forces of the cylinders BC and AD [N], > 0 pushing.
)pbdoc" + limits_doc +
         result_doc + R"pbdoc(    The steer torque [N·m], > 0 towards +φ.
)pbdoc" + raises_doc)
            .c_str());
    m.def(
        "pressure_torque",
        [](const Mechanism& mech, Joint joint, const py::object& angle, const py::object& pressure,
           const py::object& direction, const py::object& limits) {
            if (joint == Joint::roll) throw py::value_error("joint = roll: the roll is passive, no cylinder drives it");
            mech.cylinder().piston_area();  // ValueError now if the type has no diameters
            const Limits check = to_limits(limits);
            return elementwise({{"angle", angle}, {"pressure", pressure}, {"direction", direction}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return pressure_torque(mech, joint, x[0][i], x[1][i], to_direction(x[2][i]), check);
                               });
        },
        py::arg("mechanism"), py::arg("joint"), py::arg("angle"), py::arg("pressure"), py::arg("direction") = 1,
        py::kw_only(), py::arg("limits") = "raise",
        (std::string(R"pbdoc(
The torque when the valves drive a joint with a supply pressure, the return at 0: τ = Σ n·F·dl/dθ.

A cylinder that lengthens in that direction has the pressure on its cap side (F = p·π/4·D²), one that
shortens on its rod side (F = −p·π/4·(D² − d²)); τ has the sign of `direction`. For phi both steer cylinders
add up; for theta_r the pair counts twice.
)pbdoc") +
         arrays_doc + R"pbdoc(joint : Joint
    The joint: theta_r, phi or theta_f.
angle : array_like of float
    The joint's angle θ [rad].
pressure : array_like of float
    The gauge supply pressure p ≥ 0 [Pa].
direction : array_like of float, default 1
    +1 to drive towards +θ, −1 towards −θ.
)pbdoc" + limits_doc +
         result_doc + R"pbdoc(    The torque τ [N·m].
)pbdoc" + raises_doc +
         R"pbdoc(    Also for psi, a cylinder type without diameters, a negative pressure or a direction other than ±1.
)pbdoc")
            .c_str());
}

}  // namespace asmkin::python
