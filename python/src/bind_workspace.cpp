// The workspace of section 5 (Fig. 11): materialised grids, streamed bounds and voxels. The GIL is
// released while the core runs; progress and Ctrl-C are handled from the calling thread.

#include <algorithm>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "asmkin/workspace.hpp"
#include "bindings.hpp"
#include "progress.hpp"
#include "values.hpp"

namespace asmkin::python {

namespace {

bool same_bounds(const WorkspaceBounds& a, const WorkspaceBounds& b) {
    return a.min == b.min && a.max == b.max && a.count == b.count;
}

// The pickled state of WorkspaceBounds: (min, max, count).
py::tuple bounds_state(const WorkspaceBounds& b) {
    return py::make_tuple(std::array<double, 3>{b.min.x(), b.min.y(), b.min.z()},
                          std::array<double, 3>{b.max.x(), b.max.y(), b.max.z()}, b.count);
}

WorkspaceBounds to_bounds(const py::handle& state) {
    const auto t = state.cast<py::tuple>();
    const auto lo = t[0].cast<std::array<double, 3>>(), hi = t[1].cast<std::array<double, 3>>();
    return {Eigen::Vector3d(lo[0], lo[1], lo[2]), Eigen::Vector3d(hi[0], hi[1], hi[2]), t[2].cast<std::size_t>()};
}

// A sample count of one joint: an integer from 1 to max_axis_samples.
std::size_t to_count(const py::object& value, const char* name) {
    return to_integer<std::size_t>(value, name, 1, max_axis_samples);
}

// n_rear·n_steer·n_roll·n_front in floating point: a grid past 2⁶⁴ samples is too large, not an overflow.
double samples(const WorkspaceGrid& g) {
    return static_cast<double>(g.n_rear) * static_cast<double>(g.n_steer) * static_cast<double>(g.n_roll) *
           static_cast<double>(g.n_front);
}

Sampling to_sampling(const std::string& by) {
    if (by == "cylinder") return Sampling::cylinder;
    if (by == "angle") return Sampling::angle;
    throw py::value_error("by = '" + by + "': must be 'cylinder' or 'angle'");
}

WorkspaceGrid to_grid(const py::object& n_steer, const py::object& n_rear, const py::object& n_front,
                      const py::object& n_roll, const std::string& by, const py::object& roll) {
    WorkspaceGrid g;
    g.n_steer = to_count(n_steer, "n_steer");
    g.n_rear = to_count(n_rear, "n_rear");
    g.n_front = to_count(n_front, "n_front");
    g.n_roll = to_count(n_roll, "n_roll");
    g.by = to_sampling(by);
    if (!roll.is_none()) {
        py::array_t<double> r = as_real_array(roll, "roll");
        if (r.ndim() != 1 || r.shape(0) != 2) throw py::value_error("roll: expected (lo, hi) [rad]");
        g.roll = std::array<double, 2>{r.at(0), r.at(1)};
    }
    return g;
}

// Runs `call(progress)` without the GIL. The progress callback takes the GIL, turns Ctrl-C into a
// cancellation and drives `progress` (ProgressReporter: None a tqdm bar for large grids on a terminal or in
// Jupyter, True always, False never; a callable gets the fraction done, returning False cancels).
template <class Call>
auto run(const py::object& progress, double total, const char* label, Call call) {
    ProgressReporter reporter(progress, total, label);
    bool interrupted = false;
    const Progress report = [&](double fraction) {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
            interrupted = true;
            return false;
        }
        return reporter(fraction);
    };
    try {
        py::gil_scoped_release release;
        return call(report);
    } catch (const WorkspaceCancelled&) {
        if (interrupted) throw py::error_already_set();
        throw;
    }
}

// out= of workspace(): exactly a writeable C-contiguous float64 (n, 3) ndarray; TypeError for another
// type or dtype, ValueError naming the shape or layout that is wrong, as the Mechanism batch calls do.
py::array_t<double> checked_out(const py::object& out, std::size_t n) {
    const std::string required =
        "a writeable C-contiguous numpy.ndarray of dtype float64 and shape (" + std::to_string(n) + ", 3)";
    if (!py::isinstance<py::array>(out)) {
        throw py::type_error("out: expected " + required + ", got " + type_name(out));
    }
    auto a = py::reinterpret_borrow<py::array>(out);
    const std::string what = "out (shape " + py::str(a.attr("shape")).cast<std::string>() + ", dtype " +
                             py::str(a.dtype()).cast<std::string>() + ")";
    if (!a.dtype().equal(py::dtype::of<double>())) throw py::type_error(what + ": expected " + required);
    if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) || a.shape(1) != 3) {
        throw py::value_error(what + ": wrong shape; expected " + required);
    }
    if (!(a.flags() & py::array::c_style)) throw py::value_error(what + " is not C-contiguous; expected " + required);
    if (!a.writeable()) throw py::value_error(what + " is read-only; expected " + required);
    return py::reinterpret_borrow<py::array_t<double>>(out);
}

