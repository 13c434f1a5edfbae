// Readings found by the twenty-first held-out part (session 29), each as a general
// rule tested on sentences of its own: the held-out entries themselves stay in the
// corpus.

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

// "do that again twice more" did the work three more times ("again" and "twice more"
// added): again with a count of more is that count.
TEST(TwentyFirstPartReadings, AgainWithACountOfMoreIsThatCount) {
  EXPECT_THAT(
      understood(kPaper, "Haul a bucket to the dumping site and do it again two more times."),
      HasSubstr("dump_truck: 3 trips"));
  EXPECT_THAT(understood(kPaper, "Haul a bucket to the dumping site and then do it again."),
              HasSubstr("dump_truck: 2 trips"));
}

// "a second bucket into the truck" was read as the second truck; "repeat both steps"
// as both trucks.
TEST(TwentyFirstPartReadings, ASecondBucketAndBothStepsAreWorkNotTrucks) {
  EXPECT_THAT(understood(kPaper,
                         "Put one bucket on the temporary site and a second bucket in the "
                         "truck; then the truck takes it to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 1 bucket from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kThree,
                         "Load carrier 1 once and send it to the fill zone; repeat all the "
                         "steps once."),
              HasSubstr("carrier_1: 2 trips"));
  // The ordinal of a truck is still a truck.
  EXPECT_THAT(
      understood(kTwo, "Load the second truck with a bucket and haul it to the dumping site."),
      HasSubstr("dump_truck_2: 1 trip"));
}

// Who asks for the work, and a machine said to be available, frame it.
TEST(TwentyFirstPartReadings, WhoAsksAndWhatIsAvailableFrameTheWork) {
  EXPECT_THAT(understood(kPaper, "The foreman asks for one bucket on the temporary site."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kTwo,
                         "Only truck 1 is available: take one bucket with it to the dumping "
                         "site."),
              HasSubstr("dump_truck_1: 1 trip; trip 1: 1 bucket"));
}

}  // namespace
}  // namespace tandem::planner
