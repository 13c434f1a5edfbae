// Readings found by the fifteenth held-out part (session 27), each as a general rule
// and tested on sentences of its own: the held-out entries themselves stay in the corpus.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/planner/offline/understood.hpp"

namespace tandem::planner {
namespace {

using readings::kPaper;
using readings::kThree;
using readings::kTwo;
using readings::understood;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(FifteenthPartReadings, ATimeOfDayIsNoWork) {
  // "lunch" was an unknown word: the plan keeps no clock.
  EXPECT_THAT(understood(kPaper, "By noon, put two buckets on the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "After breakfast haul one bucket to the dumping site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
}

TEST(FifteenthPartReadings, AWordOfOnePlacesNameBeforeAPlaceNoun) {
  EXPECT_THAT(understood(kPaper, "Put a bucket on the temporary patch."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kThree, "Haul two buckets to the tipping spot with carrier 1."),
              HasSubstr("2 buckets from spoil_heap, dumped at fill_zone"));
  // The start of such a word (four letters or more) too.
  EXPECT_THAT(understood(kPaper, "Take one bucket from the pile to the temp site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  // A word two places share names neither.
  EXPECT_THAT(understood(kPaper, "Move the excavator to the excavation spot."),
              HasSubstr("REFUSED"));
}

TEST(FifteenthPartReadings, ACountOfTheSoilDugGoesWhereItsClauseSays) {
  // "three go into the truck" was a move of the truck ("move where?").
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets; two go into the truck and one goes onto the "
                         "temporary site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets; one goes onto the temporary site and the next "
                         "two into the truck."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Excavate three buckets: the first two into the truck and the last "
                         "one onto the temporary site."),
              HasSubstr("trip 1: 2 buckets from mound"));
  // "the first one" is still a machine where no soil is shared out in order.
  EXPECT_THAT(understood(kTwo,
                         "Load the second truck twice and send it to the dumping site; leave "
                         "the first one at its parking."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets"));
}

TEST(FifteenthPartReadings, LastPutsAClauseAfterTheRestOfTheWork) {
  const std::string said =
      understood(kPaper,
                 "Level nothing. Put one bucket on the temporary site last, and haul two buckets "
                 "to the dumping site.");
  ASSERT_THAT(said, HasSubstr("temporary_site"));
  EXPECT_LT(said.find("dump_truck"), said.find("excavator: 1 bucket from mound to temporary"))
      << said;
  // "the last truck" is the highest-numbered one.
  EXPECT_THAT(understood(kTwo, "Send the last truck to the dumping site with one bucket."),
              HasSubstr("dump_truck_2: 1 trip"));
  // "the last" of nothing said is refused with the reason.
  EXPECT_THAT(understood(kPaper, "Load the truck and then the last goes to the dumping site."),
              HasSubstr("REFUSED"));
}

TEST(FifteenthPartReadings, WhereATruckIsLoadedIsNoLoadingOfItsOwn) {
  // "stays where it is loaded" was a third bucket.
  EXPECT_THAT(understood(kPaper, "Load the truck twice; it should stay where it was loaded."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
}

TEST(FifteenthPartReadings, RepeatingTheHaulingRepeatsTheHaulOnly) {
  // "repeat the hauling" repeated the temporary site's bucket too, between the trips.
  const std::string said =
      understood(kPaper,
                 "Put a bucket on the temporary site, then load the truck twice and take it to the "
                 "dumping site. Repeat the hauling.");
  EXPECT_THAT(said, HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(said, HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; "
                              "trip 2: 2 buckets"));
  EXPECT_THAT(said, Not(HasSubstr("excavator: 2 buckets")));
}

// Found while probing after the part was scored.
TEST(FifteenthPartReadings, LoadsOfBucketsAreTrips) {
  // "two loads of three buckets" was refused ("2 and 3 buckets"); then 3 in 2 trips.
  EXPECT_THAT(understood(kPaper, "Carry two loads of three buckets to the dumping site."),
              HasSubstr("2 trips; trip 1: 3 buckets from mound, dumped at dumping_site; trip 2: "
                        "3 buckets"));
  EXPECT_THAT(understood(kPaper, "The truck takes one load of two buckets to the dumping site."),
              HasSubstr("1 trip; trip 1: 2 buckets"));
  // "aside" says nothing of where
  EXPECT_THAT(understood(kPaper, "Set one bucket aside on the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(FifteenthPartReadings, TheSameForAnotherTruckGoesToItsOwnPlace) {
  // "comes back to its parking; dump truck 2 does the same" sent truck 2 to parking_1.
  const std::string said = understood(
      kTwo,
      "Dump truck 1 takes one bucket to the dumping site and comes back to its parking; dump "
      "truck 2 does the same.");
  EXPECT_THAT(said, HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket from mound, dumped at "
                              "dumping_site; drives to parking_2; ends at parking_2"));
  // (That the second waits for the first to leave the dumping site is
  // coordinator_test.cpp's.)
  EXPECT_THAT(understood(kThree,
                         "Carrier 2 hauls one bucket to the fill zone and returns to its "
                         "depot. Do the same for carrier 1."),
              HasSubstr("carrier_1: 1 trip; trip 1: 1 bucket from spoil_heap, dumped at "
                        "fill_zone; drives to depot_1"));
}

TEST(FifteenthPartReadings, TheRestIsWhatIsLeftOfTheSoilDug) {
  const std::string said = understood(
      kPaper, "Dig five buckets; put two in the truck and the rest on the temporary site.");
  EXPECT_THAT(said, HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(said, HasSubstr("excavator: 3 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets: one onto the temporary site, the others into the "
                         "truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Dig four buckets; the remaining ones go into the truck after one goes "
                         "onto the temporary site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
  // Nothing left over, or nothing dug: refused, not a bucket guessed.
  EXPECT_THAT(understood(kPaper,
                         "Dig two buckets; put two in the truck and the rest on the temporary "
                         "site."),
              HasSubstr("REFUSED: 'the rest on the temporary site': the rest of what?"));
  EXPECT_THAT(understood(kPaper, "Load the rest into the truck."), HasSubstr("REFUSED"));
}

TEST(FifteenthPartReadings, WorkOfOneKindToAnotherPlaceIsNotTheMainClausesWork) {
  // The subordinate clause's bucket was dropped as "the same work" (silently).
  const std::string said =
      understood(kPaper, "Load the truck after putting one bucket on the temporary site.");
  EXPECT_THAT(said, HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_LT(said.find("excavator"), said.find("dump_truck")) << said;
  EXPECT_THAT(understood(kPaper,
                         "Put a bucket on the temporary site after loading the truck "
                         "twice."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  // The same work named twice still orders only.
  EXPECT_THAT(understood(kPaper,
                         "Before loading the truck, put a bucket on the temporary site; "
                         "then load it once."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound; ends"));
}

TEST(FifteenthPartReadings, ATrailingButOnlyAfterOrdersTheMainClauseBeforeIt) {
  // The truck drove to the dumping site empty, then was loaded (silently).
  EXPECT_THAT(understood(kPaper,
                         "Take the truck to the dumping site, but only after it holds "
                         "two buckets."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at "
                        "dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Send the truck to the dumping site, but only after loading it "
                         "twice."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
}

TEST(FifteenthPartReadings, APassiveLoadingIsTheTrucksNotThePlaceTheMainClauseNames) {
  // "when the truck has been loaded twice, put one on the temporary site" put all three
  // on the temporary site and sent the truck empty (silently); now the truck is loaded
  // twice, and the excavator's work while it waits to leave is refused with the reason.
  EXPECT_THAT(understood(kPaper,
                         "When the truck has been loaded twice, put one bucket on the "
                         "temporary site and then send the truck to the dumping site."),
              HasSubstr("REFUSED: the excavator's work at temporary_site while dump_truck waits "
                        "loaded at loading_site is not coordinated"));
  EXPECT_THAT(understood(kPaper,
                         "After the truck has been loaded twice, put a bucket on the "
                         "temporary site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
}

}  // namespace
}  // namespace tandem::planner
