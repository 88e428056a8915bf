// calibration.csv, residuals.csv and points.csv of calibrate (and adjust): CsvWriter for
// output (exact numbers), CsvTable for reading a calibration back (georef).
#include "io/calibration_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "ba/geometry/rotation.h"
#include "ba/stats/accuracy.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/field_readers.h"
#include "io/point_fields.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

bool Finish(const CsvWriter& out, const std::string& path, std::string* error) {
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  return WriteTextFile(path, out.content(), error);
}

// FLIGHT-DATA.md's interior columns of calibration.csv, values then sds.
const char* const kInteriorValueColumns[7] = {"cx_px", "cy_px", "k1", "k2",
                                              "k3",    "p1",    "p2"};
const char* const kInteriorSdColumns[7] = {"sd_cx_px", "sd_cy_px", "sd_k1", "sd_k2",
                                           "sd_k3",    "sd_p1",    "sd_p2"};

// cx_px .. p2 of the calibration (camera.csv's for a solver that holds them), then each
// estimated one's sd (empty when held or when the solver gave no covariance).
void InteriorFields(const Camera& camera, const CameraCalibration& cal, CsvWriter* out) {
  const InteriorOrientation interior = cal.interior.value_or(InteriorOf(camera));
  const BrownConrady& d = interior.distortion;
  for (const double v : {interior.cx_px, interior.cy_px, d.k1, d.k2, d.k3, d.p1, d.p2})
    out->Number(v);
  for (int j = 0; j < 7; ++j) {
    if (!cal.interior_estimated[j] || !cal.interior_covariance) out->Empty();
    else out->Number(std::sqrt(std::max(0.0, (*cal.interior_covariance)(j, j))));
  }
}

// The interior columns of a row when the file has them (all seven values; each sd
// optional, empty for a held parameter).
bool ReadInterior(const CsvTable& table, const CsvRow& row, CameraCalibrationRecord* r,
                  std::string* error) {
  const bool any = std::any_of(std::begin(kInteriorValueColumns),
                               std::end(kInteriorValueColumns),
                               [&](const char* c) { return table.Has(c); });
  if (!any) return true;
  double v[7];
  for (int j = 0; j < 7; ++j) {
    if (!row.Number(kInteriorValueColumns[j], NumberRule::kAny, &v[j], error)) return false;
    if (!row.OptionalNumber(kInteriorSdColumns[j], NumberRule::kNonNegative,
                            &r->interior_sd[j], error))
      return false;
  }
  r->interior = InteriorOrientation{v[0], v[1], BrownConrady::FromArray(v + 2)};
  return true;
}

// Theta, its sds and correlations: angles and sds within 1 deg, the estimated angles'
// correlation matrix positive semi-definite (else the covariance georef propagates
// would give negative variances: NaN object sds).
bool ReadAngles(const CsvRow& row, CameraCalibrationRecord* r, std::string* error) {
  const char* names[3] = {"t1_arcsec", "t2_arcsec", "t3_arcsec"};
  const char* sd_names[3] = {"sd1_arcsec", "sd2_arcsec", "sd3_arcsec"};
  std::optional<double> sd[3];
  bool all_sd = true;
  for (int i = 0; i < 3; ++i) {
    std::optional<double> t;
    if (!row.OptionalNumber(names[i], NumberRule::kAny, &t, error)) return false;
    if (t && !(std::fabs(*t) <= kMaxCalibrationAngleArcsec)) {
      *error =
          row.ColumnError(names[i],
                          "a boresight angle within +-3600 arcsec (1 deg: the model's "
                          "small angles; a larger one is a q_ek mistake in camera.csv)",
                          Quote(row.Text(names[i])));
      return false;
    }
    r->held[i] = t.has_value() ? 0 : 1;
    r->theta_rad[i] = t.value_or(0.0) * kArcsecToRad;
    if (!row.OptionalNumber(sd_names[i], NumberRule::kNonNegative, &sd[i], error))
      return false;
    if (sd[i] && !(*sd[i] <= kMaxCalibrationSdArcsec)) {
      *error =
          row.ColumnError(sd_names[i],
                          "an sd of at most 3600 arcsec (1 deg: beyond it the angle is "
                          "not determined and the small-angle model does not hold)",
                          Quote(row.Text(sd_names[i])));
      return false;
    }
    if (!r->held[i] && !sd[i]) all_sd = false;
  }
  const char* corr_names[3] = {"corr12", "corr13", "corr23"};
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  Eigen::Matrix3d corr = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 3; ++k) {
    std::optional<double> c;
    if (!row.OptionalNumber(corr_names[k], NumberRule::kAny, &c, error)) return false;
    if (c && std::fabs(*c) > 1.0) {
      *error =
          row.ColumnError(corr_names[k], "a correlation in [-1, 1]", std::to_string(*c));
      return false;
    }
    const int i = pairs[k][0], j = pairs[k][1];
    if (c && !r->held[i] && !r->held[j]) corr(i, j) = corr(j, i) = *c;
  }
  if (!all_sd) return true;
  // The held angles' rows and columns are zero: the estimated ones' block decides.
  const double min_eigenvalue =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(corr, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .minCoeff();
  if (!(min_eigenvalue >= kMinCorrelationEigenvalue)) {
    char found[96];
    std::snprintf(found, sizeof(found),
                  "a correlation matrix with smallest eigenvalue %.6g", min_eigenvalue);
    *error = row.RowError(
        "corr12, corr13, corr23 of a covariance (a positive semi-definite correlation "
        "matrix)",
        found);
    return false;
  }
  // Variances as pow(sd, 2) and covariances as corr sqrt(var_i var_j), the arithmetic of
  // the reader before the checks, so that georef's outputs stay bit for bit.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i)
    if (!r->held[i]) cov(i, i) = std::pow(*sd[i] * kArcsecToRad, 2);
  for (int k = 0; k < 3; ++k) {
    const int i = pairs[k][0], j = pairs[k][1];
    if (!r->held[i] && !r->held[j])
      cov(i, j) = cov(j, i) = corr(i, j) * std::sqrt(cov(i, i) * cov(j, j));
  }
  r->covariance_rad2 = cov;
  return true;
}

