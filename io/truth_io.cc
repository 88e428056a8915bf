// Truth rows reference the set by id; an unknown or repeated id is an error like any
// dangling reference, because evaluation code would otherwise compare the wrong things.
#include "io/truth_io.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "ba/model/id_lookup.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/field_readers.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

// Checks that the id in `column` is known (index >= 0) and not seen before in this file.
bool CheckReference(const CsvRow& row, const std::string& column, const std::string& id,
                    int index, const std::string& what, std::map<std::string, int>* seen,
                    std::string* error) {
  if (index < 0) {
    *error = row.ColumnError(column, what, Quote(id));
    return false;
  }
  const auto [it, inserted] = seen->emplace(id, row.line());
  if (!inserted) {
    *error = row.ColumnError(column, "a unique id", Quote(id) + " again (first on line " +
                                                        std::to_string(it->second) + ")");
    return false;
  }
  return true;
}

bool ReadCameras(const std::string& path, const ImageSet& set, Truth* truth,
                 std::string* error) {
  const CsvSchema schema{"truth/cameras.csv",
                         {"camera_id", "t1_arcsec", "t2_arcsec", "t3_arcsec", "focal_m"},
                         {"cx_px", "cy_px", "k1", "k2", "k3", "p1", "p2",
                          "time_offset_s"}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::map<std::string, int> seen;
  for (const CsvRow& row : csv.rows()) {
    Truth::CameraTruth c;
    if (!row.Id("camera_id", &c.camera_id, error) ||
        !CheckReference(row, "camera_id", c.camera_id, set.CameraIndex(c.camera_id),
                        "a camera of camera.csv", &seen, error) ||
        !row.Number("t1_arcsec", NumberRule::kAny, &c.t1_arcsec, error) ||
        !row.Number("t2_arcsec", NumberRule::kAny, &c.t2_arcsec, error) ||
        !row.Number("t3_arcsec", NumberRule::kAny, &c.t3_arcsec, error) ||
        !row.Number("focal_m", NumberRule::kPositive, &c.focal_m, error))
      return false;
    // All seven, or (a camera merged from a pinhole set) all seven empty.
    c.has_interior = csv.Has("cx_px") && !row.Text("cx_px").empty();
    if (c.has_interior) {
      BrownConrady& d = c.distortion;
      if (!row.Number("cx_px", NumberRule::kAny, &c.cx_px, error) ||
          !row.Number("cy_px", NumberRule::kAny, &c.cy_px, error) ||
          !row.Number("k1", NumberRule::kAny, &d.k1, error) ||
          !row.Number("k2", NumberRule::kAny, &d.k2, error) ||
          !row.Number("k3", NumberRule::kAny, &d.k3, error) ||
          !row.Number("p1", NumberRule::kAny, &d.p1, error) ||
          !row.Number("p2", NumberRule::kAny, &d.p2, error))
        return false;
    }
    // Empty for a camera without a simulated clock (a merged set).
    if (csv.Has("time_offset_s") && !row.Text("time_offset_s").empty()) {
      double offset_s = 0.0;
      if (!row.Number("time_offset_s", NumberRule::kAny, &offset_s, error)) return false;
      c.time_offset_s = offset_s;
    }
    truth->cameras.push_back(c);
  }
  return true;
}

bool ReadPoints(const std::string& path, const ImageSet& set, Truth* truth,
                std::string* error) {
  const CsvSchema schema{"truth/points.csv", {"point_id", "lat_deg", "lon_deg", "h_m"}, {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::map<std::string, int> seen;
  const IdLookup point_index(set.points);
  for (const CsvRow& row : csv.rows()) {
    Truth::PointTruth p;
    if (!row.Id("point_id", &p.point_id, error) ||
        !CheckReference(row, "point_id", p.point_id, point_index(p.point_id),
                        "a point of points.csv", &seen, error) ||
        !ReadLatitudeDeg(row, "lat_deg", &p.lat_deg, error) ||
        !ReadLongitudeDeg(row, "lon_deg", &p.lon_deg, error) ||
        !row.Number("h_m", NumberRule::kAny, &p.h_m, error))
      return false;
    truth->points.push_back(p);
  }
  return true;
}

bool ReadImages(const std::string& path, const ImageSet& set, Truth* truth,
                std::string* error) {
  const CsvSchema schema{
      "truth/images.csv",
      {"image_id", "x_m", "y_m", "z_m", "qw_je", "qx_je", "qy_je", "qz_je"}, {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::map<std::string, int> seen;
  const IdLookup image_index(set.images);
  for (const CsvRow& row : csv.rows()) {
    Truth::ImageTruth t;
    if (!row.Id("image_id", &t.image_id, error) ||
        !CheckReference(row, "image_id", t.image_id, image_index(t.image_id),
                        "an image of images.csv", &seen, error) ||
        !row.Number("x_m", NumberRule::kAny, &t.position_m.x(), error) ||
        !row.Number("y_m", NumberRule::kAny, &t.position_m.y(), error) ||
        !row.Number("z_m", NumberRule::kAny, &t.position_m.z(), error) ||
        !ReadUnitQuaternion(row, {"qw_je", "qx_je", "qy_je", "qz_je"}, &t.q_je, error))
      return false;
    truth->images.push_back(t);
  }
  return true;
}

// truth/theta_model.csv when present: rows of known cameras, each term of a camera
// once, theta0 first.
bool ReadThetaModel(const std::string& path, const ImageSet& set, Truth* truth,
                    std::string* error) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return true;
  const CsvSchema schema{"truth/theta_model.csv",
                         {"camera_id", "term", "t1_arcsec", "t2_arcsec", "t3_arcsec"},
                         {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  std::map<std::string, int> seen;
  for (const CsvRow& row : csv.rows()) {
    Truth::ThetaTermTruth t;
    if (!row.Id("camera_id", &t.camera_id, error)) return false;
    if (set.CameraIndex(t.camera_id) < 0) {
      *error = row.ColumnError("camera_id", "a camera of camera.csv", Quote(t.camera_id));
      return false;
    }
    if (!row.Id("term", &t.term, error) ||
        !CheckReference(row, "term", t.camera_id + "/" + t.term, 0, "", &seen, error) ||
        !row.Number("t1_arcsec", NumberRule::kAny, &t.arcsec.x(), error) ||
        !row.Number("t2_arcsec", NumberRule::kAny, &t.arcsec.y(), error) ||
        !row.Number("t3_arcsec", NumberRule::kAny, &t.arcsec.z(), error))
      return false;
    truth->theta_terms.push_back(t);
  }
  return true;
}

}  // namespace

bool ReadTruth(const std::string& truth_dir, const ImageSet& set, Truth* truth,
               std::string* error) {
  *truth = Truth{};
  return ReadCameras(JoinPath(truth_dir, "cameras.csv"), set, truth, error) &&
         ReadPoints(JoinPath(truth_dir, "points.csv"), set, truth, error) &&
         ReadImages(JoinPath(truth_dir, "images.csv"), set, truth, error) &&
         ReadThetaModel(JoinPath(truth_dir, "theta_model.csv"), set, truth, error);
}

bool WriteTruth(const Truth& truth, const std::string& truth_dir, std::string* error) {
  const std::string cameras_path = JoinPath(truth_dir, "cameras.csv");
  const std::string points_path = JoinPath(truth_dir, "points.csv");
  const std::string images_path = JoinPath(truth_dir, "images.csv");
  std::vector<std::string> camera_columns{"camera_id", "t1_arcsec", "t2_arcsec",
                                          "t3_arcsec", "focal_m"};
  const bool interior =
      std::any_of(truth.cameras.begin(), truth.cameras.end(),
                  [](const Truth::CameraTruth& c) { return c.has_interior; });
  if (interior)
    camera_columns.insert(camera_columns.end(),
                          {"cx_px", "cy_px", "k1", "k2", "k3", "p1", "p2"});
  const bool clock =
      std::any_of(truth.cameras.begin(), truth.cameras.end(),
                  [](const Truth::CameraTruth& c) { return c.time_offset_s.has_value(); });
  if (clock) camera_columns.push_back("time_offset_s");
  CsvWriter cameras(cameras_path, camera_columns);
  for (const Truth::CameraTruth& c : truth.cameras) {
    cameras.Id(c.camera_id);
    cameras.Number(c.t1_arcsec);
    cameras.Number(c.t2_arcsec);
    cameras.Number(c.t3_arcsec);
    cameras.Number(c.focal_m);
    const BrownConrady& d = c.distortion;
    if (interior)
      for (const double v : {c.cx_px, c.cy_px, d.k1, d.k2, d.k3, d.p1, d.p2}) {
        if (c.has_interior) cameras.Number(v);
        else cameras.Empty();
      }
    if (clock) {
      if (c.time_offset_s) cameras.Number(*c.time_offset_s);
      else cameras.Empty();
    }
    cameras.EndRow();
  }
  CsvWriter points(points_path, {"point_id", "lat_deg", "lon_deg", "h_m"});
  for (const Truth::PointTruth& p : truth.points) {
    points.Id(p.point_id);
    points.Number(p.lat_deg);
    points.Number(p.lon_deg);
    points.Number(p.h_m);
    points.EndRow();
  }
  CsvWriter images(images_path,
                   {"image_id", "x_m", "y_m", "z_m", "qw_je", "qx_je", "qy_je", "qz_je"});
  for (const Truth::ImageTruth& t : truth.images) {
    images.Id(t.image_id);
    for (int i = 0; i < 3; ++i) images.Number(t.position_m[i]);
    images.Number(t.q_je.w());
    images.Number(t.q_je.x());
    images.Number(t.q_je.y());
    images.Number(t.q_je.z());
    images.EndRow();
  }
  for (const CsvWriter* w : {&cameras, &points, &images}) {
    if (!w->ok()) {
      *error = w->error();
      return false;
    }
  }
  if (!WriteTextFile(cameras_path, cameras.content(), error) ||
      !WriteTextFile(points_path, points.content(), error) ||
      !WriteTextFile(images_path, images.content(), error))
    return false;
  if (truth.theta_terms.empty()) return true;
  const std::string model_path = JoinPath(truth_dir, "theta_model.csv");
  CsvWriter model(model_path,
                  {"camera_id", "term", "t1_arcsec", "t2_arcsec", "t3_arcsec"});
  for (const Truth::ThetaTermTruth& t : truth.theta_terms) {
    model.Id(t.camera_id);
    model.Id(t.term);
    for (int i = 0; i < 3; ++i) model.Number(t.arcsec[i]);
    model.EndRow();
  }
  if (!model.ok()) {
    *error = model.error();
    return false;
  }
  return WriteTextFile(model_path, model.content(), error);
}

}  // namespace boresight::io
