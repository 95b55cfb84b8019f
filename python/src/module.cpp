// asmkin._core: the C++ core, exposed 1:1 (names, fields, keyword arguments) to the package asmkin.

#include <string>

#include "arrays.hpp"
#include "bindings.hpp"
#include "results.hpp"

namespace py = pybind11;

namespace asmkin::python {

namespace {
py::handle unit_warning;  // the type lives as long as the process, as the exceptions' (bind_exception)
}  // namespace

void bind_unit_warning(py::module_& m) {
    unit_warning = PyErr_NewExceptionWithDoc(
        "asmkin._core.AsmkinUnitWarning",
        "A value that looks like millimetres where asmkin takes metres (a dimension above 10 m); a UserWarning, "
        "so warnings.filterwarnings can silence it or make it an error.",
        PyExc_UserWarning, nullptr);
    if (!unit_warning) throw py::error_already_set();
    m.attr("AsmkinUnitWarning") = unit_warning;
}

void warn_units(const std::string& message) {
    if (PyErr_WarnEx(unit_warning.ptr(), message.c_str(), 1) != 0) throw py::error_already_set();
}

}  // namespace asmkin::python

PYBIND11_MODULE(_core, m) {
    m.doc() = R"pbdoc(
Kinematics of a 4-DOF articulated steering mechanism (C++ core).

Import it as `asmkin`, which re-exports it; docs/architecture.md shows the layers.
)pbdoc";
    m.attr("__version__") = ASMKIN_VERSION_INFO;
    asmkin::python::bind_unit_warning(m);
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
    asmkin::python::name_bad_keywords(m);  // last: every function of the module
}
