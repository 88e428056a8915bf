// Files written by `calibrate` (DATASET.md "Written by calibrate / georef"):
// calibration.csv (one row per camera and solver), residuals.csv (one row per control
// observation of the primary solver) and points.csv (the input schema plus adjusted
// coordinates and accuracy). Angles in arcsec; an angle the run held (unobservable) is
// written empty, never as a number.
#ifndef BORESIGHT_IO_CALIBRATION_IO_H_
#define BORESIGHT_IO_CALIBRATION_IO_H_

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/model/camera_model.h"
#include "ba/model/image_set.h"
#include "ba/stats/accuracy.h"

namespace boresight::io {

bool WriteCalibrationCsv(const ImageSet& set, const CalibrationRun& run,
                         const std::string& path, std::string* error);

bool WriteResidualsCsv(const ImageSet& set, const CalibrationResult& result,
                       const std::string& path, std::string* error);

// One point's estimate for points.csv: ECEF position with covariance, and the number of
// images it was seen in (std::nullopt position: written with empty estimate columns).
struct PointEstimate {
  std::optional<Eigen::Vector3d> position_m;
  std::optional<Eigen::Matrix3d> covariance_m2;
  // The covariance's figures when the estimate's record already holds them (a located
  // point's, the same function of the same covariance); else WritePointsCsv finds them.
  std::optional<PointAccuracy> accuracy;
  int n_images = 0;
};

// points.csv: point_id, role, lat_deg, lon_deg, h_m, sigma_e/n/u_m (as read), then
// x_m, y_m, z_m, sd_e_m, sd_n_m, sd_u_m, ce90_m, le90_m, n_images, err_e/n/u_m (check
// points with an estimate: estimate minus catalogue, in the catalogue's ENU frame).
bool WritePointsCsv(const ImageSet& set, const std::vector<PointEstimate>& estimates,
                    const std::string& path, std::string* error);

// What a calibration.csv row may hold (docs/format.md gives the reasons): boresight
// angles and their sds within 1 deg, the model's small angles (a larger boresight error
// is a q_ek mistake in camera.csv, not a calibration); an sd of the focal length below
// 10 % of it; correlations whose matrix is positive semi-definite down to rounding.
constexpr double kMaxCalibrationAngleArcsec = 3600.0;
constexpr double kMaxCalibrationSdArcsec = 3600.0;
constexpr double kMaxSdFocalRel = 0.1;
constexpr double kMinCorrelationEigenvalue = -1e-9;

// A calibration as read back (for georef): per camera id, theta (rad; held angles 0),
// its covariance when the file has the sds, and the focal length.
struct CameraCalibrationRecord {
  std::string camera_id;
  std::string solver;
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3i held = Eigen::Vector3i::Zero();
  std::optional<Eigen::Matrix3d> covariance_rad2;
  double focal_m = 0.0;
  std::optional<double> sd_focal_m;  // when the file gives it (focal estimated)
  // The interior columns (cx_px .. p2) when the file has them, and the sd of each
  // estimated one (sd_cx_px .. sd_p2; none for a held parameter).
  std::optional<InteriorOrientation> interior;
  std::array<std::optional<double>, 7> interior_sd;
  // The camera's calibrated clock offset (model + dt) and its sd, when the file has them.
  std::optional<double> time_offset_s, sd_time_offset_s;
  int line = 0;                            // of the row in calibration.csv, for messages
  std::optional<bool> converged;           // the writer's column, when the file has it
  std::vector<std::string> other_solvers;  // of the camera's later rows (not used)
};

// Reads calibration.csv; every row is checked (docs/format.md's ranges, one row per
// camera and solver); with several solvers per camera, keeps the first row of each
// camera (the writer puts ceres first) and lists the others' solvers. Errors are
// "path:line: column c: expected ..., found ...".
bool ReadCalibrationCsv(const std::string& path,
                        std::vector<CameraCalibrationRecord>* records, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CALIBRATION_IO_H_
