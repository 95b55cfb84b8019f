// The one thread pool (detail::parallel_for) and the thread count (threads.hpp): precedence of the
// setting, the environment variable and the cgroup quota, each piece on text inputs.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "asmkin/detail/parallel.hpp"
#include "asmkin/threads.hpp"
#include "test_support.hpp"

using namespace asmkin;
using namespace asmkin::detail;
using namespace asmkin_test;

namespace {

// A file system of the given files only.
FileReader files(std::map<std::string, std::string> contents) {
    return [contents = std::move(contents)](const std::string& path) -> std::optional<std::string> {
        const auto it = contents.find(path);
        if (it == contents.end()) return std::nullopt;
        return it->second;
    };
}

// How often each index of [0, n) was visited by parallel_for(n, workers, chunk).
std::vector<int> visits(std::size_t n, std::size_t workers, std::size_t chunk) {
    std::vector<std::atomic<int>> seen(n);
    std::mutex mutex;
    std::map<std::size_t, std::thread::id> thread_of;
    bool one_thread_a_worker = true, whole_chunks = true;
    parallel_for(n, workers, chunk, [&](std::size_t worker, std::size_t begin, std::size_t end) {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            const auto [it, added] = thread_of.emplace(worker, std::this_thread::get_id());
            if (!added && it->second != std::this_thread::get_id()) one_thread_a_worker = false;
            if (worker >= std::max<std::size_t>(1, workers)) one_thread_a_worker = false;
            if (begin % chunk != 0 || (end - begin != chunk && end != n)) whole_chunks = false;
        }
        for (std::size_t i = begin; i < end; ++i) ++seen[i];
    });
    CHECK(one_thread_a_worker);
    CHECK(whole_chunks);
    return std::vector<int>(seen.begin(), seen.end());
}

}  // namespace

TEST_CASE("parallel_for: every index once, in whole chunks, one thread a worker", "[parallel]") {
    for (std::size_t n : {1, 2, 63, 64, 65, 1000, 4097}) {
        for (std::size_t workers : {0, 1, 2, 3, 7, 64}) {
            for (std::size_t chunk : {1, 3, 64, 5000}) {
                const std::vector<int> seen = visits(n, workers, chunk);
                CHECK(std::all_of(seen.begin(), seen.end(), [](int v) { return v == 1; }));
            }
        }
    }
    CHECK(parallel_for(0, 4, 1, [](std::size_t, std::size_t, std::size_t) { FAIL("no chunk of nothing"); }) == 0);
}

TEST_CASE("parallel_for: a worker's exception is rethrown after every thread is joined", "[parallel]") {
    std::atomic<int> after{0};
    ASMKIN_CHECK_THROWS_CONTAINING(parallel_for(1000, 4, 10,
                                                [&](std::size_t, std::size_t begin, std::size_t) {
                                                    if (begin == 500) throw std::domain_error("chunk 500");
                                                    ++after;
                                                }),
                                   std::domain_error, "chunk 500");
    CHECK(after.load() < 100);  // the chunks of the thrower's and the others' that began before it, at most
}

TEST_CASE("parallel_for: poll runs on the calling thread, and false cancels", "[parallel]") {
    const std::thread::id caller = std::this_thread::get_id();
    bool on_caller = true;
    int polls = 0;
    const std::size_t done = parallel_for(
        1000, 3, 1,
        [](std::size_t, std::size_t, std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(1)); },
        [&](std::size_t) {
            on_caller = on_caller && std::this_thread::get_id() == caller;
            return ++polls < 2;
        });
    CHECK(on_caller);
    CHECK(polls == 2);
    CHECK(done < 1000);
    // An exception of poll is the call's.
    ASMKIN_CHECK_THROWS_CONTAINING(
        parallel_for(
            1000, 2, 1,
            [](std::size_t, std::size_t, std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(1)); },
            [](std::size_t) -> bool { throw std::runtime_error("from poll"); }),
        std::runtime_error, "from poll");
}

#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__) && \
    !(defined(__has_feature) && __has_feature(address_sanitizer))
