// Interpolation at the exposures. The samples' weights come from the interpolants
// themselves, on a window of samples around the epoch: the position interpolant is
// linear in the samples, so a unit sample gives its weight exactly; the attitude one is
// not, so each sample is turned by +-1e-6 rad about each axis (central differences,
// relative error ~1e-12 from the neglected second order, ~1e-10 from rounding).
#include "ba/model/telemetry_exposure.h"

#include <algorithm>
#include <cmath>

#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/rotation.h"
#include "ba/model/units.h"
#include "ba/telemetry/attitude_interpolation.h"
#include "ba/telemetry/position_interpolation.h"
#include "ba/telemetry/stream_coverage.h"

namespace boresight {
namespace {

constexpr double kDefaultGapIntervals = 5.0;
constexpr double kWeightStepRad = 1e-6;
// Samples on each side of an epoch's interval that can enter its interpolated value:
// the attitude uses the rates of the interval's two samples (their neighbours enter),
// the 8-point Lagrange four on each side; one more keeps a window's end rates and
// stencil those of the whole stream.
constexpr int kAttitudeReach = 2;
constexpr int kPositionReach = PositionInterpolator::kLagrangePoints / 2;

template <typename Sample>
std::vector<double> SecondsFrom(const std::vector<Sample>& samples) {
  std::vector<double> t;
  t.reserve(samples.size());
  for (const Sample& s : samples) t.push_back(SecondsBetween(samples.front().time, s.time));
  return t;
}

// The window [first, last] of samples around interval k, clamped to the stream.
void Window(int k, int reach, int n, int* first, int* last) {
  *first = std::max(0, k - reach);
  *last = std::min(n - 1, k + 1 + reach);
}

template <typename T>
std::vector<T> Slice(const std::vector<T>& v, int first, int last) {
  if (v.empty()) return {};
  return std::vector<T>(v.begin() + first, v.begin() + last + 1);
}

struct Stream {
  const char* file;
  std::vector<double> t_s;
  std::vector<std::string> t_utc;  // as written, for messages
  double max_gap_s = 0.0;
};

template <typename Sample>
Stream MakeStream(const char* file, const std::vector<Sample>& samples, double max_gap_s) {
  Stream s{file, SecondsFrom(samples), {}, 0.0};
  for (const Sample& sample : samples) s.t_utc.push_back(sample.t_utc);
  s.max_gap_s = max_gap_s > 0.0 ? max_gap_s : kDefaultGapIntervals * MedianInterval(s.t_s);
  return s;
}

std::string Seconds(double s) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.6g s", s);
  return buf;
}

// The interval of `stream` holding t, or false with the refusal naming the image.
bool Interval(const Stream& stream, double t, const Image& image, const Camera& camera,
              const UtcTime& epoch, int* k, std::string* error) {
  const Coverage c = FindCoverage(stream.t_s, t, stream.max_gap_s);
  std::string at = "images.csv: image '" + image.id + "' at " + FormatIsoUtc(epoch);
  if (camera.time_offset_s != 0.0)
    at += " (t_utc " + image.t_utc + " + time_offset_s " + Seconds(camera.time_offset_s) +
          ")";
  switch (c.kind) {
    case Coverage::Kind::kInside:
      *k = IntervalIndex(stream.t_s, t);
      return true;
    case Coverage::Kind::kBefore:
    case Coverage::Kind::kAfter:
      *error = at + ": expected an epoch within " + stream.file + " (" +
               stream.t_utc.front() + " to " + stream.t_utc.back() + "), found one " +
               (c.kind == Coverage::Kind::kBefore ? "before its first" : "after its last") +
               " sample (no extrapolation)";
      return false;
    case Coverage::Kind::kInGap:
      *error = at + ": expected an epoch between samples at most " +
               Seconds(stream.max_gap_s) + " apart (--max_gap_s), found it in a gap of " +
               Seconds(c.gap_s) + " of " + stream.file + " (" + stream.t_utc[c.lower] +
               " to " + stream.t_utc[c.lower + 1] + ")";
      return false;
  }
  return false;
}

// W_j = d(error of the interpolated attitude at t)/d(error of sample j), j in the window.
bool AttitudeWeights(const std::vector<double>& t_s, const std::vector<Eigen::Quaterniond>& q,
                     int k, double t, const Eigen::Matrix3d& c_at_t,
                     std::vector<SampleWeight>* weights, std::string* error) {
  int first = 0, last = 0;
  Window(k, kAttitudeReach + 1, static_cast<int>(t_s.size()), &first, &last);
  const std::vector<double> times = Slice(t_s, first, last);
  weights->clear();
  for (int j = first; j <= last; ++j) {
    SampleWeight w{j, Eigen::Matrix3d::Zero()};
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d turned[2];
      for (int sign = 0; sign < 2; ++sign) {
        std::vector<Eigen::Quaterniond> local = Slice(q, first, last);
        const Eigen::Vector3d eps =
            (sign == 0 ? kWeightStepRad : -kWeightStepRad) * Eigen::Vector3d::Unit(axis);
        local[j - first] = Eigen::Quaterniond(local[j - first].toRotationMatrix() *
                                              ExpRotation(eps));
        AttitudeInterpolator interpolator;
        if (!AttitudeInterpolator::Create(times, local, &interpolator, error)) return false;
        turned[sign] = LogRotation(c_at_t.transpose() * interpolator.At(t).c);
      }
      w.weight.col(axis) = (turned[0] - turned[1]) / (2.0 * kWeightStepRad);
    }
    if (!w.weight.isZero(1e-9)) weights->push_back(w);
  }
  return true;
}

