#pragma once
// Threads over the points of a sweep: a work queue (an atomic counter over the points to do);
// each thread computes a row and hands it to the sink. Which thread computes a point changes
// nothing in its row: the result is the same bytes for any thread count.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "coulomb2d/sweep/rows.hpp"

namespace coulomb2d::sweep {

/// Parses --shard i/N (0 <= i < N <= 1000000); throws std::invalid_argument with the allowed
/// form.
struct Shard {
  std::size_t i = 0, n = 1;
  /// The points [begin, end) of this shard of a sweep of `points` points: contiguous blocks in
  /// grid order, so that the shards' outputs concatenated are the whole sweep's.
  std::size_t begin(std::size_t points) const;
  std::size_t end(std::size_t points) const;
};
Shard parse_shard(const std::string&);

/// All cores: std::thread::hardware_concurrency(), at least 1.
unsigned default_threads();

/// Calls `body(k)` for k = 0 ... n-1 on `threads` threads (0: all cores), each k once, in any
/// order. An exception stops the queue and is rethrown after the threads have joined.
void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body);

/// Computes `compute(i)` for every i of `todo` on `threads` threads (0: all cores) and passes
/// each row to `sink` (called from the worker threads; it must be thread-safe). An exception in
/// compute or sink stops the queue and is rethrown here after the threads have joined.
void run_points(const std::vector<std::size_t>& todo, unsigned threads,
                const std::function<Row(std::size_t)>& compute,
                const std::function<void(const Row&)>& sink);

} // namespace coulomb2d::sweep
