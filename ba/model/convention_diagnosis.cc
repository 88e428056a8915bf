// The hypotheses are whole readings of the files (every quaternion, every time tag), so
// that telemetry sets are interpolated as they would be; the markers are projected with
// the model mount alone because the boresight is what the calibration is to find.
#include "ba/model/convention_diagnosis.h"

#include <algorithm>
#include <cmath>

#include "ba/geometry/utc_time.h"
#include "ba/model/camera_model.h"
#include "ba/model/exposure.h"

namespace boresight {
namespace {

Eigen::Quaterniond Reread(const Eigen::Quaterniond& q, QuaternionReading reading) {
  // q holds the columns as read: q.w() = column qw_*, q.x() = column qx_*, ...
  const Eigen::Quaterniond scalar_last(q.z(), q.w(), q.x(), q.y());
  switch (reading) {
    case QuaternionReading::kAsWritten:
      return q;
    case QuaternionReading::kScalarLast:
      return scalar_last;
    case QuaternionReading::kInverse:
      return q.conjugate();
    case QuaternionReading::kScalarLastInverse:
      return scalar_last.conjugate();
  }
  return q;
}

// The UTC instant of a tag written in GPS time (gps) or TAI.
UtcTime Retime(const UtcTime& t, bool gps) {
  const double tai_utc = TaiMinusUtcS(ModifiedJulianDate(t));
  return AddSeconds(t, -(gps ? tai_utc - 19.0 : tai_utc));
}

// Whether the images' (or the streams') tags are read on another scale than UTC, and
// whether that scale is GPS time (else TAI).
bool ShiftsImages(TimeScaleReading t) {
  return t == TimeScaleReading::kGps || t == TimeScaleReading::kTai ||
         t == TimeScaleReading::kImagesGps;
}
bool ShiftsStreams(TimeScaleReading t) {
  return t == TimeScaleReading::kGps || t == TimeScaleReading::kTai ||
         t == TimeScaleReading::kStreamsGps;
}

std::string Name(QuaternionReading q, TimeScaleReading t, bool time_enters) {
  std::string name;
  switch (q) {
    case QuaternionReading::kAsWritten:
      name = "as written (w, x, y, z)";
      break;
    case QuaternionReading::kScalarLast:
      name = "scalar last (x, y, z, w)";
      break;
    case QuaternionReading::kInverse:
      name = "inverse (w, x, y, z of the conjugate)";
      break;
    case QuaternionReading::kScalarLastInverse:
      name = "scalar last and inverse (x, y, z, w of the conjugate)";
      break;
  }
  if (!time_enters) return name;
  switch (t) {
    case TimeScaleReading::kUtc:
      return name + ", times UTC";
    case TimeScaleReading::kGps:
      return name + ", times GPS (UTC + TAI-UTC - 19 s)";
    case TimeScaleReading::kTai:
      return name + ", times TAI (UTC + TAI-UTC)";
    case TimeScaleReading::kStreamsGps:
      return name + ", attitude.csv and ephemeris.csv in GPS time, images.csv in UTC";
    case TimeScaleReading::kImagesGps:
      return name + ", images.csv in GPS time, attitude.csv and ephemeris.csv in UTC";
  }
  return name;
}

void Score(const ImageSet& set, ConventionHypothesis* h) {
  std::vector<Exposure> exposures;
  if (!ComputeExposures(set, &exposures, &h->error)) return;
  std::vector<double> norms;
  for (const Observation& o : set.observations) {
    const int i = o.image >= 0 ? o.image : set.ImageIndex(o.image_id);
    const int k = o.point >= 0 ? o.point : set.PointIndex(o.point_id);
    if (i < 0 || k < 0) continue;
    const Point& point = set.points[k];
    if (point.role != PointRole::kControl || !point.has_position) continue;
    const Image& image = set.images[i];
    const int c = image.camera >= 0 ? image.camera : set.CameraIndex(image.camera_id);
    if (c < 0) continue;
    const Camera& camera = set.cameras[c];
    const Exposure& e = exposures[i];
    const Eigen::Vector3d d_k =
        (e.c_je * camera.CekModel()).transpose() * (point.EcefM() - e.position_m);
    Eigen::Vector2d pixel;
    if (!ProjectToPixel(camera, camera.focal_m, d_k, &pixel)) {
      ++h->n_not_projected;
      continue;
    }
    norms.push_back((pixel - Eigen::Vector2d(o.col_px, o.row_px)).norm());
  }
  h->n_projected = static_cast<int>(norms.size());
  if (norms.empty()) return;
  double sum2 = 0.0;
  for (double n : norms) sum2 += n * n;
  h->rms_px = std::sqrt(sum2 / norms.size());
  std::sort(norms.begin(), norms.end());
  const size_t m = norms.size() / 2;
  h->median_px = norms.size() % 2 ? norms[m] : 0.5 * (norms[m - 1] + norms[m]);
}

// Fewer markers behind the camera first, then the smaller RMS; a failed reading last.
bool Better(const ConventionHypothesis& a, const ConventionHypothesis& b) {
  if (a.error.empty() != b.error.empty()) return a.error.empty();
  if (a.n_projected == 0 || b.n_projected == 0) return a.n_projected > b.n_projected;
  if (a.n_not_projected != b.n_not_projected)
    return a.n_not_projected < b.n_not_projected;
  return a.rms_px < b.rms_px;
}

}  // namespace

ImageSet ReadAs(const ImageSet& set, QuaternionReading quaternion,
                TimeScaleReading time) {
  ImageSet out = set;
  const bool gps = time != TimeScaleReading::kTai;
  for (Image& image : out.images) {
    image.q_attitude = Reread(image.q_attitude, quaternion);
    if (ShiftsImages(time)) image.time = Retime(image.time, gps);
  }
  if (out.telemetry) {
    for (AttitudeSample& s : out.telemetry->attitude.samples) {
      s.q = Reread(s.q, quaternion);
      if (ShiftsStreams(time)) s.time = Retime(s.time, gps);
    }
    if (ShiftsStreams(time))
      for (EphemerisSample& s : out.telemetry->ephemeris.samples)
        s.time = Retime(s.time, gps);
  }
  return out;
}

ConventionDiagnosis DiagnoseConventions(const ImageSet& set) {
  ConventionDiagnosis d;
  d.time_enters = set.telemetry.has_value() ||
                  std::any_of(set.images.begin(), set.images.end(), [](const Image& im) {
                    return im.attitude_frame == AttitudeFrame::kInertial;
                  });
  std::vector<TimeScaleReading> times = {TimeScaleReading::kUtc};
  if (d.time_enters)
    times.insert(times.end(), {TimeScaleReading::kGps, TimeScaleReading::kTai});
  if (set.telemetry)
    times.insert(times.end(),
                 {TimeScaleReading::kStreamsGps, TimeScaleReading::kImagesGps});
  for (QuaternionReading q :
       {QuaternionReading::kAsWritten, QuaternionReading::kScalarLast,
        QuaternionReading::kInverse, QuaternionReading::kScalarLastInverse})
    for (TimeScaleReading t : times) {
      ConventionHypothesis h;
      h.quaternion = q;
      h.time = t;
      h.name = Name(q, t, d.time_enters);
      Score(ReadAs(set, q, t), &h);
      d.hypotheses.push_back(h);
    }
  for (size_t i = 0; i < d.hypotheses.size(); ++i)
    if (d.best < 0 || Better(d.hypotheses[i], d.hypotheses[d.best]))
      d.best = static_cast<int>(i);
  // The whole-set scales against each other, for the best quaternion reading.
  const ConventionHypothesis& best = d.hypotheses[d.best];
  if (d.time_enters && best.n_projected > 0 &&
      (best.time == TimeScaleReading::kUtc || best.time == TimeScaleReading::kGps ||
       best.time == TimeScaleReading::kTai))
    for (const ConventionHypothesis& h : d.hypotheses)
      if (&h != &best && h.quaternion == best.quaternion && h.error.empty() &&
          h.n_projected > 0 && h.n_not_projected == best.n_not_projected &&
          (h.time == TimeScaleReading::kUtc || h.time == TimeScaleReading::kGps ||
           h.time == TimeScaleReading::kTai) &&
          h.rms_px < kTimeMargin * best.rms_px)
        d.time_told_apart = false;
  return d;
}

}  // namespace boresight
