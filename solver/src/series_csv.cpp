// A forcing time series from a CSV file (series_csv.hpp): the file's kind and size first, then
// its lines, a header when there is one, the column of F, and the samples' rules (Series).
#include "coulomb2d/series_csv.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>
#include <vector>

#include "coulomb2d/printable.hpp"

namespace coulomb2d {

namespace {

// What a path is when it is not a regular file (stat follows symbolic links), or why it is too
// big; nullopt for a regular file of at most series_max_file_bytes.
std::optional<std::string> refuse_unread(const std::filesystem::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0)
    return std::string("cannot read the series file: ") + std::strerror(errno);
  if (S_ISREG(st.st_mode)) {
    if (static_cast<std::size_t>(st.st_size) <= series_max_file_bytes) return std::nullopt;
    return "is " + std::to_string(st.st_size) + " bytes, larger than " +
           std::to_string(series_max_file_bytes >> 20) +
           " MiB; a series file may hold at most that";
  }
  if (S_ISDIR(st.st_mode)) return std::string("is a directory, not a CSV file");
  if (S_ISCHR(st.st_mode))
    return std::string("is a character device (such as /dev/zero), not a regular file");
  if (S_ISBLK(st.st_mode)) return std::string("is a block device, not a regular file");
  if (S_ISFIFO(st.st_mode)) return std::string("is a named pipe (FIFO), not a regular file");
  if (S_ISSOCK(st.st_mode)) return std::string("is a socket, not a regular file");
  return std::string("is not a regular file");
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// Fields separated by commas (each trimmed) when the line has a comma, else by runs of blanks.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> f;
  if (line.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      f.push_back(trim(line.substr(start, comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return f;
  }
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) f.push_back(line.substr(start, i - start));
  }
  return f;
}

// A decimal number, all of the field (std::from_chars: no locale, no hex; a leading '+' is
// allowed). Beyond the double range it is still a number (inf or 0, refused or kept later).
std::optional<double> number(std::string_view s) {
  if (!s.empty() && s[0] == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) return std::nullopt;
  }
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ptr != s.data() + s.size()) return std::nullopt;
  if (r.ec == std::errc::result_out_of_range) return std::strtod(std::string(s).c_str(), nullptr);
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

std::string join(const std::vector<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : ", ") + printable(w, 40);
  return s;
}

struct Row {
  std::size_t line;
  std::vector<double> values;
};

} // namespace

Series read_series_csv(const SeriesFile& src) {
  const std::string name = printable(src.file.string(), 4096);
  const auto fail = [&](const std::string& why) { return SeriesError(name + ": " + why, false); };
  // The file: regular, bounded, read at most one chunk past the bound (it may grow meanwhile).
  if (const auto why = refuse_unread(src.file)) throw fail(*why);
  std::ifstream in(src.file, std::ios::binary);
  if (!in) throw fail(std::string("cannot read the series file: ") + std::strerror(errno));
  std::string text;
  std::vector<char> buf(std::size_t{1} << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > series_max_file_bytes)
      throw fail("larger than " + std::to_string(series_max_file_bytes >> 20) +
                 " MiB; a series file may hold at most that");
  }
  if (in.bad()) throw fail(std::string("cannot read the series file: ") + std::strerror(errno));
  return parse_series_csv(text, src);
}

