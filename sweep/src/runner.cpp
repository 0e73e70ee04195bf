// Threads over points and the shard split (runner.hpp).
#include "coulomb2d/sweep/runner.hpp"

#include <atomic>
#include <charconv>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace coulomb2d::sweep {

std::size_t Shard::begin(std::size_t points) const {
  // floor(i points / n) without overflow: points = q n + r.
  return i * (points / n) + i * (points % n) / n;
}
std::size_t Shard::end(std::size_t points) const {
  return Shard{i + 1, n}.begin(points);
}

Shard parse_shard(const std::string& text) {
  const std::string allowed = "i/N with integers 0 <= i < N <= 1000000 (e.g. 0/4 ... 3/4)";
  const std::size_t slash = text.find('/');
  Shard s;
  const auto whole = [](std::string_view t, std::size_t& v) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
  };
  if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), s.i) ||
      !whole(std::string_view(text).substr(slash + 1), s.n) || s.n < 1 || s.n > 1'000'000 ||
      s.i >= s.n)
    throw std::invalid_argument("--shard " + text + ": must be " + allowed);
  return s;
}

unsigned default_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

void parallel_for(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& body) {
  if (threads == 0) threads = default_threads();
  if (threads > n) threads = static_cast<unsigned>(std::max<std::size_t>(1, n));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const auto work = [&] {
    try {
      for (std::size_t k; !stop && (k = next++) < n;) body(k);
    } catch (...) {
      stop = true;
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work(); // this thread is one of the workers
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

void run_points(const std::vector<std::size_t>& todo, unsigned threads,
                const std::function<Row(std::size_t)>& compute,
                const std::function<void(const Row&)>& sink) {
  parallel_for(todo.size(), threads, [&](std::size_t k) { sink(compute(todo[k])); });
}

} // namespace coulomb2d::sweep