// w_j: the interpolated position's response to a unit error of sample j (exact: linear).
bool PositionWeights(const EphemerisStream& ephemeris, const std::vector<double>& t_s, int k,
                     double t, std::vector<SampleWeight>* weights, std::string* error) {
  int first = 0, last = 0;
  Window(k, kPositionReach + 1, static_cast<int>(t_s.size()), &first, &last);
  const std::vector<double> times = Slice(t_s, first, last);
  weights->clear();
  for (int j = first; j <= last; ++j) {
    std::vector<Eigen::Vector3d> unit(times.size(), Eigen::Vector3d::Zero());
    unit[j - first] = Eigen::Vector3d::UnitX();
    std::vector<Eigen::Vector3d> velocity;
    if (ephemeris.has_velocity) velocity.assign(times.size(), Eigen::Vector3d::Zero());
    PositionInterpolator interpolator;
    if (!PositionInterpolator::Create(times, unit, velocity, &interpolator, error))
      return false;
    const double w = interpolator.At(t).position_m.x();
    if (w != 0.0) weights->push_back({j, w * Eigen::Matrix3d::Identity()});
  }
  return true;
}

}  // namespace

bool TelemetryExposures(const ImageSet& set, std::vector<Exposure>* exposures,
                        std::string* error) {
  const Telemetry& tm = *set.telemetry;
  const auto& att = tm.attitude.samples;
  const auto& eph = tm.ephemeris.samples;
  const Stream att_stream = MakeStream("attitude.csv", att, tm.max_gap_s);
  const Stream eph_stream = MakeStream("ephemeris.csv", eph, tm.max_gap_s);

  std::vector<Eigen::Quaterniond> q;
  for (const AttitudeSample& s : att) q.push_back(s.q);
  std::vector<Eigen::Vector3d> position, velocity;
  for (const EphemerisSample& s : eph) {
    position.push_back(s.position_m);
    if (tm.ephemeris.has_velocity) velocity.push_back(s.velocity_mps);
  }
  AttitudeInterpolator attitude;
  PositionInterpolator orbit;
  std::string why;
  if (!AttitudeInterpolator::Create(att_stream.t_s, q, &attitude, &why)) {
    *error = "attitude.csv: " + why;
    return false;
  }
  if (!PositionInterpolator::Create(eph_stream.t_s, position, velocity, &orbit, &why)) {
    *error = "ephemeris.csv: " + why;
    return false;
  }
  const Eigen::Vector3d gm_var =
      tm.noise ? Eigen::Vector3d((tm.noise->gm_sigma_arcsec * kArcsecToRad).array().square())
               : Eigen::Vector3d::Zero();

  exposures->clear();
  exposures->reserve(set.images.size());
  for (const Image& image : set.images) {
    const Camera& camera = set.cameras[image.camera];
    Exposure e;
    e.epoch = AddSeconds(image.time, camera.time_offset_s);
    const double ta = SecondsBetween(att.front().time, e.epoch);
    const double te = SecondsBetween(eph.front().time, e.epoch);
    int ka = 0, ke = 0;
    if (!Interval(att_stream, ta, image, camera, e.epoch, &ka, error) ||
        !Interval(eph_stream, te, image, camera, e.epoch, &ke, error))
      return false;

    const AttitudeState a = attitude.At(ta);
    if (!AttitudeWeights(att_stream.t_s, q, ka, ta, a.c, &e.attitude_weights, &why) ||
        !PositionWeights(tm.ephemeris, eph_stream.t_s, ke, te, &e.position_weights, &why)) {
      *error = "images.csv: image '" + image.id + "': sample weights: " + why;
      return false;
    }
    e.c_je = a.c;
    e.rate_rad_s = a.rate_rad_s;
    e.rate_dot_rad_s2 = a.rate_dot_rad_s2;
    if (tm.attitude.frame == AttitudeFrame::kInertial) {
      EarthOrientation eop;
      if (!set.eop.At(e.epoch, &eop, &why)) {
        *error = "images.csv: image '" + image.id + "': " + why;
        return false;
      }
      // C_JE = C_JI C_IE and dC_JI/dt = -Phi(Omega_J) C_JI: the body rate loses the
      // Earth's rotation seen in E; its derivative gains rate x (C_JE^T Omega_J).
      e.c_je = CelestialToTerrestrial(e.epoch, eop) * a.c;
      const Eigen::Vector3d earth_e = e.c_je.transpose() * EarthRotationRateItrs(eop);
      e.rate_rad_s = a.rate_rad_s - earth_e;
      e.rate_dot_rad_s2 = a.rate_dot_rad_s2 + e.rate_rad_s.cross(earth_e);
    }
    const PositionState p = orbit.At(te);
    e.position_m = p.position_m;
    e.velocity_mps = p.velocity_mps;
    e.acceleration_mps2 = p.acceleration_mps2;

    Eigen::Matrix3d att_cov = gm_var.asDiagonal();
    for (const SampleWeight& w : e.attitude_weights) {
      const Eigen::Vector3d sd = att[w.sample].sigma_st_arcsec * kArcsecToRad;
      att_cov += w.weight * sd.array().square().matrix().asDiagonal() * w.weight.transpose();
    }
    e.sigma_st_rad = att_cov.diagonal().cwiseSqrt();
    double pos_var = 0.0;
    for (const SampleWeight& w : e.position_weights)
      pos_var += std::pow(w.weight(0, 0) * eph[w.sample].sigma_pos_m, 2);
    e.sigma_pos_m = std::sqrt(pos_var);
    exposures->push_back(std::move(e));
  }
  return true;
}

}  // namespace boresight
