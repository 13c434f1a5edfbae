// Readings found by the sixteenth held-out part (session 27) and the probes after it,
// each as a general rule tested on sentences of its own: the held-out entries
// themselves stay in the corpus.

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
using ::testing::Not;

TEST(SixteenthPartReadings, ATruckDumpingTheSoilJustDugCarriesIt) {
  // The soil went to the temporary site and the truck "dumped" with nothing in it.
  EXPECT_THAT(
      understood(kPaper,
                 "Dig three buckets and empty them at the dumping site with the "
                 "truck."),
      HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Dig three buckets and empty them at the dumping site with the "
                         "truck."),
              Not(HasSubstr("temporary_site")));
}

TEST(SixteenthPartReadings, SomeBucketsIsNoCount) {
  EXPECT_THAT(understood(kPaper, "Put some buckets on the temporary site."),
              HasSubstr("REFUSED: could not place the word 'some' (how many?"));
  EXPECT_THAT(understood(kPaper, "Make any trips you need to the dumping site."),
              HasSubstr("REFUSED"));
  // Soil itself, uncounted, is still one bucket as "the soil" is.
  EXPECT_THAT(understood(kPaper, "Put some soil on the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
}

TEST(SixteenthPartReadings, FramingAndManner) {
  EXPECT_THAT(understood(kPaper, "To be safe, put one bucket on the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Be careful: haul one bucket to the dumping site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Haul four buckets to the dumping site in as few trips as possible, "
                         "two per trip."),
              HasSubstr("2 trips; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper,
                         "Load the truck once and haul it to the dumping site; in the "
                         "end, park it."),
              HasSubstr("ends at parking"));
}

TEST(SixteenthPartReadings, TheSameAtAnotherPlace) {
  // "do the same at the dumping site with the truck" was refused ("for 0 trucks"); "the
  // same at the dumping site" drove the truck there empty; "haul two there and do the
  // same at the temporary site" hauled to the dumping site twice (silently).
  EXPECT_THAT(understood(kPaper,
                         "Put two buckets on the temporary site; then the same at the "
                         "dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at "
                        "dumping_site"));
  const std::string there = understood(
      kPaper, "Haul one bucket to the dumping site and do the same at the temporary site.");
  EXPECT_THAT(there, HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(there, HasSubstr("dump_truck: 1 trip;"));
  EXPECT_THAT(understood(kPaper,
                         "Load the truck, haul it to the dumping site and park it; then "
                         "do the same at the temporary site."),
              HasSubstr("REFUSED"));
}

TEST(SixteenthPartReadings, WhatEachTripCarriesSaidAfterTheTrips) {
  // "make two trips ..., carrying two buckets each time" was three trips (1, 1, 2), and
  // "haul two buckets ..., carrying one each time" three buckets (silently).
  EXPECT_THAT(understood(kThree,
                         "Carrier 1 makes two trips to the fill zone, carrying one "
                         "bucket each time."),
              HasSubstr("carrier_1: 2 trips; trip 1: 1 bucket from spoil_heap, dumped at "
                        "fill_zone; trip 2: 1 bucket"));
  EXPECT_THAT(understood(kPaper, "Haul four buckets to the dumping site, taking two each time."),
              HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: "
                        "2 buckets from mound, dumped at dumping_site; ends"));
  EXPECT_THAT(understood(kPaper,
                         "Drive the truck to the dumping site three times, carrying one "
                         "bucket each time."),
              HasSubstr("3 trips; trip 1: 1 bucket"));
}

TEST(SixteenthPartReadings, BackAndForthBetweenTwoPlacesIsTrips) {
  EXPECT_THAT(understood(kPaper,
                         "Drive back and forth between the loading area and the dump "
                         "site three times with one bucket each time."),
              HasSubstr("3 trips; trip 1: 1 bucket from mound, dumped at dumping_site"));
  // Soil put "between" two places is put at neither.
  EXPECT_THAT(understood(kPaper, "Put a bucket between the mound and the temporary site."),
              HasSubstr("REFUSED: could not place the word 'between'"));
  // The loading site takes soil only in a truck.
  EXPECT_THAT(understood(kPaper, "Put two buckets at the loading site."),
              HasSubstr("REFUSED: soil released at loading_site goes into a truck's bed"));
}

TEST(SixteenthPartReadings, TripsToldOneByOneWithNoCountOfThemBefore) {
  // "haul four buckets; the first trip takes three, the second one" was three trips of
  // 4, 3 and 3 buckets (silently).
  EXPECT_THAT(understood(kPaper,
                         "Haul five buckets to the dumping site; the first trip takes "
                         "two, the second three."),
              HasSubstr("2 trips; trip 1: 2 buckets from mound, dumped at dumping_site; trip 2: "
                        "3 buckets"));
  // Told trips must make the count.
  EXPECT_THAT(understood(kPaper,
                         "Haul five buckets to the dumping site; the first trip takes "
                         "two."),
              HasSubstr("REFUSED: 'haul five buckets to the dumping site': its trips carry 2 "
                        "buckets, not 5"));
  EXPECT_THAT(understood(kPaper,
                         "Haul five buckets to the dumping site; the second trip takes "
                         "two."),
              HasSubstr("REFUSED"));
}

TEST(SixteenthPartReadings, DigsOneAfterAnotherAreOneHeapOfSoil) {
  // "dig a bucket, then another, then another, and drop all three there" was refused
  // (the first two were left on the temporary site as soil nobody placed).
  EXPECT_THAT(understood(kPaper,
                         "Dig one bucket, then another one, and put both into the "
                         "truck."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound; ends"));
  EXPECT_THAT(understood(kPaper,
                         "Dig once. Dig twice more. Put the three buckets on the "
                         "temporary site."),
              HasSubstr("excavator: 3 buckets from mound to temporary_site"));
}

TEST(SixteenthPartReadings, TheSecondOneAfterTheFirstBucketIsABucket) {
  // "the second one in the truck" was read as a truck, and both buckets went to the
  // temporary site (silently).
  const std::string said = understood(
      kPaper, "Drop the first bucket onto the temporary site and the second one into the truck.");
  EXPECT_THAT(said, HasSubstr("excavator: 1 bucket from mound to temporary_site; ends"));
  EXPECT_THAT(said, HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket"));
}

}  // namespace
}  // namespace tandem::planner
