// The master and the workers of an MPI sweep (master_worker.hpp).
#include "master_worker.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#include "coulomb2d/sweep/point.hpp"

namespace coulomb2d::sweep::mpi {

namespace {

enum Tag : int {
  tag_request = 1, ///< worker -> master: give me a point (empty, the first time)
  tag_result = 2,  ///< worker -> master: a row, and give me the next point
  tag_work = 3,    ///< master -> worker: the index of a point (uint64)
  tag_stop = 4,    ///< master -> worker: no more points
};

// A row as bytes: index (uint64), CSV length (uint64), the CSV line, the JSON line.
std::string pack(const Row& r) {
  std::string b(16, '\0');
  const std::uint64_t index = r.index, n = r.csv.size();
  std::memcpy(b.data(), &index, 8);
  std::memcpy(b.data() + 8, &n, 8);
  return b + r.csv + r.json;
}

Row unpack(const std::string& b) {
  if (b.size() < 16) throw std::runtime_error("MPI sweep: a truncated row message");
  std::uint64_t index = 0, n = 0;
  std::memcpy(&index, b.data(), 8);
  std::memcpy(&n, b.data() + 8, 8);
  if (n > b.size() - 16) throw std::runtime_error("MPI sweep: a malformed row message");
  return Row{static_cast<std::size_t>(index), b.substr(16, n), b.substr(16 + n)};
}

void send_index(int rank, std::uint64_t index) {
  MPI_Send(&index, 1, MPI_UINT64_T, rank, tag_work, MPI_COMM_WORLD);
}

void send_stop(int rank) {
  MPI_Send(nullptr, 0, MPI_BYTE, rank, tag_stop, MPI_COMM_WORLD);
}

} // namespace

void master(const Sweep& sweep, const std::vector<std::size_t>& todo, SweepOutput& out,
            Progress& progress) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  // Rank 0's own share: the same queue.
  std::thread local([&] {
    try {
      for (std::size_t k; !stop && (k = next++) < todo.size();) {
        out.add(evaluate_row(sweep, todo[k]));
        progress.tick();
      }
    } catch (...) {
      failure = std::current_exception();
      stop = true;
    }
  });
  int running = size - 1; // workers not yet told to stop
  std::string buffer;
  try {
    while (running > 0) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) {
        // A blocking receive would spin on a core (OpenMPI polls): sleep between probes.
        std::this_thread::sleep_for(std::chrono::microseconds(100));
        continue;
      }
      int bytes = 0;
      MPI_Get_count(&st, MPI_BYTE, &bytes);
      buffer.assign(static_cast<std::size_t>(bytes), '\0');
      MPI_Recv(buffer.data(), bytes, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (st.MPI_TAG == tag_result) {
        out.add(unpack(buffer));
        progress.tick();
      }
      const std::size_t k = stop ? todo.size() : next++;
      if (k < todo.size()) {
        send_index(st.MPI_SOURCE, todo[k]);
      } else {
        send_stop(st.MPI_SOURCE);
        --running;
      }
    }
  } catch (...) {
    stop = true;
    local.join();
    throw;
  }
  local.join();
  if (failure) std::rethrow_exception(failure);
}

void worker(const Sweep& sweep) {
  std::string message; // empty: the first request
  int tag = tag_request;
  for (;;) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, tag, MPI_COMM_WORLD);
    MPI_Status st;
    std::uint64_t index = 0;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == tag_stop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, tag_stop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    MPI_Recv(&index, 1, MPI_UINT64_T, 0, tag_work, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    message = pack(evaluate_row(sweep, static_cast<std::size_t>(index)));
    tag = tag_result;
  }
}

} // namespace coulomb2d::sweep::mpi
