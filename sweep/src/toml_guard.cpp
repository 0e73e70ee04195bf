// toml_guard (toml_guard.hpp): a small TOML lexer that tracks strings, comments, keys and
// values, enough to count key segments and nesting and to see where a string may start.
#include "toml_guard.hpp"

#include <vector>

namespace coulomb2d::sweep::detail {

std::optional<GuardFailure> toml_guard(std::string_view s) {
  enum class In { code, comment, basic, literal, ml_basic, ml_literal } in = In::code;
  enum class Mode { key, value } mode = Mode::key;
  std::vector<char> stack;  // 'A' an array, 'T' an inline table
  bool expect_start = true; // a string or a quoted key may start here
  bool header = false;      // inside a [table] or [[array]] header
  bool line_start = true;   // nothing but whitespace on this top-level line yet
  int segments = 1;         // segments of the key being read
  int line = 1, column = 1;
  std::size_t i = 0;
  if (s.substr(0, 3) == "\xEF\xBB\xBF") i = 3; // a UTF-8 byte order mark is fine
  if (s.substr(0, 2) == "\xFF\xFE" || s.substr(0, 2) == "\xFE\xFF")
    return GuardFailure{1, 1, "not valid TOML: a UTF-16 byte order mark; TOML files are UTF-8"};
  const auto fail = [&](std::string why) {
    return std::optional<GuardFailure>(GuardFailure{line, column, std::move(why)});
  };
  const auto step = [&] {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u == '\n') {
      ++line;
      column = 1;
    } else if ((u & 0xC0) != 0x80) {
      ++column;
    }
    ++i;
  };
  const auto at = [&](std::string_view what) { return s.substr(i, what.size()) == what; };
  const auto non_ascii = [&] { return i < s.size() && static_cast<unsigned char>(s[i]) >= 0x80; };
  const auto new_key = [&] {
    mode = Mode::key;
    segments = 1;
    expect_start = true;
  };
  while (i < s.size()) {
    const char ch = s[i];
    switch (in) {
    case In::code:
      if (non_ascii())
        return fail("not valid TOML: a non-ASCII character outside a string or comment");
      if (ch == '\n') {
        if (stack.empty()) {
          new_key();
          header = false;
          line_start = true;
        }
      } else if (ch == ' ' || ch == '\t' || ch == '\r') {
        // whitespace keeps the expectation
      } else if (ch == '#') {
        in = In::comment;
      } else if (ch == '"' || ch == '\'') {
        if (!expect_start)
          return fail("not valid TOML: a quote where no string or quoted key can start");
        const bool basic = ch == '"';
        if (at(basic ? "\"\"\"" : "'''")) {
          in = basic ? In::ml_basic : In::ml_literal;
          step();
          step();
        } else {
          in = basic ? In::basic : In::literal;
        }
        expect_start = false;
        line_start = false;
      } else if (mode == Mode::key) {
        if (ch == '.') {
          if (++segments > max_key_segments)
            return fail("a key with more than " + std::to_string(max_key_segments) +
                        " dotted segments");
          expect_start = true;
        } else if (ch == '=' && !header) {
          mode = Mode::value;
          expect_start = true;
        } else if (ch == '[' && (header || (stack.empty() && line_start))) {
          header = true; // `[` or the second `[` of `[[`
          expect_start = true;
        } else if (ch == ']' && header) {
          header = false;
          mode = Mode::value; // nothing but a comment may follow a header
          expect_start = false;
        } else {
          expect_start = false; // a bare key character
        }
        line_start = false;
      } else { // a value
        if (ch == '[' || ch == '{') {
          stack.push_back(ch == '[' ? 'A' : 'T');
          if (stack.size() > static_cast<std::size_t>(max_nesting))
            return fail("arrays and inline tables nested deeper than " +
                        std::to_string(max_nesting));
          if (ch == '{')
            new_key();
          else
            expect_start = true;
        } else if (ch == ']' || ch == '}') {
          if (!stack.empty()) stack.pop_back();
          expect_start = false;
        } else if (ch == ',') {
          if (!stack.empty() && stack.back() == 'T')
            new_key();
          else
            expect_start = true;
        } else {
          expect_start = false; // part of a number, boolean or date
        }
      }
      step();
      break;
    case In::comment:
      if (ch == '\n') {
        in = In::code;
        continue; // the newline is code
      }
      step();
      break;
    case In::basic:
      if (ch == '\\' && i + 1 < s.size())
        step();
      else if (ch == '"' || ch == '\n')
        in = In::code;
      step();
      break;
    case In::literal:
      if (ch == '\'' || ch == '\n') in = In::code;
      step();
      break;
    case In::ml_basic:
      if (ch == '\\') {
        step();
        bool line_ending = false;
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n')) {
          step();
          line_ending = true;
        }
        if (non_ascii())
          return fail("unsupported TOML: a non-ASCII character right after a backslash in a "
                      "multi-line string (escape it as \\uXXXX)");
        if (!line_ending && i < s.size()) step(); // the escaped character
      } else if (at("\"\"\"")) {
        while (i < s.size() && s[i] == '"') step();
        in = In::code;
      } else {
        step();
      }
      break;
    case In::ml_literal:
      if (at("'''")) {
        while (i < s.size() && s[i] == '\'') step();
        in = In::code;
      } else {
        step();
      }
      break;
    }
  }
  return std::nullopt;
}

} // namespace coulomb2d::sweep::detail
