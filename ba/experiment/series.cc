// Monte-Carlo series (see series.h). Work is split into tasks (scenario group, run);
// workers take tasks from an atomic counter and write each task's records into its own
// slot, so the result is the same for any number of threads. Reductions run over the
// records sorted by (row, run).
#include "ba/experiment/series.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include <Eigen/Dense>

#include "ba/calib/problem_terms.h"
#include "ba/calib/sightings.h"
#include "ba/experiment/cramer_rao.h"
#include "ba/geometry/rotation.h"
#include "ba/georef/adjust.h"
#include "ba/sim/simulator.h"
#include "ba/stats/chi_square.h"

namespace boresight {

bool SeriesOptions::IsValid(std::string* why) const {
  if (runs < 1) {
    *why = "runs must be >= 1";
    return false;
  }
  if (threads < 1) {
    *why = "threads must be >= 1";
    return false;
  }
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count) {
    *why = "shard must be K/N with 1 <= K <= N";
    return false;
  }
  if (georef_fuzzy_passes < 0) {
    *why = "georef_fuzzy_passes must be >= 0";
    return false;
  }
  return fuzzy.IsValid(why) && iterated.IsValid(why) && ceres.IsValid(why) &&
         georef.IsValid(why);
}

namespace {

// The interior fields of a run's record for a camera with interior priors (nothing for
// one without): Ceres' errors, reported variances and NEES of the estimated parameters,
// and with `bound` the Cramer-Rao variances. False when the bound's information is
// singular.
bool InteriorOfRun(const CalibrationData& data, const CalibrationResult& ceres,
                   const SimTruth& truth, const CeresCalibrationOptions& options, bool bound,
                   RunRecord* out) {
  const CameraCalibration& cal = ceres.cameras.at(0);
  out->has_interior = data.set->cameras[0].InteriorSigmas().any() && cal.interior;
  if (!out->has_interior) return true;
  const RunRecord::Vector7d error =
      InteriorValues(*cal.interior) - InteriorValues(truth.interior);
  std::vector<int> free;
  for (int j = 0; j < 7; ++j)
    if (cal.interior_estimated[j]) free.push_back(j);
  std::vector<Eigen::Matrix<double, 7, 7>> crlb;
  std::string why;
  if (bound && !CramerRaoInterior(data, options, TruthOfSimulation(data, truth), &crlb, &why))
    return false;
  for (int j : free) {
    out->interior_error[j] = error[j];
    if (cal.interior_covariance) out->interior_var[j] = (*cal.interior_covariance)(j, j);
    if (bound && !crlb.empty()) out->interior_crlb_var[j] = crlb[0](j, j);
  }
  if (cal.interior_covariance && !free.empty()) {
    Eigen::VectorXd e(free.size());
    Eigen::MatrixXd p(free.size(), free.size());
    for (size_t a = 0; a < free.size(); ++a) {
      e[a] = error[free[a]];
      for (size_t b = 0; b < free.size(); ++b)
        p(a, b) = (*cal.interior_covariance)(free[a], free[b]);
    }
    out->interior_nees = e.dot(p.ldlt().solve(e));
  }
  return true;
}

Eigen::Vector3d ResidualAngles(const Eigen::Vector3d& truth, const CalibrationResult& r) {
  const Eigen::Vector3d estimate = r.cameras.at(0).theta_rad;
  return -LogRotation(ExpRotation(-truth) * ExpRotation(estimate));
}

// d(residual angles) / d(theta estimate) at the truth, up to sign: Exp(-t) Exp(t + e) =
// Exp(J_r(t) e) with J_r(t) = Exp(-t) J_l(t). A covariance of theta (Ceres', the bound)
// describes the residual angles as J P J^T: with theta ~ 10' the cross term t x e moves
// ~0.2" of a 100" t3 error into t1 and t2, which P alone would not show.
Eigen::Matrix3d ResidualJacobian(const Eigen::Vector3d& truth) {
  return ExpRotation(-truth) * LeftJacobian(truth);
}

struct Group {
  std::vector<int> rows;  // indices into the rows, in row order
};

// Locates the objects of `set` with `calibration` applied, by every georef solver that
// applies to the set (series.h), and returns their errors against the truth.
bool GeorefErrors(const ImageSet& set, const SimulationReport& report,
                  const CalibrationResult& calibration, const SeriesOptions& options,
                  std::vector<RunRecord::ObjectErrors>* out, std::string* why) {
  out->clear();
  GeorefContext context;
  if (!MakeGeorefContext(set, CalibrationInputs(set, calibration), &context, why))
    return false;
  GeorefOptions base = options.georef;
  base.locate.compute_covariance = false;  // the series' scatter is the accuracy
  std::vector<std::pair<std::string, GeorefOptions>> solvers;
  if (set.images.size() >= 2) {
    base.method = GeorefMethod::kMulti;
    solvers.emplace_back("multi", base);
  } else {
    base.method = GeorefMethod::kSingle;
    base.height.kind = HeightSourceKind::kEllipsoid;
    base.single_solver = SingleSolver::kCeres;
    solvers.emplace_back("single_ceres", base);
    if (options.georef_fuzzy_passes > 0) {
      base.single_solver = SingleSolver::kFuzzy;
      base.fuzzy.passes = options.georef_fuzzy_passes;
      solvers.emplace_back("single_fuzzy", base);
    }
  }
  for (const auto& [name, georef_options] : solvers) {
    GeorefResult result;
    if (!RunGeoref(context, georef_options, &result, why)) {
      *why = name + ": " + *why;
      return false;
    }
    RunRecord::ObjectErrors errors;
    errors.solver = name;
    for (const LocatedPoint& p : result.points) {
      if (set.points[p.point].role != PointRole::kObject) continue;
      errors.error_m.push_back(p.located
                                   ? Eigen::Vector3d(p.position_m -
                                                     report.truth.point_position_j[p.point])
                                   : Eigen::Vector3d::Constant(NAN));
    }
    out->push_back(std::move(errors));
  }
  return true;
}

// One run of one scenario group: its records, one per row of the group. False with
// *error only when the scenario cannot be simulated.
bool RunTask(const std::vector<SeriesRow>& rows, const Group& group, int run,
             const SeriesOptions& options, std::vector<RunRecord>* out, std::string* error) {
  const SeriesRow& first = rows[group.rows.front()];
  // A georef row calibrates on its calibration scenario; the same (seed, run) gives the
  // geo-referencing set the same camera truth.
  const ScenarioOptions& scenario = first.calibration ? *first.calibration : first.scenario;
  ImageSet set, georef_set;
  SimulationReport report, georef_report;
  std::string why;
  if (!Simulate(scenario, options.seed, run, &set, &why, &report)) {
    *error = "row " + first.name + " run " + std::to_string(run) +
             ": cannot simulate" + (first.calibration ? " the calibration: " : ": ") + why;
    return false;
  }
  const ScenarioOptions georef_scenario = GeorefScenarioOf(scenario, first.scenario);
  if (first.calibration &&
      !Simulate(georef_scenario, options.seed, run, &georef_set, &why, &georef_report)) {
    *error = "row " + first.name + " run " + std::to_string(run) + ": cannot simulate: " + why;
    return false;
  }
  if (first.calibration && !CalibrationFitsCamera(set, georef_set, &why)) {
    *error = "row " + first.name + ": " + why;
    return false;
  }
  std::vector<RunRecord> records(group.rows.size());
  for (size_t i = 0; i < group.rows.size(); ++i) {
    records[i].row = group.rows[i];
    records[i].run = run;
  }
  auto fail_all = [&](const std::string& message) {
    for (RunRecord& r : records) {
      r.ok = false;
      r.failure = message;
    }
    *out = std::move(records);
    return true;
  };
  CalibrationData data;
  if (!BuildCalibrationData(set, &data, &why)) return fail_all("sightings: " + why);
  const Eigen::Vector3d truth = report.truth.theta_rad;

  CeresCalibrationOptions ceres_options = options.ceres;
  ceres_options.solver.num_threads = 1;
  CalibrationResult ceres;
  if (!SolveCeres(data, ceres_options, &ceres, &why)) return fail_all("ceres: " + why);
  const Eigen::Vector3d ceres_error = ResidualAngles(truth, ceres);
  const Eigen::Matrix3d to_residual = ResidualJacobian(truth);
  Eigen::Vector3d ceres_var = Eigen::Vector3d::Constant(NAN);
  double nees = NAN;
  if (ceres.cameras.at(0).covariance_rad2) {
    const Eigen::Matrix3d p =
        to_residual * *ceres.cameras[0].covariance_rad2 * to_residual.transpose();
    ceres_var = p.diagonal();
    nees = ceres_error.dot(p.ldlt().solve(ceres_error));
  }
  Eigen::Vector3d crlb_var = Eigen::Vector3d::Constant(NAN);
  const std::optional<BoundSource> share = BoundSourceOf(options.bound_source);
  if (options.crlb && options.bound_source == ErrorSource::kAll) {
    std::vector<Eigen::Matrix3d> bound;
    if (CramerRaoTheta(data, ceres_options, TruthOfSimulation(data, report.truth), &bound,
                       &why) &&
        !bound.empty())
      crlb_var = (to_residual * bound[0] * to_residual.transpose()).diagonal();
  } else if (options.crlb && share) {
    BoundShares shares;
    if (CramerRaoThetaShares(data, ceres_options, TruthOfSimulation(data, report.truth),
                             &shares, &why))
      crlb_var = (to_residual * shares.share[static_cast<int>(*share)] *
                  to_residual.transpose())
                     .diagonal();
  }
  RunRecord interior;  // its interior fields, shared by the group's records
  if (!InteriorOfRun(data, ceres, report.truth, ceres_options,
                     options.crlb && options.bound_source == ErrorSource::kAll, &interior))
    return fail_all("interior bound: singular information");
  const bool pinhole_solvers = set.cameras[0].distortion.IsZero();
  for (RunRecord& r : records) {
    const SeriesRow& row = rows[r.row];
    r.ceres_rad = ceres_error;
    r.ceres_var_rad2 = ceres_var;
    r.ceres_nees = nees;
    r.crlb_var_rad2 = crlb_var;
    r.has_interior = interior.has_interior;
    r.interior_error = interior.interior_error;
    r.interior_var = interior.interior_var;
    r.interior_crlb_var = interior.interior_crlb_var;
    r.interior_nees = interior.interior_nees;
    if (!pinhole_solvers) {  // the paper's solvers do not model a lens: not run
      r.fuzzy_rad = r.iterated_rad = Eigen::Vector3d::Constant(NAN);
      r.ok = true;
      continue;
    }
    FuzzyOptions fuzzy_options = options.fuzzy;
    fuzzy_options.passes = row.n_l;
    CalibrationResult fuzzy, iterated;
    if (!SolveFuzzy(data, fuzzy_options, &fuzzy, &why)) {
      r.failure = "fuzzy: " + why;
      continue;
    }
    IteratedOptions iterated_options = options.iterated;
    iterated_options.iterations = row.n_l;
    if (!SolveIterated(data, iterated_options, &iterated, &why)) {
      r.failure = "iterated: " + why;
      continue;
    }
    r.fuzzy_rad = ResidualAngles(truth, fuzzy);
    r.iterated_rad = ResidualAngles(truth, iterated);
    // The paper geo-references with its own calibration: the fuzzy observer at N_L.
    if (row.calibration &&
        !GeorefErrors(georef_set, georef_report, fuzzy, options, &r.georef, &why)) {
      r.failure = "georef: " + why;
      r.georef.clear();
      continue;
    }
    r.ok = true;
  }
  *out = std::move(records);
  return true;
}

}  // namespace

