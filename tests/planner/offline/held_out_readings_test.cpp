// Readings found by the fourth held-out part (session 23), each as a general rule and
// tested on sentences of its own: the held-out entries themselves stay in the corpus.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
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

TEST(HeldOutReadings, NotHereButThereIsTheWorkThere) {
  EXPECT_THAT(understood(kPaper,
                         "Load the truck once and do not dump at the temporary site but at the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound, dumped at dumping_site"));
  // Not dumping at a place forbids that place only; not dumping at all, every dump.
  EXPECT_THAT(understood(kPaper, "Load the truck once and do not dump it."),
              HasSubstr("ends at loading_site"));
}

TEST(HeldOutReadings, AParticipleSayingWhatEachTripCarriesBelongsToItsClause) {
  const std::string said = understood(
      kTwo, "Both trucks make one trip each to the dumping site, carrying two buckets per trip.");
  EXPECT_THAT(said, HasSubstr("dump_truck_1: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(said, HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets"));
}

TEST(HeldOutReadings, EveryBucketAsTheObjectOfALoadIsAllOfThem) {
  EXPECT_THAT(understood(kPaper,
                         "Excavate three times, loading every bucket onto the truck, then send "
                         "it to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
  // As the clock of a trip it still says when the truck goes.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck three times and send it to the dumping site after every "
                         "bucket."),
              HasSubstr("dump_truck: 3 trips"));
}

TEST(HeldOutReadings, CountsAndMachineNumbersAsPeopleWriteThem) {
  EXPECT_THAT(understood(kPaper, "Put a couple of buckets at the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kTwo, "Send truck number 2 to the dumping site with one bucket."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(
      understood(kPaper, "Load two buckets, then drive the loaded truck to the dumping site."),
      HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

TEST(HeldOutReadings, LeavingSoilAndLeavingAMachine) {
  EXPECT_THAT(understood(kPaper, "Dig a bucket and leave it at the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  const std::string alone =
      understood(kPaper, "Leave the truck alone and put one bucket at the temporary site.");
  EXPECT_THAT(alone, HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(alone, Not(HasSubstr("dump_truck:")));
}

TEST(HeldOutReadings, ABoundTheWorkKeepsAsksForNothing) {
  EXPECT_THAT(
      understood(kPaper, "Put one bucket at the temporary site and do not dig more than that."),
      HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(HeldOutReadings, APlacesNameWhereAVerbStandsIsTheVerb) {
  EXPECT_THAT(understood(kPaper, "Dig at the mound and pile the soil at the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  // After a preposition it is still the place.
  EXPECT_THAT(understood(kPaper, "Take one bucket from the pile to the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(HeldOutReadings, TheSpeakersViewCarriesNoWork) {
  EXPECT_THAT(understood(kPaper, "As you know, the truck takes one bucket to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket"));
}

TEST(HeldOutReadings, TheOthersAreTheMachinesNotSpokenOfLast) {
  const std::string said = understood(
      kThree, "Carrier 1 takes one bucket to the fill zone; the others stay in their depots.");
  EXPECT_THAT(said, HasSubstr("carrier_1: 1 trip"));
  EXPECT_THAT(said, Not(HasSubstr("carrier_2:")));
  EXPECT_THAT(understood(kThree, "The others stay in their depots."), HasSubstr("REFUSED"));
}

TEST(HeldOutReadings, TheSameBucketTakenAndReleasedIsOneBucket) {
  EXPECT_THAT(understood(kPaper, "Scoop a bucket and carry it to the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site; ends"));
  EXPECT_THAT(
      understood(kPaper, "Dig a bucket, put it at the temporary site and release it there."),
      HasSubstr("excavator: 1 bucket from mound to temporary_site; ends"));
  // Another count is another bucket.
  EXPECT_THAT(understood(kPaper, "Put one bucket at the temporary site, then put one more there."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site; 1 bucket"));
}

TEST(HeldOutReadings, ABoundOnTheBucketsDugIsHeldToTheWork) {
  EXPECT_THAT(understood(kPaper, "Do not dig more than twice: two buckets to the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets at the temporary site, but do not dig more "
                         "than twice."),
              HasSubstr("REFUSED: 'but do not dig more than twice': the rest of the instruction "
                        "digs 3 buckets, more than 2"));
}

TEST(HeldOutReadings, WhatEachTripCarriesSaidAfterAComma) {
  EXPECT_THAT(understood(kPaper,
                         "Send the truck to the dumping site three times, one bucket "
                         "each time."),
              HasSubstr("dump_truck: 3 trips; trip 1: 1 bucket"));
  EXPECT_THAT(understood(kPaper, "Make two runs to the dumping site, each with three buckets."),
              HasSubstr("dump_truck: 2 trips; trip 1: 3 buckets"));
  // A count left with no work to count is refused, never dropped.
  EXPECT_THAT(understood(kPaper, "Put one bucket at the temporary site. Two buckets in each."),
              HasSubstr("REFUSED"));
}

TEST(HeldOutReadings, CountedSoilToWhereOnlyTrucksGoIsCarried) {
  EXPECT_THAT(understood(kTwo, "Use dump truck 2: three buckets to the dumping site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 3 buckets"));
}

TEST(HeldOutReadings, AStayingParticipleDescribesTheMachineBeforeIt) {
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets into the truck standing at the loading site "
                         "and send it to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

}  // namespace
}  // namespace tandem::planner
