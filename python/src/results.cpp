#include "results.hpp"

#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>

namespace asmkin::python {

namespace {

// The types by name. The handles own a reference that is never released: the types live as long as the
// process, and no Python call is needed to find them (_core imports nothing from the package).
std::map<std::string, py::handle>& registry() {
    static std::map<std::string, py::handle> types;
    return types;
}

struct Field {
    const char* name;
    const char* type;  // as the annotation of a typing.NamedTuple field, for the stub generator and readers
    const char* doc;
};

// collections.namedtuple(name, fields) with module asmkin._core (so that pickle finds it there), its class
// docstring, one docstring per field and the field types as __annotations__ (strings, as a typing.NamedTuple
// has them), set as m.<name>.
py::object def_result(py::module_& m, const char* name, const char* doc, std::initializer_list<Field> fields) {
    py::list names;
    for (const Field& f : fields) names.append(f.name);
    py::object type =
        py::module_::import("collections").attr("namedtuple")(name, names, py::arg("module") = m.attr("__name__"));
    type.attr("__doc__") = doc;
    py::dict annotations;
    for (const Field& f : fields) {
        type.attr(f.name).attr("__doc__") = f.doc;
        annotations[f.name] = f.type;
    }
    type.attr("__annotations__") = annotations;
    m.attr(name) = type;
    registry()[name] = type.inc_ref();
    return type;
}

constexpr const char* array = "numpy.ndarray";
constexpr const char* optional_array = "numpy.ndarray | None";

}  // namespace

py::handle result_type(const char* name) {
    const auto it = registry().find(name);
    if (it == registry().end()) throw std::logic_error(std::string("asmkin._core: no result type ") + name);
    return it->second;
}

void bind_results(py::module_& m) {
    // ---- the Mechanism batch calls (bind_mechanism.cpp) ------------------------------------------------
    def_result(m, "CylinderLengths", "Pin-to-pin cylinder lengths [m], each float64 of the broadcast input shape.",
               {{"steer_right", array, "BC, right steer cylinder (y < 0), eq. (11)"},
                {"steer_left", array, "AD, left steer cylinder (y > 0), eq. (12) corrected"},
                {"rear_pitch", array, "EF, the rear pitch pair, eq. (22)"},
                {"front_pitch", array, "CD, front pitch cylinder, eq. (25)"}});
    def_result(m, "ActuatedAngles",
               "Actuated joint angles [rad] from cylinder lengths; None where no length was given.",
               {{"theta_r", optional_array, "rear pitch"},
                {"phi", optional_array, "steer"},
                {"theta_f", optional_array, "front pitch"}});

    // ---- inverse kinematics and the vehicle level (bind_kinematics.cpp) --------------------------------
    def_result(m, "IKJoints",
               "The four joint angles of an IK solution [rad], in the argument order of ``Mechanism.forward``.",
               {{"theta_r", array, "rear pitch"},
                {"phi", array, "steer (yaw)"},
                {"psi", array, "roll"},
                {"theta_f", array, "front pitch"}});
    def_result(m, "IKSolution",
               "An inverse-kinematics result (C++ ``IKSolution``), each field of the broadcast target shape.",
               {{"joints", "IKJoints", "within the joint ranges and roll limits [rad]"},
                {"lengths", "CylinderLengths", "pin-to-pin cylinder lengths at the joints [m]"},
                {"stroke_margin", "CylinderLengths", "per cylinder min(l - l_min, l_max - l) [m]"},
                {"residual", array, "distance from the target: rotation angle [rad] or ‖O5 − target‖ [m]"},
                {"reachable", array, "bool, residual <= tolerance"}});
    def_result(m, "TurningRadius",
               "Signed steady turning radii [m]: positive for a left turn (phi > 0), inf for phi = 0.",
               {{"rear", array, "of O1's path, (a cos phi + b) / sin phi"},
                {"front", array, "of O5's path, (a + b cos phi) / sin phi"}});
    def_result(m, "MinTurningRadius", "The tightest turns, at the ends of the steer range.",
               {{"phi_left", "float", "steer range hi [rad]"},
                {"left", "TurningRadius", "radii at phi_left [m] (positive)"},
                {"phi_right", "float", "steer range lo [rad]"},
                {"right", "TurningRadius", "radii at phi_right [m] (negative)"}});
    def_result(m, "VehiclePath", "Both units' paths for a steering profile (planar kinematic model, no track slip).",
               {{"t", array, "(n,) sample times [s]"},
                {"phi", array, "(n,) steer angles [rad]"},
                {"rear", array, "(n, 3) rows (x, y, heading) of O1 [m, m, rad]"},
                {"front", array, "(n, 3) rows (x, y, heading) of O5 [m, m, rad]"},
                {"offtracking", array, "(n,) signed distance of O1 from O5's path [m], + to its right; NaN: no foot"}});
    def_result(m, "NoseRise", "The front unit's nose as the front pitch cylinder strokes, the other joints held.",
               {{"front_pitch", array, "(n,) cylinder lengths [m], increasing"},
                {"theta_f", array, "(n,) front pitch at those lengths [rad]"},
                {"nose", array, "(n, 3) the nose point in the rear frame [m]; nose[:, 2] is its height"},
                {"dz_dl", array, "(n,) nose height slope over the length [m/m]; > 0: extending raises the nose"}});

    // ---- the transmission (bind_modes.cpp) -------------------------------------------------------------
    py::object oil = def_result(
        m, "OilVolume",
        "Oil into the two chambers of one cylinder [m³], signed: > 0 flows in, < 0 flows out.\n\n"
        "For an elongation Δl: ``cap = π/4·D²·Δl`` and ``rod = −π/4·(D² − d²)·Δl``. Each field is float64 of the\n"
        "call's broadcast shape (a NumPy scalar for a scalar call).",
        {{"cap", array, "cap side (full bore)"}, {"rod", array, "rod side (annulus)"}});
    oil.attr("net") =
        py::module_::import("builtins")
            .attr("property")(py::cpp_function([](const py::tuple& v) { return v[0] + v[1]; }), py::none(), py::none(),
                              "cap + rod: what the circuit supplies to the cylinder (> 0) or takes "
                              "back (< 0), π/4·d²·Δl.");
    def_result(m, "OilVolumes",
               "The oil a motion displaces, per cylinder, for the pair of rear pitch cylinders, and in total.",
               {{"steer_right", "OilVolume", "BC"},
                {"steer_left", "OilVolume", "AD"},
                {"rear_pitch", "OilVolume", "ONE of the two identical rear pitch cylinders"},
                {"rear_pitch_total", "OilVolume", "both rear pitch cylinders"},
                {"front_pitch", "OilVolume", "CD"},
                {"total", "OilVolume", "all five cylinders"}});

    // ---- the pin layout (bind_description.cpp) ---------------------------------------------------------
    def_result(
        m, "CylinderPins",
        "One cylinder's two pins (C++ ``CylinderPins``), each fixed in a frame of the chain (1 ... 5, section 3) "
        "at a point of that frame [m].",
        {{"fixed_letter", "str", "the paper's letter of the pin on the body before the joint"},
         {"fixed_frame", "int", "the frame that pin is fixed in, 1 ... 5"},
         {"fixed_pin", array, "(3,) float64, its point in that frame [m]"},
         {"moving_letter", "str", "the paper's letter of the pin on the body the joint turns"},
         {"moving_frame", "int", "the frame that pin is fixed in, 1 ... 5"},
         {"moving_pin", array, "(3,) float64, its point in that frame [m]"}});
    def_result(m, "PinLayout",
               "The pins of the five cylinders on the bodies of the chain (C++ ``PinLayout``, ``pins.hpp``).",
               {{"steer_right", "CylinderPins", "BC, eq. (11): B in frame 2, C in frame 3"},
                {"steer_left", "CylinderPins", "AD, eq. (12) corrected: A in frame 2, D in frame 3"},
                {"rear_pitch_right", "CylinderPins", "EF at y = -w, eq. (22): E in frame 1, F in frame 2"},
                {"rear_pitch_left", "CylinderPins", "EF at y = +w, eq. (22)"},
                {"front_pitch", "CylinderPins", "CD, eq. (25): C in frame 4, D in frame 5"}});
}

}  // namespace asmkin::python
