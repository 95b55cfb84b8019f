#pragma once
// The thread count of the threaded calls (the batch kernels' threads=, workspace, workspace_bounds,
// workspace_voxels, monte_carlo_ranges). A call given threads = N > 0 runs on at most N threads; a call
// given 0 runs on num_threads(), which is, in this order of precedence (docs/threads.md):
//   1. the process-wide setting of set_num_threads(n), when n > 0;
//   2. the environment variable ASMKIN_NUM_THREADS, read once, when set to an integer 1 to max_threads
//      (0 or empty: as if unset; anything else makes num_threads() throw std::invalid_argument naming the
//      variable, its value and the allowed range);
//   3. the automatic count: the CPUs of the affinity mask, capped by the cgroup CPU quota where one is set
//      (cgroup v2 cpu.max, v1 cpu.cfs_quota_us / cpu.cfs_period_us: ceil(quota / period)).
// Results do not depend on the thread count.

namespace asmkin {

// The most threads one call takes.
inline constexpr unsigned max_threads = 1024;

// Sets the thread count of the calls given threads = 0, for the whole process (every thread); 0 returns
// to the environment variable or the automatic count. Throws std::invalid_argument for n > max_threads.
void set_num_threads(unsigned n);

// The thread count a call given threads = 0 runs on now (see above), at least 1. Throws
// std::invalid_argument if that count comes from a malformed ASMKIN_NUM_THREADS.
unsigned num_threads();

}  // namespace asmkin
