#pragma once
// A scan of TOML text before toml++ 3.3.0 parses it: refuses the inputs on which that library
// crashes or reaches undefined behaviour, so that a hostile sweep file is an error, not a crash.
//  - a dotted key or table header with thousands of segments: toml++ recurses once per segment
//    and overflows the stack (measured: a key of 100 000 segments crashes it; 30 000 do not);
//  - a non-ASCII byte outside strings and comments, or right after a backslash (and its
//    whitespace) in a multi-line basic string: toml++ reaches __builtin_unreachable() while it
//    classifies the code point (marzer/tomlplusplus#190, #295; the scene reader guards the same);
//  - a quote that cannot start a string or a quoted key (e.g. `0.4"x"`): invalid TOML anyway,
//    and the place where toml++'s lexer takes the byte after it as one of the cases above.
// Valid TOML passes unless a key has more than max_key_segments segments, or arrays and inline
// tables nest deeper than max_nesting.
#include <optional>
#include <string>
#include <string_view>

namespace coulomb2d::sweep::detail {

inline constexpr int max_key_segments = 64;
inline constexpr int max_nesting = 64;

struct GuardFailure {
  int line = 1;
  int column = 1;
  std::string why;
};

/// nullopt when toml++ may parse the text; else where and why not.
std::optional<GuardFailure> toml_guard(std::string_view text);

} // namespace coulomb2d::sweep::detail