// The focal length and its sd (below kMaxSdFocalRel of it: a focal known worse than
// that is no calibration).
bool ReadFocal(const CsvRow& row, CameraCalibrationRecord* r, std::string* error) {
  if (!row.Number("focal_m", NumberRule::kPositive, &r->focal_m, error) ||
      !row.OptionalNumber("sd_focal_m", NumberRule::kNonNegative, &r->sd_focal_m, error))
    return false;
  if (r->sd_focal_m && !(*r->sd_focal_m <= kMaxSdFocalRel * r->focal_m)) {
    *error = row.ColumnError("sd_focal_m",
                             "an sd of at most 10 % of focal_m " +
                                 std::string(row.Text("focal_m")) +
                                 " (a focal length known worse is no calibration)",
                             Quote(row.Text("sd_focal_m")));
    return false;
  }
  return true;
}

// The clock columns, in camera.csv's ranges (field_readers.h); converged 0 or 1.
bool ReadClockAndStatus(const CsvRow& row, CameraCalibrationRecord* r,
                        std::string* error) {
  if (!row.OptionalNumber("time_offset_s", NumberRule::kAny, &r->time_offset_s, error) ||
      !row.OptionalNumber("sd_time_offset_s", NumberRule::kNonNegative,
                          &r->sd_time_offset_s, error))
    return false;
  if (r->time_offset_s && !(std::fabs(*r->time_offset_s) < kMaxTimeOffsetS)) {
    *error =
        row.ColumnError("time_offset_s",
                        "a clock offset within +-10 s (a larger one is a wrong column "
                        "or unit, not an offset)",
                        Quote(row.Text("time_offset_s")));
    return false;
  }
  if (r->sd_time_offset_s && !(*r->sd_time_offset_s <= kMaxSigmaTimeOffsetS)) {
    *error =
        row.ColumnError("sd_time_offset_s",
                        "an sd of at most 1 s (a clock known worse than 1 s is a wrong "
                        "column or unit)",
                        Quote(row.Text("sd_time_offset_s")));
    return false;
  }
  const std::string_view converged = row.Text("converged");
  if (converged == "0" || converged == "1") {
    r->converged = converged == "1";
  } else if (!converged.empty()) {
    *error = row.ColumnError("converged", "0 or 1", Quote(converged));
    return false;
  }
  return true;
}

bool ReadCalibrationRow(const CsvTable& table, const CsvRow& row,
                        CameraCalibrationRecord* r, std::string* error) {
  r->line = row.line();
  return row.Id("camera_id", &r->camera_id, error) &&
         row.Id("solver", &r->solver, error) && ReadAngles(row, r, error) &&
         ReadFocal(row, r, error) && ReadInterior(table, row, r, error) &&
         ReadClockAndStatus(row, r, error);
}

}  // namespace

