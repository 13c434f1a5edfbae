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
using ::testing::AllOf;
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

// Found by probing the rules above with sentences of other shapes (silent misreads before).
TEST(EighthPartReadings, TimesOfCountedLoadingMultiply) {
  EXPECT_THAT(understood(kPaper, "Load two buckets into the truck three times."),
              HasSubstr("trip 1: 6 buckets from mound"));
  EXPECT_THAT(understood(kPaper, "Drop three buckets at the temporary site twice."),
              HasSubstr("excavator: 6 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Load the truck with one bucket, three times."),
              HasSubstr("trip 1: 3 buckets from mound; ends at loading_site"));
}

TEST(EighthPartReadings, ASecondCountAfterAndIsMoreWorkOfTheVerb) {
  const std::string said = understood(kPaper,
                                      "Drop 1 bucket at the temporary site and 3 buckets "
                                      "into the truck.");
  EXPECT_THAT(said, HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(said, HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets into the truck and a bucket at the temporary "
                         "site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(EighthPartReadings, TwoCountsForOneWorkAreRefused) {
  EXPECT_THAT(understood(kPaper, "Excavate 3 buckets and 2 buckets."),
              StartsWith("REFUSED: 'excavate 3 buckets and': 3 and 2 buckets"));
  // "a load of two buckets" is one count, the buckets.
  EXPECT_THAT(understood(kPaper, "Carry a load of three buckets to the dumping site."),
              HasSubstr("trip 1: 3 buckets from mound, dumped at dumping_site"));
}

TEST(EighthPartReadings, EachTimeRepeatsFromTheCountedLoading) {
  EXPECT_THAT(understood(kPaper,
                         "Load the truck three times and empty it at the dumping site "
                         "each time."),
              HasSubstr("3 trips; trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets into the truck twice; after each load, haul "
                         "it to the dumping site."),
              HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip "
                        "2: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Load the truck twice. Every time it gets loaded, take it to "
                         "the dumping site."),
              HasSubstr("2 trips"));
  // Each time of a clause that is not the loading is not guessed.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck twice; each time it drives off, level the "
                         "leveling area."),
              StartsWith("REFUSED: could not place the word 'drives'"));
  EXPECT_THAT(understood(kPaper, "Each time, dump the truck at the dumping site."),
              StartsWith("REFUSED: 'dump the truck at the dumping site': each time of what?"));
}

TEST(EighthPartReadings, SendingSomeOfTheTrucksLoadedAlikeSendsOnlyThem) {
  const std::string said = understood(kTwo,
                                      "Load both trucks with one bucket each, then send truck "
                                      "1 to the dumping site.");
  EXPECT_THAT(said, HasSubstr("dump_truck_1: 1 trip; trip 1: 1 bucket from mound, dumped at "
                              "dumping_site"));
  EXPECT_THAT(said, HasSubstr("dump_truck_2: 1 trip; trip 1: 1 bucket from mound; ends at "
                              "loading_site"));
  // A load shared between them cannot be split by a guess.
  EXPECT_THAT(understood(kTwo,
                         "Load both trucks with three buckets in total and send truck 2 to the "
                         "dumping site."),
              HasSubstr("REFUSED: 'send truck 2 to the dumping site': the load before is shared"));
}

TEST(EighthPartReadings, MachinesLeftOutAreTakenOutOfTheOthers) {
  EXPECT_THAT(understood(kTwo, "All but dump truck 1 haul two buckets to the dumping site."),
              AllOf(HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets"),
                    Not(HasSubstr("dump_truck_1: 1 trip"))));
  const std::string said = understood(kThree,
                                      "Load every carrier except carrier 3 with one bucket and "
                                      "send them to the fill zone.");
  EXPECT_THAT(said, HasSubstr("carrier_1: 1 trip"));
  EXPECT_THAT(said, HasSubstr("carrier_2: 1 trip"));
  EXPECT_THAT(said, Not(HasSubstr("carrier_3: 1 trip")));
  EXPECT_THAT(understood(kThree, "Every carrier but the second hauls a bucket to the fill zone."),
              StartsWith("REFUSED: could not place the word 'second'"));
  EXPECT_THAT(understood(kPaper, "Load three buckets except one into the truck."),
              StartsWith("REFUSED: could not place the word 'except'"));
}

