#pragma once
// Reading a forcing time series from a CSV file (format: docs/scene-files.md, "Time series").
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "coulomb2d/forcing.hpp"

namespace coulomb2d {

/// Series files larger than this are refused unread, and so are more data rows than
/// series_max_rows (2e6 samples hold 32 MB of doubles; a scene's series is usually far smaller).
inline constexpr std::size_t series_max_file_bytes = std::size_t{64} << 20;
inline constexpr std::size_t series_max_rows = 2'000'000;

/// Where a series comes from: a CSV file whose first column is the time t and whose other
/// columns are forcing values; the first line is a header when none of its fields is a number.
struct SeriesFile {
  std::filesystem::path file;
  /// The column of F: by header name, else by position counted from 1 (the time is column 1),
  /// else (both empty) the only value column of a two-column file.
  std::string column_name;
  int column_number = 0;
  Series::Interpolation interpolation = Series::Interpolation::linear;
  Series::Extension extension = Series::Extension::none;
};

/// Bad series input. what() reads `FILE: line N: ...` (a line of the file, counted from 1) or
/// `FILE: ...`; about_column() when the column choice is what is wrong (the scene key `column`).
class SeriesError : public std::runtime_error {
public:
  SeriesError(const std::string& message, bool about_column)
      : std::runtime_error(message), about_column_(about_column) {}
  bool about_column() const { return about_column_; }

private:
  bool about_column_;
};

/// Reads a series: a regular file of at most series_max_file_bytes; rows separated by commas or
/// by blanks (spaces, tabs), LF or CRLF line ends; blank lines and lines starting with '#' are
/// skipped. Throws SeriesError.
Series read_series_csv(const SeriesFile& source);
/// The same from the file's text; `source.file` names it in messages.
Series parse_series_csv(std::string_view text, const SeriesFile& source);
/// A two-column file (t, F) with the given interpolation and no extension.
Series read_series_csv(const std::filesystem::path& file, Series::Interpolation interpolation);

} // namespace coulomb2d
