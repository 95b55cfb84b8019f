#pragma once
// The kinematic batch kernels of batch.hpp with an explicit thread count, for the Python bindings
// (threads=) and the benchmarks. Not part of the public API; batch.hpp's forward_batch and
// points_batch, and jacobian.hpp's jacobian_batch, call these with threads = 0.

#include <cstddef>

#include "asmkin/batch.hpp"
#include "asmkin/jacobian.hpp"

namespace asmkin::detail {

// Configurations per block: the unit of the fused checks and of the sin/cos calls.
inline constexpr std::size_t batch_block = 64;

// Configurations per thread below which a batch is not split (spawning a thread costs ~20–50 µs).
inline constexpr std::size_t batch_min_per_thread = std::size_t{1} << 15;

// Outputs from this size on are written with non-temporal stores if their pages are mapped already:
// they would not stay in cache anyway, and these stores skip reading every line before it is written
// (half the memory traffic). Into pages not touched yet (fresh from mmap, as a large new array's) they
// are slower than ordinary stores, since the kernel has just zeroed those pages into the cache.
inline constexpr std::size_t stream_bytes = std::size_t{8} << 20;

// Whether the pages of [p, p + bytes) are mapped already, judged from the first, middle and last page.
bool resident(void* p, std::size_t bytes);

// The threads a batch of n configurations runs on: resolve_threads(requested) (parallel.hpp);
// never more than one per batch_min_per_thread configurations, never fewer than one.
unsigned batch_threads(std::size_t n, unsigned requested);

// As forward_batch / points_batch (batch.hpp), on batch_threads(n, threads) threads. The results are
// the same bits whatever the thread count: each element's result depends on its own inputs only.
// The checks of batch.hpp are fused into the kernel, block by block (batch_block configurations): an
// error names the first bad element, and the blocks before that element's block may have been written
// (a batch of up to batch_block configurations is checked whole before anything is written).
// Large outputs (8 MiB and more) whose pages are already mapped are written with non-temporal stores,
// which halve the memory traffic; into pages not yet touched (a new array's, fresh from mmap) ordinary
// stores are faster, since the kernel has just zeroed those pages into the cache.
void forward_batch(const Mechanism& m, const JointArrays& q, const double* rear_pose, std::size_t n, double* T_0_5,
                   Limits limits, unsigned threads);
void points_batch(const Mechanism& m, const JointArrays& q, const double* points_5, const double* rear_pose,
                  std::size_t n, double* out, Limits limits, unsigned threads);
// As jacobian_batch (jacobian.hpp), on batch_threads(n, threads) threads; the same bits whatever the count.
void jacobian_batch(const Mechanism& m, const JointArrays& q, std::size_t n, double* J, JacobianWrt wrt, Limits limits,
                    unsigned threads);

}  // namespace asmkin::detail
