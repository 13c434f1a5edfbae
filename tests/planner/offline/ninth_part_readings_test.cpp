// Readings found by the ninth held-out part (session 25), each as a general rule and
// tested on sentences of its own: the held-out entries themselves stay in the corpus.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/planner/offline/understood.hpp"

namespace tandem::planner {
namespace {

using readings::kPaper;
using readings::kThree;
using readings::understood;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(NinthPartReadings, FewerPutThanDugIsRefusedNotACrash) {
  // The haul this put would open cannot be one; the planner crashed here before.
  EXPECT_THAT(understood(kPaper,
                         "Dig four buckets, then load one bucket into the truck and haul "
                         "it to the dumping site."),
              StartsWith("REFUSED: "));
}

TEST(NinthPartReadings, InOneGoIsOneTrip) {
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets and haul them to the dumping site in a single "
                         "go."),
              HasSubstr("1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
}

TEST(NinthPartReadings, BucketsInEachIsWhatEachTripCarries) {
  EXPECT_THAT(understood(kPaper, "Make two trips to the dumping site with two buckets on each."),
              HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: 2 "
                        "buckets"));
  // Of soil put on the ground, "each" counts nothing.
  EXPECT_THAT(understood(kPaper, "Put two buckets at the temporary site. One bucket each."),
              StartsWith("REFUSED: 'put two buckets at the temporary site': 'one bucket each'"));
}

TEST(NinthPartReadings, ExactnessAndARecordAreNoWork) {
  EXPECT_THAT(understood(kPaper, "For the record: put precisely one bucket at the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(NinthPartReadings, ADumpCountedWithNothingLoadedIsAHaul) {
  EXPECT_THAT(understood(kPaper, "Dump two buckets at the dumping site with the truck."),
              HasSubstr("1 trip; trip 1: 2 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper, "Dump a bucket at the dumping site with the truck. Repeat once."),
              HasSubstr("2 trips"));
  // A dump that restates the haul before is that haul's dump.
  EXPECT_THAT(understood(kPaper,
                         "Haul three buckets to the dumping site and dump three buckets "
                         "there."),
              HasSubstr("1 trip; trip 1: 3 buckets"));
}

TEST(NinthPartReadings, PlacesAfterACommaBelongToTheClauseBefore) {
  EXPECT_THAT(understood(kThree, "We move two buckets, from the heap to the yard."),
              HasSubstr("excavator: 2 buckets from spoil_heap to stockpile_yard"));
}

TEST(NinthPartReadings, TheFirstOneOfAPutIsABucket) {
  EXPECT_THAT(understood(kPaper,
                         "Put a bucket at the temporary site two more times after putting "
                         "the first one."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site; 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "After dropping the first one, drop two more at the temporary "
                         "site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site; 2 buckets"));
}

}  // namespace
}  // namespace tandem::planner
