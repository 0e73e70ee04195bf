// The output files of a sweep (output.hpp).
#include "coulomb2d/sweep/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace coulomb2d::sweep {

namespace fs = std::filesystem;

OutputPaths output_paths(const fs::path& stem) {
  fs::path s = stem;
  if (s.extension() == ".csv" || s.extension() == ".jsonl") s.replace_extension();
  return {s.string() + ".csv", s.string() + ".jsonl", s.string() + ".pending"};
}

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

[[noreturn]] void io_error(const fs::path& f, const std::string& what) {
  throw OutputError(f.string() + ": " + what + ": " + std::strerror(errno));
}

std::string read_all(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  if (!in) io_error(f, "cannot read it");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The complete lines of a file's text (a trailing partial line is left out), and the byte
// length they take.
struct Lines {
  std::vector<std::string_view> lines;
  std::vector<std::size_t> end; // byte offset after each line's newline
};
Lines complete_lines(std::string_view text) {
  Lines l;
  std::size_t from = 0;
  for (std::size_t nl; (nl = text.find('\n', from)) != std::string_view::npos; from = nl + 1) {
    l.lines.push_back(text.substr(from, nl - from));
    l.end.push_back(nl + 1);
  }
  return l;
}

bool starts_with(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

int open_append(const fs::path& f) {
  const int fd = ::open(f.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) io_error(f, "cannot open it for writing");
  return fd;
}

void cut(const fs::path& f, std::size_t bytes) {
  if (::truncate(f.c_str(), static_cast<off_t>(bytes)) != 0) io_error(f, "cannot truncate it");
}

} // namespace

SweepOutput::SweepOutput(const Sweep& sweep, const fs::path& stem, std::size_t begin,
                         std::size_t end, OpenMode mode)
    : sweep_(sweep), paths_(output_paths(stem)), begin_(begin), end_(end), next_(begin) {
  std::error_code ec;
  const bool csv_there = fs::exists(paths_.csv, ec), jsonl_there = fs::exists(paths_.jsonl, ec);
  if (mode == OpenMode::create && (csv_there || jsonl_there))
    throw OutputError((csv_there ? paths_.csv : paths_.jsonl).string() +
                      ": exists; pass --resume to continue that sweep, or --overwrite to replace "
                      "it");
  const std::string header = csv_header(sweep_);
  std::size_t n = 0; // rows both files hold
  if (mode == OpenMode::resume && (csv_there || jsonl_there)) {
    const std::string csv = csv_there ? read_all(paths_.csv) : std::string();
    const std::string jsonl = jsonl_there ? read_all(paths_.jsonl) : std::string();
    const Lines c = complete_lines(csv), j = complete_lines(jsonl);
    if (!c.lines.empty() && c.lines[0] != header)
      throw OutputError(paths_.csv.string() +
                        ": its header is not this sweep's columns (another sweep file wrote it); "
                        "--resume continues the same sweep only");
    const std::size_t n_csv = c.lines.empty() ? 0 : c.lines.size() - 1;
    const auto check = [&](const fs::path& f, std::size_t k, std::string_view line,
                           const std::string& identity) {
      if (begin_ + k >= end_ || !starts_with(line, identity))
        throw OutputError(f.string() + ": row " + std::to_string(k + 1) + " is not point " +
                          std::to_string(begin_ + k) +
                          " of this sweep (index and axis values differ: the sweep file or the "
                          "--shard changed); --resume continues the same sweep only");
    };
    for (std::size_t k = 0; k < n_csv; ++k)
      check(paths_.csv, k, c.lines[k + 1], csv_identity(sweep_, begin_ + k));
    for (std::size_t k = 0; k < j.lines.size(); ++k)
      check(paths_.jsonl, k, j.lines[k], json_identity(sweep_, begin_ + k));
    n = std::min(n_csv, j.lines.size());
    // Cut both to the rows they share (and the CSV header), dropping partial lines.
    if (csv_there) cut(paths_.csv, c.lines.empty() ? 0 : c.end[n]);
    if (jsonl_there) cut(paths_.jsonl, n == 0 ? 0 : j.end[n - 1]);
    next_ = begin_ + n;
    resumed_ = n;
    // Rows that had arrived early.
    if (fs::exists(paths_.pending, ec)) {
      const std::string pending = read_all(paths_.pending);
      const Lines p = complete_lines(pending);
      for (std::string_view line : p.lines) {
        const std::size_t tab = line.find('\t');
        if (tab == std::string_view::npos) continue;
        Row r;
        r.json = std::string(line.substr(0, tab));
        r.csv = std::string(line.substr(tab + 1));
        try {
          r.index = nlohmann::json::parse(r.json).at("index").get<std::size_t>();
        } catch (const std::exception&) {
          continue; // not a row: the pending file is a cache, never trusted blindly
        }
        if (r.index < next_ || r.index >= end_ || early_.count(r.index) ||
            !starts_with(r.json, json_identity(sweep_, r.index)) ||
            !starts_with(r.csv, csv_identity(sweep_, r.index)))
          continue;
        early_.emplace(r.index, std::move(r));
      }
      cut(paths_.pending, p.end.empty() ? 0 : p.end.back());
      resumed_ += early_.size();
    }
  } else {
    for (const fs::path& f : {paths_.csv, paths_.jsonl, paths_.pending}) {
      fs::remove(f, ec);
      if (ec) throw OutputError(f.string() + ": cannot replace it: " + ec.message());
    }
  }
  csv_fd_ = open_append(paths_.csv);
  jsonl_fd_ = open_append(paths_.jsonl);
  pending_fd_ = open_append(paths_.pending);
  if (::lseek(csv_fd_, 0, SEEK_END) == 0) append(csv_fd_, paths_.csv, header);
  last_sync_ = now();
  // Pending rows that are next in order now.
  while (!early_.empty() && early_.begin()->first == next_) {
    const Row r = early_.begin()->second;
    early_.erase(early_.begin());
    write_in_order(r);
  }
  sync(true);
}

SweepOutput::~SweepOutput() {
  for (int fd : {csv_fd_, jsonl_fd_, pending_fd_})
    if (fd >= 0) ::close(fd);
}

std::vector<std::size_t> SweepOutput::todo() const {
  std::lock_guard lock(mutex_);
  std::vector<std::size_t> t;
  for (std::size_t i = next_; i < end_; ++i)
    if (!early_.count(i)) t.push_back(i);
  return t;
}

void SweepOutput::append(int fd, const fs::path& f, const std::string& line) {
  // One write() per complete line: a killed process leaves whole lines behind.
  const std::string text = line + '\n';
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) io_error(f, "cannot write it");
    done += static_cast<std::size_t>(w);
  }
}

