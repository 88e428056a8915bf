// Two cameras sharing markers: one theta per camera, estimated jointly. The set is a
// noise-free Table 2 simulation whose odd images are re-assigned to a second camera with
// another model mount C_EK2* = exp(Phi(phi)) C_EK1*: the physical C_EK is the same, so its
// true angles follow from exp(-theta2) C_EK2* = exp(-theta1) C_EK1*.
#include <gtest/gtest.h>

#include "ba/calib/calibrate.h"
#include "ba/geometry/rotation.h"
#include "calib_test_util.h"

namespace boresight {
namespace {

TEST(MultiCameraTest, EachCameraGetsItsOwnAnglesFromSharedMarkers) {
  auto c = testing::Simulated(testing::NoiseFree(testing::Table2()), 31, 0);
  ImageSet& set = c->set;
  Camera second = set.cameras[0];
  second.id = "CAM2";
  const Eigen::Vector3d phi(0.02, -0.01, 0.03);  // rad: a different nominal mount
  second.q_ek = Eigen::Quaterniond(ExpRotation(phi) * set.cameras[0].CekModel());
  set.cameras.push_back(second);
  for (size_t i = 1; i < set.images.size(); i += 2) {
    set.images[i].camera = 1;
    set.images[i].camera_id = "CAM2";
  }
  std::string error;
  ASSERT_TRUE(BuildCalibrationData(set, &c->data, &error)) << error;
  const Eigen::Vector3d theta1 = c->report.truth.theta_rad;
  const Eigen::Vector3d theta2 =
      -LogRotation(ExpRotation(-theta1) * set.cameras[0].CekModel() *
                   set.cameras[1].CekModel().transpose());
  CalibrateOptions options;
  options.solvers = {SolverKind::kCeres, SolverKind::kIterated};
  options.iterated.iterations = 5;
  CalibrationRun run;
  ASSERT_TRUE(RunCalibration(c->data, options, &run, &error)) << error;
  for (const CalibrationResult& r : run.results) {
    ASSERT_EQ(r.cameras.size(), 2u) << r.solver;
    const Eigen::Vector3d e1 = (r.cameras[0].theta_rad - theta1) * kRadToArcsec;
    const Eigen::Vector3d e2 = (r.cameras[1].theta_rad - theta2) * kRadToArcsec;
    EXPECT_LT(e1.cwiseAbs().maxCoeff(), 1e-4) << r.solver << " " << e1.transpose();
    EXPECT_LT(e2.cwiseAbs().maxCoeff(), 1e-4) << r.solver << " " << e2.transpose();
  }
  // theta2 is far from theta1 (phi is ~2 deg), so the test does tell cameras apart.
  EXPECT_GT((theta2 - theta1).norm(), 0.01);
}

}  // namespace
}  // namespace boresight
