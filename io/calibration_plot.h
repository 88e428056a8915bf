// angles_<camera>.{dat,gp} (and .png when gnuplot runs): each solver's boresight angles
// t1, t2, t3 (arcsec, one panel each, the solvers side by side as categories) with +-1 sd
// error bars where the solver reports an uncertainty (ceres), and the truth as a line
// when the set is simulated (truth/). Held angles are not drawn.
#ifndef BORESIGHT_IO_CALIBRATION_PLOT_H_
#define BORESIGHT_IO_CALIBRATION_PLOT_H_

#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/model/image_set.h"

namespace boresight::io {

std::string AnglesStem(const std::string& camera_id);

// The .dat of camera `camera`: a header, then per solver "index solver t1 sd1 t2 sd2 t3
// sd3" in arcsec ('?' where held or without sd); empty when no solver has the camera.
std::string AnglesData(const ImageSet& set, const CalibrationRun& run, int camera);
// The .gp for it; the truth (arcsec) drawn when given.
std::string AnglesScript(const std::string& camera_id, const CalibrationRun& run,
                         const Eigen::Vector3d* truth_arcsec);

// Every camera's files into `dir` (and PNGs with run_gnuplot), names appended to *files;
// *report_line: one line for report.md naming them.
bool WriteAnglesPlots(const std::string& dir, const ImageSet& set,
                      const CalibrationRun& run, bool run_gnuplot,
                      std::vector<std::string>* files, std::string* report_line,
                      std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_CALIBRATION_PLOT_H_
