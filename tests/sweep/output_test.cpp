// The output of a sweep: the same bytes for any thread count and any shard split concatenated;
// --resume after an interruption (rows early in the pending file, partial trailing lines) gives
// the same bytes as an uninterrupted run; an output of another sweep is refused.
#include <gtest/gtest.h>

#include <fstream>

#include "coulomb2d/sweep/point.hpp"
#include "coulomb2d/sweep/run_sweep.hpp"
#include "helpers.hpp"

namespace coulomb2d::sweep::test {
namespace {

// 12 points of the 2-D elliptic oscillator (event-driven solver: points of unequal cost), one of
// them invalid (mu_k above mu_s).
Sweep twelve(const Scratch& d, const std::string& mu_values = "0.1, 0.3, 0.6") {
  d.write("base.toml", std::string(two_d_scene) + "");
  return parse_sweep("scene = \"base.toml\"\n[[axis]]\nkey = \"forcing.phase_difference\"\n"
                     "from = 0\nto = 1.5707963267948966\ncount = 4\n[[axis]]\nkeys = "
                     "[\"system.mu_k\"]\nvalues = [" +
                         mu_values + "]\n",
                     d.dir() / "s.toml");
}

struct Bytes {
  std::string csv, jsonl;
  bool operator==(const Bytes&) const = default;
};

Bytes run(const Sweep& s, const fs::path& stem, unsigned threads, Shard shard = {},
          OpenMode mode = OpenMode::create) {
  SweepJob job;
  job.stem = stem;
  job.threads = threads;
  job.shard = shard;
  job.mode = mode;
  const SweepReport r = run_sweep(s, job);
  EXPECT_FALSE(fs::exists(r.paths.pending)) << "the pending file outlived a finished sweep";
  return {read(r.paths.csv), read(r.paths.jsonl)};
}

TEST(SweepOutput, BitIdenticalForAnyThreadCountAndShardSplit) {
  Scratch d;
  const Sweep s = twelve(d);
  const Bytes one = run(s, d.dir() / "t1", 1);
  EXPECT_EQ(std::count(one.csv.begin(), one.csv.end(), '\n'), 13); // header + 12 rows
  EXPECT_EQ(std::count(one.jsonl.begin(), one.jsonl.end(), '\n'), 12);
  EXPECT_NE(one.csv.find(",invalid,system.mu_s = 0.3: must be"), std::string::npos)
      << "the invalid point vanished";
  EXPECT_EQ(run(s, d.dir() / "t3", 3), one);
  EXPECT_EQ(run(s, d.dir() / "t12", 12), one);
  for (std::size_t n : {2u, 3u, 5u, 12u}) {
    Bytes cat;
    for (std::size_t i = 0; i < n; ++i) {
      const Bytes part = run(s, d.dir() / ("shard" + std::to_string(i)), 2, Shard{i, n});
      // Every shard's CSV has the header; the concatenation keeps the first one.
      cat.csv += i == 0 ? part.csv : part.csv.substr(part.csv.find('\n') + 1);
      cat.jsonl += part.jsonl;
      fs::remove(d.dir() / ("shard" + std::to_string(i) + ".csv"));
      fs::remove(d.dir() / ("shard" + std::to_string(i) + ".jsonl"));
    }
    EXPECT_EQ(cat, one) << n << " shards";
  }
}

TEST(SweepOutput, ShardsAreContiguousBlocksCoveringEveryPointOnce) {
  for (std::size_t points : {0u, 1u, 7u, 12u, 1000u})
    for (std::size_t n : {1u, 2u, 3u, 7u, 13u}) {
      std::size_t next = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Shard s{i, n};
        EXPECT_EQ(s.begin(points), next);
        EXPECT_GE(s.end(points), s.begin(points));
        EXPECT_LE(s.end(points) - s.begin(points), points / n + 1);
        next = s.end(points);
      }
      EXPECT_EQ(next, points);
    }
  EXPECT_EQ(parse_shard("2/5").i, 2u);
  for (const char* bad : {"5/5", "1", "-1/3", "1/0", "a/b", "1/3x", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(SweepOutput, ResumeAfterAnInterruptionGivesTheUninterruptedBytes) {
  Scratch d;
  const Sweep s = twelve(d);
  const Bytes want = run(s, d.dir() / "full", 2);
  const fs::path stem = d.dir() / "cut";
  {
    // Points 0, 1, 2 reached the files; 5 and 7 finished early and wait in the pending file;
    // then the process dies (no finish()).
    SweepOutput out(s, stem, 0, s.size(), OpenMode::create);
    for (std::size_t i : {5u, 0u, 7u, 1u, 2u}) out.add(evaluate_row(s, i));
    EXPECT_EQ(out.todo(), (std::vector<std::size_t>{3, 4, 6, 8, 9, 10, 11}));
  }
  const OutputPaths p = output_paths(stem);
  EXPECT_TRUE(fs::exists(p.pending));
  // Killed mid-line: a partial row in each file, and a partial pending line.
  std::ofstream(p.csv, std::ios::app) << "3,1,0,0.5235987755982988,0.1,fini";
  std::ofstream(p.jsonl, std::ios::app) << "{\"index\":3,\"i0\":1";
  std::ofstream(p.pending, std::ios::app) << "{\"index\":9,\"i0\":3,";
  SweepJob job;
  job.stem = stem;
  job.threads = 2;
  job.mode = OpenMode::resume;
  const SweepReport r = run_sweep(s, job);
  EXPECT_EQ(r.resumed, 5u);
  EXPECT_EQ(r.computed, 7u);
  EXPECT_EQ((Bytes{read(p.csv), read(p.jsonl)}), want);
  EXPECT_FALSE(fs::exists(p.pending));
  // Resuming a finished sweep computes nothing and changes nothing.
  const SweepReport again = run_sweep(s, job);
  EXPECT_EQ(again.computed, 0u);
  EXPECT_EQ((Bytes{read(p.csv), read(p.jsonl)}), want);
  EXPECT_EQ(again.statuses.at("finished") + again.statuses.at("invalid"), 12u);
}

TEST(SweepOutput, AFileOneRowLongerThanTheOtherIsCutToTheRowsBothHold) {
  Scratch d;
  const Sweep s = twelve(d);
  const Bytes want = run(s, d.dir() / "full", 1);
  const fs::path stem = d.dir() / "cut";
  {
    SweepOutput out(s, stem, 0, s.size(), OpenMode::create);
    for (std::size_t i = 0; i < 4; ++i) out.add(evaluate_row(s, i));
  }
  // The CSV got row 4, the JSON lines file did not (killed between the two writes).
  const OutputPaths p = output_paths(stem);
  std::ofstream(p.csv, std::ios::app) << evaluate_row(s, 4).csv << '\n';
  SweepJob job;
  job.stem = stem;
  job.mode = OpenMode::resume;
  EXPECT_EQ(run_sweep(s, job).resumed, 4u);
  EXPECT_EQ((Bytes{read(p.csv), read(p.jsonl)}), want);
}

TEST(SweepOutput, AnOutputOfAnotherSweepOrAnExistingOneIsRefused) {
  Scratch d;
  const Sweep s = twelve(d);
  const fs::path stem = d.dir() / "out";
  run(s, stem, 2);
  SweepJob job;
  job.stem = stem;
  EXPECT_THROW(run_sweep(s, job), OutputError); // create: exists
  job.mode = OpenMode::resume;
  const Sweep other = twelve(d, "0.1, 0.35, 0.6"); // same columns, other values
  try {
    run_sweep(other, job);
    FAIL() << "resumed another sweep's output";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not point 1 of this sweep"), std::string::npos)
        << e.what();
  }
  job.mode = OpenMode::overwrite;
  run_sweep(other, job);
  EXPECT_NE(read(output_paths(stem).csv).find(",0.35,"), std::string::npos);
}

} // namespace
} // namespace coulomb2d::sweep::test
