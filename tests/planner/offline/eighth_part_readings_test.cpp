// Readings found by the eighth held-out part (session 25), each as a general rule and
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

TEST(EighthPartReadings, GettingAMachineDoneIsTheParticiplesWork) {
  // "get the truck loaded": one load, not a receive and a load.
  EXPECT_THAT(understood(kPaper, "Get the truck loaded with three buckets."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper, "Please get it loaded once and dumped at the dumping site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
  // "the truck gets two buckets" still receives them.
  EXPECT_THAT(understood(kPaper, "The truck gets one bucket."),
              HasSubstr("trip 1: 1 bucket from mound"));
}

TEST(EighthPartReadings, GettingAMachineSomewhereDrivesIt) {
  EXPECT_THAT(understood(kPaper, "Get the truck to the loading site."),
              HasSubstr("dump_truck: drives to loading_site; ends at loading_site"));
  const std::string said =
      understood(kPaper, "Load the truck twice, then get it over to the dumping site.");
  EXPECT_THAT(said, HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
}

TEST(EighthPartReadings, CoordinatedOrdinalsNameEachMachine) {
  const std::string said = understood(kThree,
                                      "The second and the third carrier take one bucket each "
                                      "to the fill zone.");
  EXPECT_THAT(said, HasSubstr("carrier_2: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, HasSubstr("carrier_3: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, Not(HasSubstr("carrier_1: 1 trip")));
  EXPECT_THAT(
      understood(kTwo, "The first and third trucks take one bucket each to the dumping site."),
      StartsWith("REFUSED: could not place the words 'first third'"));
}

TEST(EighthPartReadings, ARelativeClauseOfAMachineIsItsWork) {
  EXPECT_THAT(understood(kTwo,
                         "Put two buckets into dump truck 2, which then drives to the dumping "
                         "site."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets from mound, dumped at "
                        "dumping_site"));
  // Of the soil, a relative clause is refused rather than guessed.
  EXPECT_THAT(understood(kPaper, "Dig one bucket, which goes to the temporary site."),
              StartsWith("REFUSED: could not place the word 'which'"));
}

TEST(EighthPartReadings, ASizeFramesARequestButCountsNothing) {
  EXPECT_THAT(understood(kPaper, "A short task for the crew: one bucket to the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Put a big load into the truck."),
              StartsWith("REFUSED: could not place the word 'big'"));
}

TEST(EighthPartReadings, NotDiggingSomewhereForbidsOnlyThere) {
  EXPECT_THAT(understood(kPaper,
                         "Do not excavate at the other excavation point; put one bucket at the "
                         "temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Move the excavator to excavation point 2 and dig one bucket for the "
                         "temporary site, but never dig at excavation point 2."),
              StartsWith("REFUSED: the instruction says not to excavate at excavation_point_2"));
  EXPECT_THAT(understood(kPaper, "Never excavate. Put one bucket at the temporary site."),
              StartsWith("REFUSED: the instruction says not to excavate,"));
}

}  // namespace
}  // namespace tandem::planner