bool WriteCalibrationCsv(const ImageSet& set, const CalibrationRun& run,
                         const std::string& path, std::string* error) {
  std::vector<std::string> columns{
      "camera_id",  "solver",     "t1_arcsec",  "t2_arcsec", "t3_arcsec", "sd1_arcsec",
      "sd2_arcsec", "sd3_arcsec", "corr12",     "corr13",    "corr23",    "focal_m",
      "sd_focal_m", "qw_ek",      "qx_ek",      "qy_ek",     "qz_ek",     "iterations",
      "final_cost", "sigma0",     "converged"};
  // Interior columns only for a set whose cameras have interior orientation: a pinhole
  // set's calibration.csv stays as DATASET.md's first edition has it.
  const bool interior = std::any_of(set.cameras.begin(), set.cameras.end(),
                                    [](const Camera& c) { return c.HasInterior(); });
  if (interior) {
    columns.insert(columns.end(), std::begin(kInteriorValueColumns),
                   std::end(kInteriorValueColumns));
    columns.insert(columns.end(), std::begin(kInteriorSdColumns), std::end(kInteriorSdColumns));
  }
  // The clock columns likewise only for a set whose cameras have a clock offset.
  const bool clock = std::any_of(set.cameras.begin(), set.cameras.end(),
                                 [](const Camera& c) { return c.HasClock(); });
  if (clock) columns.insert(columns.end(), {"time_offset_s", "sd_time_offset_s"});
  CsvWriter out(path, columns);
  // Cameras in file order, solvers in run order within each camera.
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    for (const CalibrationResult& result : run.results) {
      for (const CameraCalibration& cal : result.cameras) {
        if (cal.camera != static_cast<int>(c)) continue;
        out.Id(set.cameras[c].id);
        out.Text(result.solver);
        for (int i = 0; i < 3; ++i) {
          if (cal.held[i]) out.Empty();
          else out.Number(cal.theta_rad[i] * kRadToArcsec);
        }
        const bool cov = cal.covariance_rad2.has_value();
        Eigen::Vector3d sd = Eigen::Vector3d::Zero();
        if (cov) sd = cal.covariance_rad2->diagonal().cwiseMax(0.0).cwiseSqrt();
        for (int i = 0; i < 3; ++i) {
          if (!cov || cal.held[i]) out.Empty();
          else out.Number(sd[i] * kRadToArcsec);
        }
        for (auto [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
          if (!cov || cal.held[i] || cal.held[j] || sd[i] <= 0.0 || sd[j] <= 0.0) out.Empty();
          else out.Number((*cal.covariance_rad2)(i, j) / (sd[i] * sd[j]));
        }
        out.Number(cal.focal_m);
        out.OptionalNumber(cal.sd_focal_m);
        const Eigen::Quaterniond q(CorrectedCek(cal.theta_rad, set.cameras[c].CekModel()));
        out.Number(q.w());
        out.Number(q.x());
        out.Number(q.y());
        out.Number(q.z());
        out.Integer(result.iterations);
        out.Number(result.final_cost);
        out.OptionalNumber(result.sigma0);
        out.Integer(result.converged ? 1 : 0);
        if (interior) InteriorFields(set.cameras[c], cal, &out);
        if (clock) {
          // A solver without the clock (the reference solvers) used camera.csv's offset.
          out.Number(cal.clock_estimated ? cal.time_offset_s : set.cameras[c].time_offset_s);
          out.OptionalNumber(cal.sd_time_offset_s);
        }
        out.EndRow();
      }
    }
  }
  return Finish(out, path, error);
}

