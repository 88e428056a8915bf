// The in-memory image set: exactly what the files of DATASET.md say (cameras, images,
// points, observations, optional EOP table, optional simulator truth), in the files'
// units with the unit in each name so that a read/write round trip is exact. Solvers
// use the SI accessors (rad, m). Ids are resolved to indices once, by the reader.
#ifndef BORESIGHT_BA_MODEL_IMAGE_SET_H_
#define BORESIGHT_BA_MODEL_IMAGE_SET_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ba/geometry/earth_orientation.h"
#include "ba/geometry/lens_distortion.h"
#include "ba/geometry/utc_time.h"
#include "ba/geometry/wgs84.h"
#include "ba/model/telemetry.h"
#include "ba/model/units.h"

namespace boresight {

// camera.csv: one pinhole frame camera (DATASET.md "Camera frame K and the image").
struct Camera {
  std::string id;
  double focal_m = 0.0;          // model focal length, > 0
  double pixel_m = 0.0;          // square pixel pitch, > 0
  int cols = 0, rows = 0;        // sensor size, pixels
  double cx_px = 0.0, cy_px = 0.0;  // principal point (column, row)
  Eigen::Quaterniond q_ek = Eigen::Quaterniond::Identity();  // model C_EK*, unit
  double sigma_focal_rel = 0.0;  // prior relative sigma of the focal length; 0 = exact
  // Interior orientation (FLIGHT-DATA.md "camera.csv"): the lens distortion, and the
  // prior sigmas of the principal point (px) and of each coefficient; 0 = known, held.
  BrownConrady distortion;
  double sigma_cx_px = 0.0, sigma_cy_px = 0.0;
  double sigma_k1 = 0.0, sigma_k2 = 0.0, sigma_k3 = 0.0, sigma_p1 = 0.0, sigma_p2 = 0.0;
  // Clock (FLIGHT-DATA.md "camera.csv"): the true exposure epoch is t_utc +
  // time_offset_s + dt, dt the correction estimated with prior sd sigma_time_offset_s
  // (0 = known, held at 0). Both 0 (the default) when the columns are absent.
  double time_offset_s = 0.0;
  double sigma_time_offset_s = 0.0;

  Eigen::Matrix3d CekModel() const { return q_ek.toRotationMatrix(); }
  // [sigma_cx_px, sigma_cy_px, sigma_k1, sigma_k2, sigma_k3, sigma_p1, sigma_p2]: the
  // order of the estimation's interior block (residuals/collinearity_residual.h).
  Eigen::Matrix<double, 7, 1> InteriorSigmas() const;
  // Whether any interior column differs from its default (a pinhole camera with a known
  // principal point: the set's files then have no interior columns, as before them).
  bool HasInterior() const;
  // Whether a clock column differs from its default (the columns are then written).
  bool HasClock() const { return time_offset_s != 0.0 || sigma_time_offset_s != 0.0; }
};

// images.csv: one exposure. With telemetry streams (ImageSet::telemetry) only id,
// camera and time are read; the pose and sigma fields stay at their defaults and the
// measured pose comes from the streams (ba/model/exposure.h).
struct Image {
  std::string id;
  std::string camera_id;
  int camera = -1;               // index into ImageSet::cameras
  std::string t_utc;             // as written (ISO 8601, `Z`)
  UtcTime time;                  // parsed t_utc
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // GPS position of O, ITRS
  double sigma_pos_m = 0.0;      // per axis
  AttitudeFrame attitude_frame = AttitudeFrame::kInertial;
  Eigen::Quaterniond q_attitude = Eigen::Quaterniond::Identity();  // C_IE or C_JE
  Eigen::Vector3d sigma_st_arcsec = Eigen::Vector3d::Zero();  // about E axes 1, 2, 3