TEST(EighthPartReadings, RepeatUntilACountIsThatManyInAll) {
  EXPECT_THAT(understood(kPaper,
                         "Load two buckets into the truck and dump them at the dumping site; "
                         "repeat until eight buckets are delivered."),
              HasSubstr("4 trips"));
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets at the temporary site and repeat until three buckets "
                         "are there."),
              StartsWith("REFUSED: 'repeat until"));
}

TEST(EighthPartReadings, BackAfterAHaulIsWhereTheTripsStarted) {
  EXPECT_THAT(understood(kPaper,
                         "Take one bucket to the dumping site with the truck, then bring it "
                         "back."),
              HasSubstr("dumped at dumping_site; drives to loading_site; ends at loading_site"));
  // A count for a drive to the loading site says nothing of where the buckets go.
  EXPECT_THAT(understood(kPaper, "Drive the truck to the loading site with three buckets."),
              StartsWith("REFUSED: 'drive the truck to the loading site with three buckets': "
                         "dump_truck goes to loading_site"));
}

TEST(EighthPartReadings, SoilSpokenOfAgainIsDugBackFromWhereItWasPut) {
  EXPECT_THAT(understood(kPaper,
                         "Drop two buckets at the temporary site; later load them into the "
                         "truck."),
              HasSubstr("trip 1: 2 buckets from temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Put three buckets at the temporary site, then load the truck with "
                         "those buckets."),
              HasSubstr("trip 1: 3 buckets from temporary_site"));
  EXPECT_THAT(understood(kPaper,
                         "Put one bucket at the temporary site, then load those two buckets "
                         "into the truck."),
              StartsWith("REFUSED: 'then load those two buckets into the truck': 2 buckets, and "
                         "1 were put at temporary_site"));
  // Soil dug and not yet put anywhere is what "them" is.
  EXPECT_THAT(understood(kPaper, "Dig two buckets and load them into the truck."),
              HasSubstr("trip 1: 2 buckets from mound"));
}

TEST(EighthPartReadings, AnotherNIsThatManyMore) {
  EXPECT_THAT(understood(kPaper, "Put one bucket into the truck, then another 2."),
              HasSubstr("trip 1: 3 buckets from mound"));
}

TEST(EighthPartReadings, ABoundIsNoCountOfWork) {
  EXPECT_THAT(understood(kPaper, "Load no more than three buckets into the truck."),
              StartsWith("REFUSED: 'load no more than three buckets into the truck': 'no more "
                         "than three buckets' is a limit"));
  // A bound on other work, said apart, still holds it.
  EXPECT_THAT(understood(kPaper, "Load one bucket into the truck and do not dig more than once."),
              HasSubstr("trip 1: 1 bucket from mound"));
}

TEST(EighthPartReadings, LoadingEachTimeADigIsCountedIsThatLoading) {
  EXPECT_THAT(understood(kPaper,
                         "Dig three times, putting the soil into the truck every time, then take "
                         "it all to the dumping site."),
              HasSubstr("1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
}

TEST(EighthPartReadings, AMachineNamedAfterTheWorkDoesItLikewise) {
  const std::string said = understood(kThree,
                                      "Carrier 3 hauls one bucket to the fill zone, then carrier "
                                      "1 does the same, then carrier 2.");
  EXPECT_THAT(said, HasSubstr("carrier_1: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, HasSubstr("carrier_2: 1 trip; trip 1: 1 bucket"));
  EXPECT_THAT(said, HasSubstr("carrier_3: 1 trip; trip 1: 1 bucket"));
  // "too": the same work, counted alike, not a drive there.
  EXPECT_THAT(understood(kTwo, "Truck 1 takes two buckets to the dumping site. Truck 2 as well."),
              HasSubstr("dump_truck_2: 1 trip; trip 1: 2 buckets from mound, dumped"));
  EXPECT_THAT(understood(kThree, "Carrier 2."),
              StartsWith("REFUSED: 'carrier 2': what is carrier_2 to do?"));
}

TEST(EighthPartReadings, AMachineFirstOrdersTheWorkBefore) {
  const std::string said = understood(kThree,
                                      "Carriers 1 and 3 take a bucket each to the fill zone, "
                                      "carrier 3 first.");
  EXPECT_LT(said.find("carrier_3: 1 trip"), said.find("carrier_1: 1 trip")) << said;
  EXPECT_THAT(understood(kThree,
                         "Carriers 1 and 3 take a bucket each to the fill zone, carrier 2 "
                         "first."),
              StartsWith("REFUSED: 'carrier 2 first': first of which?"));
}

}  // namespace
}  // namespace tandem::planner
