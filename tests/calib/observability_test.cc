// Observability: the paper's geometry determines all three angles; one marker on the
// optical axis (zero pointing error) leaves t3 unobservable and the check names it.
#include <gtest/gtest.h>

#include "ba/calib/observability.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

TEST(ObservabilityTest, PaperGeometryIsObservable) {
  const auto c = testing::Simulated(testing::Table1(), 5, 0);
  const auto obs = AnalyseObservability(c->data, ObservabilityOptions{});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].unobservable, Eigen::Vector3i::Zero()) << obs[0].diagnostics.size();
  // t3 is the weak angle: its conditional sd is far above t1's and t2's.
  EXPECT_GT(obs[0].sd_rad[2], 20 * obs[0].sd_rad[0]);
}

TEST(ObservabilityTest, OneMarkerOnTheOpticalAxisLeavesT3Unobservable) {
  ScenarioOptions o = testing::Table1();
  o.n_markers = 1;
  o.pointing_error_m = 0.0;
  const auto c = testing::Simulated(o, 5, 0);
  const auto obs = AnalyseObservability(c->data, ObservabilityOptions{});
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].unobservable, Eigen::Vector3i(0, 0, 1));
  ASSERT_EQ(obs[0].diagnostics.size(), 1u);
  EXPECT_NE(obs[0].diagnostics[0].find("t3 unobservable"), std::string::npos)
      << obs[0].diagnostics[0];
  EXPECT_NE(obs[0].diagnostics[0].find("1 marker(s)"), std::string::npos);
}

}  // namespace
}  // namespace boresight
