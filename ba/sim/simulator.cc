// The simulation pipeline: orbit -> scene -> exposure times (pitch solve, rounded to the
// microsecond the files keep) -> camera (sensor sized from the geometry) -> random draws
// in a fixed order per stream -> measurements. Every draw is made whether or not its
// source is switched on, so switching a source off never shifts another's numbers.
#include "ba/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ba/geometry/argument_of_latitude.h"
#include "ba/geometry/rotation.h"
#include "ba/model/camera_model.h"
#include "ba/sim/pointing.h"
#include "ba/sim/random.h"

namespace boresight {
namespace {

// Window of the pitch solve around t0: 300 s of flight covers |pitch| up to ~60 deg
// from 670 km while staying on this side of the horizon.
constexpr double kPitchWindowS = 300.0;
// Telemetry samples beyond the first and last epoch: the 8-point Lagrange position
// interpolant needs 4 on each side, the attitude one 2; 6 leave room for a clock
// correction to move an epoch by more than an interval.
constexpr long kMarginSamples = 6;

Eigen::Quaterniond CanonicalQuaternion(const Eigen::Matrix3d& m) {
  Eigen::Quaterniond q(m);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

// Geodetic in the files' degrees, and the ECEF position a reader rebuilds from them, so
// that the in-memory truth equals the truth read back.
struct FilePosition {
  double lat_deg, lon_deg, h_m;
  Eigen::Vector3d ecef;
};
FilePosition ToFilePosition(const Geodetic& g) {
  FilePosition f{g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m, {}};
  f.ecef = EcefFromGeodetic({f.lat_deg * kDegToRad, f.lon_deg * kDegToRad, f.h_m});
  return f;
}

// Sigmas written in arcsec: round away the last-bit noise of the rad -> arcsec trip so
// the file says 0.4, not 0.40000000000000002.
double CleanArcsec(double rad) { return std::round(rad * kRadToArcsec * 1e9) / 1e9; }

class Simulation {
 public:
  Simulation(const ScenarioOptions& o, uint64_t seed, int run, ImageSet* out,
             SimulationReport* report)
      : o_(o), seed_(seed), run_(static_cast<uint64_t>(run)), out_(out), r_(report) {}

  bool Run(std::string* error) {
    return Setup(error) && PlanExposures(error) && MakeCamera(error) &&
           MakeImages(error) && MakeTelemetry(error) && MakePoints() && MakeObservations();
  }

 private:
  bool EopAt(const UtcTime& t, EarthOrientation* eop, std::string* error) const {
    return o_.eop.At(t, eop, error);
  }

  bool Setup(std::string* error) {
    if (!o_.IsValid(error)) return false;
    ParseIsoUtc(o_.epoch_utc, &t0_, error);
    EarthOrientation eop0;
    if (!EopAt(t0_, &eop0, error)) return false;
    if (!PlaceOrbitOverTarget(t0_, eop0, o_.target, o_.altitude_m, o_.inclination_rad,
                              o_.ascending, &r_->orbit, error))
      return false;
    r_->track = MakeTrackFrame(o_.target, StateAt(r_->orbit, t0_, eop0).v_j);
    // Truth positions as the files will give them back.
    for (const ScenePoint& p : LayOutScene(o_, r_->track)) {
      scene_.push_back(p);
      file_truth_.push_back(ToFilePosition(p.geodetic));
    }
    return ChooseAimPoint(error);
  }

  bool ChooseAimPoint(std::string* error) {
    if (o_.aim == AimMode::kTarget) {
      r_->aim_point_j = r_->track.origin_j;
    } else if (o_.aim == AimMode::kObject) {
      const std::string id = PointId('O', o_.aim_object);
      auto it = std::find_if(scene_.begin(), scene_.end(),
                             [&id](const ScenePoint& p) { return p.id == id; });
      if (it == scene_.end()) {
        *error = "aim: expected an existing object, found " + id;
        return false;
      }
      r_->aim_point_j = file_truth_[it - scene_.begin()].ecef;
    } else {
      // The markers' centroid lifted back to their mean height (a chord midpoint of
      // markers 2.8 km apart lies 0.15 m below the ground).
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double h = 0.0;
      int n = 0;
      for (size_t j = 0; j < scene_.size(); ++j) {
        if (scene_[j].role != PointRole::kControl) continue;
        sum += file_truth_[j].ecef;
        h += file_truth_[j].h_m;
        ++n;
      }
      Geodetic g = GeodeticFromEcef(sum / n);
      g.h_m = h / n;
      r_->aim_point_j = EcefFromGeodetic(g);
    }
    return true;
  }

  // State at t0 + dt for the pitch solve; an EOP miss is remembered and reported after.
  EarthFixedState StateAtOffset(double dt, bool* eop_ok) const {
    const UtcTime t = AddSeconds(t0_, dt);
    EarthOrientation eop;
    std::string ignored;
    if (!EopAt(t, &eop, &ignored)) *eop_ok = false;
    return StateAt(r_->orbit, t, eop);
  }

  bool PlanExposures(std::string* error) {
    bool eop_ok = true;
    auto state_at = [this, &eop_ok](double dt) { return StateAtOffset(dt, &eop_ok); };
    const int n = static_cast<int>(o_.pitches_rad.size());
    for (int k = 0; k < n; ++k) {
      double dt;
      if (!SolveTimeForPitch(state_at, StripAimPoint(k), o_.pitches_rad[k], kPitchWindowS,
                             &dt, error))
        return false;
      r_->pitch_solved_offset_s.push_back(dt);
    }
    std::vector<double> offsets = r_->pitch_solved_offset_s;
    if (o_.spacing_s > 0.0) {
      double centre;
      const double mid = 0.5 * (o_.pitches_rad.front() + o_.pitches_rad.back());
      if (!SolveTimeForPitch(state_at, r_->aim_point_j, mid, kPitchWindowS, &centre,
                             error))
        return false;
      // The sign follows the requested order: forward-to-backward pitches run forward
      // in time.
      const double dir = o_.pitches_rad.front() >= o_.pitches_rad.back() ? 1.0 : -1.0;
      for (int k = 0; k < n; ++k)
        offsets[k] = centre + dir * (k - 0.5 * (n - 1)) * o_.spacing_s;
    }
    if (!eop_ok) {
      *error = "eop: expected a table covering the pass (epoch +-" +
               std::to_string(static_cast<int>(kPitchWindowS)) + " s), found " +
               o_.eop.rows().front().date + " to " + o_.eop.rows().back().date;
      return false;
    }
    for (int k = 0; k < n; ++k) {
      // Round to the microsecond the file keeps and compute everything from the time a
      // reader parses, so the written set is exactly self-consistent.
      Image image;
      char id[16];
      std::snprintf(id, sizeof(id), n < 100 ? "I%02d" : "I%04d", k + 1);
      image.id = id;
      // With a clock, t_utc is the camera's time: the true epoch minus the true total
      // offset; the epoch is then rebuilt from the parsed t_utc as a reader does.
      const double clock_s = TrueClockOffsetS();
      image.t_utc = FormatIsoUtc(AddSeconds(t0_, offsets[k] - clock_s), 6);
      if (!ParseIsoUtc(image.t_utc, &image.time, error)) return false;
      const UtcTime epoch = o_.telemetry ? AddSeconds(image.time, clock_s) : image.time;
      EarthOrientation eop;
      if (!EopAt(epoch, &eop, error)) return false;
      states_.push_back(StateAt(r_->orbit, epoch, eop));
      epochs_.push_back(epoch);
      r_->time_offset_s.push_back(SecondsBetween(t0_, epoch));
      r_->pitch_rad.push_back(PitchTo(states_.back(), StripAimPoint(k)));
      out_->images.push_back(image);
    }
    return true;
  }

  // Half extent (px) of the scene around the aim point over all exposures, for the
  // model camera aimed exactly.
  Eigen::Vector2d SceneHalfExtentPx(const Camera& camera) const {
    Eigen::Vector2d half = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < states_.size(); ++k) {
      const EarthFixedState& s = states_[k];
      const Eigen::Matrix3d c_jk = CameraAt(s, RolledAimPoint(k), r_->time_offset_s[k]);
      for (const FilePosition& p : file_truth_) {
        Eigen::Vector2d px;
        if (!ProjectToPixel(camera, camera.focal_m, c_jk.transpose() * (p.ecef - s.r_j),
                            &px))
          continue;
        half =
            half.cwiseMax((px - Eigen::Vector2d(camera.cx_px, camera.cy_px)).cwiseAbs());
      }
    }
    return half;
  }

  bool MakeCamera(std::string* error) {
    Camera camera;
    camera.id = "CAM1";
    camera.focal_m = o_.ModelFocalM();
    camera.pixel_m = o_.pixel_m;
    camera.q_ek = CanonicalQuaternion(ExpRotation(o_.model_mount_rad));
    camera.sigma_focal_rel = o_.focal_error ? o_.sigma_focal_rel : 0.0;
    camera.distortion = o_.model_distortion;
    camera.sigma_cx_px = o_.sigma_interior[0];
    camera.sigma_cy_px = o_.sigma_interior[1];
    camera.sigma_k1 = o_.sigma_interior[2];
    camera.sigma_k2 = o_.sigma_interior[3];
    camera.sigma_k3 = o_.sigma_interior[4];
    camera.sigma_p1 = o_.sigma_interior[5];
    camera.sigma_p2 = o_.sigma_interior[6];
    // The model clock offset stays 0: the simulated clock error is all in dt.
    camera.sigma_time_offset_s = o_.sigma_time_offset_s;
    if (o_.sensor_cols > 0) {
      camera.cols = o_.sensor_cols;
      camera.rows = o_.sensor_rows;
    } else {
      r_->sensor_auto = true;
      // The pointing error moves the scene by at most sqrt(2) E on the ground, which is
      // at most that many nadir pixels (oblique pixels are larger on the ground); a
      // focal error of 5 sigma scales the extent.
      const Eigen::Vector2d half = SceneHalfExtentPx(camera);
      const double shift = std::sqrt(2.0) * o_.pointing_error_m / o_.ground_resolution_m;
      const double scale = 1.0 + (o_.focal_error ? 5.0 * o_.sigma_focal_rel : 0.0);
      camera.cols = 2 * static_cast<int>(
                            std::ceil(half.x() * scale + shift + o_.sensor_margin_px)) +
                    1;
      camera.rows = 2 * static_cast<int>(
                            std::ceil(half.y() * scale + shift + o_.sensor_margin_px)) +
                    1;
    }
    // Principal point at the sensor centre (pixel centres are integers).
    camera.cx_px = 0.5 * (camera.cols - 1);
    camera.cy_px = 0.5 * (camera.rows - 1);

    RandomStream rng(seed_, run_, StreamPurpose::kCamera);
    Eigen::Vector3d theta;
    for (int i = 0; i < 3; ++i) theta[i] = rng.Gaussian() * o_.sigma_boresight_rad;
    const double focal_draw = rng.Gaussian() * o_.sigma_focal_rel;
    if (!o_.boresight_error) theta.setZero();
    if (o_.theta_true_rad) theta = *o_.theta_true_rad;
    Truth::CameraTruth ct;
    ct.camera_id = camera.id;
    ct.t1_arcsec = theta.x() * kRadToArcsec;
    ct.t2_arcsec = theta.y() * kRadToArcsec;
    ct.t3_arcsec = theta.z() * kRadToArcsec;
    ct.focal_m = camera.focal_m * (1.0 + (o_.focal_error ? focal_draw : 0.0));
    if (o_.telemetry) ct.time_offset_s = camera.time_offset_s + TrueClockOffsetS();
    // Interior draws after the others, so that the angle and focal draws of a seed are
    // the same with and without interior orientation.
    Eigen::Matrix<double, 7, 1> interior_error;
    for (int j = 0; j < 7; ++j) interior_error[j] = rng.Gaussian() * o_.sigma_interior[j];
    if (o_.interior_error_true) interior_error = *o_.interior_error_true;
    InteriorOrientation interior = InteriorOf(camera);
    interior.cx_px += interior_error[0];
    interior.cy_px += interior_error[1];
    BrownConrady& d = interior.distortion;
    d.k1 += interior_error[2];
    d.k2 += interior_error[3];
    d.k3 += interior_error[4];
    d.p1 += interior_error[5];
    d.p2 += interior_error[6];
    ct.has_interior = camera.HasInterior() || !interior_error.isZero(0.0);
    ct.cx_px = interior.cx_px;
    ct.cy_px = interior.cy_px;
    ct.distortion = interior.distortion;
    std::string why;
    if (!DistortionInvertibleOverFrame(camera, &why) ||
        !DistortionInvertibleOverFrame(WithInterior(camera, interior), &why)) {
      *error = "the simulated camera's distortion (model or true): " + why;
      return false;
    }
    SimTruth& t = r_->truth;
    t.interior = interior;
    t.theta_rad =
        Eigen::Vector3d(ct.t1_arcsec, ct.t2_arcsec, ct.t3_arcsec) * kArcsecToRad;
    t.focal_m = ct.focal_m;
    t.c_ek = CorrectedCek(t.theta_rad, camera.CekModel());
    out_->cameras.push_back(camera);
    truth_.cameras.push_back(ct);
    return true;
  }

  // The aim point of exposure k before its roll: the scenario's, or on a strip
  // (ScenarioOptions::aim_step_m) that point moved along track by the image's step
  // from the strip's centre, dropped back to the aim point's height (100 km along the
  // tangent plane would rise 0.8 km above the ground).
  Eigen::Vector3d StripAimPoint(size_t k) const {
    if (o_.aim_step_m == 0.0) return r_->aim_point_j;
    const double n = static_cast<double>(o_.pitches_rad.size());
    const double along_m = (static_cast<double>(k) - 0.5 * (n - 1.0)) * o_.aim_step_m;
    const double h_m = GeodeticFromEcef(r_->aim_point_j).h_m;
    Geodetic g = GeodeticFromEcef(r_->aim_point_j + along_m * r_->track.along_j);
    g.h_m = h_m;
    return EcefFromGeodetic(g);
  }

  // The aim point of exposure k: StripAimPoint's, moved across track by altitude *
  // tan(roll_k) when the exposures have rolls (the field then falls elsewhere in the
  // frame).
  Eigen::Vector3d RolledAimPoint(size_t k) const {
    if (o_.rolls_rad.empty()) return StripAimPoint(k);
    return StripAimPoint(k) +
           o_.altitude_m * std::tan(o_.rolls_rad.at(k)) * r_->track.cross_j;
  }

  // The true total clock offset (s): camera.csv's model value (0) plus the error.
  double TrueClockOffsetS() const { return o_.telemetry ? o_.clock_offset_true_s : 0.0; }

  // C_JK of the camera at `t_s` seconds from the epoch: aimed at `aim_j` from `state`,
  // turned about its cross-track axis K2 by the manoeuvre's pitch.
  Eigen::Matrix3d CameraAt(const EarthFixedState& state, const Eigen::Vector3d& aim_j,
                           double t_s) const {
    const Eigen::Matrix3d c_jk = CameraAimedAt(state, aim_j);
    const double pitch = o_.WobbleRad(t_s);
    return pitch == 0.0 ? c_jk : Eigen::Matrix3d(c_jk * ExpRotation(pitch * Eigen::Vector3d::UnitY()));
  }

  // True C_JE of that camera (the truth of both modes), its mount C_EK at the exposure.
  Eigen::Quaterniond TrueAttitude(const EarthFixedState& state,
                                  const Eigen::Vector3d& aim_j, double t_s,
                                  const Eigen::Matrix3d& c_ek) const {
    return CanonicalQuaternion(CameraAt(state, aim_j, t_s) * c_ek.transpose());
  }
  Eigen::Quaterniond TrueAttitude(const EarthFixedState& state, const Eigen::Vector3d& aim_j,
                                  double t_s) const {
    return TrueAttitude(state, aim_j, t_s, r_->truth.c_ek);
  }

  // The true theta of exposure k (ScenarioOptions::theta_model_true) with its days since
  // the model's epoch and its argument of latitude on the true orbit. A constant model
  // gives the camera's theta bit for bit.
  bool ExposureTheta(size_t k, Eigen::Vector3d* theta, double* days, double* u_rad,
                     std::string* error) const {
    const SimTruth& t = r_->truth;
    *theta = t.theta_rad;
    *days = SecondsBetween(theta_epoch_, epochs_[k]) / kSecondsPerDay;
    Eigen::Vector3d r_i, v_i;
    r_->orbit.InertialState(r_->time_offset_s[k], &r_i, &v_i);
    if (!ArgumentOfLatitude(r_i, v_i, u_rad)) *u_rad = 0.0;  // an equatorial orbit
    if (o_.theta_model_true.IsConstant()) return true;
    if (o_.theta_model_true.NeedsOrbitPhase() && !ArgumentOfLatitude(r_i, v_i, u_rad)) {
      *error =
          "theta_model_true: the orbit is equatorial, its argument of latitude undefined";
      return false;
    }
    *theta =
        o_.theta_model_true.Evaluate(t.theta_rad, o_.theta_terms_true_rad, *days, *u_rad);
    return true;
  }

  bool MakeImages(std::string* error) {
    if (o_.theta_epoch_utc.empty()) {
      theta_epoch_ = epochs_.front();  // the first exposure: the estimator's t0
      for (const UtcTime& e : epochs_)
        if (SecondsBetween(theta_epoch_, e) < 0.0) theta_epoch_ = e;
    } else if (!ParseIsoUtc(o_.theta_epoch_utc, &theta_epoch_, error)) {
      return false;
    }
    r_->truth.theta_terms_rad = o_.theta_terms_true_rad;
    if (!o_.theta_model_true.IsConstant()) {
      const Truth::CameraTruth& ct = truth_.cameras.front();
      truth_.theta_terms.push_back(
          {ct.camera_id, "theta0",
           Eigen::Vector3d(ct.t1_arcsec, ct.t2_arcsec, ct.t3_arcsec)});
      const std::vector<std::string> names = o_.theta_model_true.TermNames();
      for (size_t j = 0; j < names.size(); ++j)
        truth_.theta_terms.push_back(
            {ct.camera_id, names[j], o_.theta_terms_true_rad[j] * kRadToArcsec});
    }
    RandomStream rng(seed_, run_, StreamPurpose::kImages, o_.error_pass);
    const Geodetic aim = GeodeticFromEcef(r_->aim_point_j);
    const Eigen::Matrix3d enu = EcefFromEnu(aim.lat_rad, aim.lon_rad);
    SimTruth& t = r_->truth;
    for (size_t k = 0; k < out_->images.size(); ++k) {
      Image& image = out_->images[k];
      const EarthFixedState& s = states_[k];
      const double ue = rng.Uniform(-1.0, 1.0), un = rng.Uniform(-1.0, 1.0);
      Eigen::Vector3d delta, gps;
      for (int i = 0; i < 3; ++i) delta[i] = rng.Gaussian() * o_.sigma_st_rad[i];
      for (int i = 0; i < 3; ++i) gps[i] = rng.Gaussian() * o_.sigma_gps_m;
      // Telemetry: the exposures' errors are those of the stream samples (the draws are
      // still made, so the other streams' numbers do not depend on the mode).
      if (!o_.star_tracker_error || o_.telemetry) delta.setZero();
      if (!o_.gps_error || o_.telemetry) gps.setZero();
      const Eigen::Vector2d pointing = o_.pointing_error_m * Eigen::Vector2d(ue, un);

      const Eigen::Vector3d aim_j =
          RolledAimPoint(k) + pointing.x() * enu.col(0) + pointing.y() * enu.col(1);
      Eigen::Vector3d theta;
      double days, u;
      if (!ExposureTheta(k, &theta, &days, &u, error)) return false;
      const Eigen::Matrix3d c_ek = CorrectedCek(theta, out_->cameras[0].CekModel());
      // The truth is what the written quaternion gives back.
      const Eigen::Quaterniond q_je = TrueAttitude(s, aim_j, r_->time_offset_s[k], c_ek);
      const Eigen::Matrix3d c_je = q_je.toRotationMatrix();
      const Eigen::Matrix3d measured_error = ExpRotation(-delta);
      image.camera_id = out_->cameras[0].id;
      image.camera = 0;
      truth_.images.push_back({image.id, s.r_j, q_je});
      t.image_position_j.push_back(s.r_j);
      t.image_c_je.push_back(c_je);
      t.image_c_ji.push_back(s.c_ji);
      t.image_theta_rad.push_back(theta);
      t.image_c_ek.push_back(c_ek);
      t.image_days.push_back(days);
      t.image_u_rad.push_back(u);
      t.star_tracker_error_rad.push_back(delta);
      t.gps_error_m.push_back(gps);
      t.pointing_error_en_m.push_back(pointing);
      // Telemetry images carry only id, camera and time (ba/model/image_set.h).
      if (o_.telemetry) continue;
      image.position_m = s.r_j + gps;
      image.sigma_pos_m = o_.sigma_gps_m;
      image.attitude_frame = o_.attitude_frame;
      image.q_attitude = CanonicalQuaternion(
          o_.attitude_frame == AttitudeFrame::kInertial
              ? Eigen::Matrix3d(s.c_ji.transpose() * c_je * measured_error)
              : Eigen::Matrix3d(c_je * measured_error));
      image.sigma_st_arcsec = Eigen::Vector3d(CleanArcsec(o_.sigma_st_rad.x()),
                                              CleanArcsec(o_.sigma_st_rad.y()),
                                              CleanArcsec(o_.sigma_st_rad.z()));
    }
    return true;
  }

  // Sample times (s from t0) on a grid of `interval_s`, offset by half an interval from
  // multiples of it, covering every true and model epoch with kMarginSamples to spare.
  std::vector<double> SampleGrid(double interval_s) const {
    double first = 1e300, last = -1e300;
    for (size_t k = 0; k < epochs_.size(); ++k) {
      const double model_s = SecondsBetween(t0_, out_->images[k].time);
      const double true_s = r_->time_offset_s[k];
      first = std::min({first, model_s, true_s});
      last = std::max({last, model_s, true_s});
    }
    const long k0 = static_cast<long>(std::floor(first / interval_s - 0.5)) - kMarginSamples;
    const long k1 = static_cast<long>(std::ceil(last / interval_s - 0.5)) + kMarginSamples;
    std::vector<double> t;
    for (long k = k0; k <= k1; ++k) t.push_back((k + 0.5) * interval_s);
    return t;
  }

  // A sample time as the file keeps it (1 us) and as a reader parses it.
  bool SampleTime(double offset_s, std::string* t_utc, UtcTime* time,
                  EarthFixedState* state, std::string* error) const {
    *t_utc = FormatIsoUtc(AddSeconds(t0_, offset_s), 6);
    if (!ParseIsoUtc(*t_utc, time, error)) return false;
    EarthOrientation eop;
    if (!EopAt(*time, &eop, error)) return false;
    *state = StateAt(r_->orbit, *time, eop);
    return true;
  }

  // attitude.csv, ephemeris.csv and attitude_noise.csv of the telemetry mode. The true
  // attitude at every sample is the tracking camera's (TrueAttitude at the aim point);
  // the measured one carries white noise N(0, sigma_st) plus the Gauss-Markov process,
  // propagated exactly between samples: x' = phi x + sigma sqrt(1 - phi^2) w with
  // phi = exp(-dt / tau), started from its stationary law.
  bool MakeTelemetry(std::string* error) {
    if (!o_.telemetry) return true;
    SimTruth& t = r_->truth;
    Telemetry tm;
    tm.attitude.frame = o_.attitude_frame;
    const Eigen::Vector3d sigma_st_arcsec(CleanArcsec(o_.sigma_st_rad.x()),
                                          CleanArcsec(o_.sigma_st_rad.y()),
                                          CleanArcsec(o_.sigma_st_rad.z()));
    RandomStream att_rng(seed_, run_, StreamPurpose::kAttitudeSamples, o_.error_pass);
    Eigen::Vector3d gm = Eigen::Vector3d::Zero();
    double previous_s = 0.0;
    bool first = true;
    for (double offset_s : SampleGrid(1.0 / o_.attitude_rate_hz)) {
      AttitudeSample sample;
      EarthFixedState s;
      if (!SampleTime(offset_s, &sample.t_utc, &sample.time, &s, error)) return false;
      const double at_s = SecondsBetween(t0_, sample.time);
      Eigen::Vector3d white, w;
      for (int i = 0; i < 3; ++i) white[i] = att_rng.Gaussian() * o_.sigma_st_rad[i];
      for (int i = 0; i < 3; ++i) w[i] = att_rng.Gaussian();
      const double phi = first ? 0.0 : std::exp(-(at_s - previous_s) / o_.gm_tau_s);
      gm = phi * gm + std::sqrt(1.0 - phi * phi) * o_.gm_sigma_rad.cwiseProduct(w);
      first = false;
      previous_s = at_s;
      const Eigen::Vector3d delta =
          o_.star_tracker_error ? Eigen::Vector3d(white + gm) : Eigen::Vector3d::Zero();
      const Eigen::Matrix3d measured =
          TrueAttitude(s, r_->aim_point_j, at_s).toRotationMatrix() * ExpRotation(-delta);
      sample.q = CanonicalQuaternion(o_.attitude_frame == AttitudeFrame::kInertial
                                         ? Eigen::Matrix3d(s.c_ji.transpose() * measured)
                                         : measured);
      // The reader keeps consecutive samples in one hemisphere; so does the set here,
      // so that it equals the set read back.
      if (!tm.attitude.samples.empty() && tm.attitude.samples.back().q.dot(sample.q) < 0.0)
        sample.q.coeffs() = -sample.q.coeffs();
      sample.sigma_st_arcsec = sigma_st_arcsec;
      tm.attitude.samples.push_back(sample);
      t.attitude_sample_error_rad.push_back(delta);
    }
    RandomStream eph_rng(seed_, run_, StreamPurpose::kEphemerisSamples, o_.error_pass);
    for (double offset_s : SampleGrid(1.0 / o_.ephemeris_rate_hz)) {
      EphemerisSample sample;
      EarthFixedState s;
      if (!SampleTime(offset_s, &sample.t_utc, &sample.time, &s, error)) return false;
      Eigen::Vector3d gps;
      for (int i = 0; i < 3; ++i) gps[i] = eph_rng.Gaussian() * o_.sigma_gps_m;
      if (!o_.gps_error) gps.setZero();
      sample.position_m = s.r_j + gps;
      sample.sigma_pos_m = o_.sigma_gps_m;
      tm.ephemeris.samples.push_back(sample);
      t.ephemeris_sample_error_m.push_back(gps);
    }
    if (!o_.gm_sigma_rad.isZero(0.0)) {
      AttitudeNoise noise;
      noise.gm_sigma_arcsec = Eigen::Vector3d(CleanArcsec(o_.gm_sigma_rad.x()),
                                              CleanArcsec(o_.gm_sigma_rad.y()),
                                              CleanArcsec(o_.gm_sigma_rad.z()));
      noise.gm_tau_s = o_.gm_tau_s;
      tm.noise = noise;
    }
    out_->telemetry = std::move(tm);
    t.time_offset_s = TrueClockOffsetS();
    t.image_epoch = epochs_;
    return true;
  }

  bool MakePoints() {
    RandomStream rng(seed_, run_, StreamPurpose::kPoints, o_.error_pass);
    SimTruth& t = r_->truth;
    for (size_t j = 0; j < scene_.size(); ++j) {
      const ScenePoint& sp = scene_[j];
      const FilePosition& truth = file_truth_[j];
      Eigen::Vector3d err;
      for (int i = 0; i < 3; ++i) err[i] = rng.Gaussian() * o_.sigma_marker_m;
      const bool known = sp.role != PointRole::kObject;
      if (!known || !o_.marker_error) err.setZero();
      Point p;
      p.id = sp.id;
      p.role = sp.role;
      if (known) {
        const Eigen::Matrix3d enu =
            EcefFromEnu(truth.lat_deg * kDegToRad, truth.lon_deg * kDegToRad);
        const FilePosition cat = ToFilePosition(GeodeticFromEcef(truth.ecef + enu * err));
        p.has_position = true;
        p.lat_deg = cat.lat_deg;
        p.lon_deg = cat.lon_deg;
        p.h_m = cat.h_m;
        p.sigma_e_m = p.sigma_n_m = p.sigma_u_m = o_.sigma_marker_m;
      } else if (o_.object_sigma_u_m > 0.0) {
        p.sigma_u_m = o_.object_sigma_u_m;
      }
      out_->points.push_back(p);
      truth_.points.push_back({sp.id, truth.lat_deg, truth.lon_deg, truth.h_m});
      t.point_position_j.push_back(truth.ecef);
      t.catalogue_error_enu_m.push_back(err);
    }
    return true;
  }

  bool MakeObservations() {
    RandomStream rng(seed_, run_, StreamPurpose::kObservations, o_.error_pass);
    const SimTruth& t = r_->truth;
    // The true camera images the scene; the sensor is the model's.
    const Camera camera = WithInterior(out_->cameras[0], t.interior);
    const double c = o_.centroid_sigma_px;
    const double sigma_px = o_.rounding ? std::sqrt(1.0 / 12.0 + c * c)
                            : c > 0.0   ? c
                                        : o_.sigma_px_floor;
    for (size_t k = 0; k < out_->images.size(); ++k) {
      const Eigen::Matrix3d c_jk = t.image_c_je[k] * t.image_c_ek[k];
      for (size_t j = 0; j < scene_.size(); ++j) {
        // Four draws per (image, point) pair, used or not.
        const double n1 = rng.Gaussian(), n2 = rng.Gaussian();
        const double u_outlier = rng.Uniform(), u_angle = rng.Uniform();
        ++r_->n_pairs;
        Eigen::Vector2d px;
        if (!ProjectToPixel(
                camera, t.focal_m,
                c_jk.transpose() * (t.point_position_j[j] - t.image_position_j[k]),
                &px)) {
          ++r_->n_behind;
          continue;
        }
        if (!OnSensor(camera, px)) {
          ++r_->n_off_sensor;
          continue;
        }
        px += c * Eigen::Vector2d(n1, n2);
        if (o_.rounding) px = px.array().round();
        const bool outlier = u_outlier < o_.outlier_fraction;
        if (outlier) {
          const double a = 2.0 * kPi * u_angle;
          px += o_.outlier_px * Eigen::Vector2d(std::cos(a), std::sin(a));
        }
        if (!OnSensor(camera, px)) {
          ++r_->n_off_sensor;
          continue;
        }
        if (outlier) {
          ++r_->n_outliers;
          r_->truth.outlier_observations.push_back(
              static_cast<int>(out_->observations.size()));
        }
        Observation obs;
        obs.image_id = out_->images[k].id;
        obs.point_id = scene_[j].id;
        obs.image = static_cast<int>(k);
        obs.point = static_cast<int>(j);
        obs.col_px = px.x();
        obs.row_px = px.y();
        obs.sigma_px = sigma_px;
        out_->observations.push_back(obs);
        ++r_->n_observed;
      }
    }
    out_->eop = o_.eop;
    out_->truth = truth_;
    return true;
  }

  const ScenarioOptions& o_;
  const uint64_t seed_;
  const uint64_t run_;
  ImageSet* out_;
  SimulationReport* r_;
  UtcTime t0_;
  std::vector<ScenePoint> scene_;
  std::vector<FilePosition> file_truth_;  // per scene point, as truth/points.csv gives it
  std::vector<EarthFixedState> states_;   // per image, at the true epoch
  std::vector<UtcTime> epochs_;           // per image, the true epoch
  UtcTime theta_epoch_;                   // t0 of the true theta model
  Truth truth_;
};

}  // namespace

bool Simulate(const ScenarioOptions& options, uint64_t seed, int run, ImageSet* out,
              std::string* error, SimulationReport* report) {
  SimulationReport local;
  SimulationReport* r = report != nullptr ? report : &local;
  *r = SimulationReport{};
  *out = ImageSet{};
  if (run < 0) {
    *error = "run: expected a run number >= 0, found " + std::to_string(run);
    return false;
  }
  Simulation simulation(options, seed, run, out, r);
  return simulation.Run(error);
}

}  // namespace boresight
