// The instruction corpus: it loads, its expectations name what its sites have, and the
// offline planner's standing on it, judged by the verifier's count of the work, does not
// get worse (issue 17 raises it; the floor below is what was measured when the corpus
// was written, before the reader changed).

#include "rehearsal/corpus.hpp"

#include <fstream>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "site/site_loader.hpp"

namespace tandem::rehearsal {
namespace {

using ::testing::HasSubstr;

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(Corpus, LoadsWithEveryCategoryAtLeastFifteenEntries) {
  const CorpusLoadResult c = load_corpus("tests/planner/corpus");
  for (const auto& d : c.diagnostics) ADD_FAILURE() << d.format();
  std::map<std::string, int> per;
  std::set<std::string> ids;
  for (const CorpusEntry& e : c.entries) {
    ++per[e.category];
    EXPECT_TRUE(ids.insert(e.id).second) << "duplicate id " << e.id;
  }
  EXPECT_GE(per.size(), 8u);
  for (const auto& [category, n] : per) EXPECT_GE(n, 15) << category;
}

TEST(Corpus, BadEntriesNameTheirPointer) {
  const auto file = write_temp("bad_corpus.json", R"({
    "category": "x", "site": "assets/sites/paper_site.json",
    "entries": [
      {"id": "a", "instruction": "dig", "work": {"dug": {"moon": 1}}},
      {"id": "b", "instruction": "dig", "work": {"dug": {"mound": -1}}},
      {"id": "c", "instruction": "dig"},
      {"id": "d", "instruction": "dig", "work": {"loaded": {"excavator": 1}, "final": {"crane": "mound"}}}
    ]})");
  const CorpusLoadResult c = load_corpus_file(file);
  std::vector<std::string> messages;
  for (const auto& d : c.diagnostics) messages.push_back(d.pointer + ": " + d.message);
  EXPECT_THAT(messages, ::testing::IsSupersetOf(
                            {HasSubstr("/entries/0/work/dug/moon: no place 'moon'"),
                             HasSubstr("/entries/1/work/dug/mound: a whole number"),
                             HasSubstr("/entries/2: an entry states either the work"),
                             HasSubstr("/entries/3/work/loaded/excavator: no dump truck"),
                             HasSubstr("/entries/3/work/final/crane: no machine 'crane'")}));
}

TEST(Corpus, MismatchesNameEachCountAndUnstatedMapsAreNotCompared) {
  CorpusWork expected;
  expected.dug = std::map<std::string, int>{{"mound", 3}};
  expected.dumps = std::map<std::string, int>{};  // nothing dumped
  expected.final_places = {{"dump_truck", "dumping_site"}};
  planner::WorkSummary actual;
  actual.dug = {{"mound", 2}};
  actual.dumps = {{"dump_truck", 1}};
  actual.soil = {{"parking", 1}};  // delivered is not stated: not compared
  actual.places = {{"dump_truck", "parking"}, {"excavator", "excavation_point_1"}};
  EXPECT_THAT(
      work_mismatches(expected, actual),
      ::testing::ElementsAre("dug at mound: 2 (expected 3)", "dumps of dump_truck: 1 (expected 0)",
                             "dump_truck ends at parking (expected dumping_site)"));
}

TEST(Corpus, TwinCriteriaFollowFromTheExpectedWork) {
  CorpusEntry e;
  e.id = "x";
  e.site = "assets/sites/paper_site.json";
  CorpusWork w;
  w.dug = std::map<std::string, int>{{"mound", 3}};
  w.delivered = std::map<std::string, int>{{"dumping_site", 3}};
  w.loaded = std::map<std::string, int>{{"dump_truck", 3}};
  w.dumps = std::map<std::string, int>{{"dump_truck", 2}};
  e.work = w;
  const Scenario s = scenario_of(e, 0.8);
  ASSERT_EQ(s.criteria.soil.size(), 2u);
  EXPECT_DOUBLE_EQ(*s.criteria.soil[0].max_m3, -0.8);  // the mound loses 3 c / 3
  EXPECT_DOUBLE_EQ(*s.criteria.soil[1].min_m3, 1.2);   // 3 c / 2 at the dumping site
  EXPECT_DOUBLE_EQ(*s.criteria.soil[1].max_m3, 2.8);   // (3 + 1/2) c
  ASSERT_EQ(s.criteria.loads.size(), 1u);
  EXPECT_EQ(s.criteria.loads[0].count, 2);
  EXPECT_DOUBLE_EQ(s.criteria.loads[0].min_each_m3, 0.4);  // half the one bucket a trip takes
}

// The offline planner on the corpus (both sites), judged by the verifier's count: its
// standing may only improve. Silent misreads are the worst outcome: there may be none.
CorpusTable judge_directory(const std::string& dir) {
  const CorpusLoadResult c = load_corpus(dir);
  EXPECT_FALSE(common::has_errors(c.diagnostics));
  std::map<std::string, CorpusSite> sites;
  std::vector<CorpusOutcome> outcomes;
  for (const CorpusEntry& e : c.entries) {
    auto it = sites.find(e.site.string());
    if (it == sites.end())
      it = sites.emplace(e.site.string(), corpus_site(*site::load_site_file(e.site).site)).first;
    outcomes.push_back(judge_entry(e, it->second, /*rehearse=*/false));
  }
  return tabulate_corpus(outcomes);
}

int count(const CorpusTable& t, CorpusVerdict v) {
  const auto it = t.all.verdicts.find(v);
  return it == t.all.verdicts.end() ? 0 : it->second;
}

TEST(Corpus, TheOfflinePlannersStandingDoesNotGetWorse) {
  const CorpusTable paper = judge_directory("tests/planner/corpus");
  EXPECT_GE(count(paper, CorpusVerdict::kRight), 169) << paper.to_markdown();
  EXPECT_EQ(count(paper, CorpusVerdict::kSilentMisread), 0) << paper.to_markdown();
  const CorpusTable second = judge_directory("tests/planner/corpus/three_carriers");
  EXPECT_GE(count(second, CorpusVerdict::kRight), 48) << second.to_markdown();
  EXPECT_EQ(count(second, CorpusVerdict::kSilentMisread), 0) << second.to_markdown();
  // The held-out parts, once scored, hold their standing too (README.md).
  for (const auto& [dir, right] : {std::pair{"tests/planner/corpus/held_out", 79},
                                   std::pair{"tests/planner/corpus/three_carriers/held_out", 24},
                                   std::pair{"tests/planner/corpus/held_out_2", 40},
                                   std::pair{"tests/planner/corpus/held_out_3", 45},
                                   std::pair{"tests/planner/corpus/held_out_4", 45},
                                   std::pair{"tests/planner/corpus/held_out_5", 45},
                                   std::pair{"tests/planner/corpus/held_out_6", 45},
                                   std::pair{"tests/planner/corpus/held_out_7", 44},
                                   std::pair{"tests/planner/corpus/held_out_8", 45},
                                   std::pair{"tests/planner/corpus/held_out_9", 45},
                                   std::pair{"tests/planner/corpus/held_out_10", 45},
                                   std::pair{"tests/planner/corpus/held_out_11", 44},
                                   std::pair{"tests/planner/corpus/held_out_12", 45},
                                   std::pair{"tests/planner/corpus/held_out_13", 45},
                                   std::pair{"tests/planner/corpus/held_out_14", 45},
                                   std::pair{"tests/planner/corpus/held_out_15", 44},
                                   std::pair{"tests/planner/corpus/held_out_16", 45},
                                   std::pair{"tests/planner/corpus/held_out_17", 42},
                                   std::pair{"tests/planner/corpus/held_out_18", 45},
                                   std::pair{"tests/planner/corpus/held_out_19", 45},
                                   std::pair{"tests/planner/corpus/held_out_20", 45},
                                   std::pair{"tests/planner/corpus/held_out_21", 45}}) {
    const CorpusTable t = judge_directory(dir);
    EXPECT_GE(count(t, CorpusVerdict::kRight), right) << dir << "\n" << t.to_markdown();
    EXPECT_EQ(count(t, CorpusVerdict::kSilentMisread), 0) << dir << "\n" << t.to_markdown();
  }
}

}  // namespace
}  // namespace tandem::rehearsal
