// The per-image residual plot's numbers on a hand-built case: a 2000 x 1000 px camera,
// two images; image I1 has residuals (3, 4) and (0, 2) px, I2 one of (1, 0) px and a
// rejected one of (30, 40). Largest used |res| 5 px: the longest arrow 15 % of 2000 px =
// 300 px, 300 / 5 = 60, so x50 (1-2-5 below); RMS |res| of I1 sqrt((25 + 4) / 2).
#include "io/residual_vector_plot.h"

#include <gtest/gtest.h>

#include <cmath>

namespace boresight::io {
namespace {

TEST(ResidualVectorPlotTest, MagnificationRmsDataAndPanelsByHand) {
  ImageSet set;
  set.cameras.emplace_back();
  set.cameras[0].id = "CAM 1";  // a blank: written _20 in the file name
  set.cameras[0].cols = 2000;
  set.cameras[0].rows = 1000;
  for (const char* id : {"I1", "I2"}) {
    Image i;
    i.id = id;
    i.camera = 0;
    set.images.push_back(i);
  }
  const int image[4] = {0, 0, 1, 1};
  const double res[4][2] = {{3, 4}, {0, 2}, {1, 0}, {30, 40}};
  CalibrationResult r;
  r.solver = "ceres";
  for (int k = 0; k < 4; ++k) {
    Observation o;
    o.image = image[k];
    o.col_px = 100.0 * (k + 1);
    o.row_px = 50.0 * (k + 1);
    set.observations.push_back(o);
    ObservationResidual x;
    x.observation = k;
    x.res_col_px = res[k][0];
    x.res_row_px = res[k][1];
    x.outlier = k == 3;
    r.residuals.push_back(x);
  }
  const std::vector<ResidualVectorPlot> plots = ResidualVectorPlotsOf(set, r);
  ASSERT_EQ(plots.size(), 1u);
  const ResidualVectorPlot& p = plots[0];
  EXPECT_EQ(p.images, (std::vector<int>{0, 1}));
  EXPECT_EQ(p.used, (std::vector<int>{2, 1}));
  EXPECT_NEAR(p.rms_px[0], std::sqrt(14.5), 1e-12);
  EXPECT_NEAR(p.rms_px[1], 1.0, 1e-12);
  EXPECT_EQ(p.largest_px, 5.0);  // the rejected 50 px one does not count
  EXPECT_EQ(p.magnification, 50.0);
  // Per image an index block of "col row res_col res_row outlier", then the frame.
  EXPECT_NE(p.data.find("# image I1\n100 50 3 4 0\n200 100 0 2 0\n\n\n# image I2\n"
                        "300 150 1 0 0\n400 200 30 40 1\n\n\n# frame\n-0.5 -0.5\n"),
            std::string::npos)
      << p.data;
  EXPECT_EQ(ResidualVectorStem(p.camera_id), "residual_vectors_CAM_201");
  const std::string gp = ResidualVectorScript(set, p);
  EXPECT_NE(gp.find("set multiplot layout 1,2 "), std::string::npos) << gp;
  EXPECT_NE(gp.find("set title 'I1: RMS |res| 3.81 px over 2 used'"), std::string::npos)
      << gp;
  EXPECT_NE(gp.find("index 2 using 1:2 with lines"), std::string::npos) << gp;  // frame
  EXPECT_NE(gp.find("50*$3"), std::string::npos) << gp;
}

}  // namespace
}  // namespace boresight::io
