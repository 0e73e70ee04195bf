#pragma once
// A TOML lexer that runs before toml++ sees a scene: it finds what toml++ 3.3.0 cannot take
// safely (see toml_guard.cpp) and bounds the nesting depth. Internal to the scene reader.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace coulomb2d::detail {

struct TomlPlace {
  std::size_t line = 1;
  std::size_t column = 1; ///< in code points, as toml++ counts them
};

struct TomlScan {
  /// Set when the text must not reach toml++ at all: the reason, for a "(syntax)" message.
  std::optional<std::string> refusal;
  TomlPlace refusal_at;
  /// Set when the lexer met text that is not TOML (an ordinary syntax error, ASCII only from
  /// there to the end of its line): toml++ may see text up to `parse_length` only, and must
  /// refuse it there; `anomaly` says what the lexer saw, for the case that toml++ does not.
  std::optional<std::string> anomaly;
  TomlPlace anomaly_at;
  std::size_t parse_length = 0; ///< the whole text when there is no anomaly
};

/// Lexes `text` as TOML 1.0 (strings of all four kinds, comments, keys, table headers, arrays,
/// inline tables, bare values). `max_depth` bounds the key path length plus array nesting
/// (`a.b.c = [[1]]` has depth 5).
TomlScan scan_toml(std::string_view text, int max_depth);

} // namespace coulomb2d::detail
