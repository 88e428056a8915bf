// The campaign simulator: one pass is Simulate's set bit for bit; a campaign's passes
// carry their own error draws under one camera, ids prefixed by the pass; and a theta
// model's truth per exposure is the model at that exposure's days and argument of
// latitude, which the observations obey exactly when noise-free.
#include "ba/sim/campaign.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ba/geometry/rotation.h"
#include "ba/model/camera_model.h"
#include "ba/sim/paper_scenarios.h"

namespace boresight {
namespace {

TEST(CampaignTest, OnePassIsTheSimulatorsSetBitForBit) {
  ImageSet a, b;
  std::string error;
  ASSERT_TRUE(Simulate(PaperTable2(), 3, 1, &a, &error)) << error;
  ASSERT_TRUE(SimulateCampaign(PaperTable2(), CampaignOptions{}, 3, 1, &b, &error))
      << error;
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(a.images[i].id, b.images[i].id);
    EXPECT_EQ(a.images[i].t_utc, b.images[i].t_utc);
    EXPECT_EQ(a.images[i].position_m, b.images[i].position_m);
    EXPECT_EQ(a.images[i].q_attitude.coeffs(), b.images[i].q_attitude.coeffs());
  }
  ASSERT_EQ(a.observations.size(), b.observations.size());
  for (size_t i = 0; i < a.observations.size(); ++i) {
    EXPECT_EQ(a.observations[i].col_px, b.observations[i].col_px);
    EXPECT_EQ(a.observations[i].row_px, b.observations[i].row_px);
  }
}

TEST(CampaignTest, PassesShareTheCameraAndDrawTheirOwnErrors) {
  CampaignOptions c;
  c.passes = 3;
  c.span_days = 10.0;
  c.sites = {Geodetic{50 * kDegToRad, 30 * kDegToRad, 0},
             Geodetic{-20 * kDegToRad, 100 * kDegToRad, 0}};
  ImageSet set;
  std::string error;
  CampaignReport r;
  ASSERT_TRUE(SimulateCampaign(PaperTable2(), c, 3, 1, &set, &error, &r)) << error;
  ASSERT_EQ(set.cameras.size(), 1u);
  ASSERT_EQ(set.images.size(), 36u);
  EXPECT_EQ(set.images[0].id, "P01-I01");
  EXPECT_EQ(set.images[12].id, "P02-I01");
  EXPECT_EQ(set.points[2].id, "P02-M1");
  EXPECT_EQ(set.observations.back().image_id, "P03-I12");
  EXPECT_EQ(set.images[set.observations.back().image].id, "P03-I12");
  EXPECT_EQ(set.points[set.observations.back().point].id,
            set.observations.back().point_id);
  // The third pass flies over the first site again (sites alternate), 10 days on.
  EXPECT_NEAR(r.truth.image_days[24] - r.truth.image_days[0], 10.0, 1e-3);
  EXPECT_EQ(r.pass_of_image[35], 2);
  // Same camera truth, independent star-tracker draws.
  EXPECT_NE(r.truth.star_tracker_error_rad[0], r.truth.star_tracker_error_rad[24]);
  ASSERT_EQ(r.truth.point_position_j.size(), set.points.size());
  ASSERT_TRUE(set.truth.has_value());
  EXPECT_EQ(set.truth->images.size(), set.images.size());
  EXPECT_EQ(set.truth->points.size(), set.points.size());
  // Too close: passes must be 0.01 day apart.
  c.span_days = 0.01;
  EXPECT_FALSE(SimulateCampaign(PaperTable2(), c, 3, 1, &set, &error));
  EXPECT_NE(error.find("0.01 day or more between passes"), std::string::npos) << error;
}

TEST(CampaignTest, TheTrueThetaOfEachExposureIsTheModelsAndTheImagesObeyIt) {
  ScenarioOptions s = PaperTable2();
  s.star_tracker_error = s.gps_error = s.marker_error = s.rounding = false;
  std::string error;
  ASSERT_TRUE(ParseThetaModel("drift+orbital:1", &s.theta_model_true, &error));
  s.theta_terms_true_rad = {Eigen::Vector3d(1, 2, 3) * kArcsecToRad,
                            Eigen::Vector3d(10, -20, 30) * kArcsecToRad,
                            Eigen::Vector3d(-5, 5, 8) * kArcsecToRad};
  CampaignOptions c;
  c.passes = 4;
  c.span_days = 30.0;
  ImageSet set;
  CampaignReport r;
  ASSERT_TRUE(SimulateCampaign(s, c, 5, 0, &set, &error, &r)) << error;
  ASSERT_EQ(set.truth->theta_terms.size(), 4u);
  EXPECT_EQ(set.truth->theta_terms[1].term, "rate_per_day");
  EXPECT_NEAR(set.truth->theta_terms[2].arcsec.y(), -20.0, 1e-12);
  EXPECT_EQ(r.truth.image_days[0], 0.0);  // t0: the first exposure
  double spread = 0.0;
  for (size_t k = 0; k < set.images.size(); ++k) {
    const Eigen::Vector3d expected =
        s.theta_model_true.Evaluate(r.truth.theta_rad, s.theta_terms_true_rad,
                                    r.truth.image_days[k], r.truth.image_u_rad[k]);
    EXPECT_LT((r.truth.image_theta_rad[k] - expected).norm(), 1e-15) << k;
    spread = std::max(spread, (r.truth.image_theta_rad[k] - r.truth.theta_rad).norm());
    // The noise-free star-tracker attitude times the exposure's C_EK is the camera the
    // observations were projected with: the marker lands on its pixel.
    const Camera& camera = set.cameras[0];
    const Eigen::Matrix3d c_jk =
        r.truth.image_c_je[k] *
        CorrectedCek(r.truth.image_theta_rad[k], camera.CekModel());
    for (const Observation& obs : set.observations) {
      if (obs.image != static_cast<int>(k)) continue;
      Eigen::Vector2d px;
      ASSERT_TRUE(ProjectToPixel(camera, r.truth.focal_m,
                                 c_jk.transpose() * (r.truth.point_position_j[obs.point] -
                                                     r.truth.image_position_j[k]),
                                 &px));
      EXPECT_LT((px - Eigen::Vector2d(obs.col_px, obs.row_px)).norm(), 1e-6);
    }
  }
  EXPECT_GT(spread * kRadToArcsec, 30.0);  // the model moves theta by tens of arcsec
}

}  // namespace
}  // namespace boresight
