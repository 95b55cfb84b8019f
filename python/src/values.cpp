#include "values.hpp"

#include <algorithm>
#include <memory>

#include "arrays.hpp"

namespace asmkin::python {

namespace {

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

bool has_field(const ValueInfo& info, const std::string& name) {
    return std::find(info.fields.begin(), info.fields.end(), name) != info.fields.end();
}

}  // namespace

std::string replace_spelling(const ValueInfo& info, const std::string& field, const py::handle& value) {
    const std::string v = info.var;
    const std::string change = field + "=" + py::repr(value).cast<std::string>();
    std::string out = v + " = " + v + ".replace(" + change + ")";
    if (info.mechanism_field != nullptr) {
        const std::string mf = info.mechanism_field;
        out += ", or on a Mechanism m = m.replace(" + mf + "=m." + mf + ".replace(" + change + "))";
    }
    return out;
}

void seal(py::handle cls, const std::shared_ptr<const ValueInfo>& shared) {
    auto type = py::reinterpret_borrow<py::object>(cls);
    type.attr("__setattr__") = py::cpp_function(
        [shared](const py::object& self, const std::string& name, const py::object& value) {
            const ValueInfo& i = *shared;
            if (!has_field(i, name)) {
                // A property computed from the fields (CylinderSpec.max_length), or no attribute at all.
                const std::string c = i.class_name;
                const std::string what = py::hasattr(py::type::of(self), name.c_str())
                                             ? c + "." + name + " is computed from the fields, which are "
                                             : c + " has no field '" + name + "'; its fields are ";
                throw py::attribute_error(what + join(i.fields) + ", and " + c + " is immutable");
            }
            if (!i.replaceable) {
                throw py::attribute_error(std::string(i.class_name) + " is immutable: a result of the library, it " +
                                          "cannot be changed");
            }
            throw py::attribute_error(std::string(i.class_name) + " is immutable: use " +
                                      replace_spelling(i, name, value));
        },
        py::name("__setattr__"), py::is_method(cls), py::arg("name"), py::arg("value"));
    type.attr("__delattr__") = py::cpp_function(
        [shared](const py::object&, const std::string& name) {
            throw py::attribute_error(std::string(shared->class_name) + " is immutable: cannot delete '" + name + "'");
        },
        py::name("__delattr__"), py::is_method(cls), py::arg("name"));
    if (!shared->hashable) {
        type.attr("__hash__") = py::none();
        return;
    }
    type.attr("__hash__") = py::cpp_function(
        [shared](const py::object& self) {
            py::tuple values(shared->fields.size());
            for (std::size_t k = 0; k < shared->fields.size(); ++k) values[k] = self.attr(shared->fields[k].c_str());
            return py::hash(values);
        },
        py::name("__hash__"), py::is_method(cls));
}

py::object replaced(const py::object& self, const ValueInfo& i, const py::kwargs& changes) {
    py::dict args;
    for (const std::string& f : i.fields) args[f.c_str()] = self.attr(f.c_str());
    for (auto item : changes) {
        const std::string key = py::str(item.first);
        if (!has_field(i, key)) {
            throw py::type_error(std::string(i.class_name) + ".replace() got an unexpected keyword argument '" + key +
                                 "'; the fields are " + join(i.fields));
        }
        args[item.first] = item.second;
    }
    py::object type = py::type::of(self);
    try {
        return type(**args);
    } catch (py::error_already_set& e) {
        if (!e.matches(PyExc_TypeError)) throw;
        // The constructor's overload error names no argument: find the change it refuses alone.
        for (auto item : changes) {
            py::dict one;
            for (const std::string& f : i.fields) one[f.c_str()] = self.attr(f.c_str());
            one[item.first] = item.second;
            try {
                type(**one);
            } catch (py::error_already_set& alone) {
                if (!alone.matches(PyExc_TypeError)) continue;
                const py::object current = self.attr(item.first);
                throw py::type_error(std::string(i.class_name) +
                                     ".replace: " + py::str(item.first).cast<std::string>() + ": expected " +
                                     (current.is_none() ? std::string("float or None") : type_name(current)) +
                                     ", got " + type_name(item.second));
            }
        }
        throw;
    }
}

std::string replace_doc(const ValueInfo& info) {
    std::string fields;
    for (const std::string& f : info.fields) fields += (fields.empty() ? "" : ", ") + f + "=";
    const std::string c = info.class_name;
    return "\nA copy with the given fields replaced, validated like a new " + c + ".\n\n" + c +
           " is immutable: assigning a field raises AttributeError; write " + info.var + " = " + info.var +
           ".replace(...) instead.\n\nParameters\n----------\n\\*\\*kwargs\n    The fields to replace, by name: " +
           fields + " each as the constructor takes it.\n\nReturns\n-------\n" + c +
           "\n    The new value; this one is " +
           "unchanged.\n\nRaises\n------\nTypeError\n    For a name that is not a field (the message lists them), or "
           "a " +
           "value of the wrong type (the message names the field).\nValueError\n    For a value the constructor "
           "refuses, " +
           "as " + c + "() does.\n";
}

}  // namespace asmkin::python
