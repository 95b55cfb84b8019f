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

// The ModeError type, set by bind_modes (the translator is a plain function and cannot capture it).
py::handle mode_error;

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

int to_direction(double d) {
    if (d == 1.0) return 1;
    if (d == -1.0) return -1;
    throw std::invalid_argument("direction = " + detail::format(d) +
                                ": must be +1 (towards +theta) or -1 (towards -theta)");
}

constexpr const char* arrays_doc =
    " Numeric arguments are scalars or arrays that broadcast together (integer and float dtypes are promoted to "
    "float64); the result is float64 of the broadcast shape (a NumPy scalar for scalar arguments). check_limits: "
    "if True (default), ValueError for an angle outside the joint range; an error names the element (angle[3]).";

}  // namespace

void bind_modes(py::module_& m) {
    // ---- joints ----------------------------------------------------------------------------------------
    py::enum_<Joint>(m, "Joint", "The four joints of the chain (section 3), named after their angles.")
        .value("theta_r", Joint::theta_r, "Rear pitch θr, driven by the two rear pitch cylinders.")
        .value("phi", Joint::phi, "Steer φ, driven by the two steer cylinders.")
        .value("psi", Joint::psi, "Roll ψ, passive: no cylinder.")
        .value("theta_f", Joint::theta_f, "Front pitch θf, driven by the front pitch cylinder.");

    m.def("joint_of", &joint_of, py::arg("cylinder"), "The Joint a Cylinder drives.");
    m.def("cylinders_of", &cylinders_of, py::arg("joint"),
          "The Cylinders that drive a Joint (a list; empty for the passive roll psi).");
    m.def("cylinder_count", &cylinder_count, py::arg("cylinder"),
          "How many identical cylinders of this kind act side by side: 2 for rear_pitch (section 2), else 1.");
    m.def(
        "joint_limits",
        [](const Mechanism& mech, Joint joint) {
            const AngleInterval a = joint_limits(mech, joint);
            return py::make_tuple(a.lo, a.hi);
        },
        py::arg("mechanism"), py::arg("joint"),
        "(lo, hi) [rad] of a joint: its joint range (theta_r, phi, theta_f) or the roll limits (psi).");

    // ---- operating modes -------------------------------------------------------------------------------
    py::enum_<Mode>(m, "Mode",
                    "The operating modes of section 2 (docs/modes.md): FLOAT (oil flows freely, every joint follows "
                    "an imposed motion), LOCK (oil stopped: steer and pitches held), ACTIVE (the valves drive the "
                    "cylinders). The roll is passive in all three.")
        .value("FLOAT", Mode::float_, "\"Float\": the oil flows into and out of the cylinders freely.")
        .value("LOCK", Mode::lock, "\"Lock\": the oil movement is completely stopped.")
        .value("ACTIVE", Mode::active, "\"Active control\": the valves extend and retract the cylinders.");

    py::enum_<RangeEnd>(m, "RangeEnd", "Which end of a joint's interval.")
        .value("lo", RangeEnd::lo)
        .value("hi", RangeEnd::hi);

    // ModeError, a RuntimeError: the call is wrong for the mode, not for its values. Its `mode` (Mode) and
    // `joint` (Joint) attributes say which.
    {
        py::exception<ModeError> type(m, "ModeError", PyExc_RuntimeError);
        mode_error = type.inc_ref();  // kept for the translator below: the type lives as long as the process
        type.attr("__doc__") =
            "An action the current operating mode forbids: command() outside ACTIVE, or a motion imposed on a "
            "hydraulic joint (theta_r, phi, theta_f) outside FLOAT. A RuntimeError; the message names the mode and "
            "the joint, and the attributes `mode` (Mode) and `joint` (Joint) hold them.";
    }
    // By value: pybind11's translator type is void (*)(std::exception_ptr).
    py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ModeError& e) {
            py::object error = mode_error(e.what());
            error.attr("mode") = py::cast(e.mode());
            error.attr("joint") = py::cast(e.joint());
            PyErr_SetObject(mode_error.ptr(), error.ptr());
        }
    });

    py::class_<JointStop>(m, "JointStop",
                          "A joint an imposed motion drove past an end of its interval, and where it stopped: joint "
                          "(Joint), end (RangeEnd), requested and reached angles [rad], and limit, the RangeLimit "
                          "(cylinder and stroke end or dead centre) of that end, None for the roll stop.")
        .def_readonly("joint", &JointStop::joint, "The Joint that was stopped.")
        .def_readonly("end", &JointStop::end, "The RangeEnd (lo or hi) where it stopped.")
        .def_readonly("requested", &JointStop::requested, "The angle imposed [rad].")
        .def_readonly("reached", &JointStop::reached, "The end where the joint stopped [rad].")
        .def_readonly("limit", &JointStop::limit, "RangeLimit of that end, or None for the roll stop.")
        .def(self_eq)
        .def(self_ne)
        .def("__repr__", [](const JointStop& s) { return repr(s); });

    py::class_<MotionResult>(m, "MotionResult",
                             "The outcome of Articulation.command() or impose(): joints (JointAngles) and "
                             "cylinder_lengths (CylinderLengths [m]) after the motion, stops (list of JointStop) and "
                             "oil_volumes (OilVolumes [m³] of the motion, None unless the cylinder type has bore and "
                             "rod diameters).")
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
        .def("__repr__", [](const MotionResult& r) {
            std::string stops = "[";
            for (std::size_t i = 0; i < r.stops.size(); ++i) stops += (i ? ", " : "") + repr(r.stops[i]);
            stops += "]";
            return "MotionResult(joints=" + repr_of(py::cast(r.joints)) +
                   ", cylinder_lengths=" + repr_of(to_python(r.cylinder_lengths)) + ", stops=" + stops +
                   ", oil_volumes=" + (r.oil_volumes ? repr_of(to_python(*r.oil_volumes)) : std::string("None")) + ")";
        });

    py::class_<Articulation>(
        m, "Articulation",
        "The mechanism in operation: its joint state and operating mode (section 2, docs/modes.md). Starts at the "
        "neutral position (all joint angles 0). `mode` can be read and set at any time; setting it keeps the state. "
        "The default mode is LOCK, the safe one (oil stopped). Stateful: each call holds the GIL, so a shared "
        "Articulation is never corrupted, but the motions of several threads interleave in no set order; give each "
        "thread its own Articulation (docs/threads.md).")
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
            "Drive the cylinders with the valves (ACTIVE mode only): each actuated joint by its angle [rad] "
            "(theta_r, phi, theta_f) or by a cylinder length [m] (rear_pitch, both cylinders of the pair; "
            "steer_right, steer_left; front_pitch). Targets of one joint must agree within 1e-9 m (steer_right and "
            "steer_left together must describe one phi). Joints not named keep their angle; all targets apply or "
            "none. Returns a MotionResult. ModeError outside ACTIVE; ValueError for a target outside its joint "
            "range or stroke, a non-finite value, disagreeing targets, or no target.")
        .def(
            "impose",
            [](Articulation& a, std::optional<double> theta_r, std::optional<double> phi, std::optional<double> psi,
               std::optional<double> theta_f) {
                return a.impose({theta_r, phi, psi, theta_f});
            },
            py::kw_only(), py::arg("theta_r") = py::none(), py::arg("phi") = py::none(), py::arg("psi") = py::none(),
            py::arg("theta_f") = py::none(),
            "Apply a motion from outside (terrain, load) [rad]. FLOAT: every joint follows; an angle past an end of "
            "its range stops there (a stroke end, or a dead centre) and the roll at the roll limits, each reported "
            "in MotionResult.stops. LOCK and ACTIVE: only the passive roll psi follows (stopping at the roll "
            "limits likewise); a motion on theta_r, phi or theta_f raises ModeError. All or nothing; ValueError for "
            "a non-finite angle or no motion.")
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
        "The oil one cylinder of type `spec` displaces when its length changes by delta_length [m] (any shape, "
        "elementwise): an OilVolume(cap, rod) [m³], each float64 of that shape, signed > 0 into the chamber: cap = "
        "π/4·D²·Δl, rod = −π/4·(D² − d²)·Δl. Linear, "
        "so a speed [m/s] gives the flows [m³/s]. Not in the paper. ValueError if `spec` has no diameters.");

    // ---- velocity --------------------------------------------------------------------------------------
    m.def(
        "cylinder_speed",
        [](const Mechanism& mech, Cylinder c, const py::object& angle, const py::object& rate, bool check_limits) {
            const LimitCheck check = to_check(check_limits);
            return elementwise({{"angle", angle}, {"joint_rate", rate}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return cylinder_speed(mech, c, x[0][i], x[1][i], check);
                               });
        },
        py::arg("mechanism"), py::arg("cylinder"), py::arg("angle"), py::arg("joint_rate"),
        py::arg("check_limits").noconvert() = true,
        (std::string("The speed [m/s] (> 0 extending) of `cylinder` when its joint, at `angle` [rad], turns at "
                     "joint_rate [rad/s]: dl/dt = (dl/dθ)·dθ/dt, dl/dθ the CylinderLinkage moment arm. Not in the "
                     "paper.") +
         arrays_doc)
            .c_str());
    m.def(
        "joint_rate",
        [](const Mechanism& mech, Cylinder c, const py::object& angle, const py::object& speed, bool check_limits) {
            const LimitCheck check = to_check(check_limits);
            return elementwise({{"angle", angle}, {"cylinder_speed", speed}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return joint_rate(mech, c, x[0][i], x[1][i], check);
                               });
        },
        py::arg("mechanism"), py::arg("cylinder"), py::arg("angle"), py::arg("cylinder_speed"),
        py::arg("check_limits").noconvert() = true,
        (std::string("The joint rate [rad/s] that a speed cylinder_speed [m/s] of `cylinder` gives at `angle` [rad]: "
                     "dθ/dt = (dl/dt)/(dl/dθ). ValueError at a dead centre (|dl/dθ| ≤ 1e-12 m/rad). Not in the "
                     "paper.") +
         arrays_doc)
            .c_str());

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
        "The axial force of one cylinder [N], > 0 pushing: cap_pressure·π/4·D² − rod_pressure·π/4·(D² − d²), gauge "
        "pressures [Pa] (arrays, broadcast). Not in the paper. ValueError if `spec` has no diameters.");
    m.def(
        "joint_torque",
        [](const Mechanism& mech, Cylinder c, const py::object& angle, const py::object& force, bool check_limits) {
            const LimitCheck check = to_check(check_limits);
            return elementwise({{"angle", angle}, {"force", force}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return joint_torque(mech, c, x[0][i], x[1][i], check);
                               });
        },
        py::arg("mechanism"), py::arg("cylinder"), py::arg("angle"), py::arg("force"),
        py::arg("check_limits").noconvert() = true,
        (std::string("The torque about the joint [N·m] (> 0 towards +θ) when each cylinder of kind `cylinder` pushes "
                     "with `force` [N] (< 0 pulls): by virtual work τ = n·F·dl/dθ, n = cylinder_count(cylinder) "
                     "(2 for the rear pitch pair). Not in the paper.") +
         arrays_doc)
            .c_str());
    m.def(
        "steer_torque",
        [](const Mechanism& mech, const py::object& phi, const py::object& force_right, const py::object& force_left,
           bool check_limits) {
            const LimitCheck check = to_check(check_limits);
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
        py::arg("mechanism"), py::arg("phi"), py::arg("force_right"), py::arg("force_left"),
        py::arg("check_limits").noconvert() = true,
        (std::string("The steer torque [N·m] of both steer cylinders at phi [rad]: F_right·dl_BC/dφ + "
                     "F_left·dl_AD/dφ, forces [N] > 0 pushing. BC lengthens as AD shortens, so a left turn (> 0) "
                     "has the right cylinder pushing and the left one pulling. Not in the paper.") +
         arrays_doc)
            .c_str());
    m.def(
        "pressure_torque",
        [](const Mechanism& mech, Joint joint, const py::object& angle, const py::object& pressure,
           const py::object& direction, bool check_limits) {
            if (joint == Joint::psi) throw py::value_error("joint = psi: the roll is passive, no cylinder drives it");
            mech.cylinder().piston_area();  // ValueError now if the type has no diameters
            const LimitCheck check = to_check(check_limits);
            return elementwise({{"angle", angle}, {"pressure", pressure}, {"direction", direction}},
                               [&](const std::vector<const double*>& x, std::size_t i) {
                                   return pressure_torque(mech, joint, x[0][i], x[1][i], to_direction(x[2][i]), check);
                               });
        },
        py::arg("mechanism"), py::arg("joint"), py::arg("angle"), py::arg("pressure"), py::arg("direction") = 1,
        py::arg("check_limits").noconvert() = true,
        (std::string("The torque [N·m] when the valves drive `joint` towards +θ (direction = +1) or −θ (−1) with "
                     "gauge supply pressure `pressure` ≥ 0 [Pa], the return at 0: a cylinder that lengthens in that "
                     "direction has the pressure on its cap side (F = p·π/4·D²), one that shortens on its rod side "
                     "(F = −p·π/4·(D² − d²)); τ = Σ n·F·dl/dθ has the sign of `direction`. For phi both steer "
                     "cylinders add up; for theta_r the pair counts twice. Not in the paper. ValueError for psi, a "
                     "cylinder type without diameters, a negative pressure or a direction other than ±1.") +
         arrays_doc)
            .c_str());
}

}  // namespace asmkin::python
