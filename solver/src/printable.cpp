// printable(): see coulomb2d/printable.hpp.
#include "coulomb2d/printable.hpp"

namespace coulomb2d {

std::string printable(std::string_view text, std::size_t max_len) {
  std::string s;
  for (char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x20 && u < 0x7f) {
      s += ch;
    } else {
      constexpr char hex[] = "0123456789abcdef";
      s += "\\x";
      s += hex[u >> 4];
      s += hex[u & 15];
    }
    if (s.size() >= max_len) {
      s += "...";
      break;
    }
  }
  return s;
}

} // namespace coulomb2d
