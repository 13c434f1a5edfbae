// Readings found by the nineteenth held-out part (session 29), each as a general rule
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

// "Send the truck to dumping site 2" planned two loads: a number right after a place's
// name, where the phrase ends, names a place, and the site has no such place.
TEST(NineteenthPartReadings, ANumberAfterAPlacesNameNumbersThePlace) {
  EXPECT_THAT(understood(kPaper, "Drive the truck to parking 2."),
              HasSubstr("REFUSED: could not place the word '2' (the site has no parking 2"));
  EXPECT_THAT(understood(kThree, "Haul a bucket to fill zone 3, then stop."),
              HasSubstr("REFUSED: could not place the word '3' (the site has no fill zone 3"));
  // A count after the name still counts; "excavation point 2" is a place of the site.
  EXPECT_THAT(understood(kPaper, "Take one bucket to the dumping site 2 times."),
              HasSubstr("dump_truck: 2 trips"));
  EXPECT_THAT(understood(kPaper, "Dig one bucket at excavation point 2 for the temporary site."),
              HasSubstr("1 bucket from excavation_point_2 to temporary_site"));
  EXPECT_THAT(understood(kTwo,
                         "Load both trucks once and send them to the dumping site one after "
                         "the other."),
              HasSubstr("dump_truck_2: 1 trip"));
}

// "... and nothing for the truck" planned a second bucket: "nothing", "none" as what
// the work moves is no soil there.
TEST(NineteenthPartReadings, NothingOrNoneIsNoSoil) {
  EXPECT_THAT(understood(kPaper, "Dig two buckets for the temporary site and none for the truck."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site; ends at"));
  EXPECT_THAT(understood(kPaper, "Put nothing in the truck."), HasSubstr("REFUSED"));
  EXPECT_THAT(understood(kPaper,
                         "Haul one bucket to the dumping site and put nothing on the "
                         "temporary site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound, dumped at dumping_site"));
  // "nothing else", "nothing more" keep their readings.
  EXPECT_THAT(understood(kPaper, "Put two buckets on the temporary site and nothing else."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
}

// "never leave the loading site" was read as leaving no soil there, which forbade
// loading the truck: a place as the object of "leave" is where the machine departs.
TEST(NineteenthPartReadings, NotLeavingAPlaceIsStayingThere) {
  EXPECT_THAT(understood(kPaper, "Load the truck once and do not leave the loading site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound; ends at loading_site"));
  EXPECT_THAT(understood(kPaper,
                         "Don't leave any soil at the temporary site; haul one bucket to "
                         "the dumping site."),
              HasSubstr("dumped at dumping_site"));
}

// "half a dozen", "a dozen"; "and back again"; "stop at"; "haul both" where the site
// has one truck.
TEST(NineteenthPartReadings, DozensBackAgainStopsAndBothBuckets) {
  EXPECT_THAT(understood(kPaper, "Take half a dozen buckets to the dumping site in three trips."),
              HasSubstr("dump_truck: 3 trips; trip 1: 2 buckets"));
  EXPECT_THAT(understood(kPaper, "Put a dozen buckets on the temporary site."),
              HasSubstr("excavator: 12 buckets from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Send the truck to the loading site and back again."),
              HasSubstr("dump_truck: drives to loading_site; drives to parking; ends at parking"));
  EXPECT_THAT(understood(kPaper,
                         "Haul a bucket to the dumping site without stopping at the "
                         "temporary site."),
              HasSubstr("trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kPaper,
                         "Load two buckets into the truck, then take both to the dumping "
                         "site."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
  // With nothing counted before it, "both" is still two trucks the site does not have.
  EXPECT_THAT(understood(kPaper, "Send both to the dumping site."),
              HasSubstr("REFUSED: could not place the word 'both' (the site has 1 dump truck)"));
}

}  // namespace
}  // namespace tandem::planner
