// libFuzzer target for the scene parser: any bytes in, a Scene or a SceneError out. Any other
// exception, a crash, a sanitizer report, or a broken invariant below is a bug.
// Build and run: docs/scene-files.md, "Fuzzing the parser".
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "coulomb2d/scene_file.hpp"

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scene_fuzz: broken invariant: %s\n  %s\n", what, detail.c_str());
  std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.toml";
  try {
    const coulomb2d::Scene scene = coulomb2d::parse_scene(text, name);
    // An accepted scene obeys the rules when checked again, and has a finite run length.
    try {
      coulomb2d::validate_scene(scene);
    } catch (const coulomb2d::SceneError& e) {
      broken("parse_scene accepted a scene that validate_scene refuses", e.what());
    }
    const double length = coulomb2d::run_duration(scene);
    if (!(std::isfinite(length) && length > 0 && length <= coulomb2d::scene_max_run_time))
      broken("accepted scene with a bad run length", std::to_string(length));
  } catch (const coulomb2d::SceneError& e) {
    // The message names the file and the key, and is printable ASCII.
    const std::string what = e.what();
    if (what.rfind(name, 0) != 0) broken("message does not start with the file name", what);
    if (e.key().empty() || what.find(e.key()) == std::string::npos)
      broken("message does not name the key", what);
    for (char ch : what)
      if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f)
        broken("message has a non-printable byte", what);
  }
  return 0;
}
