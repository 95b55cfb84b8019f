// Errors that name the mistake (issue 13): an unknown keyword of any _core call, and an enum's name
// mistyped as a str, are named with the nearest valid one, instead of pybind11's "incompatible function
// arguments" and the repr of every argument.
//
// How: pybind11 calls every bound function through one C function, its dispatcher, stored in the
// PyMethodDef of the function's overload chain. name_bad_keywords replaces that pointer in every function
// and method of the module by dispatch_naming_mistakes, which calls pybind11's dispatcher and, only when it
// fails to match any overload, looks at what was passed: a keyword that no overload takes, or a str that an
// enum's name constructor (accept_names) refused. The signatures, docstrings and stubs do not change.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"

namespace asmkin::python {

namespace {

using Dispatcher = PyObject* (*)(PyObject*, PyObject* const*, std::size_t, PyObject*);
Dispatcher pybind11_dispatcher = nullptr;

// The refusal of the last enum name constructor that found no member, in this thread's outermost call
// (cleared only there: building pybind11's message calls the arguments' __repr__, through this dispatch too).
thread_local std::string refused_name;
thread_local int depth = 0;

// The keywords the overload chain takes (without self); false if an overload takes **kwargs, and so
// names an unknown keyword itself.
bool keywords_of(const py::detail::function_record* rec, std::vector<std::string>& names) {
    for (; rec != nullptr; rec = rec->next) {
        if (rec->has_kwargs) return false;
        for (const auto& a : rec->args) {
            if (a.name != nullptr && std::string(a.name) != "self") names.emplace_back(a.name);
        }
    }
    return true;
}

// "Mechanism.cylinder_lengths()", "CylinderSpec()" (a constructor), "displaced_volume()".
std::string call_name(const py::detail::function_record* rec) {
    const std::string name = rec->name;
    if (!rec->is_method || !py::hasattr(rec->scope, "__name__")) return name + "()";
    const std::string scope = py::str(rec->scope.attr("__name__"));
    return name == "__init__" ? scope + "()" : scope + "." + name + "()";
}

PyObject* dispatch_naming_mistakes(PyObject* self, PyObject* const* args, std::size_t nargsf, PyObject* kwnames) {
    if (depth == 0) refused_name.clear();
    ++depth;
    PyObject* result = pybind11_dispatcher(self, args, nargsf, kwnames);
    --depth;
    if (result != nullptr || !PyErr_ExceptionMatches(PyExc_TypeError)) return result;
    py::error_already_set error;  // fetched: restored below unless replaced
    // pybind11's: "f(): incompatible function arguments. The following argument types are supported: ..."
    // ("incompatible constructor arguments" for __init__).
    if (std::string(error.what()).find("arguments. The following argument types are supported") == std::string::npos) {
        error.restore();
        return nullptr;
    }
    const auto* rec = py::detail::function_record_ptr_from_PyObject(self);
    std::vector<std::string> names;
    if (kwnames != nullptr && rec != nullptr && keywords_of(rec, names)) {
        for (const py::handle k : py::reinterpret_borrow<py::tuple>(kwnames)) {
            const std::string keyword = py::str(k);
            if (std::find(names.begin(), names.end(), keyword) == names.end()) {
                PyErr_SetString(PyExc_TypeError, (call_name(rec) + " got an unexpected keyword argument '" + keyword +
                                                  "'" + did_you_mean(keyword, names))
                                                     .c_str());
                return nullptr;
            }
        }
    }
    if (!refused_name.empty()) {
        PyErr_SetString(PyExc_ValueError, refused_name.c_str());
        return nullptr;
    }
    error.restore();
    return nullptr;
}

// Installs dispatch_naming_mistakes in the pybind11 function `f` (a function, or a method's function).
void install(py::handle f) {
    if (!PyCFunction_Check(f.ptr())) return;
    PyObject* owner = PyCFunction_GET_SELF(f.ptr());
    auto* rec = owner == nullptr ? nullptr : py::detail::function_record_ptr_from_PyObject(owner);
    if (rec == nullptr || rec->def == nullptr) return;
    auto* const meth = reinterpret_cast<Dispatcher>(reinterpret_cast<void (*)()>(rec->def->ml_meth));
    if (meth == &dispatch_naming_mistakes) return;
    if (pybind11_dispatcher == nullptr) pybind11_dispatcher = meth;
    if (meth != pybind11_dispatcher) throw std::logic_error(std::string(rec->name) + ": not pybind11's dispatcher");
    rec->def->ml_meth = reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&dispatch_naming_mistakes));
}

// In every function, method and static method of a module's or a class's namespace.
void install_in(py::handle namespace_dict) {
    const py::handle static_method = reinterpret_cast<PyObject*>(&PyStaticMethod_Type);
    const py::handle property = reinterpret_cast<PyObject*>(&PyProperty_Type);
    const py::dict copy(py::reinterpret_borrow<py::object>(namespace_dict));  // a class's __dict__: a mappingproxy
    for (const auto item : copy) {
        py::handle v = item.second;
        if (PyInstanceMethod_Check(v.ptr())) {
            install(PyInstanceMethod_GET_FUNCTION(v.ptr()));
        } else if (py::isinstance(v, static_method)) {
            install(v.attr("__func__"));
        } else if (py::isinstance(v, property)) {  // a setter's value: an enum name (Articulation.mode)
            install(py::detail::get_function(v.attr("fset")));
        } else {
            install(v);
        }
    }
}

}  // namespace

std::string did_you_mean(const std::string& name, const std::vector<std::string>& options) {
    const auto lower = [](std::string text) {
        for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return text;
    };
    std::string near;
    for (const std::string& o : options) {  // theta_F: theta_f, which difflib ties with theta_r
        if (lower(o) == lower(name)) near = o;
    }
    if (near.empty()) {
        const py::list close = py::module_::import("difflib").attr("get_close_matches")(name, options, 1);
        if (!close.empty()) near = close[0].cast<std::string>();
    }
    if (near.empty() && !name.empty()) {
        int starting = 0;
        for (const std::string& o : options) {
            if (o.rfind(name, 0) == 0) {
                near = o;
                ++starting;
            }
        }
        if (starting != 1) near.clear();
    }
    return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

void refuse_name(const std::string& message) {
    refused_name = message;
    throw py::value_error(message);
}

void name_bad_keywords(py::module_& m) {
    m.def(
        "_did_you_mean",
        [](const py::object& name, const std::vector<std::string>& options) {
            return py::isinstance<py::str>(name) ? did_you_mean(name.cast<std::string>(), options) : std::string();
        },
        py::arg("name"), py::arg("options"),
        "\" (did you mean 'front_pitch'?)\" for the option nearest `name`: one equal but for case, else the "
        "closest by difflib's ratio (at least 0.6), else the one option that `name` begins (bore for "
        "bore_diameter); \"\" when none is near or `name` is not a str. The one suggestion of every message "
        "on a mistyped keyword, key or name.");
    const py::handle type_type = reinterpret_cast<PyObject*>(&PyType_Type);
    std::vector<py::handle> modules{m};
    for (std::size_t i = 0; i < modules.size(); ++i) {
        const py::dict d = modules[i].attr("__dict__");
        install_in(d);
        for (const auto item : d) {
            if (py::isinstance(item.second, type_type)) install_in(item.second.attr("__dict__"));
            if (py::isinstance<py::module_>(item.second)) modules.push_back(item.second);
        }
    }
}

}  // namespace asmkin::python
