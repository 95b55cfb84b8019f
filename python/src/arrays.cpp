#include "arrays.hpp"

#include <cctype>
#include <numeric>

#include <pybind11/stl.h>

#include "asmkin/detail/check.hpp"

namespace asmkin::python {

py::array_t<double> as_real_array(py::handle value, const char* name) {
    py::module_ np = py::module_::import("numpy");
    py::array array;
    try {
        array = np.attr("asarray")(value);
    } catch (py::error_already_set& e) {
        // A ragged nesting or an object NumPy cannot read: say which argument it was.
        if (!e.matches(PyExc_ValueError) && !e.matches(PyExc_TypeError)) throw;
        throw py::value_error(std::string(name) + ": cannot be read as an array of real numbers (" +
                              py::str(e.value()).cast<std::string>() + ")");
    }
    const char kind = array.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
        throw py::type_error(std::string(name) + ": expected real numbers (an integer or floating dtype), got dtype " +
                             py::str(array.dtype()).cast<std::string>());
    }
    return np.attr("asarray")(array, "float64");
}

Broadcast broadcast(const std::vector<ArrayArg>& args) {
    py::module_ np = py::module_::import("numpy");
    std::vector<py::array_t<double>> arrays;
    py::list leading;
    std::string names;
    for (const ArrayArg& arg : args) {
        py::array_t<double> a = as_real_array(arg.value, arg.name);
        if (arg.core > 0) {
            if (a.ndim() < arg.core || a.shape(a.ndim() - 1) != arg.core_size) {
                throw py::value_error(
                    std::string(arg.name) + ": expected shape (..., " + std::to_string(arg.core_size) + "), got " +
                    py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))
                        .cast<std::string>());
            }
        }
        py::tuple shape = a.attr("shape");
        leading.append(shape[py::slice(0, a.ndim() - arg.core, 1)]);
        names += (names.empty() ? "" : ", ") + std::string(arg.name) + " " + py::str(shape).cast<std::string>();
        arrays.push_back(a);
    }
    py::tuple common;
    try {
        common = np.attr("broadcast_shapes")(*leading);
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_ValueError)) throw;
        throw py::value_error("shapes do not broadcast: " + names);
    }
    Broadcast out;
    for (py::handle d : common) out.shape.push_back(d.cast<py::ssize_t>());
    out.count = std::accumulate(out.shape.begin(), out.shape.end(), std::size_t{1},
                                [](std::size_t a, py::ssize_t b) { return a * static_cast<std::size_t>(b); });
    for (std::size_t i = 0; i < args.size(); ++i) {
        py::list target = py::cast(out.shape);
        if (args[i].core > 0) target.append(args[i].core_size);
        py::object b = np.attr("broadcast_to")(arrays[i], py::tuple(target));
        out.arrays.emplace_back(np.attr("ascontiguousarray")(b, "float64"));
    }
    return out;
}

py::array_t<double> new_array(const std::vector<py::ssize_t>& shape, std::vector<py::ssize_t> core) {
    std::vector<py::ssize_t> full = shape;
    full.insert(full.end(), core.begin(), core.end());
    return py::array_t<double>(full);
}

std::string type_name(const py::handle& value) {
    return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

py::int_ checked_integer(const py::object& value, const char* name, const py::int_& lo, const py::int_& hi) {
    if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__")) {
        throw py::type_error(std::string(name) + ": expected an integer, got " + type_name(value));
    }
    auto n = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
    if (!n) throw py::error_already_set();
    if (PyObject_RichCompareBool(n.ptr(), lo.ptr(), Py_LT) == 1 ||
        PyObject_RichCompareBool(n.ptr(), hi.ptr(), Py_GT) == 1) {
        throw py::value_error(std::string(name) + " = " + py::str(n).cast<std::string>() +
                              ": must be an integer from " + py::str(lo).cast<std::string>() + " to " +
                              py::str(hi).cast<std::string>());
    }
    return n;
}

unsigned to_thread_count(const py::object& threads) {
    if (threads.is_none()) return 0;
    return to_integer<unsigned>(threads, "threads", 1, 1024);
}

std::string indexed(const std::string& message, std::size_t i, std::size_t n) {
    if (n <= 1) return message;
    std::size_t k = 0;
    while (k < message.size() && (std::isalnum(static_cast<unsigned char>(message[k])) || message[k] == '_')) ++k;
    if (k == 0 || message.compare(k, 3, " = ") != 0) return message;
    return detail::element_name(message.substr(0, k).c_str(), i, n) + message.substr(k);
}

py::object squeeze_scalar(py::array_t<double> array) {
    if (array.ndim() == 0) return array[py::tuple()];
    return std::move(array);
}

}  // namespace asmkin::python
