// Rows: the summary fields are every number and boolean of `run --json`, and a row's CSV line and
// JSON line carry the same fields, in the same order, with the same text.
#include <gtest/gtest.h>

#include <set>

#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/rows.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

// The numbers and booleans of a summary, nested objects flattened with dots (settings left out).
void numeric_fields(const nlohmann::json& j, const std::string& prefix,
                    std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix + it.key();
    if (it->is_object() && name != "settings")
      numeric_fields(*it, name + ".", out);
    else if (it->is_number() || it->is_boolean() || it->is_null()) // null: a NaN number
      out.insert(name);
  }
}

// CSV fields of one line (quotes as csv_field writes them).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> f{""};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      f.back() += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      f.emplace_back();
    } else {
      f.back() += ch;
    }
  }
  return f;
}

TEST(SweepRows, SummaryFieldsAreEveryNumberAndBooleanOfTheRunSummary) {
  for (const char* model : {"exact", "xia"}) {
    Scratch d;
    std::string base = two_d_scene;
    base.replace(base.find("\"exact\""), 7, std::string("\"") + model + "\"");
    d.write("base.toml", base);
    const Sweep s =
        parse_sweep("scene = \"base.toml\"\n[[axis]]\nkey = \"system.mu_k\"\nvalues = [0.3]\n",
                    d.dir() / "s.toml");
    const PointResult p = evaluate(s, s.values(0));
    ASSERT_TRUE(p.summary) << p.message;
    std::set<std::string> want;
    numeric_fields(*p.summary, "", want);
    const std::set<std::string> got(summary_fields().begin(), summary_fields().end());
    EXPECT_EQ(got, want) << model;
    EXPECT_EQ(got.size(), summary_fields().size()) << "a field is listed twice";
  }
}

TEST(SweepRows, CsvAndJsonLinesCarryTheSameFields) {
  Scratch d;
  d.write("base.toml", one_d_scene);
  const Sweep s = parse_sweep(
      "scene = \"base.toml\"\n[[axis]]\nkeys = [\"system.mu_k\", \"system.mu_s\"]\nvalues = "
      "[0.2, 0.7]\n[[axis]]\nkey = \"forcing.x.Omega\"\nvalues = [0.7000000000000001]\n",
      d.dir() / "s.toml");
  const std::vector<std::string> cols = columns(s);
  EXPECT_EQ(split_csv(csv_header(s)), cols);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const PointResult p = evaluate(s, s.values(i));
    // A message with a comma, quotes and a non-ASCII byte survives both formats.
    const std::string msg = p.message + " a, \"b\" \xc3\xa9";
    const Row r = make_row(s, i, p.status, msg, p.summary ? &*p.summary : nullptr);
    const auto csv = split_csv(r.csv);
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(r.json);
    ASSERT_EQ(csv.size(), cols.size());
    ASSERT_EQ(j.size(), cols.size());
    std::size_t k = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++k) {
      EXPECT_EQ(it.key(), cols[k]);
    }
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const nlohmann::ordered_json& v = j.at(cols[c]);
      if (v.is_null())
        EXPECT_EQ(csv[c], "") << cols[c];
      else if (v.is_string())
        EXPECT_EQ(csv[c], v.get<std::string>()) << cols[c];
      else if (v.is_boolean())
        EXPECT_EQ(csv[c], v.get<bool>() ? "true" : "false") << cols[c];
      else
        EXPECT_EQ(csv[c], number_text(v.get<double>())) << cols[c];
    }
    EXPECT_EQ(r.csv.rfind(csv_identity(s, i), 0), 0u);
    EXPECT_EQ(r.json.rfind(json_identity(s, i), 0), 0u);
    EXPECT_EQ(j.at("message").get<std::string>(), p.message + " a, \"b\" \\xc3\\xa9");
  }
  // The axis value at round-trip precision.
  EXPECT_NE(make_row(s, 0, "finished", "", nullptr).csv.find(",0.7000000000000001,"),
            std::string::npos);
}

} // namespace
} // namespace coulomb2d::sweep::test