bool RunSeries(const std::vector<SeriesRow>& rows, const SeriesOptions& options,
               std::vector<RunRecord>* records, std::string* error) {
  records->clear();
  if (!options.IsValid(error)) return false;
  for (const SeriesRow& row : rows) {
    if (row.n_l < 1) {
      *error = "row " + row.name + ": N_L must be >= 1";
      return false;
    }
    std::string why;
    if (!row.scenario.IsValid(&why)) {
      *error = "row " + row.name + ": " + why;
      return false;
    }
  }
  std::vector<Group> groups;
  std::map<std::string, int> group_of_key;
  for (size_t i = 0; i < rows.size(); ++i) {
    auto [it, inserted] = group_of_key.emplace(rows[i].scenario_key, groups.size());
    if (inserted) groups.emplace_back();
    groups[it->second].rows.push_back(static_cast<int>(i));
  }
  std::vector<std::pair<int, int>> tasks;  // (group, run)
  for (size_t g = 0; g < groups.size(); ++g)
    for (int k = 0; k < options.runs; ++k)
      if (options.InShard(k)) tasks.emplace_back(static_cast<int>(g), k);

  std::vector<std::vector<RunRecord>> results(tasks.size());
  std::vector<std::string> errors(tasks.size());
  std::vector<char> failed(tasks.size(), 0);
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::atomic<int> finished_workers{0};
  const int workers = std::max(1, std::min<int>(options.threads, tasks.size()));
  auto work = [&]() {
    for (size_t t = next++; t < tasks.size(); t = next++) {
      const auto [g, k] = tasks[t];
      if (!RunTask(rows, groups[g], k, options, &results[t], &errors[t])) failed[t] = 1;
      ++done;
    }
    ++finished_workers;
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  const int total = static_cast<int>(tasks.size());
  for (int ticks = 1; finished_workers.load() < workers; ++ticks) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (options.progress && ticks % 4 == 0) options.progress(done.load(), total);
  }
  for (std::thread& t : pool) t.join();
  if (options.progress) options.progress(total, total);
  for (size_t t = 0; t < tasks.size(); ++t)
    if (failed[t]) {
      *error = errors[t];  // the first failing task in task order: thread-independent
      return false;
    }
  for (std::vector<RunRecord>& r : results)
    for (RunRecord& rec : r) records->push_back(std::move(rec));
  std::sort(records->begin(), records->end(), [](const RunRecord& a, const RunRecord& b) {
    return a.row != b.row ? a.row < b.row : a.run < b.run;
  });
  return true;
}

