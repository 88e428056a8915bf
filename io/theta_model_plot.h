// The plots of a time-varying boresight (calibrate --theta_model), per camera, each a
// gnuplot data file, a script and (with gnuplot) a PNG, one panel per angle, arcsec:
// - theta_time_<camera>: theta over the campaign's days: the model at every exposure
//   (dots, the orbital terms included), the drift part theta0 + rate (t - t0) with its
//   1-sigma band, and each pass calibrated alone with a constant theta (points with
//   1-sigma bars; ba/calib/pass_estimates.h); the true drift part dashed for a simulated
//   set with truth/theta_model.csv.
// - theta_u_<camera> (orbital models): the orbit-periodic part against the argument of
//   latitude u: the fitted harmonics with their 1-sigma band over 0..360 deg, and each
//   pass's estimate less the model's drift part at its days (bars: the pass's own sd);
//   the true harmonics dashed with truth.
#ifndef BORESIGHT_IO_THETA_MODEL_PLOT_H_
#define BORESIGHT_IO_THETA_MODEL_PLOT_H_

#include <string>
#include <vector>

#include "ba/calib/calibrate.h"

namespace boresight::io {

// The data file and the script(s) of camera `cal` (a ceres result with the model's terms
// and covariance); the scripts draw "<stem>.png" where stem = ThetaTimeStem / ThetaUStem.
std::string ThetaTimeStem(const std::string& camera_id);
std::string ThetaUStem(const std::string& camera_id);
std::string ThetaPlotData(const CalibrationData& data, const CalibrateOptions& options,
                          const CalibrationRun& run, const CameraCalibration& cal);
std::string ThetaTimeScript(const CalibrationData& data, const CalibrateOptions& options,
                            const CameraCalibration& cal);
std::string ThetaUScript(const CalibrationData& data, const CalibrateOptions& options,
                         const CameraCalibration& cal);

// Writes every camera's files into `dir` (theta_<camera>.dat and the scripts) and, with
// `run_gnuplot`, draws them; the names written go to *files, a line for report.md to
// *report_lines. Nothing for a constant theta.
bool WriteThetaModelPlots(const std::string& dir, const CalibrationData& data,
                          const CalibrateOptions& options, const CalibrationRun& run,
                          bool run_gnuplot, std::vector<std::string>* files,
                          std::vector<std::string>* report_lines, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_PLOT_H_
