// run_figure_staged (output_folder.hpp).
#include "output_folder.hpp"

#include <fstream>
#include <iostream>
#include <set>
#include <string>

#include "coulomb2d/outputs/staged_folder.hpp"

namespace coulomb2d::repro {

namespace {

// A reproduction's folder from before the manifests: results.json of this figure, and only the
// kinds of file a reproduction writes.
bool earlier_figure_output(const fs::path& dir, std::string_view name) {
  static const std::set<std::string> kinds{".png", ".svg",  ".dat", ".gp", ".json",
                                           ".log", ".toml", ".csv", ".tmp"};
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_directory(ec)) continue;
    if (!it->is_regular_file(ec) || !kinds.count(it->path().extension().string())) return false;
  }
  std::ifstream f(dir / "results.json");
  if (!f || ec) return false;
  try {
    const json j = json::parse(f);
    return j.is_object() && j.value("figure", std::string()) == name;
  } catch (const json::exception&) {
    return false;
  }
}

} // namespace

int run_figure_staged(FigureEntry figure, std::string_view name, ReproOptions options) {
  const fs::path dir = options.out;
  const std::string label(name);
  std::unique_ptr<outputs::StagedFolder> out;
  try {
    out = std::make_unique<outputs::StagedFolder>(
        dir, outputs::FolderRules{"coulomb2d reproduce " + label, [label](const fs::path& d) {
                                    return earlier_figure_output(d, label);
                                  }});
  } catch (const outputs::OutputError& e) {
    std::cerr << "error: " << label << " --out " << e.what() << '\n';
    return 2;
  }
  options.destination = out->destination();
  options.out = out->path();
  const int rc = figure(options);
  if (rc != 0 && rc != 1) return rc; // the destructor removes the staging folder
  if (!fs::is_regular_file(out->path() / "results.json")) {
    std::cerr << "error: " << label << " wrote no results.json; " << dir.string()
              << " is left as it was\n";
    return 3;
  }
  try {
    out->commit();
  } catch (const outputs::OutputError& e) {
    std::cerr << "error: " << label << " --out " << dir.string() << ": " << e.what() << '\n';
    return 3;
  }
  return rc;
}

} // namespace coulomb2d::repro
