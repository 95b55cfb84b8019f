#include "progress.hpp"

#include "arrays.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

namespace asmkin::python {

namespace {

// Draws "label  42% [########          ] 4.2e+08/1e+09 samples  3.1 s" on one line of sys.stderr; a new
// line once the fraction reaches 1.
py::object bar(double samples, const std::string& label) {
    const auto start = std::chrono::steady_clock::now();
    py::object stream = py::module_::import("sys").attr("stderr");
    return py::cpp_function([samples, label, start, stream](double fraction) {
        constexpr int width = 30;
        const int filled = static_cast<int>(std::nearbyint(width * fraction));  // half to even, as Python's round
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        char percent[32], counts[64], elapsed[32];
        std::snprintf(percent, sizeof percent, "%3.0f", 100 * fraction);
        std::snprintf(counts, sizeof counts, "%.2g/%.2g", fraction * samples, samples);
        std::snprintf(elapsed, sizeof elapsed, "%5.1f", seconds);
        std::string line = "\r" + label + " " + percent + "% [" + std::string(filled, '#') +
                           std::string(width - filled, ' ') + "] " + counts + " samples " + elapsed + " s";
        if (fraction >= 1.0) line += "\n";
        stream.attr("write")(line);
        stream.attr("flush")();
    });
}

}  // namespace

py::object progress_callback(const py::object& progress, double samples, const char* label) {
    const bool flag = py::isinstance<py::bool_>(progress);
    if (!flag && PyCallable_Check(progress.ptr())) return progress;
    if (!flag && !progress.is_none()) {
        throw py::type_error("progress: expected None, True, False or a callable taking the fraction done, got " +
                             type_name(progress));
    }
    const bool show = progress.is_none() ? samples >= auto_progress_samples &&
                                               py::module_::import("sys").attr("stderr").attr("isatty")().cast<bool>()
                                         : progress.cast<bool>();
    return show ? bar(samples, label) : py::none();
}

}  // namespace asmkin::python
