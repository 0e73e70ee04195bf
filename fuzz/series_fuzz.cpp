// libFuzzer target for the series reader: any bytes in, a Series or a SeriesError out. The first
// byte picks the options (interpolation, extension, column); the rest is the file's text. Any
// other exception, a crash, a sanitizer report, or a broken invariant below is a bug.
// Build and run: docs/scene-files.md, "Fuzzing the parser".
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "coulomb2d/series_csv.hpp"

namespace {

[[noreturn]] void broken(const char* what, const std::string& detail) {
  std::fprintf(stderr, "series_fuzz: broken invariant: %s\n  %s\n", what, detail.c_str());
  std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned options = data[0];
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  coulomb2d::SeriesFile src;
  src.file = "fuzz.csv";
  src.interpolation = options & 1 ? coulomb2d::Series::Interpolation::cubic
                                  : coulomb2d::Series::Interpolation::linear;
  src.extension = static_cast<coulomb2d::Series::Extension>((options >> 1) & 3);
  if (options & 8) src.column_number = static_cast<int>((options >> 4) & 7); // 0 ... 7
  if (options & 128) src.column_name = "F";
  try {
    const coulomb2d::Series s = coulomb2d::parse_series_csv(text, src);
    // An accepted series obeys its own rules and gives finite values inside and outside.
    if (coulomb2d::Series::problem(s.times(), s.values(), s.interpolation()))
      broken("accepted samples that Series::problem refuses", "");
    const double span = s.end() - s.begin();
    for (double f : {-1.5, -0.25, 0.0, 0.3, 0.5, 1.0, 1.75, 3.1}) {
      const double t = s.begin() + f * span;
      if (!std::isfinite(t)) continue;
      if (!std::isfinite(s.value(t)) || !std::isfinite(s.rate(t)))
        broken("a non-finite value or rate", std::to_string(t));
      if (!(s.next_breakpoint(t) > t)) broken("next_breakpoint not after t", std::to_string(t));
    }
  } catch (const coulomb2d::SeriesError& e) {
    const std::string what = e.what();
    if (what.rfind("fuzz.csv: ", 0) != 0) broken("message does not start with the file name", what);
    for (char ch : what)
      if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f)
        broken("message has a non-printable byte", what);
  }
  return 0;
}
