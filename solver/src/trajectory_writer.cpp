// TrajectoryCsvWriter (trajectory_writer.hpp): buffered stdio, one fprintf per row.
#include "coulomb2d/trajectory_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace coulomb2d {

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::filesystem::path& file, bool event_column)
    : file_(file), f_(std::fopen(file.c_str(), "w"), &std::fclose), event_column_(event_column) {
  if (!f_) throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  std::setvbuf(f_.get(), nullptr, _IOFBF, 1 << 20);
  std::fputs(event_column_ ? "t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode,event\n"
                           : "t,x,y,vx,vy,F_mu_x,F_mu_y,theta,mode\n",
             f_.get());
}

TrajectoryCsvWriter::~TrajectoryCsvWriter() = default; // (unique_ptr's fclose)

void TrajectoryCsvWriter::write(const Sample& s, bool event) {
  if (!f_) return;
  int n = std::fprintf(f_.get(), "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d", s.t,
                       s.state[ix], s.state[iy], s.state[ivx], s.state[ivy], s.friction.x,
                       s.friction.y, s.theta, static_cast<int>(s.mode));
  if (n >= 0)
    n = event_column_ ? std::fprintf(f_.get(), ",%d\n", event ? 1 : 0) : std::fputc('\n', f_.get());
  if (n < 0) failed_ = true;
  ++rows_;
}

SampleSink TrajectoryCsvWriter::sink() {
  return [this](const Sample& s) { write(s); };
}

void TrajectoryCsvWriter::close() {
  if (!f_) return;
  const bool bad = failed_ || std::ferror(f_.get()) != 0;
  FILE* f = f_.release();
  const bool close_failed = std::fclose(f) != 0;
  if (bad || close_failed)
    throw std::runtime_error("error writing " + file_.string() + ": " + std::strerror(errno));
}

} // namespace coulomb2d