void NeesInterval(int n, int d, double* lo, double* hi) {
  *lo = ChiSquareQuantile(0.025, static_cast<double>(d) * n) / n;
  *hi = ChiSquareQuantile(0.975, static_cast<double>(d) * n) / n;
}

namespace {

SolverStats Stats(const std::vector<Eigen::Vector3d>& x) {
  SolverStats s;
  const int n = static_cast<int>(x.size());
  if (n == 0) return s;
  for (const Eigen::Vector3d& v : x) s.mean_rad += v;
  s.mean_rad /= n;
  if (n < 2) return s;
  Eigen::Vector3d ss = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : x) ss += (v - s.mean_rad).cwiseAbs2();
  s.sd_rad = (ss / (n - 1)).cwiseSqrt();
  return s;
}

// Per-object statistics of every georef solver of a row's successful runs (the solvers
// are those of its first successful run; every run of a row has the same ones).
std::vector<ObjectSeries> SummariseObjects(const std::vector<RunRecord>& records) {
  std::vector<ObjectSeries> out;
  const RunRecord* first = nullptr;
  for (const RunRecord& r : records)
    if (r.ok && !r.georef.empty()) {
      first = &r;
      break;
    }
  if (first == nullptr) return out;
  for (size_t s = 0; s < first->georef.size(); ++s) {
    ObjectSeries series;
    series.solver = first->georef[s].solver;
    const size_t n_objects = first->georef[s].error_m.size();
    series.n.assign(n_objects, 0);
    series.mean_m.assign(n_objects, Eigen::Vector3d::Zero());
    series.sd_m.assign(n_objects, Eigen::Vector3d::Constant(NAN));
    for (size_t j = 0; j < n_objects; ++j) {
      std::vector<Eigen::Vector3d> x;
      for (const RunRecord& r : records)
        if (r.ok && s < r.georef.size() && j < r.georef[s].error_m.size() &&
            r.georef[s].error_m[j].allFinite())
          x.push_back(r.georef[s].error_m[j]);
      const SolverStats st = Stats(x);
      series.n[j] = static_cast<int>(x.size());
      series.mean_m[j] = st.mean_rad;  // Stats is unit-free: metres here
      if (x.size() >= 2) series.sd_m[j] = st.sd_rad;
      for (int a = 0; a < 3; ++a) {
        if (x.size() < 2) continue;
        const double sd = series.sd_m[j][a], m = std::abs(series.mean_m[j][a]);
        auto lower = [](double* v, double x) { *v = std::isnan(*v) ? x : std::min(*v, x); };
        auto upper = [](double* v, double x) { *v = std::isnan(*v) ? x : std::max(*v, x); };
        lower(&series.sd_min_m[a], sd);
        upper(&series.sd_max_m[a], sd);
        lower(&series.abs_mean_min_m[a], m);
        upper(&series.abs_mean_max_m[a], m);
      }
    }
    out.push_back(std::move(series));
  }
  return out;
}

