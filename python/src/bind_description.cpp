// The pin layout and the robot descriptions (URDF, MJCF) as Mechanism methods (pins.hpp,
// robot_description.hpp).

#include <string>

#include "arrays.hpp"
#include "asmkin/pins.hpp"
#include "asmkin/robot_description.hpp"
#include "bindings.hpp"
#include "results.hpp"

namespace asmkin::python {

namespace {

py::object pins_result(const CylinderPins& p) {
    const auto point = [](const Eigen::Vector3d& v) { return copy_array(std::array<double, 3>{v.x(), v.y(), v.z()}); };
    return make_result("CylinderPins", std::string(1, p.fixed_letter), p.fixed_frame, point(p.fixed_pin),
                       std::string(1, p.moving_letter), p.moving_frame, point(p.moving_pin));
}

// Writes `text` to `path` (a str or os.PathLike) when it is not None, and returns `text`; errors name `path`.
py::str written(const std::string& text, const py::object& path, const char* what) {
    py::str result(text);
    if (path.is_none()) return result;
    if (!py::isinstance<py::str>(path) && !py::isinstance(path, py::module_::import("os").attr("PathLike")))
        throw py::type_error("path: expected a str, an os.PathLike or None, got " + type_name(path));
    try {
        py::module_::import("pathlib").attr("Path")(path).attr("write_text")(result, py::arg("encoding") = "utf-8");
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_OSError)) throw;
        const std::string message =
            "path = " + py::repr(py::module_::import("os").attr("fspath")(path)).cast<std::string>() +
            ": cannot write the " + what + ": " + py::str(e.value()).cast<std::string>();
        py::raise_from(e, e.type().ptr(), message.c_str());
        throw py::error_already_set();
    }
    return result;
}

constexpr const char* path_doc = R"pbdoc(path : str, os.PathLike or None, default None
    If given, the file to write the text to (UTF-8, replaced if it exists).
)pbdoc";

constexpr const char* write_raises_doc = R"pbdoc(
Raises
------
TypeError
    `path` not a str, os.PathLike or None.
OSError
    The file cannot be written (FileNotFoundError, PermissionError, ...); the message names `path`.
)pbdoc";

}  // namespace

void bind_description(py::module_& m) {
    py::object cls = m.attr("Mechanism");

    method(
        cls, "pin_layout",
        [](const Mechanism& self) {
            const PinLayout p = pin_layout(self);
            return make_result("PinLayout", pins_result(p.steer_right), pins_result(p.steer_left),
                               pins_result(p.rear_pitch_right), pins_result(p.rear_pitch_left),
                               pins_result(p.front_pitch));
        },
        R"pbdoc(
Where the cylinder pins sit on the bodies of the chain (C++ ``pin_layout``, ``pins.hpp``).

Each pin is fixed in one frame of the chain (1 the rear unit, 2 the yaw and pitch block, 3 the rear roll
block, 4 the front roll block, 5 the front unit; section 3) at a point of that frame: the pins of Figs.
4(b), 6 and 7 (eqs. (11), (12), (22), (25)) placed on the chain of eqs. (2)-(5). The paper gives no
offsets out of the figures' planes; chosen (``docs/drawing.md``): the steer pins at z = 0, the front pitch
cylinder at y = 0, the rear pitch pair at y = ±ab/2 of the steer. ``asmkin.mechanism_pins`` and the URDF
and MJCF place these points.

Returns
-------
PinLayout
    (steer_right, steer_left, rear_pitch_right, rear_pitch_left, front_pitch), each a CylinderPins
    (fixed_letter, fixed_frame, fixed_pin, moving_letter, moving_frame, moving_pin): the frame numbers
    (int) and the points, float64 of shape (3,) [m].
)pbdoc");

    method(
        cls, "to_urdf",
        [](const Mechanism& self, const py::object& path) { return written(to_urdf(self), path, "URDF"); },
        py::arg("path") = py::none(),
        (std::string(R"pbdoc(
The mechanism as URDF (ROS, RViz, Pinocchio): the open chain of eqs. (2)-(5) and the pins as frames.

The root link ``rear_unit`` is frame 1 at O1; the revolute joints ``theta_r``, ``phi``, ``psi``,
``theta_f`` have the axes and offsets of eqs. (2)-(5), so that each link's frame is that of
``frames``; eq. (5) translates after it rotates, so the ``theta_f`` joint turns the link
``front_unit_pitch`` and a fixed joint gives the last link, ``front_unit``, frame 5 at O5. Limits:
``joint_ranges()`` and ``roll_limits``; ``effort`` and ``velocity``, which URDF requires and the paper does
not give, are 0 (not given). Each cylinder pin of ``pin_layout()`` is a fixed link named after the
cylinder and its letter (``steer_right_B`` ...). URDF holds no closed loops: the cylinders are not in it.
Box, cylinder and sphere visuals, no inertias (``docs/formats.md``). Numbers print so that they read back
as the same doubles.

Parameters
----------
)pbdoc") +
         path_doc + R"pbdoc(
Returns
-------
str
    The URDF text.
)pbdoc" + write_raises_doc)
            .c_str());

    method(
        cls, "to_mjcf",
        [](const Mechanism& self, const py::object& path, bool free) {
            return written(to_mjcf(self, free), path, "MJCF");
        },
        py::arg("path") = py::none(), py::kw_only(), py::arg("free").noconvert() = false,
        (std::string(R"pbdoc(
The mechanism as MJCF (MuJoCo): the chain of ``to_urdf``, with the five cylinders as tendons.

The hinge joints ``theta_r``, ``phi``, ``psi``, ``theta_f`` have the ranges of ``to_urdf``; by default the
rear unit is fixed and ``qpos`` is (θr, φ, ψ, θf). Sites: every pin (named as in ``to_urdf``) and
``O1`` ... ``O5``. Each cylinder is a spatial tendon from pin to pin, ``steer_right``, ``steer_left``,
``rear_pitch_right``, ``rear_pitch_left``, ``front_pitch``, whose length is ``cylinder_lengths`` (eqs.
(11), (12), (22), (25)), limited to the stroke, with a position actuator of the same name (ctrlrange the
stroke: a control is a cylinder length, the ACTIVE mode). Chosen, as the paper gives none
(``docs/formats.md``): kp = 1e7 N/m and kv = 1e6 N·s/m, the geoms' mass at 1000 kg/m³, no contacts.

Parameters
----------
)pbdoc") +
         path_doc + R"pbdoc(free : bool, default False
    If True, the rear unit gets a free joint ``rear_unit_free`` (``qpos`` 7 + 4: position, quaternion,
    then the four joints), for simulation.

Returns
-------
str
    The MJCF text.
)pbdoc" + write_raises_doc)
            .c_str());
}

}  // namespace asmkin::python
