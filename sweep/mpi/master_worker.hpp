#pragma once
// Dynamic load balancing over MPI ranks: rank 0 holds the queue of points and the output files;
// every other rank asks for a point, computes its row and sends it back with the next request.
// Points differ in cost by orders of magnitude, so a rank gets one point at a time, when it is
// free. Rank 0 also computes points on a thread of its own (only rank 0's main thread calls MPI:
// MPI_THREAD_FUNNELED). The rows go through the same SweepOutput as a threaded run: the same
// bytes.
#include <cstddef>
#include <vector>

#include "coulomb2d/sweep/output.hpp"
#include "coulomb2d/sweep/progress.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep::mpi {

/// Rank 0: hands out `todo` to the other ranks and to its own compute thread, adds every row to
/// `out`. Returns when every point is done and every other rank has been told to stop.
void master(const Sweep&, const std::vector<std::size_t>& todo, SweepOutput& out, Progress&);

/// Ranks 1 ... N-1: ask for points until told to stop.
void worker(const Sweep&);

} // namespace coulomb2d::sweep::mpi
