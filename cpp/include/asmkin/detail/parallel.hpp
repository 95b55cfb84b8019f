#pragma once
// The one thread pool of the core (batch.cpp, workspace.cpp, tolerance.cpp), and the pieces of
// num_threads() (threads.hpp) as pure functions, for the tests.

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace asmkin::detail {

// The error of a thread count out of range: "threads = 2000: must be 0 (automatic) to 1024".
std::invalid_argument thread_count_error(const std::string& name, const std::string& value);

// `requested` if > 0, else num_threads(). Throws thread_count_error("threads", ...) for requested > max_threads.
unsigned resolve_threads(unsigned requested);

// The CPUs a cgroup CPU quota allows, ceil(quota / period) and at least 1, or nullopt when there is no
// quota ("max") or the text is not one.
// v2: the text of cpu.max, "<quota> <period>" in µs ("max 100000", "150000 100000").
std::optional<unsigned> cgroup_v2_cpus(std::string_view cpu_max);
// v1: the texts of cpu.cfs_quota_us ("-1" for none) and cpu.cfs_period_us.
std::optional<unsigned> cgroup_v1_cpus(std::string_view cfs_quota_us, std::string_view cfs_period_us);

// A file's text, or nullopt if it cannot be read.
using FileReader = std::function<std::optional<std::string>(const std::string& path)>;

// The CPU limit of the cgroups of this process, read through `read`: for cgroup v2, the smallest
// cgroup_v2_cpus of cpu.max from the process's own cgroup (/proc/self/cgroup, "0::<path>") up to
// /sys/fs/cgroup; else for cgroup v1, cgroup_v1_cpus of the cpu controller's directory (its own
// cgroup, then the mount's root). nullopt when no quota is set.
std::optional<unsigned> cgroup_cpu_limit(const FileReader& read);

// The value of ASMKIN_NUM_THREADS: 0 for unset (nullptr) or empty, else an integer 0 to max_threads.
// Throws std::invalid_argument naming the variable, its value and the allowed range.
unsigned parse_num_threads_env(const char* value);

// body(worker, begin, end) for a chunk [begin, end) of [0, n); worker < the workers count, and one
// worker's chunks run on one thread one after the other, so per-worker accumulators need no lock.
using ChunkBody = std::function<void(std::size_t worker, std::size_t begin, std::size_t end)>;
// Called on the calling thread about every 100 ms with the items done so far; false cancels.
using Poll = std::function<bool(std::size_t done)>;

// Runs body over [0, n) in chunks of `chunk` items (the last one shorter), handed out in order to
// `workers` workers (clamped to 1 … the chunk count): the calling thread is worker 0, the others are
// std::threads. A thread that cannot be started leaves its share to the workers that run, down to the
// calling thread alone. After the first exception of a body or of `poll`, or a cancel, no new chunk
// starts; every thread is joined before that exception is rethrown. Returns the items done: n unless
// cancelled.
std::size_t parallel_for(std::size_t n, std::size_t workers, std::size_t chunk, const ChunkBody& body,
                         const Poll& poll = {});

}  // namespace asmkin::detail
