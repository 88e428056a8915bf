// The angles plot's data and script on a hand-built run: ceres with a covariance
// (sd 2" and 3" on t1, t2), iterated without one and t3 held by both; a truth line
// when the set has truth/.
#include "io/calibration_plot.h"

#include <gtest/gtest.h>

#include <sstream>

#include "ba/model/units.h"

namespace boresight::io {
namespace {

TEST(CalibrationPlotTest, DataAndScriptByHand) {
  ImageSet set;
  set.cameras.emplace_back();
  set.cameras[0].id = "CAM1";
  CalibrationRun run;
  for (const char* solver : {"ceres", "iterated"}) {
    CalibrationResult r;
    r.solver = solver;
    CameraCalibration c;
    c.camera = 0;
    c.theta_rad = Eigen::Vector3d(10.0, -20.0, 0.0) * kArcsecToRad;
    c.held = Eigen::Vector3i(0, 0, 1);
    if (r.solver == "ceres")
      c.covariance_rad2 =
          Eigen::Vector3d(4.0, 9.0, 0.0).asDiagonal() * (kArcsecToRad * kArcsecToRad);
    r.cameras.push_back(c);
    run.results.push_back(r);
  }
  const std::string data = AnglesData(set, run, 0);
  // Round trips of 10 * kArcsecToRad * kRadToArcsec differ from 10 in the last bit at
  // most: compare the fields by value.
  std::istringstream in(data);
  std::string header, solver, t1, sd1, t2, sd2, t3, sd3;
  int index = 0;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("# camera CAM1", 0), 0u) << data;
  in >> index >> solver >> t1 >> sd1 >> t2 >> sd2 >> t3 >> sd3;
  EXPECT_EQ(index, 1);
  EXPECT_EQ(solver, "ceres");
  EXPECT_NEAR(std::stod(t1), 10.0, 1e-12);
  EXPECT_NEAR(std::stod(sd1), 2.0, 1e-12);
  EXPECT_NEAR(std::stod(t2), -20.0, 1e-12);
  EXPECT_NEAR(std::stod(sd2), 3.0, 1e-12);
  EXPECT_EQ(t3 + sd3, "??");  // held: not drawn
  in >> index >> solver >> t1 >> sd1;
  EXPECT_EQ(solver, "iterated");
  EXPECT_EQ(sd1, "?");                     // no uncertainty: a point without a bar
  EXPECT_EQ(AnglesData(set, run, 1), "");  // a camera no solver has

  const Eigen::Vector3d truth(11.5, -19.0, 3.0);
  const std::string gp = AnglesScript("CAM1", run, &truth);
  EXPECT_NE(gp.find("set multiplot layout 1,3"), std::string::npos) << gp;
  EXPECT_NE(gp.find("using 1:3:4:xtic(2) with yerrorbars"), std::string::npos) << gp;
  EXPECT_NE(gp.find("11.5 with lines dt 2"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set xrange [0.5:2.5]"), std::string::npos) << gp;
  EXPECT_EQ(AnglesScript("CAM1", run, nullptr).find("with lines dt 2"),
            std::string::npos);
}

}  // namespace
}  // namespace boresight::io
