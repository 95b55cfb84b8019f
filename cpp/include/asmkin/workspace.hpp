#pragma once
// The workspace of the front unit relative to the rear unit (section 5, Fig. 11): O5 over a grid of
// the three actuated joints and the passive roll, materialised or reduced on the fly.
//
// The grid is separable: every axis's sines and cosines are computed once, and O5 is assembled from
// them with the closed form of eqs. (2)–(5) (see chain.hpp, point_in_rear). Points are ordered as a
// C-order array of shape (n_rear, n_steer, n_roll, n_front), the joints' order along the chain
// (θr, φ, ψ, θf): point i = ((i_r · n_steer + i_s) · n_roll + i_p) · n_front + i_f.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "asmkin/mechanism.hpp"
#include "asmkin/threads.hpp"

namespace asmkin {

// How the samples of an actuated joint are spread over its range.
enum class Sampling {
    cylinder,  // each cylinder's length evenly across its usable stroke (the lengths at the range ends),
               // as the paper sweeps "the elongation and shortening of hydraulic cylinders". For the steer,
               // the extending cylinder sets the sample (BC for φ > 0, AD for φ < 0), its elongation
               // spread evenly from 0 to full; as l_AD(φ) = l_BC(−φ) the samples are symmetric in φ
    angle,     // each joint angle evenly across its range, ends included (like numpy.linspace)
    // Either way one sample on an axis is the neutral angle 0, and the roll, which has no cylinder, is
    // spread evenly in angle.
};

// A workspace grid request.
struct WorkspaceGrid {
    std::size_t n_steer = 0;  // samples of φ, ≥ 1
    std::size_t n_rear = 0;   // samples of θr, ≥ 1
    std::size_t n_front = 0;  // samples of θf, ≥ 1
    std::size_t n_roll = 1;   // samples of ψ, ≥ 1; one sample is ψ = 0
    Sampling by = Sampling::cylinder;
    // Roll interval [rad]; the mechanism's roll limits if empty. Must lie within the roll limits.
    std::optional<std::array<double, 2>> roll;

    // n_rear · n_steer · n_roll · n_front; throws std::invalid_argument (naming the count) if a count is
    // zero or above max_axis_samples, or std::overflow_error if the product overflows.
    std::size_t size() const;
};

// The largest number of samples on one axis: beyond it a grid is a mistake, not a request.
inline constexpr std::size_t max_axis_samples = std::size_t{1} << 24;

// The sample values of each joint [rad], in grid order.
struct WorkspaceAxes {
    std::vector<double> theta_r;  // rear pitch θr samples [rad]
    std::vector<double> phi;      // steer φ
    std::vector<double> psi;      // passive roll ψ
    std::vector<double> theta_f;  // front pitch θf
};

// Validates `grid` against `m` and returns its axes.
WorkspaceAxes workspace_axes(const Mechanism& m, const WorkspaceGrid& grid);

// Thrown when a materialised workspace would not fit in memory; the message names the bytes needed,
// the bytes available and the streaming form (workspace_voxels / workspace_bounds).
class WorkspaceTooLarge : public std::length_error {
public:
    using std::length_error::length_error;  // from the message
};

// Bytes a materialised grid of `points` samples needs with the requested outputs.
std::size_t workspace_bytes(std::size_t points, bool joints, bool poses);

// Throws WorkspaceTooLarge if `bytes` exceed the memory available now (MemAvailable of /proc/meminfo
// on Linux, physical memory elsewhere).
void check_workspace_memory(std::size_t bytes);

// Called now and then from the calling thread with the fraction of samples done, in [0, 1]; return
// false to cancel (the call then throws WorkspaceCancelled).
using Progress = std::function<bool(double)>;

// Thrown when a Progress callback returns false; the message names the call and the samples done.
class WorkspaceCancelled : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;  // from the message
};

// Fills the grid: `points` is N×3 (O5 in the rear frame [m]); `joints` (N×4: θr, φ, ψ, θf) and
// `poses` (N×4×4 row-major ¹T₅) may be nullptr. `threads` = 0 runs on num_threads() (threads.hpp), at
// most max_threads. The results are the same bit for bit whatever the thread count.
void workspace(const Mechanism& m, const WorkspaceGrid& grid, double* points, double* joints, double* poses,
               unsigned threads = 0, const Progress& progress = {});

// The axis-aligned bounds of the workspace, streamed: no point is stored.
struct WorkspaceBounds {
    Eigen::Vector3d min;  // smallest x, y, z of O5 in the rear frame [m]
    Eigen::Vector3d max;  // largest x, y, z [m]
    std::size_t count;    // samples visited

    Eigen::Vector3d extent() const { return max - min; }  // per-axis extents [m]
};

// The bounds of the grid's points O5, without storing them; `threads` and `progress` as for workspace().
WorkspaceBounds workspace_bounds(const Mechanism& m, const WorkspaceGrid& grid, unsigned threads = 0,
                                 const Progress& progress = {});

// A voxel occupancy grid of the workspace, streamed. Voxel (i, j, k) covers
// origin + resolution·[i, i+1) × [j, j+1) × [k, k+1); the grid spans the workspace bounds.
struct WorkspaceVoxels {
    double resolution;                 // voxel edge [m]
    Eigen::Vector3d origin;            // corner of voxel (0, 0, 0) [m]
    std::array<std::size_t, 3> shape;  // voxels along x, y, z
    std::vector<std::uint64_t> bits;   // occupancy, one bit a voxel, index (i·shape[1] + j)·shape[2] + k
    WorkspaceBounds bounds;            // of the samples themselves

    // Whether voxel (i, j, k) holds a sample (false outside the grid), and how many voxels do.
    bool occupied(std::size_t i, std::size_t j, std::size_t k) const;
    std::size_t occupied_count() const;
    // occupied_count · resolution³ [m³]; +∞ where that exceeds the largest double (a resolution above
    // about 5.6e102 m, which makes one voxel of the whole workspace).
    double occupied_volume() const;
};

// The largest voxel grid workspace_voxels allocates (one bit a voxel, one copy a thread) [bytes].
inline constexpr std::size_t max_voxel_bytes = std::size_t{64} << 20;

// Two streaming passes: the bounds, then occupancy. Throws std::invalid_argument for a resolution that
// is not positive and finite, and WorkspaceTooLarge if the grid would need more than max_voxel_bytes
// per thread (choose a coarser resolution).
WorkspaceVoxels workspace_voxels(const Mechanism& m, const WorkspaceGrid& grid, double resolution, unsigned threads = 0,
                                 const Progress& progress = {});

}  // namespace asmkin
