// `mpirun -np N coulomb2d-mpi sweep SWEEP.toml [--shard i/N] [--resume|--overwrite] [--out STEM]`:
// the sweep of `coulomb2d sweep` over the ranks of an MPI job, into the same files, row for row
// (docs/sweeps.md, "MPI"). Rank 0 reads the sweep file, checks the output and writes it; every
// rank computes points.
#include <mpi.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/run_sweep.hpp"
#include "master_worker.hpp"

namespace fs = std::filesystem;
using namespace coulomb2d;

namespace {

struct Args {
  std::string file, out, shard;
  bool resume = false, overwrite = false, quiet = false;
};

// Rank 0's part before any point is computed: read and check everything, open the output.
// Returns 0 or the exit code.
int prepare(const Args& a, sweep::Sweep& s, sweep::SweepJob& job,
            std::unique_ptr<sweep::SweepOutput>& out) {
  const auto bad = [](const std::string& what) {
    std::cerr << "error: " << what << '\n';
    return 2;
  };
  if (a.resume && a.overwrite) return bad("--resume and --overwrite exclude each other");
  try {
    s = sweep::read_sweep(a.file);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  try {
    if (!a.shard.empty()) job.shard = sweep::parse_shard(a.shard);
  } catch (const std::invalid_argument& e) {
    return bad(e.what());
  }
  job.stem = a.out.empty() ? fs::path(a.file).stem() : fs::path(a.out);
  if (a.out.empty() && job.shard.n > 1)
    job.stem += ".shard-" + std::to_string(job.shard.i) + "-of-" + std::to_string(job.shard.n);
  std::error_code ec;
  const fs::path dir = fs::absolute(job.stem, ec).parent_path();
  if (ec || !fs::is_directory(dir, ec) || ::access(dir.c_str(), W_OK) != 0)
    return bad("--out " + job.stem.string() + ": the folder " + dir.string() +
               " does not exist or is not writable");
  job.mode = a.resume      ? sweep::OpenMode::resume
             : a.overwrite ? sweep::OpenMode::overwrite
                           : sweep::OpenMode::create;
  try {
    out = std::make_unique<sweep::SweepOutput>(s, job.stem, job.shard.begin(s.size()),
                                               job.shard.end(s.size()), job.mode);
  } catch (const sweep::OutputError& e) {
    return bad(e.what());
  }
  return 0;
}

int run(const Args& a, int rank, int size) {
  sweep::Sweep s;
  sweep::SweepJob job;
  std::unique_ptr<sweep::SweepOutput> out;
  int code = rank == 0 ? prepare(a, s, job, out) : 0;
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (code != 0) return rank == 0 ? code : 0;
  if (rank != 0) {
    try {
      s = sweep::read_sweep(a.file);
    } catch (const std::exception& e) {
      std::cerr << "error: rank " << rank << ": " << e.what() << '\n';
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    sweep::mpi::worker(s);
    return 0;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::size_t> todo = out->todo();
    const std::size_t points = job.shard.end(s.size()) - job.shard.begin(s.size());
    sweep::Progress progress(points, points - todo.size(),
                             !a.quiet && ::isatty(STDERR_FILENO) != 0);
    sweep::mpi::master(s, todo, *out, progress);
    progress.finish();
    out->finish();
    sweep::SweepReport r;
    r.points = points;
    r.resumed = out->resumed();
    r.computed = todo.size();
    r.paths = out->paths();
    sweep::count_statuses(r.paths.jsonl, r);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << a.file << ": " << r.points << " points on " << size << " ranks, " << r.resumed
              << " already done, " << r.computed << " computed in " << r.seconds << " s\n";
    for (const auto& [status, n] : r.statuses) {
      std::cout << "  " << status << ": " << n;
      if (status != "finished") std::cout << " (first: " << r.first_message[status] << ")";
      std::cout << '\n';
    }
    std::cout << "  rows: " << r.paths.csv.string() << ", " << r.paths.jsonl.string() << '\n';
    return r.all_finished() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 1;
}

} // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  CLI::App app{"coulomb2d-mpi: a sweep over the ranks of an MPI job (mpirun -np N coulomb2d-mpi "
               "sweep SWEEP.toml); the same files as `coulomb2d sweep`"};
  app.require_subcommand(1);
  Args a;
  CLI::App* cmd = app.add_subcommand("sweep", "Run every point of a sweep file on all ranks");
  cmd->add_option("sweep", a.file, "Sweep file (TOML; format: docs/sweeps.md)")->required();
  cmd->add_option("--shard", a.shard, "Run only the i-th of N contiguous blocks of points, i/N");
  cmd->add_flag("--resume", a.resume, "Continue an interrupted sweep");
  cmd->add_flag("--overwrite", a.overwrite, "Replace an existing output");
  cmd->add_option("--out", a.out, "Output STEM: STEM.csv and STEM.jsonl");
  cmd->add_flag("--quiet", a.quiet, "No progress line");
  cmd->footer("Exit codes (rank 0): 0 every point finished, 1 some did not, 2 bad input.");
  int code = 0;
  try {
    app.parse(argc, argv);
    if (provided < MPI_THREAD_FUNNELED) {
      if (rank == 0) std::cerr << "error: the MPI library gives no MPI_THREAD_FUNNELED\n";
      code = 2;
    } else {
      code = run(a, rank, size);
    }
  } catch (const CLI::ParseError& e) {
    code = rank == 0 ? app.exit(e) : 0;
    if (code != 0 && e.get_exit_code() != 0) code = 2;
  }
  MPI_Finalize();
  return code;
}