void SweepOutput::write_in_order(const Row& r) {
  append(csv_fd_, paths_.csv, r.csv);
  append(jsonl_fd_, paths_.jsonl, r.json);
  ++next_;
}

void SweepOutput::sync(bool force) {
  const double t = now();
  if (!force && t - last_sync_ < 1.0) return;
  for (int fd : {csv_fd_, jsonl_fd_, pending_fd_}) ::fdatasync(fd);
  last_sync_ = t;
}

void SweepOutput::add(const Row& r) {
  std::lock_guard lock(mutex_);
  if (r.index < next_ || r.index >= end_ || early_.count(r.index))
    throw std::logic_error("SweepOutput::add: row " + std::to_string(r.index) + " is not expected");
  if (r.index != next_) {
    append(pending_fd_, paths_.pending, r.json + '\t' + r.csv);
    early_.emplace(r.index, r);
  } else {
    write_in_order(r);
    while (!early_.empty() && early_.begin()->first == next_) {
      write_in_order(early_.begin()->second);
      early_.erase(early_.begin());
    }
  }
  sync(false);
}

void SweepOutput::finish() {
  std::lock_guard lock(mutex_);
  if (next_ != end_)
    throw OutputError(paths_.csv.string() + ": " + std::to_string(end_ - next_) +
                      " rows are missing");
  sync(true);
  ::close(pending_fd_);
  pending_fd_ = -1;
  std::error_code ec;
  fs::remove(paths_.pending, ec);
}

} // namespace coulomb2d::sweep
