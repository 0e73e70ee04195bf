// The identity of a process and the proof that it is dead (process_identity.hpp).
#include "process_identity.hpp"

#include <unistd.h>

#include <climits>
#include <fstream>
#include <sstream>

namespace coulomb2d::outputs::detail {

namespace {

std::string first_line(const char* file) {
  std::ifstream f(file);
  std::string line;
  std::getline(f, line);
  return line;
}

std::string link_target(const char* link) {
  char buf[PATH_MAX];
  const ssize_t n = ::readlink(link, buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

} // namespace

std::optional<unsigned long long> start_time_of(long long pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!f || !std::getline(f, text)) return std::nullopt;
  // "PID (COMM) STATE PPID ...": COMM may hold spaces and parentheses; fields resume after the
  // last ')'. The start time is field 22, i.e. the 20th after COMM.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream rest(text.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 21; ++i) rest >> field;
  unsigned long long start = 0;
  if (!(rest >> start)) return std::nullopt;
  return start;
}

ProcessIdentity self_identity() {
  ProcessIdentity p;
  p.pid = ::getpid();
  p.start_time = start_time_of(p.pid).value_or(0);
  p.boot_id = first_line("/proc/sys/kernel/random/boot_id");
  p.pid_namespace = link_target("/proc/self/ns/pid");
  return p;
}

std::string to_text(const ProcessIdentity& p) {
  return "pid " + std::to_string(p.pid) + "\nstart " + std::to_string(p.start_time) + "\nboot " +
         p.boot_id + "\nns " + p.pid_namespace + "\n";
}

std::optional<ProcessIdentity> parse_identity(const std::string& text) {
  std::istringstream in(text);
  ProcessIdentity p;
  std::string key;
  int seen = 0;
  while (in >> key) {
    if (key == "pid" && in >> p.pid)
      seen |= 1;
    else if (key == "start" && in >> p.start_time)
      seen |= 2;
    else if (key == "boot" && in >> p.boot_id)
      seen |= 4;
    else if (key == "ns" && in >> p.pid_namespace)
      seen |= 8;
    else
      return std::nullopt;
  }
  if (seen != 15 || p.pid <= 0) return std::nullopt;
  return p;
}

bool provably_dead(const ProcessIdentity& who) {
  const ProcessIdentity me = self_identity();
  if (me.boot_id.empty() || who.boot_id.empty()) return false;
  if (who.boot_id != me.boot_id) return true; // every process of an earlier boot is gone
  if (me.pid_namespace.empty() || who.pid_namespace != me.pid_namespace) return false;
  if (who.pid == me.pid) return who.start_time != me.start_time;
  const auto start = start_time_of(who.pid);
  return !start || *start != who.start_time;
}

} // namespace coulomb2d::outputs::detail
