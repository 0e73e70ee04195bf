// The corpus of invalid scene files, tests/scene/invalid/ with its MANIFEST.tsv
// (file <TAB> expected key <TAB> expected part of the message): every file is refused with a
// SceneError whose message names the file path, the key and what is allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "coulomb2d/scene_file.hpp"

namespace c2 = coulomb2d;
namespace fs = std::filesystem;

namespace {

const fs::path corpus = fs::path(COULOMB2D_TEST_DATA) / "scene" / "invalid";

struct Entry {
  std::string file, key, substring;
};

std::vector<Entry> manifest() {
  std::vector<Entry> entries;
  std::ifstream in(corpus / "MANIFEST.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Entry e;
    std::getline(fields, e.file, '\t');
    std::getline(fields, e.key, '\t');
    std::getline(fields, e.substring);
    entries.push_back(e);
  }
  return entries;
}

} // namespace

TEST(InvalidCorpus, ManifestCoversTheCorpus) {
  const auto entries = manifest();
  EXPECT_GE(entries.size(), 35u);
  std::set<std::string> listed;
  for (const Entry& e : entries) {
    EXPECT_TRUE(listed.insert(e.file).second) << "listed twice: " << e.file;
    EXPECT_FALSE(e.key.empty()) << e.file;
    EXPECT_FALSE(e.substring.empty()) << e.file;
    EXPECT_TRUE(fs::exists(corpus / e.file)) << "listed but missing: " << e.file;
  }
  for (const auto& f : fs::directory_iterator(corpus)) {
    const std::string name = f.path().filename().string();
    if (name == "MANIFEST.tsv" || name == "README.md") continue;
    EXPECT_TRUE(listed.count(name)) << "not in MANIFEST.tsv: " << name;
  }
}

TEST(InvalidCorpus, EveryFileIsRefused) {
  for (const Entry& e : manifest()) {
    const std::string path = (corpus / e.file).string();
    SCOPED_TRACE(e.file);
    try {
      c2::read_scene(path);
      ADD_FAILURE() << "accepted: " << e.file;
    } catch (const c2::SceneError& err) {
      const std::string what = err.what();
      EXPECT_EQ(err.file(), path);
      EXPECT_EQ(err.key(), e.key) << what;
      EXPECT_NE(what.find(path), std::string::npos) << what;
      EXPECT_NE(what.find(e.key), std::string::npos) << what;
      EXPECT_NE(what.find(e.substring), std::string::npos) << what;
      // Bad bytes from the file never reach the terminal raw.
      for (char ch : what)
        EXPECT_TRUE(static_cast<unsigned char>(ch) >= 0x20 && static_cast<unsigned char>(ch) < 0x7f)
            << what;
    } catch (const std::exception& other) {
      ADD_FAILURE() << "not a SceneError: " << other.what();
    }
  }
}

TEST(InvalidCorpus, MissingFile) {
  const std::string path = (corpus / "does-not-exist.toml").string();
  try {
    c2::read_scene(path);
    FAIL();
  } catch (const c2::SceneError& err) {
    EXPECT_EQ(err.key(), "(file)");
    EXPECT_NE(std::string(err.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("No such file"), std::string::npos) << err.what();
  }
}

// The parser must not depend on reading the file itself: the same text through parse_scene, under
// the same name (a series path is relative to the scene's folder), gives the same key.
TEST(InvalidCorpus, ParseSceneAgrees) {
  for (const Entry& e : manifest()) {
    std::ifstream in(corpus / e.file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (text.str().size() > c2::scene_max_file_bytes) continue; // refused by read_scene only
    try {
      c2::parse_scene(text.str(), corpus / e.file);
      ADD_FAILURE() << "accepted: " << e.file;
    } catch (const c2::SceneError& err) {
      EXPECT_EQ(err.key(), e.key) << e.file;
    }
  }
}
