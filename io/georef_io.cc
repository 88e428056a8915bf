// georef/adjust files: calibration inputs from calibration.csv records, objects.csv,
// and the check-point summary line.
#include "io/georef_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>

#include "io/crs_transform.h"
#include "io/csv_writer.h"
#include "io/number_format.h"
#include "io/text_file.h"

namespace boresight::io {

namespace {

// The shortest decimal that reads back as v ("150", not "1.5e+02").
std::string Shortest(double v) { return FormatNumber(v); }

// |rel| in per cent, to 3 digits: "2 %".
std::string Percent(double rel) { return FormatWith("%.3g %%", std::fabs(rel) * 100.0); }

// "'a', 'b'" for messages.
std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

// "path:line: column c: expected ..., found ..." for a record's row.
std::string RecordError(const std::string& path, const CameraCalibrationRecord& r,
                        const std::string& column, const std::string& expected,
                        const std::string& found) {
  return path + ":" + std::to_string(r.line) + ": column " + column + ": expected " +
         expected + ", found " + found;
}

// What the camera itself says about its calibration: the focal length near camera.csv's
// (10 % off is another camera's calibration or a unit mistake, refused; beyond 5 sigma
// of its prior a doubt, warned), the principal point on the sensor.
bool CheckRecordAgainstCamera(const Camera& camera, const CameraCalibrationRecord& r,
                              const std::string& path, std::vector<std::string>* warnings,
                              std::string* error) {
  const double departure = r.focal_m / camera.focal_m - 1.0;
  if (!(std::fabs(departure) <= kMaxFocalDepartureRel)) {
    *error = RecordError(path, r, "focal_m",
                         "a focal length within 10 % of camera.csv's " +
                             Shortest(camera.focal_m) + " m of camera '" + camera.id +
                             "' (another camera's calibration?)",
                         Shortest(r.focal_m));
    return false;
  }
  if (std::fabs(departure) > kFocalWarnSigmas * camera.sigma_focal_rel &&
      std::fabs(departure) > 1e-12)
    warnings->push_back(path + ":" + std::to_string(r.line) + ": camera '" + camera.id +
                        "': focal_m " + Shortest(r.focal_m) + " is " +
                        Percent(departure) + " off camera.csv's " +
                        Shortest(camera.focal_m) + " m, beyond 5 sigma of its " +
                        "prior (sigma_focal_rel " + Shortest(camera.sigma_focal_rel) +
                        "): is it this "
                        "camera's calibration?");
  if (r.interior) {
    const double c[2] = {r.interior->cx_px, r.interior->cy_px};
    const int size[2] = {camera.cols, camera.rows};
    const char* names[2] = {"cx_px", "cy_px"};
    for (int k = 0; k < 2; ++k)
      if (!(c[k] >= 0.0 && c[k] <= size[k])) {
        *error = RecordError(path, r, names[k],
                             "a principal point on the sensor of camera '" + camera.id +
                                 "', in [0, " + std::to_string(size[k]) + "] px",
                             Shortest(c[k]));
        return false;
      }
  }
  return true;
}

}  // namespace

bool CalibrationInputsFromRecords(const ImageSet& set,
                                  const std::vector<CameraCalibrationRecord>& records,
                                  const std::string& path,
                                  std::vector<CameraCalibrationInput>* inputs,
                                  std::vector<std::string>* warnings,
                                  std::string* error) {
  inputs->assign(set.cameras.size(), CameraCalibrationInput{});
  for (const CameraCalibrationRecord& r : records)
    if (set.CameraIndex(r.camera_id) < 0)
      warnings->push_back(path + ":" + std::to_string(r.line) + ": camera '" +
                          r.camera_id +
                          "' is not in the dataset's camera.csv: its row is not used");
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    const CameraCalibrationRecord* found = nullptr;
    for (const CameraCalibrationRecord& r : records)
      if (r.camera_id == set.cameras[c].id) found = &r;
    if (found == nullptr) {
      *error =
          path + ": expected a row for camera '" + set.cameras[c].id + "', found none";
      return false;
    }
    if (!CheckRecordAgainstCamera(set.cameras[c], *found, path, warnings, error))
      return false;
    if (found->converged && !*found->converged)
      warnings->push_back(path + ":" + std::to_string(found->line) + ": camera '" +
                          found->camera_id + "': solver '" + found->solver +
                          "' did not converge (converged 0): its calibration is used as "
                          "it stands");
    // The writer puts ceres, the production solver, first: another solver first means
    // a file written or edited otherwise, and the choice is worth a line.
    if (!found->other_solvers.empty() && found->solver != "ceres")
      warnings->push_back(path + ":" + std::to_string(found->line) + ": camera '" +
                          found->camera_id + "': using the first of its rows, solver '" +
                          found->solver + "', not the later " +
                          JoinQuoted(found->other_solvers));
    CameraCalibrationInput& in = (*inputs)[c];
    in.theta_rad = found->theta_rad;
    in.held = found->held;
    in.covariance_rad2 = found->covariance_rad2;
    in.focal_m = found->focal_m;
    in.sd_focal_m = found->sd_focal_m;
    in.interior = found->interior;
    std::string why;
    if (in.interior &&
        !DistortionInvertibleOverFrame(WithInterior(set.cameras[c], *in.interior), &why)) {
      *error = path + ":" + std::to_string(found->line) +
               ": expected a calibrated distortion with a unique inverse over the "
               "frame, found " +
               why;
      return false;
    }
  }
  return true;
}