TEST_CASE("parallel_for: threads that cannot start leave their share to the calling thread", "[parallel]") {
    // In a child process whose address space has room for a few thread stacks only, so that
    // std::thread throws std::system_error after the first few.
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        long pages = 0, size = 0;
        if (FILE* statm = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(statm, "%ld", &pages) != 1) pages = 0;
            std::fclose(statm);
        }
        size = pages * sysconf(_SC_PAGESIZE);
        const rlimit limit{static_cast<rlim_t>(size + (32 << 20)), static_cast<rlim_t>(size + (32 << 20))};
        if (pages == 0 || setrlimit(RLIMIT_AS, &limit) != 0) _exit(2);
        std::vector<int> seen(100000, 0);
        std::set<std::size_t> workers;
        std::mutex mutex;
        const std::size_t done = parallel_for(seen.size(), 200, 100, [&](std::size_t id, std::size_t b, std::size_t e) {
            {
                const std::lock_guard<std::mutex> lock(mutex);
                workers.insert(id);
            }
            for (std::size_t i = b; i < e; ++i) ++seen[i];
            std::this_thread::sleep_for(std::chrono::microseconds(100));  // so that every thread started gets chunks
        });
        const bool ok = done == seen.size() && std::all_of(seen.begin(), seen.end(), [](int v) { return v == 1; });
        // Fewer workers than asked: some threads did not start (4 here with 32 MiB of room).
        _exit(ok && workers.size() < 200 ? 0 : 1);
    }
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
}
#endif

TEST_CASE("threads: cgroup v2 cpu.max text", "[threads]") {
    CHECK(cgroup_v2_cpus("200000 100000\n") == 2u);
    CHECK(cgroup_v2_cpus("150000 100000") == 2u);  // ceil(1.5)
    CHECK(cgroup_v2_cpus("50000 100000\n") == 1u);
    CHECK(cgroup_v2_cpus("6400000 100000\n") == 64u);
    CHECK(cgroup_v2_cpus("max 100000\n") == std::nullopt);
    CHECK(cgroup_v2_cpus("") == std::nullopt);
    CHECK(cgroup_v2_cpus("200000") == std::nullopt);
    CHECK(cgroup_v2_cpus("200000 abc") == std::nullopt);
    CHECK(cgroup_v2_cpus("-200000 100000") == std::nullopt);
    CHECK(cgroup_v2_cpus("0 100000") == std::nullopt);
    CHECK(cgroup_v2_cpus("100000 0") == std::nullopt);
    CHECK(cgroup_v2_cpus("2.5 1") == std::nullopt);
}

TEST_CASE("threads: cgroup v1 cfs quota and period text", "[threads]") {
    CHECK(cgroup_v1_cpus("250000\n", "100000\n") == 3u);
    CHECK(cgroup_v1_cpus("100000", "100000") == 1u);
    CHECK(cgroup_v1_cpus("-1\n", "100000\n") == std::nullopt);
    CHECK(cgroup_v1_cpus("x", "100000") == std::nullopt);
    CHECK(cgroup_v1_cpus("100000", "") == std::nullopt);
}