bool WriteResidualsCsv(const ImageSet& set, const CalibrationResult& result,
                       const std::string& path, std::string* error) {
  CsvWriter out(path, {"image_id", "point_id", "res_col_px", "res_row_px", "norm_res",
                       "outlier"});
  for (const ObservationResidual& r : result.residuals) {
    const Observation& o = set.observations[r.observation];
    out.Id(o.image_id);
    out.Id(o.point_id);
    out.Number(r.res_col_px);
    out.Number(r.res_row_px);
    out.Number(r.norm_res);
    out.Integer(r.outlier ? 1 : 0);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WritePointsCsv(const ImageSet& set, const std::vector<PointEstimate>& estimates,
                    const std::string& path, std::string* error) {
  // A crs.txt set's points in both systems: its own columns, then WGS 84.
  const bool crs = !set.crs.empty();
  std::vector<std::string> columns = PointInputColumns(crs);
  if (crs) columns.insert(columns.end(), {"lat_deg", "lon_deg", "h_m"});
  for (const char* c : {"x_m", "y_m", "z_m", "sd_e_m", "sd_n_m", "sd_u_m", "ce90_m", "le90_m",
                        "n_images", "err_e_m", "err_n_m", "err_u_m"})
    columns.push_back(c);
  CsvWriter out(path, columns);
  for (size_t k = 0; k < set.points.size(); ++k) {
    const Point& p = set.points[k];
    const PointEstimate& e = estimates.at(k);
    WritePointInputFields(p, &out, crs);
    if (crs) WritePointWgs84Fields(p, &out);
    if (e.position_m) {
      out.Number(e.position_m->x());
      out.Number(e.position_m->y());
      out.Number(e.position_m->z());
    } else {
      out.Empty();
      out.Empty();
      out.Empty();
    }
    if (e.position_m && e.covariance_m2) {
      const PointAccuracy a = e.accuracy ? *e.accuracy : [&]() {
        const Geodetic g = GeodeticFromEcef(*e.position_m);
        return AccuracyFromEcefCovariance(*e.covariance_m2, g.lat_rad, g.lon_rad);
      }();
      out.Number(a.sd_enu_m.x());
      out.Number(a.sd_enu_m.y());
      out.Number(a.sd_enu_m.z());
      out.Number(a.ce90_m);
      out.Number(a.le90_m);
    } else {
      for (int i = 0; i < 5; ++i) out.Empty();
    }
    out.Integer(e.n_images);
    if (p.role == PointRole::kCheck && e.position_m && p.has_position) {
      const Geodetic g = p.GeodeticRad();
      const Eigen::Vector3d err =
          EcefFromEnu(g.lat_rad, g.lon_rad).transpose() * (*e.position_m - p.EcefM());
      out.Number(err.x());
      out.Number(err.y());
      out.Number(err.z());
    } else {
      out.Empty();
      out.Empty();
      out.Empty();
    }
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool ReadCalibrationCsv(const std::string& path,
                        std::vector<CameraCalibrationRecord>* records, std::string* error) {
  CsvSchema schema;
  schema.file_label = "calibration.csv";
  schema.required = {"camera_id", "solver", "t1_arcsec", "t2_arcsec", "t3_arcsec",
                     "focal_m"};
  schema.optional = {"sd1_arcsec", "sd2_arcsec", "sd3_arcsec", "corr12", "corr13", "corr23",
                     "sd_focal_m", "qw_ek", "qx_ek", "qy_ek", "qz_ek", "iterations",
                     "final_cost", "sigma0", "converged"};
  schema.optional.insert(schema.optional.end(), std::begin(kInteriorValueColumns),
                         std::end(kInteriorValueColumns));
  schema.optional.insert(schema.optional.end(), std::begin(kInteriorSdColumns),
                         std::end(kInteriorSdColumns));
  schema.optional.insert(schema.optional.end(), {"time_offset_s", "sd_time_offset_s"});
  CsvTable table;
  if (!table.Read(path, schema, error)) return false;
  records->clear();
  // (camera, solver) -> line of its row: a second row would be a merge of two files,
  // and which one georef took would be an accident of their order.
  std::map<std::pair<std::string, std::string>, int> rows_seen;
  for (const CsvRow& row : table.rows()) {
    CameraCalibrationRecord r;
    if (!ReadCalibrationRow(table, row, &r, error)) return false;
    const auto [at, inserted] =
        rows_seen.emplace(std::pair{r.camera_id, r.solver}, row.line());
    if (!inserted) {
      *error =
          row.RowError("one row per camera and solver",
                       "camera '" + r.camera_id + "' solver '" + r.solver +
                           "' again (first at line " + std::to_string(at->second) + ")");
      return false;
    }
    auto first = std::find_if(records->begin(), records->end(),
                              [&](const auto& e) { return e.camera_id == r.camera_id; });
    if (first != records->end())
      first->other_solvers.push_back(r.solver);
    else
      records->push_back(std::move(r));
  }
  if (records->empty()) {
    *error = path + ": expected at least one calibration row, found none";
    return false;
  }
  return true;
}

}  // namespace boresight::io
