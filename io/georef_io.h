// Files of `georef` and `adjust`: the calibration to apply (calibration.csv rows matched
// to the set's cameras by id), objects.csv (one row per located or attempted point:
// method, ECEF and geodetic position, the 3x3 ECEF covariance, ENU sd, CE90, LE90,
// images, convergence angle, height source and height used, check-point errors) and
// the points.csv / residuals.csv of DATASET.md through calibration_io.h.
#ifndef BORESIGHT_IO_GEOREF_IO_H_
#define BORESIGHT_IO_GEOREF_IO_H_

#include <string>
#include <vector>

#include "ba/georef/georef.h"
#include "io/calibration_io.h"

namespace boresight::io {

// Per camera of the set, the calibration of the record with its id. A camera without a
// record is an error "path: expected a row for camera 'id', found none"; so is a record
// that cannot be this camera's (focal length more than kMaxFocalDepartureRel off
// camera.csv's, principal point outside the sensor: "path:line: column c: ..."). Less
// certain doubts are `warnings` (for stderr and report.md): a focal length beyond
// kFocalWarnSigmas of camera.csv's prior, a run that did not converge, a record of a
// camera the set does not have.
constexpr double kMaxFocalDepartureRel = 0.1;
constexpr double kFocalWarnSigmas = 5.0;
bool CalibrationInputsFromRecords(const ImageSet& set,
                                  const std::vector<CameraCalibrationRecord>& records,
                                  const std::string& path,
                                  std::vector<CameraCalibrationInput>* inputs,
                                  std::vector<std::string>* warnings, std::string* error);

// The calibrated clock offsets of `records` into the set's cameras (by id): the
// exposures are then interpolated at the epochs the calibration found.
void ApplyCalibratedClockOffsets(const std::vector<CameraCalibrationRecord>& records,
                                 ImageSet* set);

// objects.csv columns: point_id, role, method, solver, located, n_images,
// n_observations, x_m, y_m, z_m, lat_deg, lon_deg, h_m, cov_xx_m2, cov_xy_m2, cov_xz_m2,
// cov_yy_m2, cov_yz_m2, cov_zz_m2, sd_e_m, sd_n_m, sd_u_m, ce90_m, le90_m,
// convergence_deg, near_parallel, height_source, height_used_m, height_sigma_m,
// iterations, err_e_m, err_n_m, err_u_m, note. Empty fields where not applicable. A set
// with crs.txt adds x_crs, y_crs, h_crs after h_m: the position in crs.txt's system.
// "check points: n, RMSE E/N/U a/b/c m, CE90 x m, LE90 y m" for stdout and reports.
std::string CheckPointLine(const CheckPointStats& checks);

bool WriteObjectsCsv(const ImageSet& set, const std::vector<LocatedPoint>& points,
                     const std::string& height_source, const std::string& path,
                     std::string* error);

// points.csv estimates (every point of the set; those not in `points` stay empty).
std::vector<PointEstimate> PointEstimatesOf(const ImageSet& set,
                                            const std::vector<LocatedPoint>& points);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_GEOREF_IO_H_
