// asmkin._core: the C++ core, exposed 1:1 (names, fields, keyword arguments) to the package asmkin.

#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "results.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
    m.doc() = R"pbdoc(
Kinematics of a 4-DOF articulated steering mechanism (C++ core).

Import it as `asmkin`, which re-exports it; docs/architecture.md shows the layers.
)pbdoc";
    m.attr("__version__") = ASMKIN_VERSION_INFO;
    asmkin::python::bind_results(m);
    asmkin::python::bind_geometry(m);
    asmkin::python::bind_mechanism(m);
    asmkin::python::bind_paper(m);
    asmkin::python::bind_workspace(m);
    asmkin::python::bind_modes(m);
    asmkin::python::bind_kinematics(m);
    asmkin::python::bind_design(m);
    asmkin::python::bind_threads(m);
    asmkin::python::bind_description(m);
    // The bindings' integer parser, for the Python layers above (plotting, transmission_plot): one parser,
    // one message for both.
    m.def(
        "_integer",
        [](const py::object& value, const std::string& name, const py::int_& lo, const py::int_& hi) {
            return asmkin::python::checked_integer(value, name.c_str(), lo, hi);
        },
        py::arg("value"), py::arg("name"), py::arg("lo"), py::arg("hi"),
        "value (an int or NumPy integer; not bool, not float) as an int in [lo, hi]; TypeError or ValueError "
        "naming `name` otherwise.");
}
