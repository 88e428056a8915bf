// ReadImageSet: the files of DATASET.md in dependency order (camera, eop, the telemetry
// streams of FLIGHT-DATA.md, images, points, observations, truth), each checked row by
// row so that the first problem is reported as one line "path:line: [column c: ]expected
// ..., found ...". The CSV layer (and why it is our own rather than libfccp's) is
// io/csv_table.cc.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "ba/geometry/utc_time.h"
#include "ba/model/camera_model.h"
#include "io/crs_io.h"
#include "io/csv_table.h"
#include "io/eop_io.h"
#include "io/field_readers.h"
#include "io/image_set_io.h"
#include "io/number_format.h"
#include "io/telemetry_io.h"
#include "io/truth_io.h"

namespace boresight::io {
namespace {

// The margin around a sensor within which a measured pixel is still read (see
// ReadObservations), as a share of its larger side.
constexpr double kPixelMarginFraction = 0.1;


// id -> (index, line where it was defined), for duplicate and reference checks.
using IdIndex = std::unordered_map<std::string, std::pair<int, int>>;

bool AddUniqueId(const CsvRow& row, const std::string& column, const std::string& id,
                 int index, IdIndex* ids, std::string* error) {
  const auto [it, inserted] = ids->emplace(id, std::make_pair(index, row.line()));
  if (!inserted) {
    *error = row.ColumnError(column, "a unique id", Quote(id) + " again (first on line " +
                                                        std::to_string(it->second.second) +
                                                        ")");
    return false;
  }
  return true;
}

bool Resolve(const CsvRow& row, const std::string& column, const std::string& id,
             const IdIndex& ids, const std::string& what, int* index, std::string* error) {
  const auto it = ids.find(id);
  if (it == ids.end()) {
    *error = row.ColumnError(column, what, Quote(id));
    return false;
  }
  *index = it->second.first;
  return true;
}

// An optional column of FLIGHT-DATA.md's camera.csv: a number when the header has it,
// `rule` as for every number; its default (0) when the header does not.
bool OptionalColumnNumber(const CsvTable& csv, const CsvRow& row,
                          const std::string& column, NumberRule rule, double* value,
                          std::string* error) {
  *value = 0.0;
  return !csv.Has(column) || row.Number(column, rule, value, error);
}

// k1..p2 and the interior sigmas; then the distortion must have a unique inverse over
// the frame (camera_model.h), or the row is refused with the coefficients named.
bool ReadInterior(const CsvTable& csv, const CsvRow& row, Camera* c, std::string* error) {
  BrownConrady& d = c->distortion;
  const NumberRule any = NumberRule::kAny, sigma = NumberRule::kNonNegative;
  if (!OptionalColumnNumber(csv, row, "k1", any, &d.k1, error) ||
      !OptionalColumnNumber(csv, row, "k2", any, &d.k2, error) ||
      !OptionalColumnNumber(csv, row, "k3", any, &d.k3, error) ||
      !OptionalColumnNumber(csv, row, "p1", any, &d.p1, error) ||
      !OptionalColumnNumber(csv, row, "p2", any, &d.p2, error) ||
      !OptionalColumnNumber(csv, row, "sigma_cx_px", sigma, &c->sigma_cx_px, error) ||
      !OptionalColumnNumber(csv, row, "sigma_cy_px", sigma, &c->sigma_cy_px, error) ||
      !OptionalColumnNumber(csv, row, "sigma_k1", sigma, &c->sigma_k1, error) ||
      !OptionalColumnNumber(csv, row, "sigma_k2", sigma, &c->sigma_k2, error) ||
      !OptionalColumnNumber(csv, row, "sigma_k3", sigma, &c->sigma_k3, error) ||
      !OptionalColumnNumber(csv, row, "sigma_p1", sigma, &c->sigma_p1, error) ||
      !OptionalColumnNumber(csv, row, "sigma_p2", sigma, &c->sigma_p2, error))
    return false;
  std::string why;
  if (!DistortionInvertibleOverFrame(*c, &why)) {
    *error = row.RowError("a distortion with a unique inverse over the frame", why);
    return false;
  }
  return true;
}

// The camera clock (FLIGHT-DATA.md "camera.csv"): both optional, default 0, within
// field_readers.h's kMaxTimeOffsetS and kMaxSigmaTimeOffsetS.

bool ReadClock(const CsvTable& csv, const CsvRow& row, Camera* c, std::string* error) {
  if (!OptionalColumnNumber(csv, row, "time_offset_s", NumberRule::kAny,
                            &c->time_offset_s, error) ||
      !OptionalColumnNumber(csv, row, "sigma_time_offset_s", NumberRule::kNonNegative,
                            &c->sigma_time_offset_s, error))
    return false;
  if (!(std::abs(c->time_offset_s) < kMaxTimeOffsetS)) {
    *error =
        row.ColumnError("time_offset_s",
                        "a clock offset within +-10 s (a larger one is a wrong column "
                        "or unit, not an offset)",
                        Quote(row.Text("time_offset_s")));
    return false;
  }
  if (!(c->sigma_time_offset_s <= kMaxSigmaTimeOffsetS)) {
    *error = row.ColumnError("sigma_time_offset_s",
                             "a number <= 1 (s: a clock known worse than 1 s is a wrong "
                             "column or unit)",
                             Quote(row.Text("sigma_time_offset_s")));
    return false;
  }
  return true;
}

bool ReadCameras(const std::string& path, ImageSet* set, IdIndex* ids,
                 std::string* error) {
  const CsvSchema schema{
      "camera.csv",
      {"camera_id", "focal_m", "pixel_m", "cols", "rows", "cx_px", "cy_px", "qw_ek",
       "qx_ek", "qy_ek", "qz_ek", "sigma_focal_rel"},
      {"k1", "k2", "k3", "p1", "p2", "sigma_cx_px", "sigma_cy_px", "sigma_k1", "sigma_k2",
       "sigma_k3", "sigma_p1", "sigma_p2", "time_offset_s", "sigma_time_offset_s"}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  for (const CsvRow& row : csv.rows()) {
    Camera c;
    if (!row.Id("camera_id", &c.id, error) ||
        !AddUniqueId(row, "camera_id", c.id, static_cast<int>(set->cameras.size()), ids,
                     error) ||
        !row.Number("focal_m", NumberRule::kPositive, &c.focal_m, error) ||
        !row.Number("pixel_m", NumberRule::kPositive, &c.pixel_m, error) ||
        !row.PositiveInt("cols", &c.cols, error) ||
        !row.PositiveInt("rows", &c.rows, error) ||
        !row.Number("cx_px", NumberRule::kAny, &c.cx_px, error) ||
        !row.Number("cy_px", NumberRule::kAny, &c.cy_px, error) ||
        !ReadUnitQuaternion(row, {"qw_ek", "qx_ek", "qy_ek", "qz_ek"}, &c.q_ek, error) ||
        !row.Number("sigma_focal_rel", NumberRule::kNonNegative, &c.sigma_focal_rel,
                    error) ||
        !ReadInterior(csv, row, &c, error) || !ReadClock(csv, row, &c, error))
      return false;
    set->cameras.push_back(std::move(c));
  }
  if (set->cameras.empty()) {
    *error = path + ": expected at least one camera row, found only the header";
    return false;
  }
  return true;
}

// With telemetry streams the pose of an exposure comes from them: images.csv's pose
// columns may be in the header but every field must be empty (FLIGHT-DATA.md: with
// both, which one wins would be a guess).
const std::vector<std::string>& PoseColumns() {
  static const std::vector<std::string> columns = {"x_m",
                                                   "y_m",
                                                   "z_m",
                                                   "sigma_pos_m",
                                                   "qw_ie",
                                                   "qx_ie",
                                                   "qy_ie",
                                                   "qz_ie",
                                                   "qw_je",
                                                   "qx_je",
                                                   "qy_je",
                                                   "qz_je",
                                                   "sigma_st1_arcsec",
                                                   "sigma_st2_arcsec",
                                                   "sigma_st3_arcsec"};
  return columns;
}

bool NoPoseValues(const CsvRow& row, std::string* error) {
  for (const std::string& c : PoseColumns()) {
    if (!row.Text(c).empty()) {
      *error =
          row.ColumnError(c,
                          "an empty field (the poses come from attitude.csv and "
                          "ephemeris.csv; with both, which one wins would be a guess)",
                          Quote(row.Text(c)));
      return false;
    }
  }
  return true;
}

bool ReadImages(const std::string& path, const IdIndex& camera_ids, ImageSet* set,
                IdIndex* ids, std::string* error) {
  const bool streams = set->telemetry.has_value();
  CsvSchema schema{"images.csv", {"image_id", "camera_id", "t_utc"}, {}};
  if (streams) {
    schema.optional = PoseColumns();
  } else {
    schema.required.insert(schema.required.end(),
                           {"x_m", "y_m", "z_m", "sigma_pos_m", "sigma_st1_arcsec",
                            "sigma_st2_arcsec", "sigma_st3_arcsec"});
    schema.optional = {"qw_ie", "qx_ie", "qy_ie", "qz_ie",
                       "qw_je", "qx_je", "qy_je", "qz_je"};
  }
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;

  std::array<std::string, 4> q_columns;
  AttitudeFrame frame = AttitudeFrame::kInertial;
  if (!streams && !ReadAttitudeColumns(csv, &q_columns, &frame, error)) return false;

  for (const CsvRow& row : csv.rows()) {
    Image im;
    im.attitude_frame = frame;
    std::string why;
    if (!row.Id("image_id", &im.id, error) ||
        !AddUniqueId(row, "image_id", im.id, static_cast<int>(set->images.size()), ids,
                     error) ||
        !row.Id("camera_id", &im.camera_id, error) ||
        !Resolve(row, "camera_id", im.camera_id, camera_ids, "a camera of camera.csv",
                 &im.camera, error))
      return false;
    im.t_utc = std::string(row.Text("t_utc"));
    if (!ParseIsoUtc(im.t_utc, &im.time, &why)) {
      *error = row.ColumnMessage("t_utc", why);  // why: "expected ..., found ..."
      return false;
    }
    if (streams) {
      // The time is checked against the streams' span where the poses are interpolated
      // (ba/telemetry/), and the streams' own times against eop.csv.
      if (!NoPoseValues(row, error)) return false;
      set->images.push_back(std::move(im));
      continue;
    }
    // An inertial attitude needs C_JI(t): with a table, t must lie inside it (no
    // extrapolation, see EopTable::At), so the problem surfaces here, with its line.
    if (frame == AttitudeFrame::kInertial && !set->eop.empty()) {
      const double mjd = ModifiedJulianDate(im.time);
      const auto& eop = set->eop.rows();
      if (mjd < eop.front().mjd || mjd > eop.back().mjd) {
        *error = row.ColumnError("t_utc",
                                 "a time within eop.csv (" + eop.front().date + " to " +
                                     eop.back().date + ")",
                                 Quote(im.t_utc));
        return false;
      }
    }
    // The same physical ranges as the telemetry streams' (io/field_readers.h).
    const std::string st_why = "arcsec: a sigma above 1 deg is no star tracker's";
    if (!row.Number("x_m", NumberRule::kAny, &im.position_m.x(), error) ||
        !row.Number("y_m", NumberRule::kAny, &im.position_m.y(), error) ||
        !row.Number("z_m", NumberRule::kAny, &im.position_m.z(), error) ||
        !CheckSpacecraftRadius(row, im.position_m, error) ||
        !ReadSigma(row, "sigma_pos_m", kMaxSigmaPosM,
                   "m: a position sigma above 10 km is no GPS or orbit fit's", &im.sigma_pos_m,
                   error) ||
        !ReadUnitQuaternion(row, q_columns, &im.q_attitude, error) ||
        !ReadSigma(row, "sigma_st1_arcsec", kMaxSigmaAttitudeArcsec, st_why,
                   &im.sigma_st_arcsec[0], error) ||
        !ReadSigma(row, "sigma_st2_arcsec", kMaxSigmaAttitudeArcsec, st_why,
                   &im.sigma_st_arcsec[1], error) ||
        !ReadSigma(row, "sigma_st3_arcsec", kMaxSigmaAttitudeArcsec, st_why,
                   &im.sigma_st_arcsec[2], error))
      return false;
    set->images.push_back(std::move(im));
  }
  if (set->images.empty()) {
    *error = path + ": expected at least one image row, found only the header";
    return false;
  }
  return true;
}

bool ReadRole(const CsvRow& row, PointRole* role, std::string* error) {
  const std::string_view text = row.Text("role");
  for (PointRole r : {PointRole::kControl, PointRole::kCheck, PointRole::kObject}) {
    if (text == PointRoleName(r)) {
      *role = r;
      return true;
    }
  }
  *error = row.ColumnError("role", "control, check or object",
                           text.empty() ? "an empty field" : Quote(text));
  return false;
}

// A point's prior sigmas as the GPS position's: below 1e-6 m the weight overflows (1e-300
// gave a rank-deficient covariance, not a refusal), above 10 km no survey's.
constexpr char kPointSigmaWhy[] =
    "m: below, the weight would overflow; above 10 km no survey's";

// The position columns: WGS 84, or crs.txt's system (then converted once, here).
struct PositionColumns {
  const char* names[3];
  const char* all_or_none;
  const CrsTransform* crs;  // null: lat_deg, lon_deg, h_m
};
PositionColumns PositionColumnsOf(const CrsTransform* crs) {
  if (crs != nullptr)
    return {{"x_crs", "y_crs", "h_crs"},
            "x_crs, y_crs and h_crs all given or all empty for an object",
            crs};
  return {{"lat_deg", "lon_deg", "h_m"},
          "lat_deg, lon_deg and h_m all given or all empty for an object",
          nullptr};
}

bool ReadPosition(const CsvRow& row, const PositionColumns& cols, Point* p,
                  std::string* error) {
  if (cols.crs == nullptr)
    return ReadLatitudeDeg(row, "lat_deg", &p->lat_deg, error) &&
           ReadLongitudeDeg(row, "lon_deg", &p->lon_deg, error) &&
           ReadHeightM(row, "h_m", &p->h_m, error);
  Eigen::Vector3d xyh;
  for (int i = 0; i < 3; ++i)
    if (!row.Number(cols.names[i], NumberRule::kAny, &xyh[i], error)) return false;
  std::string why;
  if (!cols.crs->ToWgs84(xyh.x(), xyh.y(), xyh.z(), &p->lat_deg, &p->lon_deg, &p->h_m,
                         &why)) {
    *error = row.ColumnError(
        "x_crs", "a position in '" + cols.crs->name() + "'",
        Quote(row.Text("x_crs")) + ", " + Quote(row.Text("y_crs")) + ": " + why);
    return false;
  }
  // The height's physical range, as for h_m (io/field_readers.h), after conversion.
  if (!(std::fabs(p->h_m) <= kMaxAbsHeightM)) {
    *error = row.ColumnError("h_crs",
                             "a height within 20000 m of the ellipsoid once converted (m, "
                             "not mm or cm)",
                             Quote(row.Text("h_crs")));
    return false;
  }
  p->crs_xyh = xyh;
  return true;
}

bool ReadPoint(const CsvRow& row, const PositionColumns& cols, Point* p,
               std::string* error) {
  if (!ReadRole(row, &p->role, error)) return false;
  const char* role = PointRoleName(p->role);
  if (p->role == PointRole::kObject) {
    // An object's position is only an initial approximation: all three or none.
    const int given = !row.Text(cols.names[0]).empty() +
                      !row.Text(cols.names[1]).empty() + !row.Text(cols.names[2]).empty();
    if (given != 0 && given != 3) {
      for (const char* c : cols.names) {
        if (row.Text(c).empty()) {
          *error = row.ColumnError(c, cols.all_or_none, "an empty field");
          return false;
        }
      }
    }
    p->has_position = given == 3;
    for (const char* c : {"sigma_e_m", "sigma_n_m"}) {
      if (!row.Text(c).empty()) {
        *error = row.ColumnError(c, "an empty field (an object takes only a height prior "
                                    "sigma_u_m)", Quote(row.Text(c)));
        return false;
      }
    }
    if (!row.Text("sigma_u_m").empty()) {
      double u = 0;
      if (!ReadSigma(row, "sigma_u_m", kMaxSigmaPosM, kPointSigmaWhy, &u, error))
        return false;
      p->sigma_u_m = u;
    }
  } else {
    p->has_position = true;
    const std::string need = std::string(" (a ") + role + " point needs it)";
    for (const char* c : {cols.names[0], cols.names[1], cols.names[2], "sigma_e_m",
                          "sigma_n_m", "sigma_u_m"}) {
      if (row.Text(c).empty()) {
        *error = row.ColumnError(
            c, std::string(c).rfind("sigma", 0) == 0 ? "a number > 0" + need : "a number" + need,
            "an empty field");
        return false;
      }
    }
    double e = 0, n = 0, u = 0;
    if (!ReadSigma(row, "sigma_e_m", kMaxSigmaPosM, kPointSigmaWhy, &e, error) ||
        !ReadSigma(row, "sigma_n_m", kMaxSigmaPosM, kPointSigmaWhy, &n, error) ||
        !ReadSigma(row, "sigma_u_m", kMaxSigmaPosM, kPointSigmaWhy, &u, error))
      return false;
    p->sigma_e_m = e;
    p->sigma_n_m = n;
    p->sigma_u_m = u;
  }
  return !p->has_position || ReadPosition(row, cols, p, error);
}

// crs.txt when the set has one: the system its points.csv is in.
bool ReadCrs(const std::string& dir, ImageSet* set, std::unique_ptr<CrsTransform>* crs,
             std::string* error) {
  const std::string path = JoinPath(dir, "crs.txt");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return true;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = path +
             ": expected a file of one line naming a reference system, found a directory";
    return false;
  }
  return ReadCrsFile(path, &set->crs, crs, error);
}

bool ReadPoints(const std::string& path, const CrsTransform* crs, ImageSet* set,
                IdIndex* ids, std::string* error) {
  const PositionColumns cols = PositionColumnsOf(crs);
  const CsvSchema schema{crs != nullptr ? "points.csv with crs.txt" : "points.csv",
                         {"point_id", "role", cols.names[0], cols.names[1], cols.names[2],
                          "sigma_e_m", "sigma_n_m", "sigma_u_m"},
                         {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  for (const CsvRow& row : csv.rows()) {
    Point p;
    if (!row.Id("point_id", &p.id, error) ||
        !AddUniqueId(row, "point_id", p.id, static_cast<int>(set->points.size()), ids,
                     error) ||
        !ReadPoint(row, cols, &p, error))
      return false;
    set->points.push_back(std::move(p));
  }
  return true;
}

bool ReadObservations(const std::string& path, const IdIndex& image_ids,
                      const IdIndex& point_ids, ImageSet* set, std::string* error) {
  const CsvSchema schema{"observations.csv",
                         {"image_id", "point_id", "col_px", "row_px", "sigma_px"}, {}};
  CsvTable csv;
  if (!csv.Read(path, schema, error)) return false;
  // (image, point) of each row, checked for pairs seen twice once all rows are read: a
  // sort of a million keys, where a map would allocate a node for each.
  std::vector<std::pair<uint64_t, size_t>> pairs;
  pairs.reserve(csv.rows().size());
  for (const CsvRow& row : csv.rows()) {
    Observation o;
    if (!row.Id("image_id", &o.image_id, error) ||
        !Resolve(row, "image_id", o.image_id, image_ids, "an image of images.csv", &o.image,
                 error) ||
        !row.Id("point_id", &o.point_id, error) ||
        !Resolve(row, "point_id", o.point_id, point_ids, "a point of points.csv", &o.point,
                 error))
      return false;
    pairs.emplace_back(
        static_cast<uint64_t>(o.image) << 32 | static_cast<uint32_t>(o.point),
        pairs.size());
    // A measured pixel lies on its camera's sensor, [-0.5, cols - 0.5] x [-0.5, rows -
    // 0.5]; one within a margin of a tenth of the larger side outside is kept (calibrate
    // warns of it, it may be a principal-point or size mistake to look at); one beyond
    // it is no measurement. A sigma above the larger side says nothing about the pixel.
    const Camera& camera = set->cameras[set->images[o.image].camera];
    const double side = std::max(camera.cols, camera.rows);
    const double margin = kPixelMarginFraction * side;
    const auto within = [&](const char* column, double value, int size) {
      if (value >= -0.5 - margin && value <= size - 0.5 + margin) return true;
      *error = row.ColumnError(
          column,
          "a pixel on the sensor of camera " + Quote(camera.id) + " (" +
              std::to_string(size) + " px) or within " + FormatNumber(margin) +
              " px of it",
          Quote(row.Text(column)));
      return false;
    };
    if (!row.Number("col_px", NumberRule::kAny, &o.col_px, error) ||
        !within("col_px", o.col_px, camera.cols) ||
        !row.Number("row_px", NumberRule::kAny, &o.row_px, error) ||
        !within("row_px", o.row_px, camera.rows) ||
        !ReadSigma(row, "sigma_px", side, "px: a sigma above the sensor's larger side",
                   &o.sigma_px, error))
      return false;
    set->observations.push_back(std::move(o));
  }
  // The first row (in file order) that repeats an earlier row's pair: sorted by (pair,
  // row), each run of one pair starts with its first row and goes on with its repeats.
  std::sort(pairs.begin(), pairs.end());
  size_t repeat = pairs.size(), first = 0;
  for (size_t i = 1, start = 0; i < pairs.size(); ++i) {
    if (pairs[i].first != pairs[i - 1].first) {
      start = i;
    } else if (i == start + 1 && pairs[i].second < repeat) {
      repeat = pairs[i].second;
      first = pairs[start].second;
    }
  }
  if (repeat < pairs.size()) {
    const CsvRow& row = csv.rows()[repeat];
    const Observation& o = set->observations[repeat];
    *error = row.RowError(
        "one observation of point " + Quote(o.point_id) + " in image " +
            Quote(o.image_id),
        "a second one (first on line " + std::to_string(csv.rows()[first].line()) + ")");
    set->observations.clear();
    return false;
  }
  return true;
}

}  // namespace

bool ReadImageSet(const std::string& dir, ImageSet* set, std::string* error) {
  namespace fs = std::filesystem;
  *set = ImageSet{};
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = dir + ": expected an image-set directory, found " +
             (fs::exists(dir, ec) ? "a file" : "nothing");
    return false;
  }
  IdIndex camera_ids, image_ids, point_ids;
  std::unique_ptr<CrsTransform> crs;
  if (!ReadCameras(JoinPath(dir, "camera.csv"), set, &camera_ids, error)) return false;
  const std::string eop_path = JoinPath(dir, "eop.csv");
  if (fs::exists(eop_path, ec) && !ReadEopCsv(eop_path, &set->eop, error)) return false;
  // The streams before images.csv: whether they are there decides its columns.
  if (!ReadTelemetry(dir, set->eop, &set->telemetry, error)) return false;
  if (!ReadImages(JoinPath(dir, "images.csv"), camera_ids, set, &image_ids, error) ||
      !ReadCrs(dir, set, &crs, error) ||
      !ReadPoints(JoinPath(dir, "points.csv"), crs.get(), set, &point_ids, error) ||
      !ReadObservations(JoinPath(dir, "observations.csv"), image_ids, point_ids, set,
                        error))
    return false;
  const std::string truth_dir = JoinPath(dir, "truth");
  if (fs::exists(truth_dir, ec)) {
    if (!fs::is_directory(truth_dir, ec)) {
      *error = truth_dir + ": expected a directory of simulator truth, found a file";
      return false;
    }
    Truth truth;
    if (!ReadTruth(truth_dir, *set, &truth, error)) return false;
    set->truth = std::move(truth);
  }
  return true;
}

bool ReadCameraCsv(const std::string& path, std::vector<Camera>* cameras,
                   std::string* error) {
  ImageSet set;
  IdIndex ids;
  if (!ReadCameras(path, &set, &ids, error)) return false;
  *cameras = std::move(set.cameras);
  return true;
}

}  // namespace boresight::io