py::dict axes_dict(const WorkspaceAxes& x) {
    py::dict d;
    d["theta_r"] = copy_array(x.theta_r);
    d["phi"] = copy_array(x.phi);
    d["psi"] = copy_array(x.psi);
    d["theta_f"] = copy_array(x.theta_f);
    return d;
}

// The materialised workspace returned by Mechanism.workspace, as NumPy arrays.
struct Workspace {
    py::object points, joints, poses, shape, axes;

    py::ssize_t size() const { return static_cast<py::ssize_t>(py::len(points)); }
};

// Whether two workspaces hold the same arrays (numpy.array_equal, None equal to None), shape and axes.
bool same_workspace(const Workspace& a, const Workspace& b) {
    const py::object equal = py::module_::import("numpy").attr("array_equal");
    auto same = [&equal](const py::object& x, const py::object& y) {
        if (x.is_none() || y.is_none()) return x.is_none() && y.is_none();
        return equal(x, y).cast<bool>();
    };
    if (!same(a.points, b.points) || !same(a.joints, b.joints) || !same(a.poses, b.poses) || !a.shape.equal(b.shape) ||
        py::len(a.axes) != py::len(b.axes)) {
        return false;
    }
    const auto axes = py::reinterpret_borrow<py::dict>(a.axes);
    return std::all_of(axes.begin(), axes.end(), [&](const auto& item) {
        return b.axes.contains(item.first) && same(py::reinterpret_borrow<py::object>(item.second), b.axes[item.first]);
    });
}

// The names of the joint columns, in order.
constexpr const char* joint_names[] = {"theta_r", "phi", "psi", "theta_f"};

// The Parameters and Returns of the three writers (to_csv, to_npz, to_ply), after each one's summary.
constexpr const char* export_doc = R"pbdoc(Parameters
----------
path : str or os.PathLike
    The file to write (replaced if it exists).

Returns
-------
pathlib.Path
    The path written.
)pbdoc";

py::object to_csv(const Workspace& w, const py::object& path_arg) {
    py::module_ np = py::module_::import("numpy");
    py::object path = py::module_::import("pathlib").attr("Path")(path_arg);
    py::list columns, header;
    columns.append(w.points);
    for (const char* axis : {"x", "y", "z"}) header.append(axis);
    if (!w.joints.is_none()) {
        columns.append(w.joints);
        for (const char* name : joint_names) header.append(name);
    }
    np.attr("savetxt")(path, np.attr("hstack")(columns), py::arg("delimiter") = ",",
                       py::arg("header") = py::str(",").attr("join")(header), py::arg("comments") = "",
                       py::arg("fmt") = "%.17g");
    return path;
}

py::object to_npz(const Workspace& w, const py::object& path_arg) {
    py::module_ np = py::module_::import("numpy");
    py::object path = py::module_::import("pathlib").attr("Path")(path_arg);
    py::dict arrays;
    arrays["points"] = w.points;
    arrays["shape"] = np.attr("asarray")(w.shape);
    for (py::handle item : w.axes.attr("items")()) {
        const auto key_value = py::reinterpret_borrow<py::tuple>(item);
        arrays[py::str("axis_" + py::str(key_value[0]).cast<std::string>())] = key_value[1];
    }
    if (!w.joints.is_none()) arrays["joints"] = w.joints;
    if (!w.poses.is_none()) arrays["poses"] = w.poses;
    np.attr("savez_compressed")(path, **arrays);
    return path;
}

