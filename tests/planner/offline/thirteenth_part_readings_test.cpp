// Readings found by the thirteenth held-out part (session 26), each as a general rule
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
using ::testing::StartsWith;

TEST(ThirteenthPartReadings, FramingThatIsNoWork) {
  EXPECT_THAT(understood(kPaper, "Heads up: two buckets go on the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  // "one thing" heads the work; "that's all" ends it (it was read as the work again).
  EXPECT_THAT(understood(kPaper, "One more thing: load the truck twice. That's it, thanks."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper, "Put a bucket at the temporary site. That is all."),
              Not(HasSubstr("; 1 bucket from mound to temporary_site")));
}

TEST(ThirteenthPartReadings, MovedIntoATruckIsLoaded) {
  // It went to the temporary site.
  EXPECT_THAT(understood(kPaper, "Move three buckets from the pile into the truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound; ends at loading_site"));
}

TEST(ThirteenthPartReadings, ASharePerTruckMakesTheCount) {
  // "two per truck" was two per trip, eight buckets in all.
  EXPECT_THAT(understood(kTwo,
                         "Haul six buckets to the dumping site with both trucks, three per "
                         "truck."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 3 buckets from mound"));
  EXPECT_THAT(understood(kThree,
                         "Take six buckets to the fill zone with all carriers, three per "
                         "carrier."),
              HasSubstr("for 3 trucks is 9 buckets, not 6"));
}

TEST(ThirteenthPartReadings, NotLeftSomewhereAndNotLeavingIt) {
  // "do not leave it at the dumping site" forbade the trip there.
  EXPECT_THAT(understood(kPaper,
                         "Take a bucket to the dumping site, but don't leave the truck "
                         "there; drive it back to the parking."),
              HasSubstr("dumped at dumping_site; drives to parking; ends at parking"));
  EXPECT_THAT(understood(kPaper,
                         "Take a bucket to the dumping site; the truck must not stay at "
                         "the dumping site."),
              HasSubstr("leaves dump_truck at dumping_site; say where it goes after"));
  // "must not leave the loading site" is staying there.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck three times; it must not leave the loading "
                         "area."),
              HasSubstr("trip 1: 3 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper,
                         "Don't leave any soil at the temporary site; put two buckets "
                         "there."),
              HasSubstr("not to put soil at temporary_site"));
}

TEST(ThirteenthPartReadings, NothingGoesThere) {
  // It drove the truck to the temporary site.
  EXPECT_THAT(understood(kPaper,
                         "Nothing goes on the temporary site; haul one bucket to the "
                         "dumping site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper, "Nothing goes to the temporary site; drop a bucket there."),
              HasSubstr("not to put soil at temporary_site"));
}

TEST(ThirteenthPartReadings, CountsAfterAColonCountTheWorkBefore) {
  // Read as a second haul (three buckets).
  EXPECT_THAT(understood(kPaper,
                         "Carry soil from the pile to the dumping site: three buckets in "
                         "the truck."),
              Not(HasSubstr("trip 2")));
  EXPECT_THAT(understood(kPaper,
                         "Carry soil from the pile to the dumping site: three buckets by "
                         "truck."),
              HasSubstr("1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
}

TEST(ThirteenthPartReadings, PlacesAndPartsOfBuckets) {
  EXPECT_THAT(understood(kPaper, "Unload two buckets at the stock area."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Scoop two buckets out of the pile into the truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound"));
  EXPECT_THAT(understood(kPaper, "Haul one point five buckets to the dumping site."),
              StartsWith("REFUSED: could not place the word 'point'"));
  // "where it started", "its starting position" (was the excavator's initial pose).
  EXPECT_THAT(understood(kPaper,
                         "Haul a bucket to the dumping site, then send the truck back to "
                         "where it started."),
              HasSubstr("drives to parking; ends at parking"));
  EXPECT_THAT(understood(kTwo,
                         "Truck 2 hauls a bucket to the dumping site and returns to its "
                         "starting position."),
              HasSubstr("drives to parking_2; ends at parking_2"));
}

TEST(ThirteenthPartReadings, PutInAnother) {
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets in the truck, then put in another, and haul "
                         "them to the dumping site."),
              HasSubstr("trip 1: 3 buckets from mound, dumped at dumping_site"));
}

// Found by probing after the part's rules.
TEST(ThirteenthPartReadings, ProbedMisreads) {
  // "...; the truck carries; two buckets in total" read as a third haul.
  EXPECT_THAT(
      understood(kPaper,
                 "The excavator digs; the truck hauls; three buckets in total to "
                 "the dumping site."),
      HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
  // A counted haul and a different total are refused, not one of them dropped.
  EXPECT_THAT(understood(kPaper, "Haul two buckets to the dumping site. Five buckets in total."),
              HasSubstr("2 buckets, and 5 in total; say how many trips"));
  // "between them": shared by the trucks named.
  EXPECT_THAT(understood(kThree,
                         "Carriers 1 and 3 haul four buckets between them to the fill "
                         "zone."),
              HasSubstr("carrier_3: 1 trip; trip 1: 2 buckets"));
  // A chain of clauses with no verb of their own takes the verb of the last that had one,
  // and "all" is every truck of the work so far (was the last two).
  EXPECT_THAT(understood(kThree,
                         "Load carrier 3 with two buckets, carrier 1 with one, and "
                         "carrier 2 with one; all go to the fill zone."),
              HasSubstr("carrier_1: 1 trip; trip 1: 1 bucket from spoil_heap, dumped at "
                        "fill_zone"));
}

}  // namespace
}  // namespace tandem::planner
