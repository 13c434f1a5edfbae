// Readings found by the tenth held-out part (session 25), each as a general rule and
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
using ::testing::StartsWith;

TEST(TenthPartReadings, EqualTripsCarryAlikeOrAreRefused) {
  EXPECT_THAT(
      understood(kPaper, "Take four buckets to the dumping site in two equal trips."),
      HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: 2"));
  EXPECT_THAT(understood(kPaper, "Take five buckets to the dumping site in two equal trips."),
              StartsWith("REFUSED: 'equal': 5 buckets do not split evenly into 2 trips (3 + 2)"));
  EXPECT_THAT(understood(kPaper, "Divide five buckets equally over two trips to the dumping site."),
              StartsWith("REFUSED: 'equally'"));
}

TEST(TenthPartReadings, TransferIsAMove) {
  EXPECT_THAT(understood(kThree, "Transfer two buckets from the heap to the yard."),
              HasSubstr("excavator: 2 buckets from spoil_heap to stockpile_yard"));
}

TEST(TenthPartReadings, ThanksInAdvanceIsNoWork) {
  EXPECT_THAT(understood(kPaper, "Two buckets at the temporary site, thanks in advance."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
}

TEST(TenthPartReadings, MachinesNamedInTurnOrderTheWorkBefore) {
  const std::string said = understood(kThree,
                                      "Every carrier takes a bucket to the fill zone, first "
                                      "carrier 3, then carrier 1, then carrier 2.");
  EXPECT_LT(said.find("carrier_3: 1 trip"), said.find("carrier_1: 1 trip")) << said;
  EXPECT_LT(said.find("carrier_1: 1 trip"), said.find("carrier_2: 1 trip")) << said;
  EXPECT_EQ(said.find("2 trips"), std::string::npos) << "no more work: " << said;
}

TEST(TenthPartReadings, NotParkingForbidsOnlyTheParking) {
  EXPECT_THAT(understood(kTwo,
                         "Dump truck 2 takes one bucket to the dumping site; do not park it "
                         "afterwards."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket from mound, dumped at "
                        "dumping_site; ends at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Haul one bucket to the dumping site, then park the truck, but "
                         "don't park it."),
              StartsWith("REFUSED: "));
}

TEST(TenthPartReadings, ACountIntoATruckAfterAPutIsThatMany) {
  const std::string said =
      understood(kPaper, "First two buckets at the temporary site, then three into the truck.");
  EXPECT_THAT(said, HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(said, HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
}

TEST(TenthPartReadings, TheSameAgainNTimesIsNMore) {
  EXPECT_THAT(understood(kPaper,
                         "Haul one bucket to the dumping site. Then the same again three "
                         "times."),
              HasSubstr("4 trips"));
}

// Found by the eleventh part (scored 41/45 at first).
TEST(EleventhPartReadings, WhenItIsLoadedAfterTheLoadingOnlyOrders) {
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets into the truck; once it is loaded, haul it to "
                         "the dumping site."),
              HasSubstr("1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper, "Load the truck twice. When it has been loaded, load it again."),
              HasSubstr("trip 1: 3 buckets"));
}

TEST(EleventhPartReadings, AMachinePutSomewhereIsMovedThere) {
  // Was a load and a dump: the truck is what is put, not soil.
  EXPECT_THAT(understood(kPaper, "Drop the truck off at the dumping site."),
              StartsWith("REFUSED: "));
  EXPECT_THAT(understood(kPaper, "Dig one bucket and set it down at the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(EleventhPartReadings, OperatorsAndDriversFrameAHeading) {
  EXPECT_THAT(understood(kPaper, "To the drivers and staff: one bucket at the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

}  // namespace
}  // namespace tandem::planner
