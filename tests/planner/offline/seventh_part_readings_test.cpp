// Readings found by the seventh held-out part (session 24), each as a general rule and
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

TEST(SeventhPartReadings, NotReturningForbidsOnlyTheWayBack) {
  EXPECT_THAT(understood(kPaper,
                         "Haul one bucket to the dumping site and do not return the "
                         "truck."),
              HasSubstr("dumped at dumping_site; ends at dumping_site"));
}

TEST(SeventhPartReadings, MoreFramingWordsCarryNoWork) {
  EXPECT_THAT(understood(kPaper,
                         "Hello crew, quick request: put one bucket at the temporary "
                         "site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "It would help if the excavator dug one bucket for the "
                         "temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(SeventhPartReadings, MannerAndHedgesCarryNoWork) {
  EXPECT_THAT(understood(kPaper,
                         "Carefully load the truck twice and slowly drive it to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Cheers folks, please dig one bucket for the temporary site "
                         "asap."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(SeventhPartReadings, SoilThatEndsUpSomewhereIsTakenThere) {
  EXPECT_THAT(understood(kPaper, "Make sure two buckets end up at the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

TEST(SeventhPartReadings, AfterItIsThen) {
  const std::string said = understood(kTwo,
                                      "Dump truck 1 takes one bucket to the dumping site, and "
                                      "after it, dump truck 2 takes one bucket there too.");
  EXPECT_THAT(said, HasSubstr("dump_truck_1: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket"));
}

TEST(SeventhPartReadings, StayingPutIsNoPut) {
  const std::string said =
      understood(kPaper, "Put two buckets at the temporary site; the truck stays put.");
  EXPECT_THAT(said, HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(said, Not(HasSubstr("dump_truck")));
}

TEST(SeventhPartReadings, BucketsAtAPlaceOnlyTrucksReachAreHauledThere) {
  EXPECT_THAT(understood(kPaper, "Three buckets at the dumping site, please."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
}

TEST(SeventhPartReadings, TheSoilSpokenOfTakenInTripsIsThatSoilNotMore) {
  EXPECT_THAT(understood(kPaper,
                         "Four buckets go to the dumping site. The truck takes them in "
                         "two trips."),
              HasSubstr("dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at "
                        "dumping_site; trip 2: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets into the truck; the truck takes them to the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
}

}  // namespace
}  // namespace tandem::planner
