// asmkin._core: the C++ core, exposed 1:1 (names, fields, keyword arguments) to the package asmkin.

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
    m.doc() = R"pbdoc(
Kinematics of a 4-DOF articulated steering mechanism (C++ core).

Import it as `asmkin`, which re-exports it; docs/architecture.md shows the layers.
)pbdoc";
    m.attr("__version__") = ASMKIN_VERSION_INFO;
    asmkin::python::bind_geometry(m);
    asmkin::python::bind_mechanism(m);
    asmkin::python::bind_paper(m);
    asmkin::python::bind_workspace(m);
    asmkin::python::bind_modes(m);
    asmkin::python::bind_kinematics(m);
    asmkin::python::bind_design(m);
}
