#pragma once
// `coulomb2d run SCENE --plot DIR [--model M,M2,...]`: the standard panels of the scene
// (reproductions/common/panels.hpp) for one or more models, written into DIR through a staging
// folder (outputs/staged_folder.hpp) as PNG, SVG and the .dat/.gp pair that re-renders them, with
// each model's summary.json. docs/run.md, "Plots".
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/outputs/staged_folder.hpp"
#include "repro.hpp"

namespace coulomb2d::app {

/// The models of `--model` with --plot: a comma list of xia | xia-isotropic | exact | moreau,
/// each once. An empty `list` is the scene's own model (one entry ""). nullopt with `error` set
/// (the exit-2 message, naming the flag and the allowed values) for a bad list.
std::optional<std::vector<std::string>> plot_models(const std::string& list, std::string& error);

/// The rules of a --plot folder: writer "coulomb2d run --plot", no output from before manifests.
outputs::FolderRules plot_folder_rules();

/// Draws the panels of `runs` (the first run's scene names the figure: its title, or the file
/// name when it has none) into `staging` as panels.{png,svg,dat,gp} and summary_<model>.json.
/// The exact law (not moreau's) is the reference, drawn on top; a regularised model's key says
/// that its stops are thresholded. Returns "" when everything was written, else why not.
std::string write_plot(const std::filesystem::path& staging, const std::string& scene_file,
                       const std::vector<repro::Run>& runs);

} // namespace coulomb2d::app
