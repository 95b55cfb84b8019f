#pragma once
// The named-tuple result types of the compiled calls (CylinderLengths, IKSolution, OilVolume, ...). Each is
// a real collections.namedtuple defined in asmkin._core, so that _core returns only types it defines and
// the package above re-exports them (docs/architecture.md).

#include <utility>

#include <pybind11/pybind11.h>

namespace asmkin::python {

namespace py = pybind11;

// Defines every result type on `m` (module.cpp calls it first: the other bindings return them).
void bind_results(py::module_& m);

// The result type `name` defined by bind_results.
py::handle result_type(const char* name);

// An instance of the result type `name`, from its field values in order.
template <class... Args>
py::object make_result(const char* name, Args&&... fields) {
    return result_type(name)(std::forward<Args>(fields)...);
}

}  // namespace asmkin::python
