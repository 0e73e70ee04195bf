// A sweep on the threads of one machine (run_sweep.hpp).
#include "coulomb2d/sweep/run_sweep.hpp"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/progress.hpp"

namespace coulomb2d::sweep {

bool SweepReport::all_finished() const {
  for (const auto& [status, n] : statuses)
    if (status != "finished" && n > 0) return false;
  return true;
}

void count_statuses(const std::filesystem::path& jsonl, SweepReport& r) {
  std::ifstream in(jsonl);
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    const std::string status = j.at("status").get<std::string>();
    if (r.statuses[status]++ == 0) r.first_message[status] = j.at("message").get<std::string>();
  }
}

SweepReport run_sweep(const Sweep& sweep, const SweepJob& job) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t begin = job.shard.begin(sweep.size()), end = job.shard.end(sweep.size());
  SweepOutput out(sweep, job.stem, begin, end, job.mode);
  const std::vector<std::size_t> todo = out.todo();
  SweepReport report;
  report.points = end - begin;
  report.resumed = out.resumed();
  report.computed = todo.size();
  report.paths = out.paths();
  Progress progress(report.points, report.points - todo.size(), job.progress);
  run_points(
      todo, job.threads, [&](std::size_t i) { return evaluate_row(sweep, i); },
      [&](const Row& r) {
        out.add(r);
        progress.tick();
      });
  progress.finish();
  out.finish();
  count_statuses(report.paths.jsonl, report);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

} // namespace coulomb2d::sweep