bool WriteObjectsCsv(const ImageSet& set, const std::vector<LocatedPoint>& points,
                     const std::string& height_source, const std::string& path,
                     std::string* error) {
  // A crs.txt set's objects in both systems: WGS 84, then x_crs, y_crs, h_crs.
  std::unique_ptr<CrsTransform> crs;
  if (!set.crs.empty()) {
    crs = CrsTransform::Create(set.crs, "", error);
    if (!crs) {
      *error = path + ": " + *error;
      return false;
    }
  }
  std::vector<std::string> columns = {"point_id",
                                      "role",
                                      "method",
                                      "solver",
                                      "located",
                                      "n_images",
                                      "n_observations",
                                      "x_m",
                                      "y_m",
                                      "z_m",
                                      "lat_deg",
                                      "lon_deg",
                                      "h_m",
                                      "cov_xx_m2",
                                      "cov_xy_m2",
                                      "cov_xz_m2",
                                      "cov_yy_m2",
                                      "cov_yz_m2",
                                      "cov_zz_m2",
                                      "sd_e_m",
                                      "sd_n_m",
                                      "sd_u_m",
                                      "ce90_m",
                                      "le90_m",
                                      "convergence_deg",
                                      "near_parallel",
                                      "height_source",
                                      "height_used_m",
                                      "height_sigma_m",
                                      "iterations",
                                      "err_e_m",
                                      "err_n_m",
                                      "err_u_m",
                                      "note"};
  if (crs)
    columns.insert(std::find(columns.begin(), columns.end(), "h_m") + 1,
                   {"x_crs", "y_crs", "h_crs"});
  CsvWriter out(path, columns);
  auto empty = [&](int n) {
    for (int i = 0; i < n; ++i) out.Empty();
  };
  for (const LocatedPoint& p : points) {
    const Point& point = set.points[p.point];
    out.Id(point.id);
    out.Text(PointRoleName(point.role));
    if (p.method.empty())
      out.Empty();
    else
      out.Text(p.method);
    if (p.solver.empty())
      out.Empty();
    else
      out.Text(p.solver);
    out.Integer(p.located ? 1 : 0);
    out.Integer(p.n_images);
    out.Integer(p.n_observations);
    if (p.located) {
      for (int i = 0; i < 3; ++i) out.Number(p.position_m[i]);
      out.Number(p.geodetic.lat_rad * kRadToDeg);
      out.Number(p.geodetic.lon_rad * kRadToDeg);
      out.Number(p.geodetic.h_m);
      if (crs) {
        double x = 0, y = 0, h = 0;
        if (!crs->FromWgs84(p.geodetic.lat_rad * kRadToDeg,
                            p.geodetic.lon_rad * kRadToDeg, p.geodetic.h_m, &x, &y, &h,
                            error)) {
          *error = path + ": point '" + point.id + "': " + *error;
          return false;
        }
        out.Number(x);
        out.Number(y);
        out.Number(h);
      }
    } else {
      empty(crs ? 9 : 6);
    }
    if (p.located && p.covariance_m2) {
      const Eigen::Matrix3d& c = *p.covariance_m2;
      for (auto [i, j] : {std::pair{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}})
        out.Number(c(i, j));
    } else {
      empty(6);
    }
    if (p.located && p.accuracy) {
      for (int i = 0; i < 3; ++i) out.Number(p.accuracy->sd_enu_m[i]);
      out.Number(p.accuracy->ce90_m);
      out.Number(p.accuracy->le90_m);
    } else {
      empty(5);
    }
    if (p.n_images >= 2)
      out.Number(p.convergence_rad * kRadToDeg);
    else
      out.Empty();
    out.Integer(p.near_parallel ? 1 : 0);
    if (p.height_used_m)
      out.Text(height_source);
    else
      out.Empty();
    out.OptionalNumber(p.height_used_m);
    out.OptionalNumber(p.height_sigma_m);
    out.Integer(p.iterations);
    if (p.check_error_enu_m) {
      for (int i = 0; i < 3; ++i) out.Number((*p.check_error_enu_m)[i]);
    } else {
      empty(3);
    }
    // The format has no quoting: commas in a note become semicolons.
    std::string note = p.note;
    for (char& ch : note)
      if (ch == ',') ch = ';';
    if (note.empty())
      out.Empty();
    else
      out.Text(note);
    out.EndRow();
  }
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  return WriteTextFile(path, out.content(), error);
}

