// Readings found by the fourteenth held-out part (session 26), each as a general rule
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

TEST(FourteenthPartReadings, WhatATruckCanCarryIsHowTheWorkIsDone) {
  // "the truck can take two per trip" was a second haul (six buckets for four).
  EXPECT_THAT(
      understood(kPaper,
                 "Six buckets must get to the dumping site; the truck can carry "
                 "three at a time."),
      HasSubstr("2 trips; trip 1: 3 buckets from mound, dumped at dumping_site; trip 2: 3"));
  // Anything else a machine can do is still read as the work it says.
  EXPECT_THAT(understood(kPaper, "The truck can take one bucket to the dumping site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
}

TEST(FourteenthPartReadings, KeepingTheLoadIsNoWork) {
  // "keep the load in the truck" was a second loading.
  EXPECT_THAT(understood(kPaper, "Load the truck twice and keep the soil in it."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
}

TEST(FourteenthPartReadings, FramingIdioms) {
  EXPECT_THAT(understood(kPaper, "If you don't mind, put a bucket on the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(
      understood(kPaper, "Listen up: one bucket to the temporary site, as agreed yesterday."),
      HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(FourteenthPartReadings, ATruckUsedForCountedBuckets) {
  EXPECT_THAT(understood(kTwo, "Use truck 2 for two buckets to the dumping site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets from mound, dumped at"));
}

TEST(FourteenthPartReadings, CountsMachinesAndAPlaceSaidApart) {
  EXPECT_THAT(understood(kThree, "Two buckets per carrier, carriers 1 and 2, to the fill zone."),
              HasSubstr("carrier_2: 1 trip; trip 1: 2 buckets from spoil_heap, dumped at "
                        "fill_zone"));
  // A count and a place alone keep their own reading.
  EXPECT_THAT(understood(kPaper, "Haul four buckets, in two trips, to the dumping site."),
              Not(HasSubstr("trip 3")));
}

// Found by probing after the part's rules.
TEST(FourteenthPartReadings, FillingItTwiceCountsTheTrips) {
  // Was a haul of four and two more buckets loaded.
  EXPECT_THAT(understood(kPaper,
                         "Take six buckets to the dumping site with the truck, filling it "
                         "three times."),
              HasSubstr("3 trips; trip 1: 2 buckets from mound, dumped at dumping_site"));
  // Loading after the haul, said as more work, is more work.
  EXPECT_THAT(understood(kPaper,
                         "Haul two buckets to the dumping site, then load the truck "
                         "twice."),
              HasSubstr("trip 2: 2 buckets from mound; ends at loading_site"));
}

TEST(FourteenthPartReadings, DumpedIntoATruckIsLoaded) {
  // Was put on the temporary site, and the empty truck dumped at its parking.
  EXPECT_THAT(understood(kPaper, "Grab three buckets from the pile and dump them into the truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kTwo,
                         "Fill up both trucks, one bucket in each, and dispatch them to the "
                         "dumping site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket from mound, dumped at"));
}

TEST(FourteenthPartReadings, UntilTheTruckHoldsThemAndBucketsByNumber) {
  // "until two buckets are in the truck" put them on the temporary site and sent the truck
  // away empty.
  EXPECT_THAT(understood(kPaper,
                         "Dig until three buckets are in the truck, then drive it to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound, dumped at"));
  EXPECT_THAT(understood(kPaper, "Keep excavating until the truck has two buckets."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
  // "bucket two" names a bucket (it was two of them); "a bucket three times" still counts.
  EXPECT_THAT(understood(kPaper, "Bucket one into the truck, bucket two onto the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Dig a bucket three times into the truck."),
              HasSubstr("trip 1: 3 buckets from mound"));
}

TEST(FourteenthPartReadings, PartsOfWhatWasSaidAndBackForMore) {
  // "but only two of them into the truck" after loading three was five buckets.
  EXPECT_THAT(understood(kPaper, "Load four buckets, but only three of them into the truck."),
              HasSubstr("are loaded already; say how many the truck takes"));
  // A share of what was dug is still a share.
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets and put one of them into the truck and two on "
                         "the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  // "come back for one more" was dropped.
  EXPECT_THAT(understood(kPaper, "Haul a bucket to the dumping site and come back for one more."),
              HasSubstr("say what is done with the buckets counted there"));
}

}  // namespace
}  // namespace tandem::planner