py::object to_ply(const Workspace& w, const py::object& path_arg) {
    py::module_ np = py::module_::import("numpy");
    py::object path = py::module_::import("pathlib").attr("Path")(path_arg);
    std::vector<std::string> names{"x", "y", "z"};
    if (!w.joints.is_none()) names.insert(names.end(), std::begin(joint_names), std::end(joint_names));
    py::list fields;
    for (const std::string& name : names) fields.append(py::make_tuple(name, "<f4"));
    const py::ssize_t n = w.size();
    py::object vertices = np.attr("empty")(n, py::arg("dtype") = fields);
    const py::slice all{py::none(), py::none(), py::none()};
    for (std::size_t i = 0; i < names.size(); ++i) {
        const py::object& source = i < 3 ? w.points : w.joints;
        vertices[py::str(names[i])] = source[py::make_tuple(all, i < 3 ? i : i - 3)];
    }
    std::string header =
        "ply\nformat binary_little_endian 1.0\ncomment asmkin workspace: O5 in the rear frame [m]\n"
        "element vertex " +
        std::to_string(n) + "\n";
    for (const std::string& name : names) header += "property float " + name + "\n";
    header += "end_header\n";
    const auto body = vertices.attr("tobytes")().cast<std::string>();
    path.attr("write_bytes")(py::bytes(header + body));
    return path;
}

// The numpydoc pieces the three workspace calls share, in the order of their signatures.
constexpr const char* grid_doc = R"pbdoc(n_steer, n_rear, n_front : int
    Samples of φ, θr, θf: integers from 1 to 2²⁴ = 16777216 (one sample is the neutral angle).
n_roll : int, default 1
    Samples of ψ, likewise.
by : {'cylinder', 'angle'}, default 'cylinder'
    'cylinder' spreads each cylinder's length evenly across its usable stroke (the steer by the extending
    cylinder, symmetric in φ); 'angle' spreads each joint angle evenly across its range, ends included.
roll : sequence of 2 float, optional
    (lo, hi) [rad] within the roll limits; default the roll limits.
threads : int, optional
    None for the default thread count (docs/threads.md), or a count from 1 to 1024; results are identical bit for bit whatever
    the count (docs/threads.md).
)pbdoc";

constexpr const char* progress_doc = R"pbdoc(progress : bool or callable, optional
    None: a ``tqdm.auto`` bar (a widget in Jupyter, text on standard error elsewhere) for grids of at least
    5·10⁷ samples when standard error is a terminal or a Jupyter kernel runs the code; True: that bar always;
    False: none; or a callable taking the fraction done (returning False cancels). Ctrl-C cancels too.
)pbdoc";

constexpr const char* grid_raises_doc = R"pbdoc(TypeError
    For a count or `threads` that is not an integer (bool included).
ValueError
    For a count or `threads` out of range, `by` not 'cylinder' or 'angle', or `roll` not (lo, hi) within the
    roll limits.
WorkspaceCancelled
    If `progress` returned False (a RuntimeError); Ctrl-C raises KeyboardInterrupt.
)pbdoc";

}  // namespace

void bind_workspace(py::module_& m) {
    py::register_exception<WorkspaceTooLarge>(m, "WorkspaceTooLargeError", PyExc_MemoryError).attr("__doc__") =
        R"pbdoc(
A workspace that would not fit in memory, refused before anything is allocated (docs/workspace.md).

A MemoryError. Mechanism.workspace raises it for points beyond the machine's memory (use workspace_voxels or
workspace_bounds, fewer samples, or an out= array), workspace_voxels for more than 64 MiB of voxels a thread.
)pbdoc";
    py::register_exception<WorkspaceCancelled>(m, "WorkspaceCancelled", PyExc_RuntimeError).attr("__doc__") =
        R"pbdoc(
A workspace call cancelled by its `progress` callable returning False (docs/workspace.md).

