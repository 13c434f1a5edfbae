// The reader's parts on their own: tokens, lemmas, word classes and clauses.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/offline/lexicon.hpp"
#include "planner/offline/offline_planner.hpp"
#include "planner/offline/reading.hpp"
#include "planner/offline/tokens.hpp"
#include "site/site_loader.hpp"

namespace tandem::planner::offline {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> words(std::string_view text) {
  std::vector<std::string> out;
  for (const Token& t : tokenize(text)) out.push_back(t.text);
  return out;
}

const site::Site& paper() {
  static const site::Site kSite = *site::load_site_file("assets/sites/paper_site.json").site;
  return kSite;
}

TEST(Tokens, ContractionsAreSpeltOutAndPossessivesDropped) {
  EXPECT_THAT(words("Don't load it; let's go."),
              ElementsAre("do", "not", "load", "it", ";", "let", "us", "go", "."));
  EXPECT_THAT(words("I'd like the truck's bed levelled"),
              ElementsAre("i", "would", "like", "the", "truck", "bed", "levelled"));
  // U+2019, as word processors write the apostrophe; U+2013 between words separates them.
  EXPECT_THAT(words("won\xE2\x80\x99t excavator\xE2\x80\x93truck"),
              ElementsAre("will", "not", "excavator", "truck"));
  EXPECT_THAT(words("dump_truck_2, 3 times!"),
              ElementsAre("dump", "truck", "2", ",", "3", "times", "!"));
}

TEST(Lexicon, InflectionsFindTheirLemma) {
  const auto lemma = [](std::string_view w) {
    const auto found = look_up(w);
    return found ? found->lemma : std::string("?");
  };
  EXPECT_EQ(lemma("digging"), "dig");
  EXPECT_EQ(lemma("dug"), "dig");
  EXPECT_EQ(lemma("placing"), "place");
  EXPECT_EQ(lemma("carries"), "carry");
  EXPECT_EQ(lemma("carried"), "carry");
  EXPECT_EQ(lemma("dropped"), "drop");
  EXPECT_EQ(lemma("trucks"), "truck");
  EXPECT_EQ(lemma("truckloads"), "truckload");
  EXPECT_EQ(lemma("brought"), "bring");
  // Not every ending is an inflection: a loader is not a load, a bulldozer is no word.
  EXPECT_EQ(lemma("loader"), "?");
  EXPECT_EQ(lemma("bulldozer"), "?");
  EXPECT_EQ(look_up("loaded")->form, Word::Form::kPast);
  EXPECT_EQ(look_up("loading")->form, Word::Form::kGerund);
  EXPECT_EQ(look_up("trucks")->form, Word::Form::kPlural);
  EXPECT_EQ(look_up("please")->word_class, WordClass::kPoliteness);
  EXPECT_EQ(look_up("should")->word_class, WordClass::kModal);
  EXPECT_EQ(number_word("twelve"), 12);
  EXPECT_EQ(number_word("1000"), std::nullopt);
}

TEST(Reader, CutsClausesWhereANewPredicateBegins) {
  const Reading r = read_clauses(
      "Load the truck twice and haul it to the dumping site, then bring it back.", paper());
  ASSERT_EQ(r.clauses.size(), 3u);
  EXPECT_EQ(r.clauses[0].action, Action::kPut);
  ASSERT_EQ(r.clauses[0].counts.size(), 1u);
  EXPECT_EQ(r.clauses[0].counts[0].n, 2);
  EXPECT_EQ(r.clauses[1].action, Action::kCarry);
  ASSERT_EQ(r.clauses[1].places.size(), 1u);
  EXPECT_EQ(r.clauses[1].places[0].name, "dumping_site");
  EXPECT_EQ(r.clauses[1].places[0].prep, Prep::kTo);
  EXPECT_TRUE(r.clauses[2].back);
  // "and" between machines or action nouns joins them; between predicates it cuts.
  EXPECT_EQ(read_clauses("Repeat the loading and hauling sequence twice.", paper()).clauses.size(),
            1u);
}

TEST(Reader, SubordinateClausesSayWhichWayTheyOrder) {
  const Reading r =
      read_clauses("Send the truck to the dumping site once it has been loaded twice.", paper());
  ASSERT_EQ(r.clauses.size(), 2u);
  EXPECT_FALSE(r.clauses[0].subordinate);
  EXPECT_TRUE(r.clauses[1].subordinate);
  EXPECT_EQ(r.clauses[1].link, Link::kAfter);
  EXPECT_TRUE(r.clauses[1].passive);
  // "once" as a count is no conjunction.
  const Reading count = read_clauses("Load it once and haul it.", paper());
  ASSERT_FALSE(count.clauses.empty());
  EXPECT_FALSE(count.clauses[0].subordinate);
  EXPECT_EQ(count.clauses[0].counts.at(0).n, 1);
}

TEST(Reader, UnknownWordsAreQuotedWithTheNearestKnownWord) {
  const OfflinePlan plan =
      plan_offline("Excavate once and dumpp it at the temporary site.", paper());
  ASSERT_FALSE(plan.sequence);
  EXPECT_THAT(plan.diagnostics.at(0).message, HasSubstr("'dumpp'"));
  EXPECT_THAT(plan.diagnostics.at(0).message, HasSubstr("did you mean 'dump'"));
}

TEST(Reader, PlaceNamesComeFromTheSiteNotTheCode) {
  const site::Site three = *site::load_site_file("assets/sites/three_carriers.json").site;
  const OfflinePlan plan =
      plan_offline("Dig twice at the spoil heap and drop it in the yard.", three);
  ASSERT_TRUE(plan.sequence) << plan.diagnostics.at(0).message;
  EXPECT_THAT(plan.restatement.at(0), HasSubstr("2 buckets from spoil_heap to stockpile_yard"));
  // The paper site's names mean nothing there; the words of a place kind ("the mound")
  // name the site's one place of that kind.
  EXPECT_FALSE(plan_offline("Dig once at the temporary storage.", three).sequence);
  const OfflinePlan by_kind = plan_offline("Dig once at the mound into the yard.", three);
  ASSERT_TRUE(by_kind.sequence);
  EXPECT_EQ(by_kind.stated_work.dug.at("spoil_heap"), 1);
}

TEST(Interpreter, CountsThatDoNotDivideAreDistributedAndSaid) {
  const OfflinePlan plan =
      plan_offline("Excavate the soil three times and transport it in 2 trips.", paper());
  ASSERT_TRUE(plan.sequence);
  EXPECT_EQ(plan.stated_work.loaded.at("dump_truck"), 3);
  EXPECT_EQ(plan.stated_work.dumps.at("dump_truck"), 2);
  std::string said;
  for (const std::string& line : plan.restatement) said += line + "\n";
  EXPECT_THAT(said, HasSubstr("3 buckets in 2 trips: 2 + 1"));
  EXPECT_THAT(said, HasSubstr("trip 1: 2 buckets"));
  EXPECT_THAT(said, HasSubstr("trip 2: 1 bucket"));
}

TEST(Interpreter, NegationsAreConstraintsThePlanKeeps) {
  EXPECT_FALSE(plan_offline("Load the truck once and send it to the dumping site, but do not send "
                            "it to the dumping site.",
                            paper())
                   .sequence);
  const OfflinePlan nowhere =
      plan_offline("Excavate twice and do not put anything on the temporary site.", paper());
  ASSERT_FALSE(nowhere.sequence);
  EXPECT_THAT(nowhere.diagnostics.at(0).message, HasSubstr("not to put soil at temporary_site"));
  // A forbid for the truck does not forbid the place.
  EXPECT_TRUE(plan_offline("Excavate twice but don't put anything in the truck; release the soil "
                           "at the temporary site.",
                           paper())
                  .sequence);
  // A condition with no count is refused, not read as one load.
  const OfflinePlan full = plan_offline(
      "Keep loading the truck until it is full, then send it to the dumping site.", paper());
  ASSERT_FALSE(full.sequence);
  EXPECT_THAT(full.diagnostics.at(0).message, HasSubstr("'until it is full'"));
  const OfflinePlan kept = plan_offline("Load the truck twice without dumping.", paper());
  ASSERT_TRUE(kept.sequence);
  EXPECT_TRUE(kept.stated_work.dumps.empty());
  EXPECT_EQ(kept.stated_work.beds.at("dump_truck"), 2);
}

// A count in a clause is used or refused: "every second bucket", "two at a time" on the
// dump, "twice" on the dump are trips; a count for a drive or a leveling is refused.
TEST(Interpreter, EveryCountIsUsedOrRefused) {
  struct Case {
    const char* text;
    int loads, dumps;
  };
  for (const Case& c : {
           Case{"Load the truck four times and empty it at the dumping site after every second "
                "bucket.",
                4, 2},
           Case{"Load the truck six times and send it to the dumping site after every three "
                "buckets.",
                6, 2},
           Case{"Load the truck three times and dump it at the dumping site after every bucket.", 3,
                3},
           Case{"Load the truck four times and empty it at the dumping site two buckets at a time.",
                4, 2},
           Case{"Load the truck twice and empty it at the dumping site twice.", 2, 2},
           Case{"Load the truck four times and drive it to the dumping site in two trips.", 4, 2},
       }) {
    const OfflinePlan plan = plan_offline(c.text, paper());
    ASSERT_TRUE(plan.sequence) << c.text << ": " << plan.diagnostics.at(0).message;
    EXPECT_EQ(plan.stated_work.loaded.at("dump_truck"), c.loads) << c.text;
    EXPECT_EQ(plan.stated_work.dumps.at("dump_truck"), c.dumps) << c.text;
  }
  const OfflinePlan drive = plan_offline("Drive the truck to the dumping site twice.", paper());
  ASSERT_FALSE(drive.sequence);
  EXPECT_THAT(drive.diagnostics.at(0).message, HasSubstr("carries nothing there"));
  const OfflinePlan level = plan_offline("Level the leveling area three times.", paper());
  ASSERT_FALSE(level.sequence);
  EXPECT_THAT(level.diagnostics.at(0).message, HasSubstr("'three times' for level"));
}

// Buckets beyond a truck's payload (7 of 0.8 m3 at 1.8 t/m3 in 11 t) go in more trips
// when the instruction does not count them, said; counted trips that overload it are
// refused.
TEST(Interpreter, TripsKeepWithinThePayload) {
  const OfflinePlan ten = plan_offline("Carry ten buckets to the dumping site.", paper());
  ASSERT_TRUE(ten.sequence) << ten.diagnostics.at(0).message;
  EXPECT_EQ(ten.stated_work.loaded.at("dump_truck"), 10);
  EXPECT_EQ(ten.stated_work.dumps.at("dump_truck"), 2);
  std::string said;
  for (const std::string& line : ten.restatement) said += line + "\n";
  EXPECT_THAT(said, HasSubstr("10 buckets in 2 trips: dump_truck carries at most 7 buckets"));
  const OfflinePlan one = plan_offline("Take 9 buckets to the dumping site in one trip.", paper());
  ASSERT_FALSE(one.sequence);
  EXPECT_THAT(one.diagnostics.at(0).message,
              HasSubstr("dump_truck cannot take 9 buckets at once: 9 buckets of 0.8 m3 at 1.8 "
                        "t/m3 are 13.0 t"));
  EXPECT_FALSE(plan_offline("Load the truck eight times.", paper()).sequence);
}

// "before that": what follows it, to the end of its sentence, goes before what was said.
TEST(Interpreter, BeforeThatPutsTheRestOfItsSentenceFirst) {
  const OfflinePlan after = plan_offline(
      "After unloading at the dumping site, the truck goes back to parking; before that, it is "
      "loaded once.",
      paper());
  ASSERT_TRUE(after.sequence) << after.diagnostics.at(0).message;
  EXPECT_EQ(after.stated_work.loaded.at("dump_truck"), 1);
  EXPECT_EQ(after.stated_work.ends.at("dump_truck"), "parking");
  const OfflinePlan sentence =
      plan_offline("Send the truck to the dumping site. Before that, load it twice.", paper());
  ASSERT_TRUE(sentence.sequence) << sentence.diagnostics.at(0).message;
  EXPECT_EQ(sentence.stated_work.loaded.at("dump_truck"), 2);
  EXPECT_EQ(sentence.stated_work.dumps.at("dump_truck"), 1);
  EXPECT_EQ(sentence.stated_work.ends.at("dump_truck"), "dumping_site");
}

// Negations that name where they apply: "anywhere else" forbids the other places, not
// the work; a put forbidden at a place does not forbid loading the truck.
TEST(Interpreter, ANegationKeepsToWhereItApplies) {
  for (const char* text :
       {"Take two buckets to the dumping site by truck, and do not dump them anywhere else.",
        "Load the truck twice and send it to the dumping site; do not dump it elsewhere.",
        "Load the truck twice, send it to the dumping site and do not dump it at any other "
        "place."}) {
    const OfflinePlan plan = plan_offline(text, paper());
    ASSERT_TRUE(plan.sequence) << text << ": " << plan.diagnostics.at(0).message;
    EXPECT_EQ(plan.stated_work.dumps.at("dump_truck"), 1) << text;
    EXPECT_EQ(plan.stated_work.delivered.at("dumping_site"), 2) << text;
  }
  const OfflinePlan where =
      plan_offline("Load the truck once and don't dump it anywhere else.", paper());
  ASSERT_FALSE(where.sequence);
  EXPECT_THAT(where.diagnostics.at(0).message, HasSubstr("anywhere else than where?"));
  const OfflinePlan place = plan_offline(
      "Never put soil on the temporary site: load the truck once and send it to the dumping site.",
      paper());
  ASSERT_TRUE(place.sequence) << place.diagnostics.at(0).message;
  EXPECT_EQ(place.stated_work.loaded.at("dump_truck"), 1);
  EXPECT_FALSE(
      plan_offline("Load the truck once but don't put soil in the truck.", paper()).sequence);
}

// "wait until X": X is the work, and the waiting the order the plan keeps anyway.
TEST(Interpreter, WaitingUntilWorkIsDoneOrdersIt) {
  const OfflinePlan plan = plan_offline(
      "The truck should wait until it has been loaded once, and only then head to the dumping "
      "site.",
      paper());
  ASSERT_TRUE(plan.sequence) << plan.diagnostics.at(0).message;
  EXPECT_EQ(plan.stated_work.loaded.at("dump_truck"), 1);
  EXPECT_EQ(plan.stated_work.dumps.at("dump_truck"), 1);
  // A heading that names a machine is the subject of what follows.
  const site::Site two = *site::load_site_file("assets/sites/two_trucks.json").site;
  const OfflinePlan second = plan_offline(
      "Only the second truck is needed: load it with one bucket and send it to the dump site.",
      two);
  ASSERT_TRUE(second.sequence) << second.diagnostics.at(0).message;
  EXPECT_EQ(second.stated_work.loaded, (std::map<std::string, int>{{"dump_truck_2", 1}}));
  // A truck dumps where it stands only where the site takes soil (found by the fuzzer:
  // the plan failed its own verification).
  const OfflinePlan parked = plan_offline("Dump truck 1 dumps the soil where it stands.", two);
  ASSERT_FALSE(parked.sequence);
  EXPECT_THAT(parked.diagnostics.at(0).message,
              HasSubstr("dump_truck_1 would dump at parking_1, where the site takes no soil"));
  // Framing with the time it is said for carries no work.
  EXPECT_TRUE(plan_offline("The goal for this morning is simple: two scoops from the mound onto "
                           "the truck, then off to the dumping site.",
                           paper())
                  .sequence);
}

}  // namespace
}  // namespace tandem::planner::offline
