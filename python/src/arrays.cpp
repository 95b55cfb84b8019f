#include "arrays.hpp"

#include <algorithm>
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

std::size_t to_choice(const py::object& value, const char* name, std::initializer_list<const char*> choices) {
    std::string listed;  // 'raise', 'nan' or 'ignore'
    std::size_t k = 0;
    for (const char* c : choices) {
        listed += std::string(k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + "'" + c + "'";
        ++k;
    }
    if (!py::isinstance<py::str>(value)) {
        throw py::type_error(std::string(name) + ": expected a str, " + listed + ", got " + type_name(value));
    }
    const auto text = value.cast<std::string>();
    const auto* const found = std::find(choices.begin(), choices.end(), text);
    if (found == choices.end()) {
        throw py::value_error(std::string(name) + " = " + py::repr(value).cast<std::string>() + ": must be " + listed);
    }
    return static_cast<std::size_t>(found - choices.begin());
}

Limits to_limits(const py::object& limits) {
    constexpr Limits policies[] = {Limits::raise, Limits::nan, Limits::ignore};
    return policies[to_choice(limits, "limits", {"raise", "nan", "ignore"})];
}

std::array<py::object, 4> joint_arguments(const py::object& theta_r, const py::object& phi, const py::object& psi,
                                          const py::object& theta_f, const py::object& q, bool neutral, bool with_psi) {
    static const char* const names[4] = {"theta_r", "phi", "psi", "theta_f"};
    std::array<py::object, 4> angles{theta_r, phi, psi, theta_f};
    std::string given, missing;
    for (int k = 0; k < 4; ++k) {
        if (k == 2 && !with_psi) continue;
        std::string& list = angles[k].is_none() ? missing : given;
        list += (list.empty() ? "" : ", ") + std::string(names[k]);
    }
    if (q.is_none()) {
        if (!missing.empty() && !neutral) {
            throw py::type_error("missing joint angles " + missing + ": give " +
                                 (with_psi ? "theta_r, phi, psi, theta_f" : "theta_r, phi, theta_f") +
                                 ", or q of shape (..., 4)");
        }
        for (py::object& a : angles) {
            if (a.is_none()) a = py::float_(0.0);
        }
        return angles;
    }
    if (!given.empty()) throw py::type_error("give either q or the angles, not both: got q and " + given);
    py::array_t<double> a = as_real_array(q, "q");
    if (a.ndim() < 1 || a.shape(a.ndim() - 1) != 4) {
        throw py::value_error("q: expected shape (..., 4) of (theta_r, phi, psi, theta_f), got " +
                              py::str(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim()))))
                                  .cast<std::string>());
    }
    for (int k = 0; k < 4; ++k) angles[k] = a[py::make_tuple(py::ellipsis(), k)];
    return angles;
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
