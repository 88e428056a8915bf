#include "ba/calib/calibrate.h"

#include "ba/calib/problem_terms.h"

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

}  // namespace

bool RunCalibration(const CalibrationData& data, const CalibrateOptions& options,
                    CalibrationRun* run, std::string* error) {
  *run = CalibrationRun{};
  const size_t n_cameras = data.set->cameras.size();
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
  for (SolverKind kind : options.solvers) {
    CalibrationResult result;
    bool ok = false;
    switch (kind) {
      case SolverKind::kCeres: {
        CeresCalibrationOptions o = options.ceres;
        o.held = run->held;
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
  return true;
}

}  // namespace boresight
