#include "progress.hpp"

#include "arrays.hpp"

#include <cmath>
#include <string>

namespace asmkin::python {

namespace {

// True in a Jupyter kernel: ipykernel's shell is the running IPython and has a kernel. Looked up in
// sys.modules, so that nothing is imported outside Jupyter.
bool in_jupyter_kernel() {
    py::dict modules = py::module_::import("sys").attr("modules");
    if (!modules.contains("ipykernel") || !modules.contains("IPython")) return false;
    py::object shell = modules["IPython"].attr("get_ipython")();
    return !shell.is_none() && py::hasattr(shell, "kernel");
}

}  // namespace

ProgressReporter::ProgressReporter(const py::object& progress, double samples, const char* label) : samples_(samples) {
    const bool flag = py::isinstance<py::bool_>(progress);
    if (!flag && PyCallable_Check(progress.ptr())) {
        callback_ = progress;
        return;
    }
    if (!flag && !progress.is_none()) {
        throw py::type_error("progress: expected None, True, False or a callable taking the fraction done, got " +
                             type_name(progress));
    }
    const bool show =
        progress.is_none()
            ? samples >= auto_progress_samples &&
                  (py::module_::import("sys").attr("stderr").attr("isatty")().cast<bool>() || in_jupyter_kernel())
            : progress.cast<bool>();
    if (!show) return;
    // tqdm.auto: the notebook widget in Jupyter, the text bar on sys.stderr elsewhere.
    bar_ = py::module_::import("tqdm.auto")
               .attr("tqdm")(py::arg("total") = static_cast<long long>(samples), py::arg("desc") = label,
                             py::arg("unit") = " samples", py::arg("unit_scale") = true);
}

ProgressReporter::~ProgressReporter() {
    if (!bar_) return;
    try {
        try {
            bar_.attr("close")();
        } catch (py::error_already_set& e) {
            e.discard_as_unraisable("closing the workspace progress bar");
        }
    } catch (...) {  // a destructor must not throw (it may run while an exception unwinds): the bar stays open
    }
}

bool ProgressReporter::operator()(double fraction) {
    if (callback_) {
        py::object answer = callback_(fraction);
        return !(py::isinstance<py::bool_>(answer) && !answer.cast<bool>());
    }
    if (bar_) {
        // tqdm counts increments: the samples done since the last report.
        const auto done = static_cast<long long>(std::nearbyint(fraction * samples_));
        bar_.attr("update")(done - bar_.attr("n").cast<long long>());
    }
    return true;
}

}  // namespace asmkin::python