// The interior parameters' statistics of a row's successful runs (none when they have no
// interior orientation). Sums in run order, as everywhere in the summary.
std::optional<InteriorSeries> SummariseInterior(const std::vector<RunRecord>& records) {
  std::vector<const RunRecord*> ok;
  for (const RunRecord& r : records)
    if (r.ok && r.has_interior) ok.push_back(&r);
  if (ok.empty()) return std::nullopt;
  InteriorSeries s;
  s.n = static_cast<int>(ok.size());
  for (int j = 0; j < 7; ++j) {
    if (!std::isfinite(ok.front()->interior_error[j])) continue;  // held
    ++s.dof;
    double sum = 0.0, var = 0.0, crlb = 0.0, reported = 0.0;
    int n_crlb = 0, n_reported = 0;
    for (const RunRecord* r : ok) {
      sum += r->interior_error[j];
      if (std::isfinite(r->interior_crlb_var[j])) crlb += r->interior_crlb_var[j], ++n_crlb;
      if (std::isfinite(r->interior_var[j])) reported += r->interior_var[j], ++n_reported;
    }
    s.mean[j] = sum / s.n;
    for (const RunRecord* r : ok) var += std::pow(r->interior_error[j] - s.mean[j], 2);
    if (s.n >= 2) s.sd[j] = std::sqrt(var / (s.n - 1));
    if (n_crlb == s.n) s.crlb_sd[j] = std::sqrt(crlb / n_crlb);
    if (n_reported == s.n) s.reported_sd[j] = std::sqrt(reported / n_reported);
  }
  double nees = 0.0;
  int n_nees = 0;
  for (const RunRecord* r : ok)
    if (std::isfinite(r->interior_nees)) nees += r->interior_nees, ++n_nees;
  if (n_nees == s.n && s.dof > 0) {
    s.nees_mean = nees / n_nees;
    NeesInterval(n_nees, s.dof, &s.nees_lo, &s.nees_hi);
  }
  return s;
}

}  // namespace

