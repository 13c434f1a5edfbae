// Readings found by the twentieth held-out part (session 29), each as a general rule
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

// "three loads of three" was refused (9 and 3 buckets): loads of a number, with no noun
// after it, are truckloads of that many buckets, as "two loads of three buckets" are.
TEST(TwentiethPartReadings, LoadsOfANumberAreTruckloads) {
  EXPECT_THAT(
      understood(kPaper, "Transport six buckets to the dumping site in three loads of two."),
      HasSubstr("dump_truck: 3 trips; trip 1: 2 buckets"));
  EXPECT_THAT(
      understood(kThree, "Carrier 1 hauls four buckets to the fill zone, two loads of two."),
      HasSubstr("carrier_1: 2 trips; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Load the truck with three loads of soil."),
              HasSubstr("dump_truck: 1 trip; trip 1: 3 buckets"));
}

// ", one by one," between a verb and its place closed the clause before the place.
TEST(TwentiethPartReadings, AnAsideBetweenCommasStaysInItsClause) {
  EXPECT_THAT(understood(kPaper, "Drop two buckets, one by one, on the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Load the truck twice, in turn, and send it to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets"));
}

// "put a bucket on the temporary site; do the same for the truck": the same soil work,
// into that truck (it was refused: the work before was for no truck).
TEST(TwentiethPartReadings, TheSameForATruckAfterWorkOnTheGroundLoadsIt) {
  EXPECT_THAT(
      understood(kPaper,
                 "Put two buckets on the temporary site. Do the same for the truck, "
                 "then haul it to the dumping site."),
      HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(
      understood(kThree,
                 "Put one bucket in the yard and do the same for carrier 2; then "
                 "carrier 2 goes to the fill zone."),
      HasSubstr("carrier_2: 1 trip; trip 1: 1 bucket from spoil_heap, dumped at fill_zone"));
}

}  // namespace
}  // namespace tandem::planner
