// `coulomb2d continue SCENE.toml --param KEY[,KEY2] --from A --to B`: a branch of periodic orbits
// followed in one scene parameter by pseudo-arclength continuation, with its special points
// (issue 16, docs/continuation.md). The arguments are checked by continuation::continue_input
// (the Python module's coulomb2d.continue_branch calls it too): the keys are applied as a sweep
// applies them (sweep::scene_axis, point_scene: the scene reader validates every point).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "coulomb2d/continuation/branch_json.hpp"
#include "coulomb2d/continuation/continue_input.hpp"
#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/sweep/sweep_file.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {

struct ContinueArgs {
  std::string scene, param, out;
  std::optional<double> from, to, step, rtol;
  int max_points = 5000;
  bool json = false, overwrite = false;
};

int bad(const std::string& what) {
  std::cerr << "error: " << what << '\n';
  return 2;
}

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

// --out FILE: its folder must exist and be writable; an existing FILE only with --overwrite, a
// folder never.
std::optional<std::string> check_out(const ContinueArgs& a) {
  std::error_code ec;
  const fs::path file = fs::absolute(a.out, ec);
  const fs::path dir = file.parent_path();
  if (ec || !fs::is_directory(dir, ec))
    return "--out " + a.out + ": the folder " + dir.string() + " does not exist";
  if (::access(dir.c_str(), W_OK) != 0)
    return "--out " + a.out + ": the folder " + dir.string() + " is not writable";
  if (fs::is_directory(file, ec)) return "--out " + a.out + ": is a folder; give a file name";
  if (fs::exists(file, ec) && !a.overwrite)
    return "--out " + a.out + ": exists; give --overwrite to replace it";
  return std::nullopt;
}

// Writes text to `file` atomically: a temporary file in the same folder, flushed, renamed over
// the file (a reader sees the old file or the whole new one, never a part).
bool write_atomically(const fs::path& file, const std::string& text, std::string& why) {
  const fs::path tmp =
      file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    why = "cannot create " + tmp.string() + ": " + std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      why = "cannot write " + tmp.string() + ": " + std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    why = "cannot flush " + tmp.string() + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    why = "cannot rename " + tmp.string() + " to " + file.string() + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    return false;
  }
  return true;
}

int run_continue(const ContinueArgs& a) {
  // The keys, the numbers and both ends, checked by the function the Python module calls.
  continuation::ContinueArguments args;
  args.keys = continuation::split_keys(a.param);
  args.from = a.from;
  args.to = a.to;
  args.step = a.step;
  args.rtol = a.rtol;
  args.max_points = a.max_points;
  continuation::ContinueInput in;
  try {
    in = continuation::continue_input(
        [&](const std::vector<std::string>& keys, const std::string& flag) {
          return sweep::scene_axis(a.scene, keys, flag);
        },
        args);
  } catch (const SceneError& e) {
    return bad(e.what());
  }
  if (!a.out.empty())
    if (auto why = check_out(a)) return bad(*why);

  const continuation::SceneAt at = [&in](double p) { return in.scene_at(p); };
  const continuation::OrbitBranch b = continuation::continue_orbits(at, in.options);
  const nlohmann::json j = continuation::branch_json(b, in.keys, *a.from, *a.to);

  if (!a.out.empty()) {
    std::string why;
    if (!write_atomically(fs::absolute(a.out), j.dump(1) + "\n", why)) {
      std::cerr << "error: --out " << a.out << ": " << why << '\n';
      return 3;
    }
  }
  if (a.json) {
    std::cout << j.dump() << '\n';
  } else {
    std::cout << a.scene << ": " << a.param << " from " << num(*a.from) << " to " << num(*a.to)
              << ", " << b.model
              << (b.line ? " (line orbits: multipliers of the in-line block)" : "") << "\n";
    std::cout << std::setprecision(8) << "  " << std::setw(14) << "param" << std::setw(14)
              << "max_radius" << std::setw(8) << "stops" << std::setw(14) << "rho"
              << "  stable\n";
    for (const auto& p : b.points)
      std::cout << "  " << std::setw(14) << p.param << std::setw(14) << p.max_radius << std::setw(8)
                << p.stops_per_period << std::setw(14) << p.spectral_radius << "  "
                << (p.stable ? "yes" : "no") << '\n';
    for (const auto& s : b.special_points)
      std::cout << "  special: " << s.kind << " at " << std::setprecision(12) << s.param
                << " (bracket " << std::setprecision(3) << s.bracket << ")"
                << (s.resolved ? "" : " unresolved: " + s.message) << '\n';
    std::cout << "  " << b.points.size() << " points, " << b.rhs_calls << " rhs calls, "
              << std::setprecision(3) << b.seconds << " s\n";
  }
  if (!b.complete) {
    std::cerr << "error: " << a.scene << ": the branch is incomplete: " << b.message << '\n';
    return 1;
  }
  return 0;
}

} // namespace

void add_continue_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ContinueArgs>();
  CLI::App* cmd = app.add_subcommand(
      "continue", "Follow a branch of periodic orbits in one scene parameter (pseudo-arclength "
                  "continuation; frequency response; docs/continuation.md)");
  cmd->add_option("scene", a->scene, "Scene file (TOML; keys: docs/scene-files.md)")->required();
  cmd->add_option("--param", a->param,
                  "The scene key(s) moved together, comma separated (sweepable keys, "
                  "docs/sweeps.md), e.g. forcing.x.Omega,forcing.y.Omega")
      ->required();
  cmd->add_option("--from", a->from, "The first parameter value")->required();
  cmd->add_option("--to", a->to, "The last parameter value")->required();
  cmd->add_option("--step", a->step,
                  "The largest step along the branch (arclength in state and parameter; "
                  "default |to - from|/50)");
  cmd->add_option("--rtol", a->rtol, "The period map's tolerance (default: the scene's)");
  cmd->add_option("--max-points", a->max_points, "Stop after this many points (default 5000)");
  cmd->add_flag("--json", a->json, "Print exactly one JSON object on stdout");
  cmd->add_option("--out", a->out, "Write the JSON object to this file (atomically)");
  cmd->add_flag("--overwrite", a->overwrite, "Replace an existing --out file");
  cmd->footer("Exit codes: 0 the branch reached --to, 1 it could not be continued (the message "
              "says where and why; the output says complete = false), 2 bad input (nothing is "
              "written), 3 the output could not be written.");
  cmd->callback([a, &exit_code] { exit_code = run_continue(*a); });
}

} // namespace coulomb2d::app
