// The restatement of every corpus plan is held to the plan: the work it tells the user
// (buckets dug and where, loads per truck, dumps, what is left in a bed, where each
// machine ends) is the work the verifier counts in the coordinated plan.

#include <gtest/gtest.h>

#include <map>

#include "planner/offline/offline_planner.hpp"
#include "planner/plan_pipeline.hpp"
#include "rehearsal/corpus_file.hpp"
#include "site/site_loader.hpp"

namespace tandem::rehearsal {
namespace {

template <typename Map>
std::string show(const Map& m) {
  std::string out;
  for (const auto& [k, v] : m) {
    std::ostringstream s;
    s << k << "=" << v;
    out += (out.empty() ? "" : ", ") + s.str();
  }
  return "{" + out + "}";
}

TEST(Restatement, StatesTheWorkThePlanDoesForEveryCorpusEntry) {
  int compared = 0;
  int asking = 0;  // entries that ask for work
  std::map<std::string, site::Site> sites;
  for (const char* dir : {"tests/planner/corpus", "tests/planner/corpus/three_carriers"}) {
    const CorpusLoadResult corpus = load_corpus(dir);
    ASSERT_FALSE(common::has_errors(corpus.diagnostics)) << dir;
    for (const CorpusEntry& e : corpus.entries) {
      asking += e.work.has_value();
      auto it = sites.find(e.site.string());
      if (it == sites.end())
        it = sites.emplace(e.site.string(), *site::load_site_file(e.site).site).first;
      const planner::OfflinePlan plan = planner::plan_offline(e.instruction, it->second);
      if (!plan.sequence) continue;
      const planner::PipelineResult r =
          planner::check_compile_verify(*plan.sequence, it->second, {}, e.id);
      ASSERT_TRUE(r.verified && r.verified->work) << e.id;
      EXPECT_TRUE(r.verified->ok()) << e.id << ": the offline planner returned a plan that fails "
                                    << "its own verification";
      const planner::WorkSummary& done = *r.verified->work;
      const planner::StatedWork& said = plan.stated_work;
      std::string restatement;
      for (const std::string& line : plan.restatement) restatement += "\n  " + line;
      EXPECT_EQ(show(said.dug), show(done.dug)) << e.id << restatement;
      EXPECT_EQ(show(said.delivered), show(done.soil)) << e.id << restatement;
      EXPECT_EQ(show(said.loaded), show(done.loaded)) << e.id << restatement;
      EXPECT_EQ(show(said.dumps), show(done.dumps)) << e.id << restatement;
      EXPECT_EQ(show(said.beds), show(done.beds)) << e.id << restatement;
      EXPECT_EQ(show(said.ends), show(done.places)) << e.id << restatement;
      ++compared;
    }
  }
  EXPECT_EQ(compared, asking);  // every entry that asks for work is planned
}

}  // namespace
}  // namespace tandem::rehearsal
