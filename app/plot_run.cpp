// `run --plot` (plot_run.hpp).
#include "plot_run.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "coulomb2d/output.hpp"
#include "panels.hpp"

namespace fs = std::filesystem;

namespace coulomb2d::app {

namespace {
const char* const allowed = "xia | xia-isotropic | exact | moreau";
} // namespace

std::optional<std::vector<std::string>> plot_models(const std::string& list, std::string& error) {
  if (list.empty()) return std::vector<std::string>{""};
  std::vector<std::string> models;
  std::set<std::string> seen;
  std::string item;
  std::istringstream in(list + ",");
  auto refuse = [&](const std::string& why) {
    error = "--model " + list + ": " + why + "; with --plot give a comma list of " + allowed +
            ", each at most once (e.g. --model exact,xia)";
    return std::nullopt;
  };
  while (std::getline(in, item, ',')) {
    if (item != "xia" && item != "xia-isotropic" && item != "exact" && item != "moreau")
      return refuse(item.empty() ? std::string("an empty model name")
                                 : "'" + item + "' is not a model");
    if (!seen.insert(item).second) return refuse("'" + item + "' is listed twice");
    models.push_back(item);
  }
  return models;
}

outputs::FolderRules plot_folder_rules() {
  return {"coulomb2d run --plot", nullptr};
}

namespace {

// The name a run goes by in the key and in its summary's file name.
std::string model_label(const Scene& s) {
  if (s.run.model == Model::exact && effective_method(s.run) == Method::moreau) return "moreau";
  return std::string(to_string(s.run.model));
}

} // namespace

std::string write_plot(const fs::path& staging, const std::string& scene_file,
                       const std::vector<repro::Run>& runs) {
  if (runs.empty()) return "no run to plot";
  std::vector<repro::PanelSeries> series;
  bool have_reference = false;
  for (const repro::Run& r : runs) {
    const std::string label = model_label(r.scene);
    // The key is short (one row under the panels); the thresholds are in each summary_*.json
    // (stick_speed_threshold) and in the human-readable output.
    std::string key = label;
    if (r.scene.run.model != Model::exact)
      key += " {/Symbol a}=" + repro::fmt(r.scene.run.alpha) + ", stops thresholded";
    else
      key += " (" + r.sol.solver + ")";
    if (!r.sol.ok()) key += ", " + std::string(to_string(r.sol.status));
    // The exact law is the reference (the first exact run that is not moreau's scheme).
    const bool reference = !have_reference && label == "exact";
    have_reference = have_reference || reference;
    series.push_back({&r, key, reference});
    const fs::path file = staging / ("summary_" + label + ".json");
    std::ofstream f(file);
    f << summary_json(r.scene, r.sol, r.an, false)
             .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
      << '\n';
    f.flush();
    if (!f) return "cannot write " + file.string();
  }
  const Scene& first = runs.front().scene;
  const std::string title =
      first.title.empty() ? fs::path(scene_file).filename().string() : first.title;
  const std::string window =
      "analysed: " + describe_window(first, runs.front().sol, runs.front().an);
  return repro::draw_scene_panels(
      staging, series, "panels", title, false, window,
      "coulomb2d run " + valid_utf8(fs::path(scene_file).filename().string()) +
          " --plot: displacements, phase diagrams, orbit, friction locus with the limit circle "
          "mu_s, friction direction angle and |F_mu| of each model over the window (" +
          window + "), from the runs' own samples; the exact law on top.",
      repro::PanelData::samples);
}

} // namespace coulomb2d::app
