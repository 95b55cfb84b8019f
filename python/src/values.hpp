#pragma once
// The value types of the module are immutable in Python (issue 11): a field assignment would otherwise
// validate and then change only a copy (m.steer.ab = 0.2). replace(**changes) gives a changed copy instead.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>

namespace asmkin::python {

namespace py = pybind11;

// How the messages of one value type spell it.
struct ValueInfo {
    const char* class_name;           // "SteerGeometry"
    const char* var;                  // the variable of the replace spelling: "g" in g = g.replace(ab=0.2)
    const char* mechanism_field;      // the Mechanism field of this type ("steer"), or nullptr
    std::vector<std::string> fields;  // the constructor's arguments, which are the readable fields, in order
    bool replaceable = true;          // false for the library's results, which have no constructor
    bool hashable = true;             // false for results holding arrays
};

// Makes the bound class `cls` an immutable value: assigning any attribute raises AttributeError showing the
// replace() spelling, __hash__ is the hash of the field tuple (consistent with __eq__, which compares the
// fields), and, if replaceable, replace(**changes) builds a copy through the constructor, so that it is
// validated as a new value (an unknown field is a TypeError listing the fields; a wrongly typed one a
// TypeError naming it).
// (The type-independent part; immutable_value below is the entry point.)
void seal(py::handle cls, const std::shared_ptr<const ValueInfo>& shared);

// replace(): `self`'s fields with `changes`, through the constructor of its type.
py::object replaced(const py::object& self, const ValueInfo& info, const py::kwargs& changes);

// The numpydoc docstring of replace().
std::string replace_doc(const ValueInfo& info);

template <class T>
void immutable_value(py::class_<T>& cls, ValueInfo info) {
    auto shared = std::make_shared<const ValueInfo>(std::move(info));
    seal(cls, shared);
    if (!shared->replaceable) return;
    cls.def(
        "replace",
        [shared](const py::object& self, const py::kwargs& changes) {
            return replaced(self, *shared, changes).template cast<T>();
        },
        replace_doc(*shared).c_str());
}

// "a = a.replace(f=v)" of a value with the message spelling of `info`, for the AttributeError of an
// assignment (and the Mechanism's own).
std::string replace_spelling(const ValueInfo& info, const std::string& field, const py::handle& value);

}  // namespace asmkin::python
