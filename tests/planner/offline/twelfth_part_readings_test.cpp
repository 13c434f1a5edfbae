// Readings found by the twelfth held-out part (session 26), each as a general rule and
// tested on sentences of its own: the held-out entries themselves stay in the corpus.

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
using ::testing::StartsWith;

TEST(TwelfthPartReadings, TripsToldOneByOne) {
  EXPECT_THAT(understood(kPaper,
                         "Haul to the dumping site in two trips; the first trip takes two "
                         "buckets, the second trip one."),
              HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: "
                        "1 bucket from mound"));
  EXPECT_THAT(understood(kThree,
                         "Carrier 2 makes two trips to the fill zone: the first with one "
                         "bucket, the second with three."),
              HasSubstr("trip 1: 1 bucket from spoil_heap, dumped at fill_zone; trip 2: 3"));
  // A trip left untold, or trips that do not add up to the count, are refused.
  EXPECT_THAT(understood(kPaper,
                         "Make three trips to the dumping site, the first with two "
                         "buckets."),
              StartsWith("REFUSED: 'make three trips to the dumping site': trip 2 with how many"));
  EXPECT_THAT(understood(kPaper,
                         "Take five buckets to the dumping site in two trips: the first "
                         "with two, the second with two."),
              HasSubstr("its trips carry 4 buckets, not 5"));
  // With trucks spoken of last, an ordinal is a truck.
  EXPECT_THAT(understood(kTwo,
                         "Load both trucks once; the first goes to the dumping site, the "
                         "second stays."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket from mound; ends at loading_site"));
}

TEST(TwelfthPartReadings, RepeatedWithAnotherCount) {
  EXPECT_THAT(understood(kPaper,
                         "Load the truck with three buckets and dump it at the dumping "
                         "site. Then do it again with one bucket."),
              HasSubstr("trip 1: 3 buckets from mound, dumped at dumping_site; trip 2: 1 bucket"));
  EXPECT_THAT(understood(kPaper,
                         "Put one bucket at the temporary site and two in the truck; "
                         "repeat with one bucket."),
              StartsWith("REFUSED: 'repeat with one bucket': which count of the work before"));
}

TEST(TwelfthPartReadings, WhatIsLeftAfterALoadingIsTheTruck) {
  EXPECT_THAT(understood(kPaper,
                         "We want the truck loaded with three buckets and left at the "
                         "loading site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound; ends at loading_site"));
  // The soil just dug, left somewhere, is put there ("them" as well as "it").
  EXPECT_THAT(understood(kPaper, "Dig three buckets and leave them at the temporary site."),
              HasSubstr("excavator: 3 buckets from mound to temporary_site"));
  // "stays loaded", "leave it loaded": the state it is left in.
  EXPECT_THAT(
      understood(kTwo,
                 "Load each truck with two buckets; truck 1 dumps at the dumping "
                 "site and truck 2 stays loaded."),
      HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper, "Load the truck twice and leave it loaded."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
}

TEST(TwelfthPartReadings, ALimitPerTripTakesTheFewestTrips) {
  EXPECT_THAT(understood(kPaper, "Move seven buckets to the dumping site, at most three per trip."),
              HasSubstr("3 trips; trip 1: 3 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Haul four buckets to the dumping site, no more than two buckets "
                         "a trip."),
              HasSubstr("2 trips; trip 1: 2 buckets"));
  // A limit with nothing counted, or on the work itself, says nothing of how many.
  EXPECT_THAT(understood(kPaper, "Haul soil to the dumping site, up to two buckets per trip."),
              HasSubstr("is a limit; say how many buckets in all"));
  EXPECT_THAT(understood(kPaper, "Load the truck with up to four buckets."),
              StartsWith("REFUSED: 'load the truck with up to four buckets': 'up to four buckets' "
                         "is a limit"));
}

TEST(TwelfthPartReadings, DugSoilSharedAmongPuts) {
  EXPECT_THAT(understood(kPaper,
                         "Excavate three buckets: two onto the temporary site and one into "
                         "the truck."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Excavate three buckets: two onto the temporary site and one into "
                         "the truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound"));
  // Shares that leave some soil nowhere are refused; so is new digging on top of them.
  EXPECT_THAT(understood(kPaper,
                         "Dig four buckets, one at the temporary site and two into the "
                         "truck."),
              HasSubstr("4 buckets are dug before it and it puts 3; say where the others go"));
  EXPECT_THAT(understood(kPaper,
                         "Dig two buckets, put one at the temporary site, then dig one "
                         "more into the truck."),
              HasSubstr("2 buckets are dug before it and it puts 1"));
}

TEST(TwelfthPartReadings, CountsWhoseNounIsLeftOut) {
  EXPECT_THAT(understood(kTwo,
                         "Truck 1 takes one bucket and truck 2 takes three, both to the "
                         "dumping site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 3 buckets from mound, dumped at "
                        "dumping_site"));
  EXPECT_THAT(understood(kTwo,
                         "Two buckets into truck 2 and one into truck 1, then both to the "
                         "dumping site."),
              HasSubstr("dump_truck_1: 1 trip; trip 1: 1 bucket from mound"));
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets on the temporary site and one more at the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper, "Load the truck with two buckets and one more."),
              HasSubstr("trip 1: 3 buckets from mound"));
  // A count on a move counts nothing it does.
  EXPECT_THAT(understood(kPaper,
                         "Drive the truck to the loading site, then three to the dumping "
                         "site."),
              HasSubstr("of what? say what is counted"));
}

