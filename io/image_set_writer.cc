// WriteImageSet: every file with DATASET.md's column names in its order, numbers as the
// shortest round-trip decimal (io/number_format.h), text exactly as held in memory, so
// read(write(S)) == S and write(read(write(S))) is byte-identical. Columns the reader
// ignored (extra_*) are not kept, hence not written. Optional columns and files of
// FLIGHT-DATA.md (interior, clock, streams) only when the set has them, so a set of the
// first edition is written as before them.
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "ba/geometry/utc_time.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/eop_io.h"
#include "io/image_set_io.h"
#include "io/point_fields.h"
#include "io/telemetry_io.h"
#include "io/text_file.h"
#include "io/truth_io.h"

namespace boresight::io {
namespace {

bool Finish(const CsvWriter& out, const std::string& path, std::string* error) {
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  return WriteTextFile(path, out.content(), error);
}

void Quaternion(const Eigen::Quaterniond& q, CsvWriter* out) {
  out->Number(q.w());
  out->Number(q.x());
  out->Number(q.y());
  out->Number(q.z());
}

CsvWriter CamerasCsv(const std::vector<Camera>& cameras, const std::string& path) {
  std::vector<std::string> columns{"camera_id", "focal_m", "pixel_m", "cols", "rows",
                                   "cx_px",     "cy_px",   "qw_ek",   "qx_ek", "qy_ek",
                                   "qz_ek",     "sigma_focal_rel"};
  // The interior columns only when a camera has interior orientation: a pinhole set's
  // file stays as DATASET.md's first edition wrote it.
  const bool interior = std::any_of(cameras.begin(), cameras.end(),
                                    [](const Camera& c) { return c.HasInterior(); });
  if (interior)
    columns.insert(columns.end(), {"k1", "k2", "k3", "p1", "p2", "sigma_cx_px",
                                   "sigma_cy_px", "sigma_k1", "sigma_k2", "sigma_k3",
                                   "sigma_p1", "sigma_p2"});
  // Likewise the clock columns: only when a camera has a clock offset or its prior.
  const bool clock = std::any_of(cameras.begin(), cameras.end(),
                                 [](const Camera& c) { return c.HasClock(); });
  if (clock) columns.insert(columns.end(), {"time_offset_s", "sigma_time_offset_s"});
  CsvWriter out(path, columns);
  for (const Camera& c : cameras) {
    out.Id(c.id);
    out.Number(c.focal_m);
    out.Number(c.pixel_m);
    out.Integer(c.cols);
    out.Integer(c.rows);
    out.Number(c.cx_px);
    out.Number(c.cy_px);
    Quaternion(c.q_ek, &out);
    out.Number(c.sigma_focal_rel);
    if (interior) {
      const BrownConrady& d = c.distortion;
      for (const double v : {d.k1, d.k2, d.k3, d.p1, d.p2}) out.Number(v);
      for (int j = 0; j < 7; ++j) out.Number(c.InteriorSigmas()[j]);
    }
    if (clock) {
      out.Number(c.time_offset_s);
      out.Number(c.sigma_time_offset_s);
    }
    out.EndRow();
  }
  return out;
}

bool WriteCameras(const ImageSet& set, const std::string& path, std::string* error) {
  return Finish(CamerasCsv(set.cameras, path), path, error);
}

// With telemetry streams images.csv holds only the exposures (FLIGHT-DATA.md): the
// poses are in the streams, and writing both would make the set unreadable.
bool WriteExposureTimes(const ImageSet& set, const std::string& path,
                        std::string* error) {
  CsvWriter out(path, {"image_id", "camera_id", "t_utc"});
  for (const Image& im : set.images) {
    out.Id(im.id);
    out.Id(im.camera_id);
    out.Text(im.t_utc.empty() ? FormatIsoUtc(im.time, 9) : im.t_utc);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WriteImages(const ImageSet& set, const std::string& path, std::string* error) {
  if (set.telemetry.has_value()) return WriteExposureTimes(set, path, error);
  // One file carries one attitude kind; a mixed set cannot be written faithfully.
  const AttitudeFrame frame =
      set.images.empty() ? AttitudeFrame::kInertial : set.images.front().attitude_frame;
  for (const Image& im : set.images) {
    if (im.attitude_frame != frame) {
      *error = path + ": image " + Quote(im.id) + ": expected every image with the "
               "attitude frame of the first (one images.csv has _ie or _je columns), "
               "found a mixed set";
      return false;
    }
  }
  const std::string q = frame == AttitudeFrame::kInertial ? "_ie" : "_je";
  CsvWriter out(path, {"image_id", "camera_id", "t_utc", "x_m", "y_m", "z_m", "sigma_pos_m",
                       "qw" + q, "qx" + q, "qy" + q, "qz" + q, "sigma_st1_arcsec",
                       "sigma_st2_arcsec", "sigma_st3_arcsec"});
  for (const Image& im : set.images) {
    out.Id(im.id);
    out.Id(im.camera_id);
    // An image built in memory may carry only the parsed time: 9 decimals (1 ns) then.
    out.Text(im.t_utc.empty() ? FormatIsoUtc(im.time, 9) : im.t_utc);
    for (int i = 0; i < 3; ++i) out.Number(im.position_m[i]);
    out.Number(im.sigma_pos_m);
    Quaternion(im.q_attitude, &out);
    for (int i = 0; i < 3; ++i) out.Number(im.sigma_st_arcsec[i]);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WritePoints(const ImageSet& set, const std::string& path, std::string* error) {
  const bool crs = !set.crs.empty();
  CsvWriter out(path, PointInputColumns(crs));
  for (const Point& p : set.points) {
    WritePointInputFields(p, &out, crs);
    out.EndRow();
  }
  return Finish(out, path, error);
}

bool WriteObservations(const ImageSet& set, const std::string& path, std::string* error) {
  CsvWriter out(path, {"image_id", "point_id", "col_px", "row_px", "sigma_px"});
  for (const Observation& o : set.observations) {
    out.Id(o.image_id);
    out.Id(o.point_id);
    out.Number(o.col_px);
    out.Number(o.row_px);
    out.Number(o.sigma_px);
    out.EndRow();
  }
  return Finish(out, path, error);
}

}  // namespace

bool WriteImageSet(const ImageSet& set, const std::string& dir, std::string* error) {
  if (!WriteCameras(set, JoinPath(dir, "camera.csv"), error) ||
      !WriteImages(set, JoinPath(dir, "images.csv"), error) ||
      !WritePoints(set, JoinPath(dir, "points.csv"), error) ||
      !WriteObservations(set, JoinPath(dir, "observations.csv"), error))
    return false;
  if (!set.eop.empty() && !WriteEopCsv(set.eop, JoinPath(dir, "eop.csv"), error))
    return false;
  // The points' own system beside their x_crs, y_crs, h_crs, so the set reads back.
  if (!set.crs.empty() && !WriteTextFile(JoinPath(dir, "crs.txt"), set.crs + "\n", error))
    return false;
  if (set.telemetry.has_value() && !WriteTelemetry(*set.telemetry, dir, error))
    return false;
  if (set.truth.has_value()) {
    const std::string truth_dir = JoinPath(dir, "truth");
    if (::mkdir(truth_dir.c_str(), 0777) != 0 && errno != EEXIST) {
      *error = truth_dir + ": expected a directory I can create, found " +
               std::strerror(errno);
      return false;
    }
    if (!WriteTruth(*set.truth, truth_dir, error)) return false;
  }
  return true;
}

bool CameraCsvText(const std::vector<Camera>& cameras, const std::string& path,
                   std::string* text, std::string* error) {
  const CsvWriter out = CamerasCsv(cameras, path);
  if (!out.ok()) {
    *error = out.error();
    return false;
  }
  *text = out.content();
  return true;
}

}  // namespace boresight::io
