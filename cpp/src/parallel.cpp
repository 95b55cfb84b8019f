#include "asmkin/detail/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "asmkin/threads.hpp"

#if defined(__linux__)
#include <sched.h>
#endif

namespace asmkin {

namespace {

// The whole of `text` (surrounding whitespace aside) as a non-negative integer, else nullopt.
std::optional<std::uint64_t> parse_count(std::string_view text) {
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!text.empty() && space(text.front())) text.remove_prefix(1);
    while (!text.empty() && space(text.back())) text.remove_suffix(1);
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::optional<unsigned> quota_cpus(std::uint64_t quota, std::uint64_t period) {
    if (quota == 0 || period == 0) return std::nullopt;
    const std::uint64_t cpus = quota / period + (quota % period != 0);
    return static_cast<unsigned>(std::min<std::uint64_t>(cpus, std::numeric_limits<unsigned>::max()));
}

std::optional<std::string> read_text(const std::string& path) {
    std::ifstream file(path);
    if (!file) return std::nullopt;
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// The CPUs this process may run on: its affinity mask where the system has one.
unsigned affinity_cpus() {
#if defined(__linux__)
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof(set), &set) == 0 && CPU_COUNT(&set) > 0)
        return static_cast<unsigned>(CPU_COUNT(&set));
#endif
    return std::max(1u, std::thread::hardware_concurrency());
}

unsigned automatic_threads() {
    static const unsigned count = [] {
        const unsigned cpus = affinity_cpus();
        const std::optional<unsigned> limit = detail::cgroup_cpu_limit(read_text);
        return limit ? std::min(cpus, *limit) : cpus;
    }();
    return count;
}

std::atomic<unsigned> setting{0};

}  // namespace

void set_num_threads(unsigned n) {
    if (n > max_threads) throw detail::thread_count_error("n", std::to_string(n));
    setting.store(n, std::memory_order_relaxed);
}

unsigned num_threads() {
    if (const unsigned n = setting.load(std::memory_order_relaxed)) return n;
    // Read once; a malformed value is reported by every call that would use it.
    static const std::pair<unsigned, std::string> env = []() -> std::pair<unsigned, std::string> {
        try {
            return {detail::parse_num_threads_env(std::getenv("ASMKIN_NUM_THREADS")), {}};
        } catch (const std::invalid_argument& error) {
            return {0, error.what()};
        }
    }();
    if (!env.second.empty()) throw std::invalid_argument(env.second);
    return env.first > 0 ? env.first : automatic_threads();
}

