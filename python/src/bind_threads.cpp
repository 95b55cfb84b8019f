// asmkin.set_num_threads / get_num_threads: the process-wide thread count of threads=None (threads.hpp).

#include <climits>
#include <string>

#include "asmkin/detail/parallel.hpp"
#include "asmkin/threads.hpp"
#include "bindings.hpp"

namespace asmkin::python {

void bind_threads(py::module_& m) {
    m.def(
        "set_num_threads",
        [](const py::object& n) {
            // An int or an integer NumPy scalar (anything with __index__ but bool).
            if (py::isinstance<py::bool_>(n) || !PyIndex_Check(n.ptr())) {
                throw py::type_error("n: expected an int, got " +
                                     std::string(py::str(py::type::of(n).attr("__name__"))));
            }
            const py::int_ value(n);
            int overflow = 0;
            const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
            if (overflow != 0 || v < 0 || v > static_cast<long long>(max_threads)) {
                throw detail::thread_count_error("n", py::str(value));
            }
            set_num_threads(static_cast<unsigned>(v));
        },
        py::arg("n"),
        "Set the thread count of the calls given threads=None (the batch kernels, the workspace calls, "
        "design.monte_carlo_ranges), for the whole process.\n\n"
        "Parameters\n----------\n"
        "n : int\n    0 to 1024; 0 returns to ASMKIN_NUM_THREADS or the automatic count (the CPUs of the affinity "
        "mask, capped by the cgroup CPU quota).\n\n"
        "Raises\n------\n"
        "TypeError\n    n is not an int.\n"
        "ValueError\n    n is outside 0 to 1024.\n\n"
        "See docs/threads.md; results do not depend on the thread count.");
    m.def(
        "get_num_threads", [] { return num_threads(); },
        "The thread count a call given threads=None runs on now: the count of set_num_threads if set, else "
        "ASMKIN_NUM_THREADS (read once) if set, else the CPUs of the affinity mask capped by the cgroup CPU "
        "quota.\n\n"
        "Returns\n-------\n"
        "int\n    At least 1.\n\n"
        "Raises\n------\n"
        "ValueError\n    ASMKIN_NUM_THREADS is not an integer 0 to 1024 (and set_num_threads is not set).");
}

}  // namespace asmkin::python
