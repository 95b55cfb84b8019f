#pragma once
// NumPy argument handling shared by the bindings: dtype rules, broadcasting and output allocation.

#include <array>
#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "asmkin/mechanism.hpp"

namespace asmkin::python {

namespace py = pybind11;

// One array argument of a broadcasting call. `core` is the number of trailing dimensions that belong to
// one element (0 for an angle, 1 for a point (…, 3) or a pose (…, 6)) and `core_size` their length.
struct ArrayArg {
    const char* name;
    py::handle value;
    int core = 0;
    py::ssize_t core_size = 0;
};

// The arguments broadcast against each other, as C-contiguous float64 arrays of `count` elements.
struct Broadcast {
    std::vector<py::ssize_t> shape;           // the broadcast shape, without core dimensions
    std::vector<py::array_t<double>> arrays;  // in the order given
    std::size_t count = 1;                    // product of `shape`

    const double* data(std::size_t i) const { return arrays[i].data(); }
};

// np.asarray(value) as float64, accepting integer and floating dtypes (promoted to float64) and raising
// TypeError naming `name` for bool, complex, object, string and other dtypes, ValueError naming it for
// what NumPy cannot read as an array (ragged nesting).
py::array_t<double> as_real_array(py::handle value, const char* name);

// Broadcasts `args` (numpy rules on their leading dimensions) and makes each C-contiguous float64.
// Raises ValueError naming the arguments whose shapes do not broadcast, or a core dimension of the
// wrong length.
Broadcast broadcast(const std::vector<ArrayArg>& args);

// A new float64 array of shape `shape` + `core`.
py::array_t<double> new_array(const std::vector<py::ssize_t>& shape, std::vector<py::ssize_t> core);

// The name of value's type ("float", "ndarray"), as the TypeError messages print it.
std::string type_name(const py::handle& value);

// An integer argument (int, numpy integer; not bool, not float) in [lo, hi]: TypeError
// "name: expected an integer, got float", ValueError "name = 0: must be an integer from 1 to 1024". Compared
// as Python ints, so that no value is too large to report.
py::int_ checked_integer(const py::object& value, const char* name, const py::int_& lo, const py::int_& hi);

template <class T>
T to_integer(const py::object& value, const char* name, T lo, T hi) {
    return checked_integer(value, name, py::int_(lo), py::int_(hi)).template cast<T>();
}

// threads=: None (0, the core's default count) or an integer from 1 to 1024.
unsigned to_thread_count(const py::object& threads);

// A keyword taking one of a few strings (limits=, wrt=): the index of `value` among `choices`; TypeError
// for a non-str, ValueError for another string, each naming `name` and listing the choices.
std::size_t to_choice(const py::object& value, const char* name, std::initializer_list<const char*> choices);

// " (did you mean 'theta_f'?)" for the option nearest `name` (keywords.cpp; _core._did_you_mean for the
// Python layers): one equal but for case, else difflib's closest (ratio ≥ 0.6), else the one option `name`
// begins; "" if none.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& options);

// Throws ValueError `message` from an enum's name constructor, and keeps it for the call being dispatched:
// when a str passed for the enum then matches no overload, that call raises it (keywords.cpp).
[[noreturn]] void refuse_name(const std::string& message);

// The enum E takes its names as str wherever it is taken: E("rear_pitch"), and any argument declared E
// (pybind11's implicit conversion through that constructor). A name that is none of E's raises ValueError
// "Cylinder 'rear_pich': not a Cylinder; the names are ... (did you mean 'rear_pitch'?)".
template <class E>
void accept_names(py::enum_<E>& e) {
    const py::handle cls = e;  // the enum's class, which the module holds
    e.def(py::init([cls](const std::string& name) {
              const py::dict members = cls.attr("__members__");
              if (members.contains(name)) return members[py::str(name)].template cast<E>();
              std::vector<std::string> names;
              for (const auto item : members) names.push_back(py::str(item.first));
              std::string listed;
              for (const std::string& n : names) listed += (listed.empty() ? "" : ", ") + n;
              const std::string type = py::str(cls.attr("__name__"));
              refuse_name(type + " '" + name + "': not a " + type + "; the names are " + listed +
                          did_you_mean(name, names));
          }),
          py::arg("name"));
    py::implicitly_convertible<py::str, E>();
}

// limits=: 'raise', 'nan' or 'ignore' (Limits); TypeError for a non-str, ValueError for another string.
Limits to_limits(const py::object& limits);

// The four joint angles of a call that takes theta_r, phi, psi, theta_f, or q (..., 4) in that order
// instead: q's columns q[..., k] (views, so that the bits are those of the separate arguments), or the
// separate arguments. TypeError if q and an angle are both given, or an angle is missing (with
// `neutral`, a missing angle is 0 instead, as pins.mechanism_pins has it); TypeError for q of a non-real
// dtype, ValueError naming q and its shape when its last axis is not 4. Without `with_psi` the call
// takes (theta_r, phi, theta_f) only: psi is not asked for, and q's column ψ is ignored.
std::array<py::object, 4> joint_arguments(const py::object& theta_r, const py::object& phi, const py::object& psi,
                                          const py::object& theta_f, const py::object& q, bool neutral = false,
                                          bool with_psi = true);

// "angle = 0.9: …" of element i of n becomes "angle[i] = 0.9: …" (detail::element_name), as the batch calls
// name elements; a message that does not start with "<name> = " is left as it is.
std::string indexed(const std::string& message, std::size_t i, std::size_t n);

// f() for element i of n: a std::invalid_argument or std::domain_error it throws names the element (indexed).
template <class F>
auto naming_element(std::size_t i, std::size_t n, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const std::domain_error& e) {
        throw std::domain_error(indexed(e.what(), i, n));
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(indexed(e.what(), i, n));
    }
}

// A 0-d array becomes a NumPy scalar ("a scalar call returns the bare shape"); others pass through.
py::object squeeze_scalar(py::array_t<double> array);

// A new 1-d array holding a copy of `values` (a std::vector or std::array).
template <class Container>
py::array_t<typename Container::value_type> copy_array(const Container& values) {
    return py::array_t<typename Container::value_type>(static_cast<py::ssize_t>(values.size()), values.data());
}

}  // namespace asmkin::python
