// Lines of sight of observed points and the closed-form / reference locators built on
// them: the least-squares intersection of several lines (paper eq. 2), the exact
// intersection of one line with the ellipsoid raised by h (geodetic height through
// GeographicLib, Newton steps), and the paper's single-image method, eqs. (4)-(5)
// solved with the fuzzy observer. Everything in ECEF (J), metres and radians.
#ifndef BORESIGHT_BA_GEOREF_LINE_OF_SIGHT_H_
#define BORESIGHT_BA_GEOREF_LINE_OF_SIGHT_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ba/georef/theta_model_input.h"
#include "ba/model/camera_model.h"
#include "ba/model/exposure.h"
#include "ba/model/image_set.h"

namespace boresight {

// The calibration a geo-referencing applies to one camera of the set.
struct CameraCalibrationInput {
  Eigen::Vector3d theta_rad = Eigen::Vector3d::Zero();  // C_EK = exp(-Phi(theta)) C_EK*
  Eigen::Vector3i held = Eigen::Vector3i::Zero();       // angles the calibration held
  std::optional<Eigen::Matrix3d> covariance_rad2;       // of theta, when known
  double focal_m = 0.0;                                 // calibrated focal length (> 0)
  std::optional<double> sd_focal_m;                     // its sd, when known
  // The calibrated principal point and distortion; none: the camera's (camera.csv).
  std::optional<InteriorOrientation> interior;
  // A theta that changes over time: theta_rad is then theta0, and each image's theta is
  // the model's there (ResolveThetaModels, which MakeGeorefContext calls).
  std::optional<ThetaModelInput> theta_model;
};

// The theta camera calibration `cal` applies to image `image` of the set: theta_rad,
// or the resolved model's value there. False when the model was not resolved for it.
bool ThetaOfImage(const CameraCalibrationInput& cal, int image, Eigen::Vector3d* theta);

// A line of sight in J: from the measured position O of an image towards the point.
struct LineOfSight {
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();    // O (GPS), ECEF m
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit, O -> point (= -e_J)
  int observation = -1;                                  // index into the set
};

// d_J = C_JE* C_EK d_K, C_EK from the calibration, d_K from the pixel through the
// calibrated focal length and interior orientation (RayInCamera). False, with *error
// naming the image, when the pixel cannot be undistorted (beyond a fold).
bool MakeLineOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                     const std::vector<CameraCalibrationInput>& calibration,
                     int observation, LineOfSight* line, std::string* error);
// The line of sight of any pixel (col_px, row_px; integer centres, (0, 0) the top-left
// pixel) of image `image`, observed or not, by the same model (observation -1): image
// footprints and the RPC export locate sensor pixels with it.
bool MakePixelLineOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                          const std::vector<CameraCalibrationInput>& calibration,
                          int image, double col_px, double row_px, LineOfSight* line,
                          std::string* error);
// The inverse: the pixel at which image `image` sees the ECEF point point_m (through the
// calibrated camera). False when the point is behind the camera.
bool PixelOfPoint(const ImageSet& set, const std::vector<Exposure>& exposures,
                  const std::vector<CameraCalibrationInput>& calibration, int image,
                  const Eigen::Vector3d& point_m, Eigen::Vector2d* pixel);
// The lines of sight of `observations`, in order; false at the first that fails.
bool MakeLinesOfSight(const ImageSet& set, const std::vector<Exposure>& exposures,
                      const std::vector<CameraCalibrationInput>& calibration,
                      const std::vector<int>& observations, std::vector<LineOfSight>* lines,
                      std::string* error);

// Eq. (2) summed: sum Phi(e)^T Phi(e) r = sum Phi(e)^T (e x R), i.e. the point closest
// to all lines in the least-squares sense. False with *error when the lines are
// (numerically) parallel: the smallest eigenvalue of sum (I - e e^T) below 1e-12 of the
// largest.
bool IntersectLines(const std::vector<LineOfSight>& lines, Eigen::Vector3d* point_m,
                    std::string* error);

// The largest angle (rad) between any two of the lines (0 for fewer than two).
double LargestConvergenceAngle(const std::vector<LineOfSight>& lines);

// The point of the line at geodetic height height_m, nearest to the origin: first the
// quadric with semi-axes (a + h, b + h), then Newton steps on h(O + t d) - h0 (exact
// height, gradient = the up vector) until |dt| < 1e-7 m. False with *error when the
// line does not reach that surface. *newton_steps (optional) counts the steps.
bool IntersectSurface(const LineOfSight& line, double height_m, Eigen::Vector3d* point_m,
                      std::string* error, int* newton_steps = nullptr);

// Options of the paper's single-image method (eqs. 4-5 with the fuzzy observer, as
// reconstructed in docs/fuzzy-observer.md: a recursive estimator of the error
// dr of the approximation r* = r + dr, covariance P carried over the passes).
struct FuzzySingleOptions {
  int passes = 50000;    // N_L (the paper: 50,000), >= 1
  double s0_m = 100e3;   // a-priori sd of each component of dr, m (> 0)
  double noise_m = 1.0;  // sd of each equation's right-hand side, m (> 0)
  // The sign of eq. (4). false: the derived e°^T dr = s - a (first-order expansion with
  // r* = r + dr); true: the paper as printed, e°^T dr = a - s.
  bool printed_sign = false;
  bool IsValid(std::string* why) const;
};

struct FuzzySingleResult {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  int passes = 0;
  double last_correction_m = 0.0;  // |dr| of the last pass
};

// Solves eqs. (4)-(5) for one line of sight from `initial_m` (the rough approximation
// r*), with the ellipsoid raised by height_m as (a + h, b + h) (the paper's eq. 3 for
// h = 0). False with *error when the estimate leaves any sensible range (|r| > 2 a):
// that is how a wrong sign shows itself.
bool FuzzySingleImage(const LineOfSight& line, double height_m,
                      const Eigen::Vector3d& initial_m, const FuzzySingleOptions& options,
                      FuzzySingleResult* result, std::string* error);

}  // namespace boresight

#endif  // BORESIGHT_BA_GEOREF_LINE_OF_SIGHT_H_