TEST_CASE("threads: the cgroup limit of this process, from its cgroup up", "[threads]") {
    // v2, nested: the parent's quota caps the child's "max"; the smallest on the way up holds.
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "0::/a/b\n"},
                                  {"/sys/fs/cgroup/a/b/cpu.max", "max 100000\n"},
                                  {"/sys/fs/cgroup/a/cpu.max", "300000 100000\n"},
                                  {"/sys/fs/cgroup/cpu.max", "500000 100000\n"}})) == 3u);
    // v2 in a container (its own cgroup namespace): the root is its cgroup.
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "0::/\n"}, {"/sys/fs/cgroup/cpu.max", "200000 100000\n"}})) ==
          2u);
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "0::/user.slice\n"},
                                  {"/sys/fs/cgroup/user.slice/cpu.max", "max 100000\n"}})) == std::nullopt);
    // v1 in a container: the cgroup's path is the host's, the mount's root is the container's.
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "12:memory:/docker/x\n4:cpu,cpuacct:/docker/x\n"},
                                  {"/sys/fs/cgroup/cpu,cpuacct/cpu.cfs_quota_us", "200000\n"},
                                  {"/sys/fs/cgroup/cpu,cpuacct/cpu.cfs_period_us", "100000\n"}})) == 2u);
    // v1 outside a container: the process's own cgroup.
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "4:cpu,cpuacct:/job\n"},
                                  {"/sys/fs/cgroup/cpu/job/cpu.cfs_quota_us", "50000\n"},
                                  {"/sys/fs/cgroup/cpu/job/cpu.cfs_period_us", "100000\n"},
                                  {"/sys/fs/cgroup/cpu/cpu.cfs_quota_us", "-1\n"},
                                  {"/sys/fs/cgroup/cpu/cpu.cfs_period_us", "100000\n"}})) == 1u);
    CHECK(cgroup_cpu_limit(files({})) == std::nullopt);
    CHECK(cgroup_cpu_limit(files({{"/proc/self/cgroup", "garbage"}, {"/sys/fs/cgroup/cpu.max", "garbage"}})) ==
          std::nullopt);
}

TEST_CASE("threads: ASMKIN_NUM_THREADS values", "[threads]") {
    CHECK(parse_num_threads_env(nullptr) == 0);
    CHECK(parse_num_threads_env("") == 0);
    CHECK(parse_num_threads_env("0") == 0);
    CHECK(parse_num_threads_env("4") == 4);
    CHECK(parse_num_threads_env(" 8\n") == 8);
    CHECK(parse_num_threads_env("1024") == 1024);
    ASMKIN_CHECK_THROWS_CONTAINING(parse_num_threads_env("1025"), std::invalid_argument,
                                   "ASMKIN_NUM_THREADS = '1025': must be an integer 0 (automatic) to 1024");
    for (const char* bad : {"-1", "2.5", "4x", "four", "1e3", "99999999999999999999999"})
        ASMKIN_CHECK_THROWS_CONTAINING(parse_num_threads_env(bad), std::invalid_argument, "ASMKIN_NUM_THREADS = '");
}

TEST_CASE("threads: an explicit count, then set_num_threads, then the automatic count", "[threads]") {
    set_num_threads(0);
    const unsigned automatic = num_threads();
    CHECK(automatic >= 1);
    CHECK(automatic <= std::max(1u, std::thread::hardware_concurrency()));
    set_num_threads(3);
    CHECK(num_threads() == 3);
    CHECK(resolve_threads(0) == 3);
    CHECK(resolve_threads(5) == 5);
    set_num_threads(0);
    CHECK(num_threads() == automatic);
    ASMKIN_CHECK_THROWS_CONTAINING(set_num_threads(1025), std::invalid_argument,
                                   "n = 1025: must be 0 (automatic) to 1024");
    ASMKIN_CHECK_THROWS_CONTAINING(resolve_threads(2000), std::invalid_argument,
                                   "threads = 2000: must be 0 (automatic) to 1024");
    CHECK(num_threads() == automatic);
}

// Run by ctest with ASMKIN_NUM_THREADS=3 (hidden from the plain run: the variable is read once a process).
TEST_CASE("threads: ASMKIN_NUM_THREADS=3 in the environment", "[.][threads_env_good]") {
    CHECK(num_threads() == 3);
    set_num_threads(5);
    CHECK(num_threads() == 5);  // the setting comes first
    set_num_threads(0);
    CHECK(num_threads() == 3);
    CHECK(resolve_threads(2) == 2);
}

// Run by ctest with ASMKIN_NUM_THREADS=three: every call that would use it says so; others run.
TEST_CASE("threads: a malformed ASMKIN_NUM_THREADS in the environment", "[.][threads_env_bad]") {
    for (int k = 0; k < 2; ++k)
        ASMKIN_CHECK_THROWS_CONTAINING(num_threads(), std::invalid_argument,
                                       "ASMKIN_NUM_THREADS = 'three': must be an integer 0 (automatic) to 1024");
    CHECK(resolve_threads(2) == 2);
    set_num_threads(2);
    CHECK(num_threads() == 2);
    set_num_threads(0);
}