RowSummary SummariseRow(const std::vector<RunRecord>& records, double tolerance) {
  RowSummary s;
  std::vector<Eigen::Vector3d> fuzzy, iterated, ceres;
  Eigen::Vector3d crlb_sum = Eigen::Vector3d::Zero(), reported_sum = Eigen::Vector3d::Zero();
  int n_crlb = 0;
  double nees_sum = 0.0;
  for (const RunRecord& r : records) {
    if (!r.ok) {
      ++s.failed;
      continue;
    }
    fuzzy.push_back(r.fuzzy_rad);
    iterated.push_back(r.iterated_rad);
    ceres.push_back(r.ceres_rad);
    if (r.crlb_var_rad2.allFinite()) {
      crlb_sum += r.crlb_var_rad2;
      ++n_crlb;
    }
    if (std::isfinite(r.ceres_nees) && r.ceres_var_rad2.allFinite()) {
      nees_sum += r.ceres_nees;
      reported_sum += r.ceres_var_rad2;
      ++s.n_nees;
    }
  }
  s.n = static_cast<int>(ceres.size());
  s.objects = SummariseObjects(records);
  s.interior = SummariseInterior(records);
  s.fuzzy = Stats(fuzzy);
  s.iterated = Stats(iterated);
  s.ceres = Stats(ceres);
  if (s.n >= 2) {
    s.sd_ratio_lo = std::sqrt(ChiSquareQuantile(0.025, s.n - 1) / (s.n - 1));
    s.sd_ratio_hi = std::sqrt(ChiSquareQuantile(0.975, s.n - 1) / (s.n - 1));
  }
  if (s.n_nees > 0) {
    s.ceres_reported_sd_rad = (reported_sum / s.n_nees).cwiseSqrt();
    s.nees_mean = nees_sum / s.n_nees;
    NeesInterval(s.n_nees, 3, &s.nees_lo, &s.nees_hi);
    s.nees_consistent = s.nees_mean >= s.nees_lo && s.nees_mean <= s.nees_hi;
  }
  // Every successful run must have a bound, or the average would describe other runs.
  s.has_crlb = s.n >= 2 && n_crlb == s.n;
  if (!s.has_crlb) return s;
  s.crlb_sd_rad = (crlb_sum / n_crlb).cwiseSqrt();
  s.efficiency_fuzzy = s.crlb_sd_rad.cwiseQuotient(s.fuzzy.sd_rad);
  s.efficiency_iterated = s.crlb_sd_rad.cwiseQuotient(s.iterated.sd_rad);
  s.efficiency_ceres = s.crlb_sd_rad.cwiseQuotient(s.ceres.sd_rad);
  // Judged on the efficiency the table shows (CRLB sd / MC sd), each axis against the
  // tolerance and against the sampling interval of that same ratio: the true sd over a
  // sample sd of n runs lies in [1 / sd_ratio_hi, 1 / sd_ratio_lo] with 95 %.
  // Everything at the two decimals the table prints, so that the verdict and the
  // numbers beside it agree (1.1003 is shown, and judged, as 1.10).
  auto shown = [](double v) { return std::round(v * 100.0) / 100.0; };
  const double eff_lo = shown(1.0 / s.sd_ratio_hi), eff_hi = shown(1.0 / s.sd_ratio_lo);
  std::string inside, outside;
  for (int i = 0; i < 3; ++i) {
    const double e = shown(s.efficiency_ceres[i]);
    if (std::abs(e - 1.0) <= shown(tolerance) + 1e-9) continue;
    char axis[48];
    std::snprintf(axis, sizeof(axis), "t%d %.2f", i + 1, e);
    std::string& list = (e < eff_lo || e > eff_hi) ? outside : inside;
    list += (list.empty() ? "" : ", ") + std::string(axis);
  }
  if (inside.empty() && outside.empty()) return s;
  s.flagged = true;
  s.beyond_sampling = !outside.empty();
  char interval[96];
  std::snprintf(interval, sizeof(interval),
                " the 95 %% sampling interval [%.2f, %.2f] of %d runs", eff_lo, eff_hi,
                s.n);
  if (!outside.empty())
    s.reason = outside + ": outside" + interval + "; cause not identified";
  if (!inside.empty())
    s.reason += (s.reason.empty() ? "" : "; ") + inside + ": within" + interval +
                (outside.empty() ? ": run more" : "");
  if (s.failed > 0) s.reason += "; " + std::to_string(s.failed) + " runs failed";
  return s;
}

}  // namespace boresight
