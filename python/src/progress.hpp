#pragma once
// The progress of the long workspace grids: a tqdm.auto bar (a widget in Jupyter, text on a terminal) or the
// caller's callable.

#include <pybind11/pybind11.h>

namespace asmkin::python {

namespace py = pybind11;

// Grids from this many samples up show a bar by default (when standard error is a terminal or the code runs
// in a Jupyter kernel).
inline constexpr double auto_progress_samples = 50'000'000;

// What `progress=` asks for, for a call of `samples` samples labelled `label`: None a bar if there are at
// least auto_progress_samples of them and standard error is a terminal or a Jupyter kernel runs the code,
// True a bar always, False nothing, a callable the callable. TypeError for anything else. tqdm is imported
// only when a bar is shown. Construct, call and destroy it with the GIL held.
class ProgressReporter {
public:
    ProgressReporter(const py::object& progress, double samples, const char* label);
    ProgressReporter(const ProgressReporter&) = delete;
    ProgressReporter& operator=(const ProgressReporter&) = delete;
    // Closes the bar, also when the call ends by an exception (a partial bar stays, as tqdm leaves it).
    ~ProgressReporter();

    // Reports `fraction` (in [0, 1]) done; false if the callable returned False (cancel).
    bool operator()(double fraction);

private:
    py::object callback_;  // the caller's callable, or None
    py::object bar_;       // the tqdm bar, or None
    double samples_;
};

}  // namespace asmkin::python
