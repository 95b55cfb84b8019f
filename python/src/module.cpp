// asmkin._core: the C++ core, exposed 1:1 (names, fields, keyword arguments) to the package asmkin.

#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
    m.doc() = "Kinematics of a 4-DOF articulated steering mechanism (C++ core). Import it as `asmkin`.";
    m.attr("__version__") = ASMKIN_VERSION_INFO;
    asmkin::python::bind_geometry(m);
    asmkin::python::bind_mechanism(m);
    asmkin::python::bind_paper(m);
    asmkin::python::bind_workspace(m);
    asmkin::python::bind_modes(m);
    asmkin::python::bind_kinematics(m);
    asmkin::python::bind_design(m);
    asmkin::python::bind_threads(m);
}
