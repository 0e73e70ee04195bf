// `coulomb2d sweep SWEEP.toml`: run every point of a sweep file on all cores (docs/sweeps.md).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/run_sweep.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {

struct SweepArgs {
  std::string file, out, shard;
  std::optional<unsigned> threads;
  bool resume = false, overwrite = false, quiet = false;
};

int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

// The folder of --out must exist and be writable.
std::optional<std::string> check_out_folder(const fs::path& stem) {
  std::error_code ec;
  const fs::path dir = fs::absolute(stem, ec).parent_path();
  if (ec || !fs::is_directory(dir, ec))
    return "--out " + stem.string() + ": the folder " + dir.string() + " does not exist";
  if (::access(dir.c_str(), W_OK) != 0)
    return "--out " + stem.string() + ": the folder " + dir.string() + " is not writable";
  return std::nullopt;
}

int run(const SweepArgs& a) {
  if (a.resume && a.overwrite) return bad("--resume and --overwrite exclude each other");
  if (a.threads && *a.threads == 0) return bad("--threads 0: must be an integer >= 1");
  sweep::Sweep s;
  try {
    s = sweep::read_sweep(a.file);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  sweep::SweepJob job;
  if (!a.shard.empty()) {
    try {
      job.shard = sweep::parse_shard(a.shard);
    } catch (const std::invalid_argument& e) {
      return bad(e.what());
    }
  }
  // Default: the sweep file's name in the current folder (.shard-i-of-N for a shard).
  job.stem = a.out.empty() ? fs::path(a.file).stem() : fs::path(a.out);
  if (a.out.empty() && job.shard.n > 1)
    job.stem += ".shard-" + std::to_string(job.shard.i) + "-of-" + std::to_string(job.shard.n);
  if (auto why = check_out_folder(job.stem)) return bad(*why);
  job.mode = a.resume      ? sweep::OpenMode::resume
             : a.overwrite ? sweep::OpenMode::overwrite
                           : sweep::OpenMode::create;
  job.threads = a.threads.value_or(0);
  job.progress = !a.quiet && ::isatty(STDERR_FILENO) != 0;
  sweep::SweepReport r;
  try {
    r = sweep::run_sweep(s, job);
  } catch (const sweep::OutputError& e) {
    return bad(e.what());
  }
  std::cout << a.file << ": " << r.points << " points";
  if (job.shard.n > 1) std::cout << " (shard " << job.shard.i << "/" << job.shard.n << ")";
  std::cout << ", " << r.resumed << " already done, " << r.computed << " computed in " << r.seconds
            << " s on " << (job.threads ? job.threads : sweep::default_threads()) << " threads\n";
  for (const auto& [status, n] : r.statuses) {
    std::cout << "  " << status << ": " << n;
    if (status != "finished") std::cout << " (first: " << r.first_message[status] << ")";
    std::cout << '\n';
  }
  std::cout << "  rows: " << r.paths.csv.string() << ", " << r.paths.jsonl.string() << '\n';
  return r.all_finished() ? 0 : 1;
}

} // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "Run every point of a sweep file (a base scene and axes of scene keys) on all cores");
  cmd->add_option("sweep", a->file, "Sweep file (TOML; format: docs/sweeps.md)")->required();
  cmd->add_option("--threads", a->threads, "Threads (default: all cores)");
  cmd->add_option("--shard", a->shard,
                  "Run only the i-th of N contiguous blocks of points, i/N with 0 <= i < N "
                  "(the shards' rows concatenated in i order are the whole sweep's)");
  cmd->add_flag("--resume", a->resume,
                "Continue an interrupted sweep: keep the rows already in the output");
  cmd->add_flag("--overwrite", a->overwrite, "Replace an existing output");
  cmd->add_option("--out", a->out,
                  "Output STEM: writes STEM.csv and STEM.jsonl (default: the sweep file's name "
                  "in the current folder)");
  cmd->add_flag("--quiet", a->quiet, "No progress line");
  cmd->footer("Exit codes: 0 every point finished, 1 some points did not (their rows say why), "
              "2 bad input.\nProgress is shown on stderr when it is a terminal.");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

} // namespace coulomb2d::app
