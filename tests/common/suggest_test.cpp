#include "common/suggest.hpp"

#include <gtest/gtest.h>

namespace tandem::common {
namespace {

TEST(Suggest, ClosestNameWithinAThird) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(closest_name("loading_sit", {"loading_site", "dumping_site"}), "loading_site");
  EXPECT_EQ(closest_name("xyz", {"loading_site"}), "");
  EXPECT_EQ(closest_name("ab", {"ac", "ad"}), "");  // a tie is no suggestion
}

}  // namespace
}  // namespace tandem::common
