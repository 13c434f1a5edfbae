// Readings found by the sixth held-out part (session 24), each as a general rule and
// tested on sentences of its own: the held-out entries themselves stay in the corpus.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "planner/offline/offline_planner.hpp"
#include "site/site_loader.hpp"
#include "tests/planner/offline/understood.hpp"

namespace tandem::planner {
namespace {

using readings::kPaper;
using readings::kThree;
using readings::kTwo;
using readings::understood;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(SixthPartReadings, APairOfBucketsIsTwo) {
  EXPECT_THAT(understood(kPaper,
                         "Put a pair of buckets into the truck and send it to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

TEST(SixthPartReadings, WhereTheBucketsRideAndApieceSayNothingMore) {
  EXPECT_THAT(understood(kPaper,
                         "Make three trips to the dumping site with one bucket aboard "
                         "each time."),
              HasSubstr("dump_truck: 3 trips; trip 1: 1 bucket"));
  const std::string both =
      understood(kTwo, "Send both trucks to the dumping site with two buckets apiece.");
  EXPECT_THAT(both, HasSubstr("dump_truck_1: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(both, HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets"));
}

TEST(SixthPartReadings, OrderAndNeverPhrases) {
  EXPECT_THAT(understood(kPaper,
                         "Load the truck once and send it to the dumping site, twice in "
                         "a row."),
              HasSubstr("dump_truck: 2 trips"));
  const std::string never = understood(kPaper,
                                       "Load the truck twice and at no time dump at the temporary "
                                       "site; dump at the dumping site.");
  EXPECT_THAT(never, HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(never, Not(HasSubstr("temporary_site")));
  // "followed by" orders the next machine's work as "then" does.
  const std::string followed = understood(kTwo,
                                          "Dump truck 1 takes two buckets to the dumping site, "
                                          "followed by dump truck 2 with one bucket.");
  EXPECT_THAT(followed, HasSubstr("dump_truck_1: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(followed, HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket"));
}

TEST(SixthPartReadings, TheSameWayIsWhereTheWorkBeforeWent) {
  EXPECT_THAT(understood(kPaper,
                         "Put one bucket at the temporary site, then put another the "
                         "same way."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site; 1 bucket from mound "
                        "to temporary_site"));
}

TEST(SixthPartReadings, MotionWithBucketsIsAHaulAndSoilThatGoesIsConveyed) {
  EXPECT_THAT(understood(kPaper, "Drive the truck to the dumping site with two buckets."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Drive the truck to the dumping site twice."),
              HasSubstr("REFUSED"));
  EXPECT_THAT(understood(kPaper, "Two buckets go to the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "One bucket goes to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket"));
}

TEST(SixthPartReadings, AStateAfterItsMainClauseStillComesFirst) {
  EXPECT_THAT(understood(kPaper,
                         "Send the truck to the dumping site once it holds three "
                         "buckets."),
              HasSubstr("trip 1: 3 buckets from mound, dumped at dumping_site"));
  // Subject and modal inverted after it: "... should it drive".
  EXPECT_THAT(understood(kPaper,
                         "Only once the truck holds two buckets should it drive to the "
                         "dumping site."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
  // "after every second bucket" is a clock of trips, not a state.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck four times and empty it at the dumping site "
                         "after every second bucket."),
              HasSubstr("dump_truck: 2 trips"));
}

TEST(SixthPartReadings, TravellingEmptyIsNoDump) {
  EXPECT_THAT(understood(kPaper, "Drive the truck to the dumping site empty."),
              HasSubstr("dump_truck: drives to dumping_site; ends at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Load the truck once, drive it to the dumping site and empty "
                         "it."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
}

TEST(SixthPartReadings, KeepingAMachineIsItStaying) {
  const std::string said = understood(kPaper,
                                      "Load the truck twice and keep it at the loading "
                                      "site.");
  EXPECT_THAT(said, HasSubstr("trip 1: 2 buckets from mound; ends at loading_site"));
  EXPECT_THAT(said, Not(HasSubstr("dumped")));
}

TEST(SixthPartReadings, APlaceSetBeforeItsClause) {
  EXPECT_THAT(understood(kPaper,
                         "At excavation point 2, dig one bucket and put it at the "
                         "temporary site."),
              HasSubstr("1 bucket from excavation_point_2 to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "From the soil pile, put two buckets into the truck and send it "
                         "to the dumping site."),
              HasSubstr("trip 1: 2 buckets from mound"));
}

TEST(SixthPartReadings, AHeadingThatNamesAMachineIsTheSubjectOfVerblessWork) {
  EXPECT_THAT(understood(kThree,
                         "Only carrier 3 is working today: two buckets to the fill "
                         "zone."),
              HasSubstr("carrier_3: 1 trip; trip 1: 2 buckets from spoil_heap, dumped at "
                        "fill_zone"));
}

// Silent misreads found while testing the rules above, on sentences written to probe them.
TEST(SixthPartReadings, AChoiceIsRefusedNotMadeForEveryAlternative) {
  EXPECT_THAT(understood(kPaper, "Load the truck with two or three buckets."),
              HasSubstr("REFUSED: could not place the word 'or'"));
  EXPECT_THAT(understood(kTwo, "Send either truck to the dumping site with a bucket."),
              HasSubstr("'either'"));
  EXPECT_THAT(understood(kTwo, "Send truck 1 or truck 2 to the dumping site with a bucket."),
              HasSubstr("'or'"));
}

TEST(SixthPartReadings, WorkThatCannotHappenAsCountedIsRefused) {
  // A bed tips everything it holds.
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets in the truck and dump two buckets at the "
                         "dumping site."),
              HasSubstr("REFUSED: 'dump two buckets at the dumping site': dump_truck dumps all it "
                        "carries (3 buckets), not 2"));
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets in the truck and dump all three at the "
                         "dumping site."),
              HasSubstr("trip 1: 3 buckets"));
  // Dug buckets go somewhere.
  EXPECT_THAT(understood(kPaper, "Dig three times but put only one bucket into the truck."),
              HasSubstr("say where the others go"));
  EXPECT_THAT(understood(kPaper, "Dig three times and put two buckets at the temporary site."),
              HasSubstr("say where the others go"));
}

TEST(SixthPartReadings, MoreOfTheSameIsThatManyMoreOfWhatWasCounted) {
  EXPECT_THAT(understood(kPaper,
                         "Load two buckets into the truck, then two more, and send it "
                         "to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 4 buckets"));
  EXPECT_THAT(understood(kPaper, "Put one bucket at the temporary site, then two more."),
              HasSubstr("1 bucket from mound to temporary_site; 2 buckets from mound to "
                        "temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Make two trips to the dumping site with a bucket each, then "
                         "two more trips."),
              HasSubstr("dump_truck: 4 trips"));
  EXPECT_THAT(understood(kPaper,
                         "Haul two buckets to the dumping site, then haul two more "
                         "buckets there."),
              HasSubstr("trip 2: 2 buckets"));
  // After the load was sent on, "one more" is the work again.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck with a bucket and send it to the dumping site. "
                         "Then one more."),
              HasSubstr("trip 2: 1 bucket from mound, dumped at dumping_site"));
  // A count of more with nowhere to take it is refused, not dropped.
  EXPECT_THAT(understood(kPaper,
                         "Send the truck to the dumping site with two buckets, then send "
                         "it back for two more."),
              HasSubstr("REFUSED"));
}

TEST(SixthPartReadings, ATotalForSeveralTrucksIsSharedAmongThem) {
  const std::string said = understood(
      kTwo, "Load the trucks with three buckets in total and send them to the dumping site.");
  EXPECT_THAT(said, HasSubstr("dump_truck_1: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(said, HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, HasSubstr("note: 3 buckets in 2 trips: 2 + 1"));
}

TEST(SixthPartReadings, TheSameForAnotherTruckCountedIsThatManyForIt) {
  EXPECT_THAT(understood(kTwo,
                         "Dump truck 1 hauls one bucket to the dumping site; dump truck 2 "
                         "does the same twice."),
              HasSubstr("dump_truck_2: 2 trips"));
}

TEST(SixthPartReadings, TheFirstNMachinesAreThatMany) {
  const std::string said =
      understood(kThree, "Have the first two carriers haul one bucket each to the fill zone.");
  EXPECT_THAT(said, HasSubstr("carrier_1: 1 trip"));
  EXPECT_THAT(said, HasSubstr("carrier_2: 1 trip"));
  EXPECT_THAT(said, Not(HasSubstr("carrier_3")));
  EXPECT_THAT(understood(kThree, "Send the first four carriers to the fill zone."),
              HasSubstr("'four'"));
}

}  // namespace
}  // namespace tandem::planner