std::vector<PointEstimate> PointEstimatesOf(const ImageSet& set,
                                            const std::vector<LocatedPoint>& points) {
  std::vector<PointEstimate> out(set.points.size());
  // Distinct images per point: one sort of the (point, image) pairs (a std::set a point
  // cost a node per observation, seconds at 2M observations).
  std::vector<std::pair<int, int>> seen;
  seen.reserve(set.observations.size());
  for (const Observation& o : set.observations) seen.emplace_back(o.point, o.image);
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  for (const auto& [point, image] : seen) ++out[point].n_images;
  for (const LocatedPoint& p : points) {
    if (!p.located) continue;
    out[p.point].position_m = p.position_m;
    out[p.point].covariance_m2 = p.covariance_m2;
    out[p.point].accuracy = p.accuracy;
  }
  return out;
}

void ApplyCalibratedClockOffsets(const std::vector<CameraCalibrationRecord>& records,
                                 ImageSet* set) {
  for (const CameraCalibrationRecord& r : records) {
    const int c = set->CameraIndex(r.camera_id);
    if (c >= 0 && r.time_offset_s) set->cameras[c].time_offset_s = *r.time_offset_s;
  }
}

std::string CheckPointLine(const CheckPointStats& checks) {
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "check points: %d, RMSE E/N/U %.3f/%.3f/%.3f m, CE90 %.3f m, LE90 %.3f m",
                checks.n, checks.rmse_enu_m.x(), checks.rmse_enu_m.y(), checks.rmse_enu_m.z(),
                checks.ce90_m, checks.le90_m);
  std::string line = buf;
  if (checks.nees_n > 0) {
    std::snprintf(buf, sizeof(buf), ", mean NEES %.2f over %d (3 if the sds are right)",
                  checks.mean_nees, checks.nees_n);
    line += buf;
  }
  return line;
}

}  // namespace boresight::io
