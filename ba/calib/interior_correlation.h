// What the data cannot tell apart when the interior orientation is estimated with the
// boresight. In a narrow field a principal-point shift moves every image point almost as
// a small boresight rotation does (cx with t2, cy with t1); k1 moves points as the focal
// length does when they sit at one radius. Before solving, per camera, the joint
// information of [theta | df | the estimated interior parameters] from the collinearity
// residuals (nuisance known: an upper bound of what the full problem has) plus their
// priors is inverted; every pair whose correlation exceeds a threshold is named with the
// combination that is determined and what holds the other one (its prior), and a
// combination that neither the data nor the priors determine is refused by name, never
// printed as a number.
#ifndef BORESIGHT_BA_CALIB_INTERIOR_CORRELATION_H_
#define BORESIGHT_BA_CALIB_INTERIOR_CORRELATION_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "ba/calib/ceres_calibration.h"
#include "ba/calib/sightings.h"

namespace boresight {

struct InteriorCorrelationOptions {
  double max_correlation = 0.95;  // |correlation| above this names the pair
  // A parameter whose sd with the data is above this share of its prior sd "rests on
  // its prior": the data add little to it.
  double prior_share = 0.5;
  // Scaled joint information with eigenvalue ratio above this: refused.
  double max_condition = 1e12;
  // An angle whose sd with the interior estimated exceeds this (rad) is not determined:
  // refused, with the pair that takes it away (calibrate sets the observability check's
  // limit, --max_sd_arcsec).
  double max_angle_sd_rad = 600.0 / 206264.80624709636;
};

struct CameraCorrelation {
  int camera = -1;
  // The estimated parameters, in block order: t1 t2 t3 (not held), df, cx cy k1..p2.
  std::vector<std::string> names;
  std::vector<std::string> units;  // arcsec, ppm (df), px, "" (coefficients)
  Eigen::MatrixXd correlation;     // with the priors, nuisance known
  Eigen::VectorXd sd;              // in `units`
  Eigen::VectorXd prior_sd;        // in `units`; 0 for a parameter without prior (theta)
  std::vector<std::string> findings;  // one line per correlated pair
  // Non-empty: a combination neither data nor priors determine, or an angle the
  // interior takes away (its sd beyond the limit); no number is reported then.
  std::string refusal;
};

// For every camera with control sightings whose spec estimates an interior parameter
// (options.estimate_interior and camera.csv's sigmas); others get no entry.
std::vector<CameraCorrelation> AnalyseInteriorCorrelations(
    const CalibrationData& data, const CeresCalibrationOptions& options,
    const std::vector<Eigen::Vector3i>& held, const InteriorCorrelationOptions& limits);

}  // namespace boresight

#endif  // BORESIGHT_BA_CALIB_INTERIOR_CORRELATION_H_