  Eigen::Vector3d SigmaStRad() const { return sigma_st_arcsec * kArcsecToRad; }
};

enum class PointRole { kControl, kCheck, kObject };
const char* PointRoleName(PointRole role);  // "control", "check", "object"

// points.csv: a marker, a check point or an object to locate.
struct Point {
  std::string id;
  PointRole role = PointRole::kControl;
  // Geodetic position; for objects an optional initial approximation.
  bool has_position = false;
  double lat_deg = 0.0, lon_deg = 0.0, h_m = 0.0;
  // Prior sigmas in local east/north/up. Controls and checks have all three; objects at
  // most sigma_u_m (a height prior).
  std::optional<double> sigma_e_m, sigma_n_m, sigma_u_m;
  // A set with crs.txt (FLIGHT-DATA.md "Coordinates in other reference systems"): the
  // x_crs, y_crs, h_crs as read, written back as read; lat_deg, lon_deg, h_m above are
  // their WGS 84 conversion, which is all the solvers use. Empty where has_position is
  // false and in a set without crs.txt.
  std::optional<Eigen::Vector3d> crs_xyh;

  Geodetic GeodeticRad() const { return {lat_deg * kDegToRad, lon_deg * kDegToRad, h_m}; }
  Eigen::Vector3d EcefM() const { return EcefFromGeodetic(GeodeticRad()); }
};

// observations.csv: one measured image position of a point.
struct Observation {
  std::string image_id, point_id;
  int image = -1, point = -1;    // indices into ImageSet::images / points
  double col_px = 0.0, row_px = 0.0;
  double sigma_px = 0.0;
};

// truth/ written by the simulator; never read by an adjustment.
struct Truth {
  struct CameraTruth {
    std::string camera_id;
    double t1_arcsec = 0.0, t2_arcsec = 0.0, t3_arcsec = 0.0;
    double focal_m = 0.0;
    // The true principal point and distortion (FLIGHT-DATA.md "Written by the
    // simulator"), when the simulator drew them.
    bool has_interior = false;
    double cx_px = 0.0, cy_px = 0.0;
    BrownConrady distortion;
    // The true total clock offset (FLIGHT-DATA.md: true epoch = t_utc + this), s, when
    // the simulator drew a clock (telemetry sets).
    std::optional<double> time_offset_s;
  };
  struct PointTruth {
    std::string point_id;
    double lat_deg = 0.0, lon_deg = 0.0, h_m = 0.0;
  };
  struct ImageTruth {
    std::string image_id;
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q_je = Eigen::Quaterniond::Identity();
  };
  // truth/theta_model.csv (FLIGHT-DATA.md "Written by the simulator"): a simulated
  // theta model, per camera "theta0" then ThetaModel::TermNames(), arcsec (the rate
  // arcsec per day); theta0 equals cameras.csv's angles. Empty: theta constant.
  struct ThetaTermTruth {
    std::string camera_id;
    std::string term;
    Eigen::Vector3d arcsec = Eigen::Vector3d::Zero();
  };
  std::vector<CameraTruth> cameras;
  std::vector<PointTruth> points;
  std::vector<ImageTruth> images;
  std::vector<ThetaTermTruth> theta_terms;
};

struct ImageSet {
  std::vector<Camera> cameras;
  std::vector<Image> images;
  std::vector<Point> points;
  std::vector<Observation> observations;
  EopTable eop;                  // empty: UT1-UTC and polar motion taken as zero
  // attitude.csv + ephemeris.csv (+ attitude_noise.csv): the measured poses come from
  // these streams instead of images.csv's pose columns.
  std::optional<Telemetry> telemetry;
  std::optional<Truth> truth;
  // crs.txt's one line (e.g. "EPSG:32636+5773"), the system of points.csv's x_crs,
  // y_crs, h_crs; empty for a set with lat_deg, lon_deg, h_m (WGS 84).
  std::string crs;

  // Index lookups by id; -1 when absent.
  int CameraIndex(const std::string& id) const;
  int ImageIndex(const std::string& id) const;
  int PointIndex(const std::string& id) const;
};

}  // namespace boresight

#endif  // BORESIGHT_BA_MODEL_IMAGE_SET_H_
