// Readings found by the eighteenth held-out part (session 29), each as a general rule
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

// "Get two buckets to the dumping site" planned the excavator releasing soil where it
// cannot reach, and failed the site's check: soil put where only trucks take it goes
// by truck.
TEST(EighteenthPartReadings, SoilPutWhereOnlyTrucksTakeItGoesByTruck) {
  for (const char* s : {"Get two buckets to the dumping site.", "Put two buckets on the dump site.",
                        "Drop two buckets at the unloading area."}) {
    EXPECT_THAT(
        understood(kPaper, s),
        HasSubstr("dump_truck: 1 trip; trip 1: 2 buckets from mound, dumped at dumping_site"))
        << s;
  }
  EXPECT_THAT(
      understood(kThree, "Drop a bucket at the fill zone with carrier 2."),
      HasSubstr("carrier_2: 1 trip; trip 1: 1 bucket from spoil_heap, dumped at fill_zone"));
  // Not where the truck is told not to go, and not by a truck the site cannot tell.
  EXPECT_THAT(understood(kPaper, "Put two buckets on the dumping site without using the truck."),
              HasSubstr("REFUSED"));
  EXPECT_THAT(understood(kTwo, "Put two buckets on the dumping site."),
              HasSubstr("REFUSED: the instruction does not say which dump truck"));
  // The excavator still puts soil where it reaches.
  EXPECT_THAT(understood(kPaper, "Put two buckets on the temporary site."),
              HasSubstr("excavator: 2 buckets from mound to temporary_site"));
}

// "... and one on the dumping site" after a bucket into the truck, or a haul of three
// after a load of one, read the truck's one bucket as all of it: refused.
TEST(EighteenthPartReadings, MoreSoilThanTheTruckIsLoadedWithIsRefused) {
  EXPECT_THAT(understood(kPaper, "Put one bucket in the truck and one on the dumping site."),
              HasSubstr("REFUSED: 'one on the dumping site': more soil than the truck is being "
                        "loaded with"));
  EXPECT_THAT(
      understood(kPaper, "Load one bucket into the truck and haul three to the dumping site."),
      HasSubstr("REFUSED: 'haul three to the dumping site': 3 buckets, but the truck is "
                "loaded with 1"));
  // The same count again is the same soil.
  EXPECT_THAT(understood(kPaper,
                         "Load the truck with two buckets and carry two buckets to the "
                         "dumping site."),
              HasSubstr("trip 1: 2 buckets from mound, dumped at dumping_site"));
}

// "the temporary area next to the mound" was refused as a place relative to another:
// right after a place named, the relation describes it, when the site agrees.
TEST(EighteenthPartReadings, ARelationAfterAPlaceDescribesItWhereTheSiteAgrees) {
  EXPECT_THAT(understood(kPaper, "Pile one bucket in the temporary area next to the mound."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Put a bucket on the temporary site beside the mound."),
              HasSubstr("excavator: 1 bucket from mound to temporary_site"));
  EXPECT_THAT(understood(kPaper, "Pile one bucket in the temporary area next to the dumping site."),
              HasSubstr("temporary_site is not next to dumping_site (28 m apart on this site)"));
  // A relation with no place before it is still no place.
  EXPECT_THAT(understood(kPaper, "Put a bucket next to the mound."),
              HasSubstr("REFUSED: could not place the words 'next to'"));
}

// "Repeat that twice" after the work: twice in all, or twice more? The corpus had read
// it both ways; refused, with the two ways to say it.
TEST(EighteenthPartReadings, RepeatNTimesAfterTheWorkIsRefusedAsAmbiguous) {
  EXPECT_THAT(understood(kPaper, "Put one bucket on the temporary site, then repeat that twice."),
              HasSubstr("twice more (3 times in all) or twice in all? say 'twice more' or "
                        "'twice in all'"));
  EXPECT_THAT(
      understood(kPaper, "Put one bucket on the temporary site, then repeat that twice more."),
      HasSubstr("excavator: 1 bucket from mound to temporary_site; 1 bucket from mound to "
                "temporary_site; 1 bucket from mound to temporary_site;"));
  EXPECT_THAT(
      understood(kPaper, "Put one bucket on the temporary site; repeat it three times in all."),
      Not(HasSubstr("REFUSED")));
  // "Do it twice" is twice in all, "repeat once" once more, and a repeat that names its
  // work ("repeat the loading and hauling twice") is that many times.
  EXPECT_THAT(understood(kPaper,
                         "Load one bucket into the truck and dump it at the dumping site; "
                         "do this twice."),
              HasSubstr("dump_truck: 2 trips"));
  EXPECT_THAT(understood(kPaper, "Haul a bucket to the dumping site. Repeat that once."),
              HasSubstr("dump_truck: 2 trips"));
  EXPECT_THAT(understood(kPaper, "Repeat the loading and hauling sequence twice."),
              HasSubstr("dump_truck: 2 trips"));
}

// ", but with one bucket" after "do it once more" was taken for the first work's count.
TEST(EighteenthPartReadings, TheBucketsARepetitionIsDoneWithMayFollowIt) {
  for (const char* s :
       {"Carry two buckets to the dumping site. Afterwards, do it once more, but "
        "with one bucket.",
        "Carry two buckets to the dumping site. Then repeat it, with one bucket."}) {
    EXPECT_THAT(understood(kPaper, s),
                HasSubstr("dump_truck: 2 trips; trip 1: 2 buckets from mound, dumped at "
                          "dumping_site; trip 2: 1 bucket from mound"))
        << s;
  }
}

// "one after another" was read as a count of one with no work to count.
TEST(EighteenthPartReadings, OneAfterAnotherIsTheOrderWritten) {
  EXPECT_THAT(understood(kThree,
                         "All three carriers, one after another, bring two buckets each to "
                         "the fill zone."),
              HasSubstr("carrier_3: 1 trip; trip 1: 2 buckets from spoil_heap"));
  EXPECT_THAT(
      understood(kTwo, "Both trucks take a bucket to the dumping site one after the other."),
      HasSubstr("dump_truck_2: 1 trip"));
}

}  // namespace
}  // namespace tandem::planner