Series parse_series_csv(std::string_view file_text, const SeriesFile& src) {
  const std::string name = printable(src.file.string(), 4096);
  const auto fail = [&](const std::string& why, bool about_column = false) -> SeriesError {
    return SeriesError(name + ": " + why, about_column);
  };
  const auto fail_at = [&](std::size_t line, const std::string& why) -> SeriesError {
    return SeriesError(name + ": line " + std::to_string(line) + ": " + why, false);
  };
  if (file_text.size() > series_max_file_bytes)
    throw fail("larger than " + std::to_string(series_max_file_bytes >> 20) +
               " MiB; a series file may hold at most that");
  if (file_text.empty()) throw fail("is empty (0 bytes); a series file holds rows t,F");
  std::string_view text = file_text;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3); // a UTF-8 byte order mark

  // The lines: LF or CRLF. A CR without LF is refused, not read as one long line.
  std::vector<std::string> header;
  std::size_t header_line = 0;
  std::vector<Row> rows;
  std::size_t line_no = 0, columns = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    ++line_no;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (const auto cr = line.find('\r'); cr != std::string_view::npos)
      throw fail_at(line_no, "a carriage return (CR) without a line feed: the file has classic Mac "
                             "OS line ends (CR only); save it with LF or CRLF line ends");
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const auto f = fields(line);
    std::vector<double> values;
    std::vector<std::string> words;
    for (std::string_view w : f) {
      if (const auto v = number(w))
        values.push_back(*v);
      else
        words.emplace_back(w);
    }
    if (rows.empty() && header.empty() && values.empty()) { // a header: no field is a number
      header.assign(words.begin(), words.end());
      header_line = line_no;
      columns = f.size();
      continue;
    }
    if (!words.empty())
      throw fail_at(
          line_no,
          "not a row of numbers: '" + printable(line) + "' ('" + printable(words.front(), 40) +
              "' is not a number" +
              (rows.empty() && header.empty() ? "; a header line has no number in it" : "") +
              (line.find(';') != std::string_view::npos
                   ? "; fields are separated by commas or blanks, not ';'"
                   : "") +
              ")");
    if (columns == 0) columns = f.size();
    if (f.size() != columns)
      throw fail_at(line_no, std::to_string(f.size()) + " columns, but " +
                                 (header.empty() ? "the first row" : "the header") + " (line " +
                                 std::to_string(header.empty() ? rows.front().line : header_line) +
                                 ") has " + std::to_string(columns));
    if (rows.size() == series_max_rows)
      throw fail_at(line_no, "more than " + std::to_string(series_max_rows) +
                                 " data rows; a series may hold at most that");
    rows.push_back(Row{line_no, std::move(values)});
  }
  if (rows.empty())
    throw fail(header.empty()
                   ? "holds no data rows (only blank or comment lines)"
                   : "holds a header (line " + std::to_string(header_line) + ") but no data rows");
  if (columns < 2)
    throw fail("line " + std::to_string(rows.front().line) +
               ": one column; a series needs the time t and at least one column of F");

  // The column of F.
  std::size_t col = 0; // from 0; column 0 is the time
  const std::string numbers = "2 to " + std::to_string(columns);
  if (!src.column_name.empty()) {
    if (header.empty())
      throw fail("has no header line, so no column is named '" + printable(src.column_name, 40) +
                     "'; give the column by number (" + numbers + ")",
                 true);
    const auto it = std::find(header.begin(), header.end(), src.column_name);
    if (it == header.begin())
      throw fail("column '" + printable(src.column_name, 40) +
                     "' is the first column, the time; F is one of the others (" +
                     join({header.begin() + 1, header.end()}) + ")",
                 true);
    if (it == header.end())
      throw fail("no column is named '" + printable(src.column_name, 40) + "' (the header, line " +
                     std::to_string(header_line) + ", names: " + join(header) + ")",
                 true);
    col = static_cast<std::size_t>(it - header.begin());
  } else if (src.column_number != 0) {
    if (src.column_number == 1) throw fail("column 1 is the time; F is in column " + numbers, true);
    if (src.column_number < 1 || static_cast<std::size_t>(src.column_number) > columns)
      throw fail("has " + std::to_string(columns) + " columns; column " +
                     std::to_string(src.column_number) + " does not exist (F is in column " +
                     numbers + ")",
                 true);
    col = static_cast<std::size_t>(src.column_number) - 1;
  } else if (columns == 2) {
    col = 1;
  } else {
    throw fail("has " + std::to_string(columns) + " columns" +
                   (header.empty() ? "" : " (" + join(header) + ")") +
                   "; say which one holds F, by header name or by number (" + numbers + ")",
               true);
  }

  std::vector<double> t, F;
  t.reserve(rows.size());
  F.reserve(rows.size());
  for (const Row& r : rows) {
    t.push_back(r.values[0]);
    F.push_back(r.values[col]);
  }
  if (const auto p = Series::problem(t, F, src.interpolation)) {
    if (rows.size() < 2) throw fail_at(rows.front().line, "a single data row; " + p->why);
    throw fail_at(rows[p->index].line, p->why);
  }
  return Series(std::move(t), std::move(F), src.interpolation, src.extension);
}

Series read_series_csv(const std::filesystem::path& file, Series::Interpolation interpolation) {
  SeriesFile src;
  src.file = file;
  src.interpolation = interpolation;
  return read_series_csv(src);
}

} // namespace coulomb2d
