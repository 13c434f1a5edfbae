// Readings found by the seventeenth held-out part (session 28), each as a general rule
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

// A site whose one truck is "dump_truck": "dump truck 2" read the id and then "2" as a
// count of the work, and planned two loads for a truck the site does not have.
TEST(SeventeenthPartReadings, ANumberAfterAMachinesNameNumbersTheMachine) {
  EXPECT_THAT(understood(kPaper, "Take dump truck 2 to the parking."),
              HasSubstr("REFUSED: could not place the word '2' (the site has 1 dump truck)"));
  EXPECT_THAT(understood(kPaper, "Have excavator 3 put one bucket on the temporary site."),
              HasSubstr("REFUSED: could not place the word '3' (the site has 1 excavator)"));
  // The one there is, by its number; a count after the name still counts.
  EXPECT_THAT(understood(kPaper, "Dump truck 1 hauls two buckets to the dumping site."),
              HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound"));
  EXPECT_THAT(understood(kPaper, "Load the dump truck 2 times and send it to the dumping site."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
  EXPECT_THAT(understood(kThree, "Carrier 4 hauls a bucket to the fill zone."),
              HasSubstr("REFUSED: could not place the word '4'"));
}

}  // namespace
}  // namespace tandem::planner
