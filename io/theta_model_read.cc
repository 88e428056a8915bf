// Reading theta_model.csv and theta_model_covariance.csv (see theta_model_read.h).
#include "io/theta_model_read.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "ba/geometry/utc_time.h"
#include "ba/model/units.h"
#include "io/csv_table.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

// theta0 of theta_model.csv and calibration.csv's theta print the same number; beyond
// this they are two calibrations.
constexpr double kTheta0ToleranceArcsec = 1e-6;

struct CameraRows {
  int first_line = 0;
  std::vector<std::string> terms;
  std::vector<Eigen::Vector3d> values_arcsec;
  std::string t0_text, t_last_text;
};

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The model whose term list (theta0 first) is `terms`, or false.
bool ModelOfTerms(const std::vector<std::string>& terms, ThetaModel* model) {
  ThetaModel m;
  m.drift = terms.size() > 1 && terms[1] == "rate_per_day";
  const int rest = static_cast<int>(terms.size()) - 1 - (m.drift ? 1 : 0);
  if (rest < 0 || rest % 2 != 0 || rest / 2 > kMaxThetaHarmonics) return false;
  m.harmonics = rest / 2;
  std::vector<std::string> expected = m.TermNames();
  expected.insert(expected.begin(), "theta0");
  if (expected != terms || m.IsConstant()) return false;
  *model = m;
  return true;
}

bool ReadCovariance(const std::string& path, const ImageSet& set,
                    std::vector<CameraCalibrationInput>* inputs, std::string* error) {
  const CsvSchema schema{
      "theta_model_covariance.csv",
      {"camera_id", "term_a", "axis_a", "term_b", "axis_b", "covariance"},
      {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::vector<Eigen::MatrixXd> cov(set.cameras.size());
  std::vector<Eigen::MatrixXi> seen(set.cameras.size());
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    const auto& m = (*inputs)[c].theta_model;
    if (!m) continue;
    const int n = 3 * (1 + m->model.TermCount());
    cov[c] = Eigen::MatrixXd::Zero(n, n);
    seen[c] = Eigen::MatrixXi::Zero(n, n);
  }
  for (const CsvRow& row : csv.rows()) {
    std::string camera_id;
    if (!row.Id("camera_id", &camera_id, error)) return false;
    const int c = set.CameraIndex(camera_id);
    if (c < 0 || !(*inputs)[c].theta_model) {
      *error =
          row.ColumnError("camera_id", "a camera of theta_model.csv", Quote(camera_id));
      return false;
    }
    std::vector<std::string> names = (*inputs)[c].theta_model->model.TermNames();
    names.insert(names.begin(), "theta0");
    int index[2];
    for (int k = 0; k < 2; ++k) {
      const std::string term_col = k == 0 ? "term_a" : "term_b";
      const std::string axis_col = k == 0 ? "axis_a" : "axis_b";
      std::string term, axis;
      if (!row.Id(term_col, &term, error) || !row.Id(axis_col, &axis, error))
        return false;
      int j = -1;
      for (size_t t = 0; t < names.size(); ++t)
        if (names[t] == term) j = static_cast<int>(t);
      if (j < 0) {
        *error = row.ColumnError(
            term_col, "a term of camera '" + camera_id + "' (" + JoinNames(names) + ")",
            Quote(term));
        return false;
      }
      if (axis != "t1" && axis != "t2" && axis != "t3") {
        *error = row.ColumnError(axis_col, "t1, t2 or t3", Quote(axis));
        return false;
      }
      index[k] = 3 * j + (axis[1] - '1');
    }
    double value;
    if (!row.Number("covariance", NumberRule::kAny, &value, error)) return false;
    if (seen[c](index[0], index[1])++ > 0) {
      *error = row.RowError("each entry of camera '" + camera_id + "' once",
                            "a second row for it");
      return false;
    }
    cov[c](index[0], index[1]) = value * kArcsecToRad * kArcsecToRad;
  }
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    if (!(*inputs)[c].theta_model) continue;
    const int missing = static_cast<int>((seen[c].array() == 0).count());
    if (missing > 0) {
      *error = path + ": expected the " + std::to_string(cov[c].size()) +
               " entries of camera '" + set.cameras[c].id + "', found " +
               std::to_string(cov[c].size() - missing);
      return false;
    }
    if ((cov[c] - cov[c].transpose()).norm() > 1e-9 * cov[c].norm()) {
      *error = path + ": expected a symmetric covariance for camera '" +
               set.cameras[c].id + "', found entries (a, b) and (b, a) that differ";
      return false;
    }
    (*inputs)[c].theta_model->covariance_rad2 = cov[c];
  }
  return true;
}

}  // namespace