A RuntimeError. Ctrl-C raises KeyboardInterrupt instead.
)pbdoc";

    py::class_<Workspace> cloud(m, "Workspace", R"pbdoc(
Front-unit centres O5 in the rear frame over a joint grid (section 5, Fig. 11), from ``Mechanism.workspace``.

Parameters
----------
points : numpy.ndarray, shape (N, 3)
    float64 [m], O5 in the rear frame 1 (eq. (6) with the rear unit at the origin).
joints : numpy.ndarray or None, shape (N, 4)
    float64 [rad], columns theta_r, phi, psi, theta_f; None if not requested.
poses : numpy.ndarray or None, shape (N, 4, 4)
    float64, the poses ¹T₅; None if not requested.
shape : sequence of 4 int
    (n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)`` is the grid.
axes : dict
    The sample values of each joint [rad], keys theta_r, phi, psi, theta_f.
)pbdoc");
    cloud
        .def(py::init(
                 [](py::object points, py::object joints, py::object poses, const py::object& shape, py::object axes) {
                     return Workspace{
                         std::move(points), std::move(joints), std::move(poses),
                         py::make_tuple(shape[py::int_(0)], shape[py::int_(1)], shape[py::int_(2)], shape[py::int_(3)]),
                         std::move(axes)};
                 }),
             py::arg("points"), py::arg("joints"), py::arg("poses"), py::arg("shape"), py::arg("axes"))
        .def_readonly("points", &Workspace::points, "(N, 3) float64 [m], O5 in the rear frame 1.")
        .def_readonly("joints", &Workspace::joints,
                      "(N, 4) float64 [rad], columns theta_r, phi, psi, theta_f; None if not requested.")
        .def_readonly("poses", &Workspace::poses, "(N, 4, 4) float64, the poses ¹T₅; None if not requested.")
        .def_readonly("shape", &Workspace::shape,
                      "(n_rear, n_steer, n_roll, n_front): ``points.reshape(*shape, 3)`` is the grid.")
        .def_readonly("axes", &Workspace::axes,
                      "The sample values of each joint [rad], keys theta_r, phi, psi, theta_f.")
        .def("__len__", &Workspace::size)
        .def("__repr__",
             [](const Workspace& w) {
                 return "Workspace(" + std::to_string(w.size()) +
                        " points, shape=" + py::repr(w.shape).cast<std::string>() + ")";
             })
        .def("__eq__", &same_workspace, py::is_operator())
        .def(py::pickle([](const Workspace& w) { return py::make_tuple(w.points, w.joints, w.poses, w.shape, w.axes); },
                        [](const py::tuple& t) {
                            return Workspace{t[0], t[1], t[2], t[3], t[4]};
                        }))
        .def("to_csv", &to_csv, py::arg("path"),
             (std::string(R"pbdoc(
Write the points as CSV.

Columns x, y, z [m] and, if present, the joints [rad], one row per point, with a header line.

)pbdoc") + export_doc)
                 .c_str())
        .def("to_npz", &to_npz, py::arg("path"),
             (std::string(R"pbdoc(
Write the workspace as a compressed NumPy archive.

Members points, joints and poses (where present), shape and one ``axis_<name>`` per joint.

)pbdoc") + export_doc)
                 .c_str())
        .def("to_ply", &to_ply, py::arg("path"),
             (std::string(R"pbdoc(
Write a binary little-endian PLY point cloud (ParaView, MeshLab).

float x, y, z [m] and, if present, the joints [rad] as float vertex properties. float32 keeps it readable
everywhere; it rounds positions to about 0.1 µm at these sizes.

)pbdoc") + export_doc)
                 .c_str());

    immutable_value(cloud, {"Workspace", "w", nullptr, {"points", "joints", "poses", "shape", "axes"}, false, false});

    py::class_<WorkspaceBounds> bounds(m, "WorkspaceBounds", R"pbdoc(
Axis-aligned bounds of a streamed workspace [m] (section 5, Fig. 11).

Mechanism.workspace_bounds() makes them; docs/workspace.md.
)pbdoc");
    bounds.def_readonly("min", &WorkspaceBounds::min, "Smallest x, y, z of O5 (3,) [m].")
        .def_readonly("max", &WorkspaceBounds::max, "Largest x, y, z of O5 (3,) [m].")
        .def_property_readonly("extent", &WorkspaceBounds::extent, "max − min (3,) [m].")
        .def_readonly("count", &WorkspaceBounds::count, "Samples visited.")
        .def("__repr__",
             [](const WorkspaceBounds& b) {
                 return "WorkspaceBounds(min=[" + fmt(b.min.x()) + ", " + fmt(b.min.y()) + ", " + fmt(b.min.z()) +
                        "], max=[" + fmt(b.max.x()) + ", " + fmt(b.max.y()) + ", " + fmt(b.max.z()) +
                        "], count=" + std::to_string(b.count) + ")";
             })
        .def("__eq__", &same_bounds, py::is_operator())
        .def(py::pickle(&bounds_state, &to_bounds));
    immutable_value(bounds, {"WorkspaceBounds", "b", nullptr, {"min", "max", "count"}, false, false});

    py::class_<WorkspaceVoxels> voxels(m, "WorkspaceVoxels",
                                       R"pbdoc(
A voxel occupancy grid of a streamed workspace (section 5, Fig. 11).

Voxel (i, j, k) covers origin + resolution·[i, i+1) × [j, j+1) × [k, k+1) [m]. Mechanism.workspace_voxels()
makes them; docs/workspace.md.
)pbdoc");
    voxels.def_readonly("resolution", &WorkspaceVoxels::resolution, "Voxel edge [m].")
        .def_readonly("origin", &WorkspaceVoxels::origin, "Corner of voxel (0, 0, 0) (3,) [m].")
        .def_readonly("shape", &WorkspaceVoxels::shape, "Voxels along x, y, z.")
        .def_readonly("bounds", &WorkspaceVoxels::bounds, "Bounds of the samples.")
        .def_property_readonly("occupied_count", &WorkspaceVoxels::occupied_count, "Occupied voxels.")
        .def_property_readonly("occupied_volume", &WorkspaceVoxels::occupied_volume,
                               "occupied_count · resolution³ [m³].")
        .def(
            "occupancy",
            [](const WorkspaceVoxels& v) {
                py::array_t<bool> out({v.shape[0], v.shape[1], v.shape[2]});
                bool* o = out.mutable_data();
                const std::size_t n = v.shape[0] * v.shape[1] * v.shape[2];
                for (std::size_t i = 0; i < n; ++i) o[i] = (v.bits[i / 64] >> (i % 64)) & 1u;
                return out;
            },
            R"pbdoc(
The occupancy as a bool array, one byte a voxel (8× the packed grid).

Returns
-------
numpy.ndarray of bool, shape `shape`
    True where a voxel holds a sample.
)pbdoc")
        .def(
            "centers",
            [](const WorkspaceVoxels& v) {
                const std::size_t n = v.occupied_count();
                py::array_t<double> out({n, std::size_t{3}});
                double* o = out.mutable_data();
                std::size_t row = 0;
                for (std::size_t i = 0; i < v.shape[0]; ++i)
                    for (std::size_t j = 0; j < v.shape[1]; ++j)
                        for (std::size_t k = 0; k < v.shape[2]; ++k)
                            if (v.occupied(i, j, k)) {
                                o[3 * row + 0] = v.origin.x() + (static_cast<double>(i) + 0.5) * v.resolution;
                                o[3 * row + 1] = v.origin.y() + (static_cast<double>(j) + 0.5) * v.resolution;
                                o[3 * row + 2] = v.origin.z() + (static_cast<double>(k) + 0.5) * v.resolution;
                                ++row;
                            }
                return out;
            },
            R"pbdoc(
Centres of the occupied voxels.

Returns
-------
numpy.ndarray of float64, shape (occupied_count, 3)
    The centre of each occupied voxel [m], in C order of (i, j, k).
)pbdoc")
        .def("__repr__",
             [](const WorkspaceVoxels& v) {
                 return "WorkspaceVoxels(resolution=" + fmt(v.resolution) + ", shape=(" + std::to_string(v.shape[0]) +
                        ", " + std::to_string(v.shape[1]) + ", " + std::to_string(v.shape[2]) +
                        "), occupied_count=" + std::to_string(v.occupied_count()) +
                        ", occupied_volume=" + fmt(v.occupied_volume()) + ")";
             })
        .def(
            "__eq__",
            [](const WorkspaceVoxels& a, const WorkspaceVoxels& b) {
                return a.resolution == b.resolution && a.origin == b.origin && a.shape == b.shape && a.bits == b.bits &&
                       same_bounds(a.bounds, b.bounds);
            },
            py::is_operator())
        .def(py::pickle(
            [](const WorkspaceVoxels& v) {
                return py::make_tuple(v.resolution, std::array<double, 3>{v.origin.x(), v.origin.y(), v.origin.z()},
                                      v.shape, v.bits, bounds_state(v.bounds));
            },
            [](const py::tuple& t) {
                const auto o = t[1].cast<std::array<double, 3>>();
                WorkspaceVoxels v{t[0].cast<double>(), Eigen::Vector3d(o[0], o[1], o[2]),
                                  t[2].cast<std::array<std::size_t, 3>>(), t[3].cast<std::vector<std::uint64_t>>(),
                                  to_bounds(t[4])};
                if (v.bits.size() != (v.shape[0] * v.shape[1] * v.shape[2] + 63) / 64) {
                    throw py::value_error("WorkspaceVoxels pickle: the bits do not match the shape");
                }
                return v;
            }));
    immutable_value(voxels,
                    {"WorkspaceVoxels", "v", nullptr, {"resolution", "origin", "shape", "bounds"}, false, false});

    auto mech = py::reinterpret_borrow<py::class_<Mechanism>>(m.attr("Mechanism"));
    mech.def(
            "workspace",
            [](const Mechanism& self, const py::object& n_steer, const py::object& n_rear, const py::object& n_front,
               const py::object& n_roll, const std::string& by, const py::object& roll, const py::object& threads,
               const py::object& out, bool joints, bool poses, const py::object& progress) {
                const WorkspaceGrid grid = to_grid(n_steer, n_rear, n_front, n_roll, by, roll);
                // Memory first, in floating point: the product of the counts may not even fit in 64 bits.
                const double per_point = 8.0 * ((out.is_none() ? 3 : 0) + (joints ? 4 : 0) + (poses ? 16 : 0));
                const double bytes = samples(grid) * per_point;
                if (!(bytes < 1.8e19)) {  // beyond size_t: no machine has it, and the core's byte count would wrap
                    throw WorkspaceTooLarge("workspace: the points would need " + fmt(bytes / 1e9) +
                                            " GB, more than any machine has; use the streaming form (workspace_voxels "
                                            "or workspace_bounds), fewer samples, or an out= array");
                }
                check_workspace_memory(static_cast<std::size_t>(bytes));
                const std::size_t n = grid.size();
                py::array_t<double> points =
                    out.is_none() ? py::array_t<double>({n, std::size_t{3}}) : checked_out(out, n);
                py::object q = joints ? py::object(py::array_t<double>({n, std::size_t{4}})) : py::none();
                py::object T =
                    poses ? py::object(py::array_t<double>({n, std::size_t{4}, std::size_t{4}})) : py::none();
                double* p = points.mutable_data();
                double* qd = joints ? q.cast<py::array_t<double>>().mutable_data() : nullptr;
                double* Td = poses ? T.cast<py::array_t<double>>().mutable_data() : nullptr;
                const unsigned t = to_thread_count(threads);
                run(progress, static_cast<double>(n), "workspace", [&](const Progress& report) {
                    workspace(self, grid, p, qd, Td, t, report);
                    return 0;
                });
                return Workspace{points, q, T, py::make_tuple(grid.n_rear, grid.n_steer, grid.n_roll, grid.n_front),
                                 axes_dict(workspace_axes(self, grid))};
            },
            py::arg("n_steer"), py::arg("n_rear"), py::arg("n_front"), py::arg("n_roll") = 1,
            py::arg("by") = "cylinder", py::arg("roll") = py::none(), py::arg("threads") = py::none(),
            py::arg("out") = py::none(), py::arg("joints").noconvert() = true, py::arg("poses").noconvert() = false,
            py::arg("progress") = py::none(),
            (std::string(R"pbdoc(
The workspace of the front unit relative to the rear unit on a grid (section 5, Fig. 11).

Every point is stored: a grid that would not fit in memory raises WorkspaceTooLargeError before anything is
allocated; use workspace_voxels or workspace_bounds for large grids (docs/workspace.md).

Parameters
----------
)pbdoc") + grid_doc +
             R"pbdoc(out : numpy.ndarray of float64, shape (N, 3), optional
    A writeable C-contiguous float64 (N, 3) array for the points, N = n_rear·n_steer·n_roll·n_front.
joints : bool, default True
    Whether to return the joint angles of each point.
poses : bool, default False
    Whether to return ¹T₅ of each point.
)pbdoc" + progress_doc +
             R"pbdoc(
Returns
-------
asmkin.Workspace
    points (N, 3) float64 [m] (O5 in the rear frame), joints (N, 4) (theta_r, phi, psi, theta_f) [rad] if
    joints=True, poses (N, 4, 4) ¹T₅ if poses=True, and shape (n_rear, n_steer, n_roll, n_front), the C-order
    layout of the N points.

Raises
------
WorkspaceTooLargeError
    A MemoryError, if the grid would not fit in memory.
)pbdoc" + grid_raises_doc +
             R"pbdoc(TypeError, ValueError
    For `out` not an ndarray or not float64 (TypeError), or of the wrong shape or layout (ValueError).
)pbdoc")
                .c_str())
        .def(
            "workspace_bounds",
            [](const Mechanism& self, const py::object& n_steer, const py::object& n_rear, const py::object& n_front,
               const py::object& n_roll, const std::string& by, const py::object& roll, const py::object& threads,
               const py::object& progress) {
                const WorkspaceGrid grid = to_grid(n_steer, n_rear, n_front, n_roll, by, roll);
                const unsigned t = to_thread_count(threads);
                return run(progress, samples(grid), "workspace_bounds",
                           [&](const Progress& report) { return workspace_bounds(self, grid, t, report); });
            },
            py::arg("n_steer"), py::arg("n_rear"), py::arg("n_front"), py::arg("n_roll") = 1,
            py::arg("by") = "cylinder", py::arg("roll") = py::none(), py::arg("threads") = py::none(),
            py::arg("progress") = py::none(),
            (std::string(R"pbdoc(
Axis-aligned bounds and per-axis extents of the workspace, streamed in bounded memory (section 5, Fig. 11).

No point is stored (docs/workspace.md).

Parameters
----------
)pbdoc") + grid_doc +
             progress_doc + R"pbdoc(
Returns
-------
WorkspaceBounds
    min, max and extent of O5 in the rear frame (3,) [m], and the count of samples.

Raises
------
)pbdoc" + grid_raises_doc)
                .c_str())
        .def(
            "workspace_voxels",
            [](const Mechanism& self, double resolution, const py::object& n_steer, const py::object& n_rear,
               const py::object& n_front, const py::object& n_roll, const std::string& by, const py::object& roll,
               const py::object& threads, const py::object& progress) {
                const WorkspaceGrid grid = to_grid(n_steer, n_rear, n_front, n_roll, by, roll);
                const unsigned t = to_thread_count(threads);
                return run(progress, samples(grid), "workspace_voxels",
                           [&](const Progress& report) { return workspace_voxels(self, grid, resolution, t, report); });
            },
            py::arg("resolution"), py::arg("n_steer"), py::arg("n_rear"), py::arg("n_front"), py::arg("n_roll") = 1,
            py::arg("by") = "cylinder", py::arg("roll") = py::none(), py::arg("threads") = py::none(),
            py::arg("progress") = py::none(),
            (std::string(R"pbdoc(
A voxel occupancy grid of the workspace, streamed (section 5, Fig. 11).

No point is stored, so 10⁹ samples and more run in bounded memory, at most 64 MiB of voxels a thread
(docs/workspace.md).

Parameters
----------
resolution : float
    The voxel edge [m].
)pbdoc") + grid_doc +
             progress_doc + R"pbdoc(
Returns
-------
WorkspaceVoxels
    With occupied_count, occupied_volume [m³], bounds, occupancy() and centers().

Raises
------
WorkspaceTooLargeError
    A MemoryError, if the voxel grid at this resolution would take more than 64 MiB a thread.
)pbdoc" + grid_raises_doc)
                .c_str());
}

}  // namespace asmkin::python
