#pragma once
// The progress bar of the long workspace grids, drawn on standard error.

#include <pybind11/pybind11.h>

namespace asmkin::python {

namespace py = pybind11;

// Grids from this many samples up show a bar by default (when standard error is a terminal).
inline constexpr double auto_progress_samples = 50'000'000;

// The callback for `progress=`: None shows a bar for `samples` samples labelled `label` if there are at least
// auto_progress_samples of them and standard error is a terminal, True always, False never (returns None); a
// callable is returned as it is. TypeError for anything else.
py::object progress_callback(const py::object& progress, double samples, const char* label);

}  // namespace asmkin::python