bool ReadThetaModelInputs(const std::string& path, const ImageSet& set,
                          std::vector<CameraCalibrationInput>* inputs,
                          std::vector<std::string>* warnings, std::string* error) {
  const CsvSchema schema{"theta_model.csv",
                         {"camera_id", "term", "t1_arcsec", "t2_arcsec", "t3_arcsec",
                          "extra_t0_utc", "extra_t_last_utc"},
                         {"sd1_arcsec", "sd2_arcsec", "sd3_arcsec"}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::map<std::string, CameraRows> rows;  // by camera id
  for (const CsvRow& row : csv.rows()) {
    std::string camera_id, term;
    Eigen::Vector3d v;
    if (!row.Id("camera_id", &camera_id, error) || !row.Id("term", &term, error) ||
        !row.Number("t1_arcsec", NumberRule::kAny, &v.x(), error) ||
        !row.Number("t2_arcsec", NumberRule::kAny, &v.y(), error) ||
        !row.Number("t3_arcsec", NumberRule::kAny, &v.z(), error))
      return false;
    CameraRows& r = rows[camera_id];
    if (r.terms.empty()) {
      r.first_line = row.line();
      r.t0_text = std::string(row.Text("extra_t0_utc"));
      r.t_last_text = std::string(row.Text("extra_t_last_utc"));
    } else if (row.Text("extra_t0_utc") != r.t0_text ||
               row.Text("extra_t_last_utc") != r.t_last_text) {
      *error = row.ColumnError("extra_t0_utc",
                               "the epochs of camera '" + camera_id + "''s first row",
                               Quote(row.Text("extra_t0_utc")));
      return false;
    }
    r.terms.push_back(term);
    r.values_arcsec.push_back(v);
  }
  for (const auto& [id, r] : rows)
    if (set.CameraIndex(id) < 0)
      warnings->push_back(path + ":" + std::to_string(r.first_line) + ": camera '" + id +
                          "' is not in the dataset's camera.csv: its rows are not used");
  for (size_t c = 0; c < set.cameras.size(); ++c) {
    const std::string& id = set.cameras[c].id;
    const auto found = rows.find(id);
    if (found == rows.end()) {
      *error = path + ": expected the terms of camera '" + id + "', found no row for it";
      return false;
    }
    const CameraRows& r = found->second;
    const std::string where = path + ":" + std::to_string(r.first_line) + ": ";
    ThetaModelInput m;
    if (!ModelOfTerms(r.terms, &m.model)) {
      *error = where +
               "expected the terms of a theta model in order (theta0, then "
               "rate_per_day and/or cos1, sin1, ... up to cos4, sin4), found " +
               JoinNames(r.terms) + " for camera '" + id + "'";
      return false;
    }
    UtcTime t_last;
    std::string why;
    if (!ParseIsoUtc(r.t0_text, &m.t0, &why)) {
      *error = where + "column extra_t0_utc: " + why;
      return false;
    }
    if (!ParseIsoUtc(r.t_last_text, &t_last, &why)) {
      *error = where + "column extra_t_last_utc: " + why;
      return false;
    }
    m.span_days = SecondsBetween(m.t0, t_last) / kSecondsPerDay;
    if (!(m.span_days >= 0.0)) {
      *error = where +
               "column extra_t_last_utc: expected an epoch at or after "
               "extra_t0_utc, found " +
               r.t_last_text;
      return false;
    }
    CameraCalibrationInput& in = (*inputs)[c];
    const Eigen::Vector3d theta0 = r.values_arcsec[0] * kArcsecToRad;
    if ((theta0 - in.theta_rad).cwiseAbs().maxCoeff() * kRadToArcsec >
        kTheta0ToleranceArcsec) {
      auto arcsec = [](const Eigen::Vector3d& v) {
        return FormatWith("%.9g", v.x()) + ", " + FormatWith("%.9g", v.y()) + ", " +
               FormatWith("%.9g", v.z());
      };
      *error = where + "expected theta0 of camera '" + id +
               "' equal to calibration.csv's " + "theta (" +
               arcsec(in.theta_rad * kRadToArcsec) + " arcsec), found " +
               arcsec(r.values_arcsec[0]) + " (files of two calibrations?)";
      return false;
    }
    for (size_t j = 1; j < r.values_arcsec.size(); ++j)
      m.terms_rad.push_back(r.values_arcsec[j] * kArcsecToRad);
    in.theta_model = m;
  }
  const std::string covariance_path =
      (std::filesystem::path(path).parent_path() / "theta_model_covariance.csv").string();
  std::error_code ec;
  if (!std::filesystem::exists(covariance_path, ec)) {
    warnings->push_back(
        path + ": no theta_model_covariance.csv beside it: the model is " +
        "applied without its uncertainty (the objects' sds leave it out)");
    return true;
  }
  return ReadCovariance(covariance_path, set, inputs, error);
}

}  // namespace boresight::io
