// The interior-orientation plots of `calibrate`, per camera with interior orientation
// (Camera::HasInterior), each a gnuplot data file, a script and (with gnuplot) a PNG:
// - distortion_<camera>: the calibrated distortion field, on a grid over the frame the
//   displacement distorted pixel - pinhole pixel of the same direction (px), with the
//   solver's principal point, focal length and coefficients;
// - residuals_<camera>: the control points' residual vectors (predicted - measured, px)
//   at their measured pixels, before calibration (the model camera: theta 0, the model
//   focal length, camera.csv's interior, nuisance at their measured values) and after
//   (the solver's residuals), in two panels with one magnification, and a third with
//   the after residuals at their own, stated, magnification when they would not show
//   at the common one.
// Arrows are magnified by a stated 1-2-5 factor; pixels are (col, row) with row drawn
// increasing downwards, as images are viewed; <camera> is the id as a file-name part
// (io/plot_util.h).
#ifndef BORESIGHT_IO_INTERIOR_PLOT_H_
#define BORESIGHT_IO_INTERIOR_PLOT_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/calib/calibrate.h"
#include "ba/calib/sightings.h"
#include "ba/model/camera_model.h"

namespace boresight::io {

struct DistortionField {
  std::string camera_id, solver;
  int cols = 0, rows = 0;        // sensor, px
  InteriorOrientation interior;  // the solver's principal point and coefficients
  double focal_m = 0.0, pixel_m = 0.0;
  // Grid points: pinhole pixels (col, row) of directions, spanning the frame's outer
  // pixel edges (-0.5 ... cols - 0.5), and the displacement there (px).
  std::vector<Eigen::Vector2d> pinhole_px, displacement_px;
  double max_displacement_px = 0.0;
  // The largest arrow at most one grid spacing; 1 when the largest displacement is below
  // 1e-3 px (a camera without distortion).
  double magnification = 1.0;
};

// The field of `camera` as `calibration` (of solver `solver`) has it: its interior, or
// camera.csv's when the solver gives none, and its focal length. `grid_cols` >= 2 points
// across; down as many as keep the spacing about square (at least 2).
DistortionField DistortionFieldOf(const Camera& camera,
                                  const CameraCalibration& calibration,
                                  const std::string& solver, int grid_cols = 15);

struct ResidualArrow {
  int observation = -1;  // index into ImageSet::observations
  Eigen::Vector2d measured_px = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d>
      before_px;                            // none: the marker is behind the model camera
  std::optional<Eigen::Vector2d> after_px;  // none: not among the solver's residuals
  bool outlier = false;                     // rejected by the solver
};

struct ResidualField {
  std::string camera_id, solver;
  int cols = 0, rows = 0;
  std::vector<ResidualArrow> arrows;  // the camera's control sightings, in file order
  // RMS of |residual| over the sightings the solver kept (not outliers) that have it.
  int n_before = 0, n_after = 0;
  double rms_before_px = 0.0, rms_after_px = 0.0;
  double largest_before_px = 0.0, largest_after_px = 0.0;  // of those sightings
  // One factor for both panels: the largest kept residual of either reaches at most 8 %
  // of the frame's longer side (1 when every residual is below 1e-3 px).
  double magnification = 1.0;
  // When the after residuals would not show at that factor (theirs is 5 times larger or
  // more) and are not mere rounding (the largest at least 1e-3 px): the factor of a
  // third panel, the after residuals alone at their own scale (the same 8 %); 0 = no
  // third panel.
  double after_magnification = 0.0;
};

// The residuals of `camera`'s control sightings before calibration (PixelResidual at the
// model) and after (result.residuals).
ResidualField ResidualFieldOf(const CalibrationData& data, int camera,
                              const CalibrationResult& result);

// distortion_<camera>.dat: a comment header (camera, solver, interior, focal length,
// magnification, largest displacement), then index 0: per grid point col_px row_px
// dcol_px drow_px norm_px; two blank lines; index 1: the principal point cx_px cy_px.
std::string DistortionData(const DistortionField& field);
std::string DistortionScript(const DistortionField& field);
// residuals_<camera>.dat: a comment header, then per sighting observation (the data row
// of observations.csv, from 1) col_px row_px before_dcol_px before_drow_px
// after_dcol_px after_drow_px outlier (0/1); '?' where a residual is missing.
std::string ResidualData(const ResidualField& field);
std::string ResidualScript(const ResidualField& field);

// File names without extension: "distortion_" / "residuals_" + FileNamePart(camera id).
std::string DistortionStem(const std::string& camera_id);
std::string ResidualStem(const std::string& camera_id);

struct InteriorPlots {
  int camera = -1;
  DistortionField distortion;
  ResidualField residuals;
};

// One per camera with interior orientation, from the ceres result (the first result
// when there is no ceres one); empty for a set of pinhole cameras.
std::vector<InteriorPlots> InteriorPlotsOf(const CalibrationData& data,
                                           const CalibrationRun& run);

struct InteriorPlotOutput {
  // Per camera of the set, the line of report.md pointing to its plots, saying whether
  // the PNGs were drawn (empty for a camera without plots).
  std::vector<std::string> report_lines;
  std::vector<std::string>
      files;  // names written into the directory, PNGs drawn included
};

// Writes each plot's .dat and .gp into `dir` and, when `run_gnuplot`, runs gnuplot on
// each script there. False with *error when a file cannot be written; a failed gnuplot
// is not an error (the report line says so).
bool WriteInteriorPlots(const std::string& dir, const std::vector<InteriorPlots>& plots,
                        int n_cameras, bool run_gnuplot, InteriorPlotOutput* out,
                        std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_INTERIOR_PLOT_H_
