#pragma once
// The binding topics, each in its own file, registered by module.cpp.

#include <exception>
#include <string>
#include <utility>

#include <pybind11/operators.h>
#include <pybind11/pybind11.h>

#include "asmkin/detail/check.hpp"
#include "asmkin/mechanism.hpp"

namespace asmkin::python {

namespace py = pybind11;

void bind_geometry(py::module_& m);    // transforms, chain, cylinder spec and linkages (bind_geometry.cpp)
void bind_mechanism(py::module_& m);   // ranges and the mechanism (bind_mechanism.cpp)
void bind_paper(py::module_& m);       // asmkin.paper.printed / corrected (bind_paper.cpp)
void bind_workspace(py::module_& m);   // workspace grids, bounds, voxels (bind_workspace.cpp)
void bind_modes(py::module_& m);       // operating modes, Articulation, transmission (bind_modes.cpp)
void bind_kinematics(py::module_& m);  // inverse kinematics, vehicle level (bind_kinematics.cpp)
void bind_design(py::module_& m);      // tolerance analysis, sensitivity (bind_design.cpp)
void bind_threads(py::module_& m);     // set_num_threads, get_num_threads (bind_threads.cpp)
// pin layout, URDF and MJCF (bind_description.cpp)
void bind_description(py::module_& m);

// asmkin._core.AsmkinUnitWarning, the UserWarning of a value that looks like millimetres (issue 13): made
// once by module.cpp, before the topics; warn_units issues it with `message`, pointing at the caller's line.
void bind_unit_warning(py::module_& m);
void warn_units(const std::string& message);

// Every function and method of the module (and its submodules) names an unknown keyword, with the nearest
// valid one, instead of pybind11's "incompatible function arguments" (keywords.cpp); also defines
// _core._did_you_mean. module.cpp calls it last.
void name_bad_keywords(py::module_& m);

// pybind11's `py::self == py::self` (__eq__ from operator==) and `py::self != py::self`, spelled once:
// clang-tidy's misc-redundant-expression reads the idiom as an expression compared with itself.
inline const auto self_eq = py::self == py::self;  // NOLINT(misc-redundant-expression)
inline const auto self_ne = py::self != py::self;  // NOLINT(misc-redundant-expression)

// == and != (from operator==) and __repr__ (`repr`), the comparison and text of a value type.
template <class T, class Repr>
py::class_<T>& eq_repr(py::class_<T>& cls, Repr&& repr) {
    return cls.def(self_eq).def(self_ne).def("__repr__", std::forward<Repr>(repr));
}

// Adds `f` to the class `cls` (bound in another topic file) as the method `name`.
template <class F, class... Extra>
void method(py::object& cls, const char* name, F&& f, const Extra&... extra) {
    cls.attr(name) = py::cpp_function(std::forward<F>(f), py::name(name), py::is_method(cls),
                                      py::sibling(py::getattr(cls, name, py::none())), extra...);
}

// Registers the exception `name` (a subclass of `base`, docstring `doc`) that E raises in Python, with the
// attributes `attributes(e, error)` sets on it. The type lives as long as the process, held in a static:
// pybind11's translator is a plain function and cannot capture it.
template <class E>
void bind_exception(py::module_& m, const char* name, PyObject* base, const char* doc,
                    void (*attributes)(const E&, py::object&)) {
    static py::handle type;
    static void (*set_attributes)(const E&, py::object&) = nullptr;
    py::exception<E> registered(m, name, base);
    registered.attr("__doc__") = doc;
    type = registered.inc_ref();
    set_attributes = attributes;
    // By value: pybind11's translator type is void (*)(std::exception_ptr).
    py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
        try {
            if (p) std::rethrow_exception(p);
        } catch (const E& e) {
            py::object error = type(e.what());
            set_attributes(e, error);
            PyErr_SetObject(type.ptr(), error.ptr());
        }
    });
}

// The numpydoc of limits= and q=, written once for every binding (and, through _core._docs, pins.py).
inline constexpr const char* limits_doc = R"pbdoc(limits : {'raise', 'nan', 'ignore'}, default 'raise'
    What an angle outside its joint range (ψ: the roll limits) gets: 'raise', a ValueError naming it, its
    value and the range; 'nan', NaN in every result that depends on it, as for a NaN or infinite angle (for
    sampling grids); 'ignore', the geometry evaluated at any finite angle.
)pbdoc";

inline constexpr const char* q_doc = R"pbdoc(q : array_like of float, shape (..., 4), optional, keyword-only
    The joints (theta_r, phi, psi, theta_f) [rad] as one array, instead of the separate angles; the same
    bits as passing its columns.
)pbdoc";

// Shortest round-trip text of a double, for __repr__.
inline std::string fmt(double value) { return detail::format(value); }

}  // namespace asmkin::python
