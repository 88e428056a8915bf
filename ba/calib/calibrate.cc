// One calibration run: checks of the sightings, the observability decision (refuse or
// hold), every requested solver on the same data, then the small-angle check.
#include "ba/calib/calibrate.h"

#include <algorithm>
#include <cstdio>

#include "ba/calib/problem_terms.h"
#include "ba/model/units.h"

namespace boresight {

const char* SolverName(SolverKind kind) {
  switch (kind) {
    case SolverKind::kCeres: return "ceres";
    case SolverKind::kIterated: return "iterated";
    case SolverKind::kLinear: return "linear";
    case SolverKind::kFuzzy: return "fuzzy";
  }
  return "?";
}

bool ParseSolvers(const std::string& text, std::vector<SolverKind>* kinds) {
  kinds->clear();
  if (text == "all") {
    *kinds = {SolverKind::kCeres, SolverKind::kIterated, SolverKind::kLinear,
              SolverKind::kFuzzy};
    return true;
  }
  for (SolverKind k : {SolverKind::kCeres, SolverKind::kIterated, SolverKind::kLinear,
                       SolverKind::kFuzzy}) {
    if (text == SolverName(k)) {
      kinds->push_back(k);
      return true;
    }
  }
  return false;
}

namespace {

// Reference solvers leave the nuisance at the measured values: their residuals are
// taken there.
void ReferenceResiduals(const CalibrationData& data, CalibrationResult* result) {
  std::vector<Eigen::Vector3d> theta(data.set->cameras.size(), Eigen::Vector3d::Zero());
  for (const CameraCalibration& c : result->cameras) theta[c.camera] = c.theta_rad;
  for (const Sighting& s : data.sightings) {
    ObservationResidual r;
    if (PixelResidual(data, s, theta[s.camera], 0.0, Eigen::Vector3d::Zero(),
                      Eigen::Vector3d::Zero(), s.point_m, &r))
      result->residuals.push_back(r);
  }
}

// Degenerate or suspicious data, found before solving: a marker behind the camera is an
// error (no solver can use it); images without markers and measurements off the sensor
// are warnings with their counts.
bool CheckSightings(const CalibrationData& data, CalibrationRun* run, std::string* error) {
  const ImageSet& set = *data.set;
  std::vector<int> per_image(set.images.size(), 0);
  int off_sensor = 0;
  std::string first_off;
  for (const Sighting& s : data.sightings) {
    ++per_image[s.image];
    ObservationResidual r;
    if (!PixelResidual(data, s, Eigen::Vector3d::Zero(), 0.0, Eigen::Vector3d::Zero(),
                       Eigen::Vector3d::Zero(), s.point_m, &r)) {
      const Observation& o = set.observations[s.observation];
      *error = "observations.csv: image '" + o.image_id + "' point '" + o.point_id +
               "': expected the marker in front of the camera, found it behind (its "
               "catalogue position, the GPS position and the star-tracker attitude put it on "
               "the far side of the image plane)";
      return false;
    }
    const Camera& camera = set.cameras[s.camera];
    if (s.col_px < -0.5 || s.col_px > camera.cols - 0.5 || s.row_px < -0.5 ||
        s.row_px > camera.rows - 0.5) {
      if (off_sensor++ == 0)
        first_off = set.observations[s.observation].image_id + "/" +
                    set.observations[s.observation].point_id;
    }
  }
  if (off_sensor > 0)
    run->warnings.push_back(std::to_string(off_sensor) +
                            " marker measurement(s) lie off the sensor (first: " + first_off +
                            "): check the camera size and principal point");
  int empty = 0;
  std::string names;
  for (size_t i = 0; i < set.images.size(); ++i) {
    if (per_image[i] > 0) continue;
    if (empty++ < 5) names += (names.empty() ? "" : ", ") + set.images[i].id;
  }
  if (empty > 0)
    run->warnings.push_back(std::to_string(empty) + " image(s) without marker observations (" +
                            names + (empty > 5 ? ", ..." : "") +
                            ") contribute nothing to the calibration");
  return true;
}

// The paper's equation (1) is linearised about small angles; beyond ~1 deg the linear
// step is far off and the model matrix C_EK* should be corrected first.
void CheckSmallAngles(const CalibrationRun& run, const ImageSet& set,
                      std::vector<std::string>* warnings) {
  constexpr double kLarge = 1.0 * kDegToRad;
  for (const CalibrationResult& r : run.results)
    for (const CameraCalibration& c : r.cameras)
      if (c.theta_rad.cwiseAbs().maxCoeff() > kLarge) {
        char buf[200];
        std::snprintf(buf, sizeof(buf),
                      "camera '%s': %s found angles up to %.3f deg, beyond the small-angle "
                      "regime of equation (1); the linear and fuzzy solvers are unreliable "
                      "there: correct C_EK* in camera.csv and calibrate again",
                      set.cameras[c.camera].id.c_str(), r.solver.c_str(),
                      c.theta_rad.cwiseAbs().maxCoeff() * kRadToDeg);
        warnings->push_back(buf);
      }
}

}  // namespace

bool RunCalibration(const CalibrationData& data, const CalibrateOptions& options,
                    CalibrationRun* run, std::string* error) {
  *run = CalibrationRun{};
  const size_t n_cameras = data.set->cameras.size();
  if (!CheckSightings(data, run, error)) return false;
  run->observability = AnalyseObservability(data, options.observability);
  run->held.assign(n_cameras, Eigen::Vector3i::Zero());
  for (size_t c = 0; c < n_cameras; ++c) run->held[c] = HeldAngles(options.held, c);
  std::string refused;
  for (const CameraObservability& o : run->observability) {
    if (data.sightings_of_camera[o.camera].empty()) continue;  // nothing to calibrate
    for (int i = 0; i < 3; ++i) {
      if (!o.unobservable[i] || run->held[o.camera][i]) continue;
      if (options.hold_unobservable) {
        run->held[o.camera][i] = 1;
      } else {
        for (const std::string& d : o.diagnostics) refused += (refused.empty() ? "" : "; ") + d;
        break;
      }
    }
  }
  if (!refused.empty()) {
    *error = refused +
             ". Add markers off the optical axis or images from other directions, or rerun "
             "with --hold_unobservable to hold such angles at the model value";
    return false;
  }
  if (std::find(options.solvers.begin(), options.solvers.end(), SolverKind::kCeres) !=
          options.solvers.end() &&
      options.ceres.model == MeasurementModel::kCollinearity) {
    InteriorCorrelationOptions limits = options.interior_correlation;
    limits.max_angle_sd_rad = options.observability.max_sd_rad;
    run->interior_correlations =
        AnalyseInteriorCorrelations(data, options.ceres, run->held, limits);
    for (const CameraCorrelation& c : run->interior_correlations) {
      if (!c.refusal.empty()) refused += (refused.empty() ? "" : "; ") + c.refusal;
      for (const std::string& f : c.findings) run->warnings.push_back(f);
    }
    if (!refused.empty()) {
      *error = refused;
      return false;
    }
  }
  // The clock offset: the ceres solver estimates it (the reference solvers take the
  // model epochs); one the data tell less well than its prior is refused or held.
  run->held_clock.assign(n_cameras, false);
  if (std::find(options.solvers.begin(), options.solvers.end(), SolverKind::kCeres) !=
      options.solvers.end()) {
    run->clock_observability =
        AnalyseClockObservability(data, run->held, options.ceres.estimate_positions);
    for (const CameraClockObservability& o : run->clock_observability) {
      if (!o.unobservable) continue;
      if (!options.hold_unobservable) {
        refused += (refused.empty() ? "" : "; ") + o.diagnostic;
        continue;
      }
      run->held_clock[o.camera] = true;
      run->warnings.push_back(
          o.diagnostic + ": held at camera.csv's time_offset_s (--hold_unobservable); its "
          "prior sd is left out of the angles' sds");
    }
    if (!refused.empty()) {
      *error = refused +
               ". Add images taken during a pitch manoeuvre or seen from other directions "
               "(dt moves every exposure along the orbit, as the GPS's along-track error "
               "and a pitch angle do), or rerun with --hold_unobservable to hold it at "
               "camera.csv's time_offset_s";
      return false;
    }
  }
  // A time-varying theta: the ceres solver's alone, its orbital terms need every
  // image's argument of latitude, and a term the data cannot tell apart is refused.
  const ThetaModel& model = options.ceres.theta_model;
  if (!model.IsConstant()) {
    for (SolverKind kind : options.solvers)
      if (kind != SolverKind::kCeres) {
        *error = "--theta_model=" + ThetaModelName(model) +
                 " is estimated by the ceres solver only (solver '" + SolverName(kind) +
                 "' estimates one constant theta): use --solver=ceres";
        return false;
      }
    if (!ThetaModelApplies(data, model, error)) return false;
    run->theta_observability = AnalyseThetaModelObservability(
        data, model, run->held, options.observability.max_condition,
        options.observability.max_sd_rad);
    for (const ThetaModelObservability& o : run->theta_observability)
      if (!o.diagnostic.empty()) refused += (refused.empty() ? "" : "; ") + o.diagnostic;
    if (!refused.empty()) {
      *error = refused +
               ". Spread the passes over more days (a rate) or over the orbit (orbital "
               "terms: sites at other latitudes, ascending and descending passes), or "
               "choose a smaller --theta_model";
      return false;
    }
  }
  // The reference solvers are the paper's pinhole model: with a distorted lens their
  // angles would carry the distortion, so they are left out, and said so.
  std::string distorted;
  for (const Camera& c : data.set->cameras)
    if (!c.distortion.IsZero()) distorted += (distorted.empty() ? "'" : ", '") + c.id + "'";
  for (SolverKind kind : options.solvers) {
    if (kind != SolverKind::kCeres && !distorted.empty()) {
      run->warnings.push_back(std::string("solver '") + SolverName(kind) +
                              "' not run: it is the paper's pinhole model and camera(s) " +
                              distorted + " have lens distortion (ceres models it)");
      continue;
    }
    CalibrationResult result;
    bool ok = false;
    switch (kind) {
      case SolverKind::kCeres: {
        CeresCalibrationOptions o = options.ceres;
        o.held = run->held;
        o.held_clock = run->held_clock;
        ok = SolveCeres(data, o, &result, error);
        break;
      }
      case SolverKind::kIterated:
      case SolverKind::kLinear: {
        IteratedOptions o = options.iterated;
        if (kind == SolverKind::kLinear) o.iterations = 1;
        o.held = run->held;
        ok = SolveIterated(data, o, &result, error);
        if (ok) ReferenceResiduals(data, &result);
        break;
      }
      case SolverKind::kFuzzy: {
        FuzzyOptions o = options.fuzzy;
        o.held = run->held;
        ok = SolveFuzzy(data, o, &result, error);
        if (ok) ReferenceResiduals(data, &result);
        break;
      }
    }
    if (!ok) {
      *error = std::string(SolverName(kind)) + ": " + *error;
      return false;
    }
    run->results.push_back(std::move(result));
  }
  if (run->results.empty()) {
    *error = "no solver to run: the requested reference solver(s) are pinhole models and "
             "camera(s) " + distorted + " have lens distortion; use --solver=ceres";
    return false;
  }
  CheckSmallAngles(*run, *data.set, &run->warnings);
  if (!model.IsConstant()) {
    CeresCalibrationOptions o = options.ceres;
    o.held = run->held;
    o.held_clock = run->held_clock;
    ThetaModelChoice choice;
    if (!CompareThetaModels(data, o, run->results.front(), options.model_alpha, &choice,
                            error))
      return false;
    if (ThetaModelName(choice.supported) != ThetaModelName(model)) {
      char level[32];
      std::snprintf(level, sizeof(level), "%g", options.model_alpha);
      run->warnings.push_back("the likelihood-ratio test supports --theta_model=" +
                              ThetaModelName(choice.supported) + ", not the requested " +
                              ThetaModelName(model) + " (level " + level +
                              "): its further terms are not significant; report.md lists "
                              "each step");
    }
    run->theta_model_choice = choice;
    // calibration.csv has one theta per camera: alone, it is theta0 at every exposure.
    run->warnings.push_back(
        "calibration.csv holds theta0, the boresight at the first exposure; georef and rpc "
        "apply the model only with --theta_model_csv=<out>/theta_model.csv, else theta0 "
        "as one constant theta, which the time-varying model says it is not");
    run->pass_estimates.resize(n_cameras);
    for (size_t c = 0; c < n_cameras; ++c)
      if (!data.sightings_of_camera[c].empty())
        run->pass_estimates[c] = EstimatePerPass(data, o, static_cast<int>(c));
  }
  return true;
}

}  // namespace boresight