namespace detail {

std::invalid_argument thread_count_error(const std::string& name, const std::string& value) {
    return std::invalid_argument(name + " = " + value + ": must be 0 (automatic) to " + std::to_string(max_threads));
}

unsigned resolve_threads(unsigned requested) {
    if (requested > max_threads) throw thread_count_error("threads", std::to_string(requested));
    return requested > 0 ? requested : num_threads();
}

std::optional<unsigned> cgroup_v2_cpus(std::string_view cpu_max) {
    const std::size_t space = cpu_max.find(' ');
    if (space == std::string_view::npos) return std::nullopt;
    const std::optional<std::uint64_t> period = parse_count(cpu_max.substr(space + 1));
    const std::optional<std::uint64_t> quota = parse_count(cpu_max.substr(0, space));
    if (!period || !quota) return std::nullopt;  // "max" included
    return quota_cpus(*quota, *period);
}

std::optional<unsigned> cgroup_v1_cpus(std::string_view cfs_quota_us, std::string_view cfs_period_us) {
    const std::optional<std::uint64_t> quota = parse_count(cfs_quota_us), period = parse_count(cfs_period_us);
    if (!quota || !period) return std::nullopt;  // "-1" included
    return quota_cpus(*quota, *period);
}

std::optional<unsigned> cgroup_cpu_limit(const FileReader& read) {
    const std::string root = "/sys/fs/cgroup";
    // Lines "<id>:<controllers>:<path>": "0::<path>" for v2, "<n>:cpu,cpuacct:<path>" for v1's cpu.
    std::optional<std::string> v2_path, v1_path;
    std::istringstream lines(read("/proc/self/cgroup").value_or(""));
    for (std::string line; std::getline(lines, line);) {
        const std::size_t a = line.find(':'), b = a == std::string::npos ? a : line.find(':', a + 1);
        if (b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
        if (line.compare(0, a, "0") == 0 && controllers.empty()) v2_path = path;
        std::istringstream names(controllers);
        for (std::string name; std::getline(names, name, ',');)
            if (name == "cpu") v1_path = path;
    }
    // v2: every cgroup from the process's own up to the root may cap it; the smallest cap holds.
    std::optional<unsigned> limit;
    std::string dir = v2_path.value_or("/");
    for (;;) {
        const std::string base = dir == "/" ? root : root + dir;
        if (const std::optional<std::string> text = read(base + "/cpu.max")) {
            const std::optional<unsigned> cpus = cgroup_v2_cpus(*text);
            if (cpus && (!limit || *cpus < *limit)) limit = cpus;
        }
        if (dir == "/" || dir.empty()) break;
        dir = dir.substr(0, std::max<std::size_t>(1, dir.rfind('/')));
    }
    if (limit) return limit;
    // v1: the cpu controller's mount, in the process's cgroup (outside a container) or at its root (inside).
    for (const char* mount : {"/cpu", "/cpu,cpuacct", "/cpuacct,cpu"}) {
        for (const std::string& dir1 : {root + mount + v1_path.value_or(""), root + mount}) {
            const std::optional<std::string> quota = read(dir1 + "/cpu.cfs_quota_us");
            const std::optional<std::string> period = read(dir1 + "/cpu.cfs_period_us");
            if (quota && period) return cgroup_v1_cpus(*quota, *period);
        }
    }
    return std::nullopt;
}

unsigned parse_num_threads_env(const char* value) {
    if (value == nullptr || *value == '\0') return 0;
    const std::optional<std::uint64_t> n = parse_count(value);
    if (!n || *n > max_threads) {
        throw std::invalid_argument(std::string("ASMKIN_NUM_THREADS = '") + value +
                                    "': must be an integer 0 (automatic) to " + std::to_string(max_threads));
    }
    return static_cast<unsigned>(*n);
}

std::size_t parallel_for(std::size_t n, std::size_t workers, std::size_t chunk, const ChunkBody& body,
                         const Poll& poll) {
    if (n == 0) return 0;
    chunk = std::max<std::size_t>(chunk, 1);
    const std::size_t chunks = (n - 1) / chunk + 1;
    workers = std::clamp<std::size_t>(workers, 1, chunks);

    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex mutex;
    std::condition_variable finished;
    std::size_t running = 0;
    const auto fail = [&](std::exception_ptr e) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::move(e);
        stop = true;
    };
    using Clock = std::chrono::steady_clock;
    constexpr auto interval = std::chrono::milliseconds(100);
    Clock::time_point next_poll = Clock::now() + interval;
    const auto report = [&] {
        next_poll = Clock::now() + interval;
        if (!poll(done.load())) stop = true;
    };
    // Worker 0 (the calling thread) also polls between its chunks.
    const auto work = [&](std::size_t id) {
        try {
            for (std::size_t k; !stop.load(std::memory_order_relaxed) && (k = next.fetch_add(1)) < chunks;) {
                const std::size_t begin = k * chunk, end = std::min(n, begin + chunk);
                body(id, begin, end);
                done.fetch_add(end - begin);
                if (id == 0 && poll && Clock::now() >= next_poll) report();
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };

    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    for (std::size_t id = 1; id < workers; ++id) {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            ++running;
        }
        try {
            pool.emplace_back([&, id] {
                work(id);
                const std::lock_guard<std::mutex> lock(mutex);
                if (--running == 0) finished.notify_all();
            });
        } catch (...) {
            // No thread to be had (std::system_error, or no memory for its state): the workers already
            // running, the calling thread at least, share the chunks left.
            const std::lock_guard<std::mutex> lock(mutex);
            --running;
            break;
        }
    }
    work(0);
    {
        std::unique_lock<std::mutex> lock(mutex);
        while (!finished.wait_for(lock, interval, [&] { return running == 0; })) {
            if (!poll || stop) continue;
            lock.unlock();
            try {
                report();
            } catch (...) {
                fail(std::current_exception());
            }
            lock.lock();
        }
    }
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    return done.load();
}

}  // namespace detail

}  // namespace asmkin
