// IdLookup against the linear searches it replaces: the same index for every id of a
// set (the first of a repeated one), -1 for an unknown id, and another id member.
#include "ba/model/id_lookup.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ba/model/image_set.h"

namespace boresight {
namespace {

TEST(IdLookupTest, GivesWhatTheLinearSearchGives) {
  ImageSet set;
  const std::vector<std::string> ids = {"M1", "O7", "C2", "O7", "M10"};
  set.points.resize(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) set.points[i].id = ids[i];
  const IdLookup index(set.points);
  const std::vector<std::string> asked = {"M1", "O7", "C2", "M10", "M", "", "O8"};
  for (const std::string& id : asked) EXPECT_EQ(index(id), set.PointIndex(id)) << id;
  EXPECT_EQ(index("O7"), 1);  // the first of the two
  EXPECT_EQ(index("nope"), -1);
}

TEST(IdLookupTest, TakesAnotherIdMember) {
  const std::vector<std::string> ids = {"A", "B", "C"};
  std::vector<Truth::PointTruth> truth(ids.size());
  for (size_t i = 0; i < ids.size(); ++i) truth[i].point_id = ids[i];
  const IdLookup index(truth, &Truth::PointTruth::point_id);
  EXPECT_EQ(index("C"), 2);
  EXPECT_EQ(index("A"), 0);
  EXPECT_EQ(index("D"), -1);
}

}  // namespace
}  // namespace boresight
