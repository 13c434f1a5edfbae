// Readings found by the fifth held-out part (session 24), each as a general rule and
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

TEST(FifthPartReadings, ADecimalCountIsRefusedByNameNotReadAsItsWholePart) {
  const std::string said = understood(kPaper, "Put 1.5 buckets in the truck.");
  EXPECT_THAT(said, HasSubstr("REFUSED"));
  EXPECT_THAT(said, HasSubstr("'1.5'"));
  // A number before a full stop still ends its sentence.
  EXPECT_THAT(understood(kPaper, "Load the truck with 3 buckets. Send it to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
}

TEST(FifthPartReadings, ParkWithNoPlaceIsToTheMachinesOwnParking) {
  EXPECT_THAT(understood(kPaper, "Load the truck once, take it to the dumping site, then park it."),
              HasSubstr("ends at parking"));
  const std::string both = understood(
      kTwo, "Load both trucks with a bucket, send them to the dumping site, then park them.");
  EXPECT_THAT(both, HasSubstr("drives to parking_1; ends at parking_1"));
  EXPECT_THAT(both, HasSubstr("drives to parking_2; ends at parking_2"));
}

TEST(FifthPartReadings, NotAtAPlaceAfterAClauseIsThatWorkNotDoneThere) {
  const std::string said = understood(
      kPaper,
      "Take one bucket to the dumping site by truck and dump it there, not at the temporary site.");
  EXPECT_THAT(said, HasSubstr("1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(said, Not(HasSubstr("temporary_site")));
  // A count said not to be corrects the count before it; alone it is refused.
  EXPECT_THAT(
      understood(kPaper, "Load the truck once, not twice, and send it to the dumping site."),
      HasSubstr("trip 1: 1 bucket"));
  EXPECT_THAT(understood(kPaper, "Load the truck, not twice, and send it to the dumping site."),
              HasSubstr("REFUSED: 'not twice'"));
  // "skip the levelling": the action named, not the verb before.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck twice, skip the levelling, and haul it to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

TEST(FifthPartReadings, TripsToAPlaceInALoadingClauseAreTheTrucksHaul) {
  EXPECT_THAT(
      understood(kPaper, "Load six buckets into the truck in three trips to the dumping site."),
      HasSubstr("dump_truck: 3 trips; trip 1: 2 buckets from mound, dumped at dumping_site; "
                "trip 2: 2 buckets"));
}

TEST(FifthPartReadings, SoilSplitOverTripsIsAHaulInThatManyTrips) {
  EXPECT_THAT(understood(kPaper, "Haul six buckets to the dumping site, divided into three trips."),
              HasSubstr("dump_truck: 3 trips; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Split four buckets over two trips to the dumping site."),
              HasSubstr("dump_truck: 2 trips; trip 1: 2 buckets"));
  // Shared between trucks, split says nothing of how many each takes.
  EXPECT_THAT(understood(kTwo, "Split the soil between the trucks."), HasSubstr("'split'"));
}

TEST(FifthPartReadings, PolitenessIdiomsAndWishesAreNoWork) {
  EXPECT_THAT(
      understood(kPaper, "If you have a moment, dig one bucket and put it at the temporary site."),
      HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "When you get a chance, load the truck once and send it to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(understood(kPaper,
                         "I would appreciate it if the truck could take two buckets to "
                         "the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

TEST(FifthPartReadings, WaitingUntilItHoldsBucketsIsBeingLoadedWithThem) {
  EXPECT_THAT(understood(kPaper,
                         "The truck stays at the loading site until it contains two "
                         "buckets, then goes to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  // "hold" as a command is no verb tandem has.
  EXPECT_THAT(understood(kPaper, "Hold the truck at the loading site."), HasSubstr("'hold'"));
}

TEST(FifthPartReadings, AStateOfTheLoadCountsTheLoadingBeforeIt) {
  EXPECT_THAT(
      understood(kPaper, "Load the truck; when it has two buckets, send it to the dumping site."),
      HasSubstr("trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Once the truck has three buckets, send it to the dumping site."),
              HasSubstr("trip 1: 3 buckets"));
  // The loading said before it, once more, and a state that says otherwise.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck; once it has one bucket, load it again, then "
                         "send it to the dumping site."),
              HasSubstr("trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Load two buckets into the truck; once it has three buckets, "
                         "send it to the dumping site."),
              HasSubstr("REFUSED"));
}

TEST(FifthPartReadings, ALoadWithNoCountIsOneBucketMoreEachTime) {
  EXPECT_THAT(understood(kPaper,
                         "Load the truck. Load the truck again. Send it to the dumping "
                         "site."),
              HasSubstr("trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Load the truck, three times, and send it to the dumping site."),
              HasSubstr("trip 1: 3 buckets"));
}

TEST(FifthPartReadings, LastAsTheFinalStep) {
  EXPECT_THAT(understood(kPaper,
                         "First dig a bucket into the truck, then send it to the dumping "
                         "site, and last, bring it back to the parking area."),
              HasSubstr("ends at parking"));
  // (Since session 27 "the last truck" is the highest-numbered one: on this site, its
  // only truck; fifteenth_part_readings_test.cpp has the two-truck case.)
  EXPECT_THAT(understood(kPaper, "Send the last truck to the dumping site."),
              HasSubstr("dump_truck: drives to dumping_site"));
}

TEST(FifthPartReadings, TrucksUsedForCountedTripsHaul) {
  EXPECT_THAT(understood(kTwo,
                         "Use dump truck 1 for three trips to the dumping site, one bucket "
                         "per trip."),
              HasSubstr("dump_truck_1: 3 trips; trip 1: 1 bucket"));
  EXPECT_THAT(understood(kTwo, "Only use dump truck 2: one bucket to the dumping site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket"));
  // Trips with no count are no haul of their own.
  EXPECT_THAT(understood(kTwo, "Use truck 1 for the trips."), HasSubstr("REFUSED"));
}

TEST(FifthPartReadings, CountedWorkWithNoVerbBeforeAndAVerbIsAClauseOfItsOwn) {
  EXPECT_THAT(understood(kPaper,
                         "Three buckets into the truck and then send it to the dumping "
                         "site."),
              HasSubstr("trip 1: 3 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "One scoop onto the truck and have it dumped at the dumping "
                         "site."),
              HasSubstr("trip 1: 1 bucket"));
}

}  // namespace
}  // namespace tandem::planner