TEST(TwelfthPartReadings, OneTruckOfASharedLoadingDumps) {
  EXPECT_THAT(understood(kTwo,
                         "Load both trucks with one bucket each; truck 1 dumps at the "
                         "dumping site and truck 2 stays at the loading site."),
              HasSubstr("dump_truck_1: 1 trip; trip 1: 1 bucket from mound, dumped at "
                        "dumping_site"));
  EXPECT_THAT(understood(kTwo,
                         "Load both trucks with three buckets in total; truck 2 dumps at the "
                         "dumping site."),
              HasSubstr("the load before is shared by dump_truck_1, dump_truck_2"));
}

TEST(TwelfthPartReadings, FramingAndTripOrigins) {
  EXPECT_THAT(understood(kPaper,
                         "Please arrange for two buckets to be placed at the temporary "
                         "site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Safety first. Load the truck once and dump it at the dumping "
                         "site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper, "Haul two buckets from the loading area to the dumping site."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
  // A haul that names no place goes to the site's dumping site, and says so.
  EXPECT_THAT(understood(kPaper, "Haul two buckets."), HasSubstr("does not say where: to "
                                                                 "dumping_site"));
  EXPECT_THAT(understood(kPaper, "Haul two buckets to the dumping site."),
              Not(HasSubstr("does not say where")));
}

// Found by probing the rules above with sentences of their own.
TEST(TwelfthPartReadings, ProbedSilentMisreads) {
  // "again with three" was read as three more times (four trips of two).
  EXPECT_THAT(
      understood(kPaper,
                 "Send the truck to the dumping site with two buckets, then again "
                 "with three."),
      HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: 3"));
  // "in trips of two" was one trip of two.
  EXPECT_THAT(understood(kPaper, "Deliver six buckets to the dumping site in trips of three."),
              HasSubstr("2 trips; trip 1: 3 buckets"));
  // "...: three times" after the work was one time.
  EXPECT_THAT(understood(kPaper, "Excavate, load, haul, dump: twice."), HasSubstr("2 trips"));
  // "and then two more into the truck" with no verb of its own went to the temporary site.
  EXPECT_THAT(understood(kPaper,
                         "One bucket to the temporary site and then two more into the "
                         "truck, which goes to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at"));
  // "but don't dump the second one" carried both buckets and dumped none.
  EXPECT_THAT(understood(kPaper,
                         "Haul three buckets to the dumping site but don't dump two of "
                         "them."),
              HasSubstr("a truck tips all its bed holds"));
  // "and truck 2 with one": sent where truck 1 was sent.
  EXPECT_THAT(understood(kTwo,
                         "Send truck 2 to the dumping site with two buckets and truck 1 with "
                         "one."),
              Not(HasSubstr("does not say where")));
}

TEST(TwelfthPartReadings, RepeatedUntilTripsAndMomentsNoWorkMakes) {
  // "repeat until the truck has made three trips" was one more time.
  EXPECT_THAT(understood(kPaper,
                         "Haul two buckets to the dumping site; repeat until the truck "
                         "has made three trips."),
              HasSubstr("3 trips"));
  EXPECT_THAT(understood(kPaper, "Put a bucket at the temporary site; repeat until two trips."),
              HasSubstr("counts no trips one can tell"));
  // "after the second bucket" with no loading before it sent the truck away empty.
  EXPECT_THAT(understood(kPaper, "After the third bucket, drive the truck to the dumping site."),
              HasSubstr("no work before it loads that bucket"));
  EXPECT_THAT(understood(kPaper,
                         "Load the truck three times and, after the third bucket, drive "
                         "it to the dumping site."),
              HasSubstr("trip 1: 3 buckets from mound, dumped at dumping_site"));
}

}  // namespace
}  // namespace tandem::planner
