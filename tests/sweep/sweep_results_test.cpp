// Run keys, order, shards and the results.csv format.

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/sweep/sweep_results.hpp"
#include "support/thrown_error.hpp"

namespace fleet {
namespace {

RunResult resultRow(const std::string& world, std::vector<std::string> values, double makespan,
                    const std::string& status = "ok", int contacts = 0) {
  RunResult r;
  r.run = {world, std::move(values)};
  r.status = status;
  r.makespan = makespan;
  r.pathLength = 1.0 / 3.0;
  r.robotRobotContacts = contacts;
  r.expansions = 12345678901ull;
  return r;
}

TEST(SweepResults, KeysAndOrder) {
  const SweepRun a{"w", {"2", "x"}}, b{"w", {"10", "x"}}, c{"v", {"99", "x"}};
  EXPECT_EQ(runKey(a, {"p.a", "p.b"}), "w|p.a=2|p.b=x");
  EXPECT_TRUE(runLess(a, b));
  EXPECT_TRUE(runLess(c, a));
}

TEST(SweepResults, ShardsAreDisjointAndCoverEverything) {
  std::vector<SweepRun> runs;
  for (int i = 0; i < 7; ++i) runs.push_back({"w", {std::to_string(i)}});
  std::set<std::string> seen;
  std::size_t total = 0;
  for (int k = 1; k <= 3; ++k) {
    for (const SweepRun& r : shardRuns(runs, parseShard(std::to_string(k) + "/3"))) {
      seen.insert(r.values[0]);
      ++total;
    }
  }
  EXPECT_EQ(total, 7u);
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_THROW(parseShard("0/2"), InputError);
  EXPECT_THROW(parseShard("3/2"), InputError);
  EXPECT_THROW(parseShard("1-2"), InputError);
}

TEST(SweepResults, CsvRoundTripsAndDropsTornLines) {
  const std::vector<std::string> names{"weights.turn"};
  const std::string path = ::testing::TempDir() + "sweep_results_roundtrip.csv";
  const RunResult a = resultRow("a,b \"quoted\"", {"0.5"}, 21.25);
  const RunResult b = resultRow("w", {"1"}, 1e-7, "timeout");
  std::string full = resultsLine(b);
  {
    std::ofstream out(path, std::ios::binary);
    out << resultsHeader(names) << "\n" << resultsLine(a) << full.substr(0, full.size() / 2);
  }
  const ResultsFile f = readResults(path, resultsHeader(names));
  ASSERT_EQ(f.rows.size(), 1u);
  EXPECT_EQ(f.tornLines, 1u);
  EXPECT_EQ(resultsLine(f.rows[0]), resultsLine(a));
  EXPECT_THROW(readResults(path, resultsHeader({"other"})), InputError);
  std::remove(path.c_str());
}

TEST(SweepResults, PrintableTextEscapesControlBytesAndBadUtf8) {
  EXPECT_EQ(printableText("plain, é ü"), "plain, é ü");
  EXPECT_EQ(printableText(std::string("a\0b\x01\x7f", 5)), "a\\x00b\\x01\\x7f");
  EXPECT_EQ(printableText("\xff\xfe ok \xc3"), "\\xff\\xfe ok \\xc3");
  EXPECT_EQ(printableText("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a UTF-16 surrogate
  EXPECT_EQ(printableText("back\\slash"), "back\\\\slash");
  EXPECT_EQ(printableText("abcdefgh", 3), "abc...");
}

// results.csv of one parameter with a good row, then `bad` as line 3, then another good row
std::string corruptResults(const std::string& name, const std::string& bad) {
  const std::string path = ::testing::TempDir() + std::to_string(getpid()) + "_" + name;
  std::ofstream out(path, std::ios::binary);
  out << resultsHeader({"weights.turn"}) << "\n"
      << resultsLine(resultRow("w", {"0"}, 3)) << bad << "\n"
      << resultsLine(resultRow("w", {"2"}, 4));
  return path;
}

std::string strictError(const std::string& path) {
  return testing::thrownError([&] { readResults(path, resultsHeader({"weights.turn"}), true); });
}

TEST(SweepResults, StrictReadingLocatesCorruptRowsAndEscapesBytes) {
  const std::string binary =
      corruptResults("sweep_results_binary.csv", std::string("w,1,ok,3\0\x89PNG\x1b[2J", 17));
  // tolerant (resume): the row is dropped and counted
  const ResultsFile tolerant = readResults(binary, resultsHeader({"weights.turn"}));
  EXPECT_EQ(tolerant.rows.size(), 2u);
  EXPECT_EQ(tolerant.tornLines, 1u);
  // strict (merge): an error at line 3, column 9 (the NUL), every unprintable byte escaped
  const std::string e = strictError(binary);
  EXPECT_EQ(e.rfind(binary + ":3:9: unprintable byte in \"w,1,ok,3\\x00\\x89PNG\\x1b[2J\"", 0), 0u)
      << e;
  for (const char c : e) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20) << e;
  // a bad number: at the column where its field starts
  const std::string number =
      corruptResults("sweep_results_number.csv", "w,1,ok,3.5,2,0,x1,0,0,0,17");
  EXPECT_EQ(strictError(number),
            number + ":3:16: performance_index: expected a number, found \"x1\"");
  const std::string fields = corruptResults("sweep_results_fields.csv", "w,1,ok");
  EXPECT_EQ(strictError(fields), fields + ":3:1: has 3 fields, expected 11");
  // a header of garbage: line 1, from the first byte that differs
  const std::string header = corruptResults("sweep_results_header.csv", "");
  std::ofstream(header, std::ios::binary) << "worl\x01\xfe\n";
  try {
    readResults(header, resultsHeader({"weights.turn"}));
    ADD_FAILURE();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what())
                  .rfind(header + ":1:5: written by a different sweep or "
                                  "corrupt (header \"worl\\x01\\xfe\"",
                         0),
              0u)
        << error.what();
  }
  // an unterminated last line (a killed shard) is still only dropped
  const std::string torn = corruptResults("sweep_results_torn.csv", "");
  std::ofstream(torn, std::ios::binary) << resultsHeader({"weights.turn"}) << "\n"
                                        << resultsLine(resultRow("w", {"0"}, 3)) << "w,1,o";
  EXPECT_EQ(readResults(torn, resultsHeader({"weights.turn"}), true).tornLines, 1u);
  for (const std::string& p : {binary, number, fields, header, torn}) std::remove(p.c_str());
}

}  // namespace
}  // namespace fleet
