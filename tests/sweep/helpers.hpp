#pragma once
// Shared pieces of the sweep tests: a scratch folder and small, cheap sweeps.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "coulomb2d/sweep/sweep_file.hpp"

namespace coulomb2d::sweep::test {

namespace fs = std::filesystem;

/// A fresh folder under the system's temporary folder, removed at the end of the test.
class Scratch {
public:
  Scratch() {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("coulomb2d_sweep_test_" + std::to_string(rd()) + "_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const fs::path& dir() const { return dir_; }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

private:
  fs::path dir_;
};

inline std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The 1-D Den Hartog oscillator (exact model, 1-D analytic solver): cheap points.
inline const char* one_d_scene = R"(title = "1-D"
[system]
xi = 0.5
mu_k = 0.3
mu_s = 0.3
[forcing.x]
beta = 1.0
Omega = 0.7
[run]
model = "exact"
periods = 6
)";

/// The 2-D oscillator under elliptic forcing (exact model, event-driven 2-D solver).
inline const char* two_d_scene = R"(title = "2-D"
[system]
xi = 0.5
mu_k = 0.3
mu_s = 0.3
[forcing.x]
beta = 1.0
Omega = 0.7
[forcing.y]
beta = 1.0
Omega = 0.7
phi = 0.4
[run]
model = "exact"
periods = 3
)";

} // namespace coulomb2d::sweep::test
