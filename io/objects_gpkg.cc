// objects.gpkg through GDAL/OGR's C++ API (see objects_gpkg.h). GDAL's own error
// handler is silenced while writing, so that the one line printed is ours and names
// the file; all features go in one transaction. The GeoPackage's last_change stamps
// are the set's last exposure (GDAL's OGR_CURRENT_DATE), not the clock, so that the
// file is byte-identical run after run like every other output.
#include "io/objects_gpkg.h"

#include <cpl_error.h>
#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include "ba/geometry/utc_time.h"
#include "ba/georef/ground_shapes.h"
#include "ba/model/units.h"
#include "ba/stats/error_ellipse.h"
#include "io/gdal_quiet.h"
#include "io/number_format.h"
#include "io/output_dir.h"
#include "io/plot_util.h"

namespace boresight::io {
namespace {

constexpr int kEllipseVertices = 72;

// OGR_CURRENT_DATE for this thread while the file is written.
class FixedCurrentDate {
 public:
  explicit FixedCurrentDate(const std::string& iso) {
    CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", iso.c_str());
  }
  ~FixedCurrentDate() { CPLSetThreadLocalConfigOption("OGR_CURRENT_DATE", nullptr); }
  FixedCurrentDate(const FixedCurrentDate&) = delete;
  FixedCurrentDate& operator=(const FixedCurrentDate&) = delete;
};

std::string LastExposure(const ImageSet& set) {
  if (set.images.empty()) return "2000-01-01T00:00:00.000Z";
  const Image* last = &set.images.front();
  for (const Image& image : set.images)
    if (image.time.jd1 + image.time.jd2 > last->time.jd1 + last->time.jd2) last = &image;
  return FormatIsoUtc(last->time, 3);
}

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};

// Geodetic -> the output system's (x, y, z), GIS order.
class Projector {
 public:
  bool Init(const std::string& target, std::string* why) {
    const char* definition = target.empty() ? "EPSG:4326" : target.c_str();
    if (srs_.SetFromUserInput(definition) != OGRERR_NONE) {
      *why = "a reference system OGR reads, found '" + std::string(definition) + "'";
      return false;
    }
    srs_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (target.empty()) return true;
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4979);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    // Only a transformation that needs no missing grid (none taken as zero).
    OGRCoordinateTransformationOptions options;
    options.SetBallparkAllowed(false);
    transform_.reset(OGRCreateCoordinateTransformation(&wgs84, &srs_, options));
    if (transform_ == nullptr) {
      *why = "a transformation from WGS 84 to '" + target + "', found none (" +
             CPLGetLastErrorMsg() + ")";
      return false;
    }
    return true;
  }
  bool Apply(const Geodetic& g, double* x, double* y, double* z) const {
    *x = g.lon_rad * kRadToDeg;
    *y = g.lat_rad * kRadToDeg;
    *z = g.h_m;
    return transform_ == nullptr || transform_->Transform(1, x, y, z);
  }
  OGRSpatialReference* srs() { return &srs_; }

 private:
  OGRSpatialReference srs_;
  std::unique_ptr<OGRCoordinateTransformation> transform_;
};

bool AddField(OGRLayer* layer, const char* name, OGRFieldType type) {
  OGRFieldDefn field(name, type);
  return layer->CreateField(&field) == OGRERR_NONE;
}

// The ring of `vertices` (closed here) as a polygon in the output system.
bool RingPolygon(const Projector& projector, const std::vector<Geodetic>& vertices,
                 OGRPolygon* polygon) {
  OGRLinearRing ring;
  for (size_t i = 0; i <= vertices.size(); ++i) {
    double x, y, z;
    if (!projector.Apply(vertices[i % vertices.size()], &x, &y, &z)) return false;
    ring.addPoint(x, y);
  }
  return polygon->addRing(&ring) == OGRERR_NONE;
}

}  // namespace

double CheckErrorScale(const std::vector<LocatedPoint>& points) {
  double longest = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const LocatedPoint& p : points) {
    if (!p.located) continue;
    lo = lo.cwiseMin(p.position_m);
    hi = hi.cwiseMax(p.position_m);
    if (p.check_error_enu_m)
      longest = std::max(longest, p.check_error_enu_m->head<2>().norm());
  }
  if (!(longest > 0.0)) return 1.0;
  const double extent = std::max(1000.0, (hi - lo).norm());
  return std::max(1.0, Nice125Below(0.1 * extent / longest));
}

std::string CheckErrorLayerName(double scale) {
  return "check_errors_x" + FormatNumber(std::round(scale));
}

bool WriteObjectsGpkg(const std::string& path, const ImageSet& set,
                      const std::vector<LocatedPoint>& points,
                      const std::vector<FootprintRecord>& footprints,
                      const std::string& target_crs, std::string* error) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  QuietGdal quiet;
  const FixedCurrentDate date(LastExposure(set));
  const std::string name = CommittedName(path);
  auto fail = [&](const std::string& expected) {
    *error = name + ": expected " + expected;
    return false;
  };
  Projector projector;
  std::string why;
  if (!projector.Init(target_crs, &why)) return fail(why);
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GPKG");
  if (driver == nullptr) return fail("GDAL's GPKG driver, found none");
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      driver->Create(path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
  if (ds == nullptr)
    return fail(std::string("a new GeoPackage, found: ") + CPLGetLastErrorMsg());
  auto gdal_failed = [&](const std::string& what) {
    return fail(what + " written, found: " + CPLGetLastErrorMsg());
  };

  // objects
  OGRLayer* objects = ds->CreateLayer("objects", projector.srs(), wkbPoint25D, nullptr);
  if (objects == nullptr) return gdal_failed("layer 'objects'");
  for (const char* f : {"id", "role"})
    if (!AddField(objects, f, OFTString))
      return gdal_failed("field objects." + std::string(f));
  for (const char* f : {"lat", "lon", "h", "sd_e", "sd_n", "sd_u", "ce90", "le90"})
    if (!AddField(objects, f, OFTReal))
      return gdal_failed("field objects." + std::string(f));
  if (!AddField(objects, "n_images", OFTInteger))
    return gdal_failed("field objects.n_images");
  // error ellipses
  OGRLayer* ellipses =
      ds->CreateLayer("error_ellipses_95", projector.srs(), wkbPolygon, nullptr);
  if (ellipses == nullptr) return gdal_failed("layer 'error_ellipses_95'");
  for (const char* f : {"id", "role"})
    if (!AddField(ellipses, f, OFTString))
      return gdal_failed("field ellipses." + std::string(f));
  for (const char* f : {"semi_major_m", "semi_minor_m"})
    if (!AddField(ellipses, f, OFTReal))
      return gdal_failed("field ellipses." + std::string(f));
  // check errors
  const double scale = CheckErrorScale(points);
  const std::string check_name = CheckErrorLayerName(scale);
  OGRLayer* checks =
      ds->CreateLayer(check_name.c_str(), projector.srs(), wkbLineString, nullptr);
  if (checks == nullptr) return gdal_failed("layer '" + check_name + "'");
  if (!AddField(checks, "id", OFTString)) return gdal_failed("field check.id");
  for (const char* f : {"err_e", "err_n", "err_u", "scale"})
    if (!AddField(checks, f, OFTReal))
      return gdal_failed("field check." + std::string(f));
  // footprints
  OGRLayer* prints = ds->CreateLayer("footprints", projector.srs(), wkbPolygon, nullptr);
  if (prints == nullptr) return gdal_failed("layer 'footprints'");
  for (const char* f : {"image_id", "camera_id", "surface"})
    if (!AddField(prints, f, OFTString))
      return gdal_failed("field footprints." + std::string(f));

  if (ds->StartTransaction() != OGRERR_NONE) return gdal_failed("a transaction");
  for (const LocatedPoint& p : points) {
    if (!p.located) continue;
    const Point& point = set.points[p.point];
    double x, y, z;
    if (!projector.Apply(p.geodetic, &x, &y, &z))
      return fail("point '" + point.id + "' in the output system, found it outside");
    OGRFeature feature(objects->GetLayerDefn());
    feature.SetField("id", point.id.c_str());
    feature.SetField("role", PointRoleName(point.role));
    feature.SetField("lat", p.geodetic.lat_rad * kRadToDeg);
    feature.SetField("lon", p.geodetic.lon_rad * kRadToDeg);
    feature.SetField("h", p.geodetic.h_m);
    if (p.accuracy) {
      feature.SetField("sd_e", p.accuracy->sd_enu_m.x());
      feature.SetField("sd_n", p.accuracy->sd_enu_m.y());
      feature.SetField("sd_u", p.accuracy->sd_enu_m.z());
      feature.SetField("ce90", p.accuracy->ce90_m);
      feature.SetField("le90", p.accuracy->le90_m);
    }
    feature.SetField("n_images", p.n_images);
    feature.SetGeometry(std::make_unique<OGRPoint>(x, y, z).get());
    if (objects->CreateFeature(&feature) != OGRERR_NONE) return gdal_failed("an object");

    if (p.covariance_m2) {
      OGRPolygon polygon;
      const std::vector<Geodetic> ring =
          ErrorEllipseRing(p.position_m, *p.covariance_m2, kEllipseVertices);
      if (!RingPolygon(projector, ring, &polygon))
        return fail("the ellipse of '" + point.id + "' in the output system");
      OGRFeature e(ellipses->GetLayerDefn());
      e.SetField("id", point.id.c_str());
      e.SetField("role", PointRoleName(point.role));
      const Eigen::Matrix3d r = EcefFromEnu(p.geodetic.lat_rad, p.geodetic.lon_rad);
      const Eigen::Matrix3d enu = r.transpose() * *p.covariance_m2 * r;
      const ErrorEllipse axes = EllipseOfCovariance(enu.topLeftCorner<2, 2>());
      e.SetField("semi_major_m", kEllipse95Scale * axes.semi_major_m);
      e.SetField("semi_minor_m", kEllipse95Scale * axes.semi_minor_m);
      e.SetGeometry(&polygon);
      if (ellipses->CreateFeature(&e) != OGRERR_NONE) return gdal_failed("an ellipse");
    }
    if (p.check_error_enu_m && point.has_position) {
      const std::array<Geodetic, 2> ends =
          ScaledErrorVector(point.EcefM(), p.position_m, scale);
      OGRLineString line;
      for (const Geodetic& g : ends) {
        double lx, ly, lz;
        if (!projector.Apply(g, &lx, &ly, &lz))
          return fail("the check error of '" + point.id + "' in the output system");
        line.addPoint(lx, ly);
      }
      OGRFeature c(checks->GetLayerDefn());
      c.SetField("id", point.id.c_str());
      c.SetField("err_e", p.check_error_enu_m->x());
      c.SetField("err_n", p.check_error_enu_m->y());
      c.SetField("err_u", p.check_error_enu_m->z());
      c.SetField("scale", scale);
      c.SetGeometry(&line);
      if (checks->CreateFeature(&c) != OGRERR_NONE) return gdal_failed("a check error");
    }
  }
  for (const FootprintRecord& f : footprints) {
    OGRPolygon polygon;
    if (!RingPolygon(projector, {f.corners.begin(), f.corners.end()}, &polygon))
      return fail("the footprint of '" + set.images[f.image].id +
                  "' in the output system");
    OGRFeature feature(prints->GetLayerDefn());
    feature.SetField("image_id", set.images[f.image].id.c_str());
    feature.SetField("camera_id", set.images[f.image].camera_id.c_str());
    feature.SetField("surface", f.surface.c_str());
    feature.SetGeometry(&polygon);
    if (prints->CreateFeature(&feature) != OGRERR_NONE) return gdal_failed("a footprint");
  }
  if (ds->CommitTransaction() != OGRERR_NONE) return gdal_failed("the features");
  // Closing flushes the file: an error there (a full disk) is GDAL's last message.
  ds.reset();
  if (CPLGetLastErrorType() >= CE_Failure) return gdal_failed("the file");
  return true;
}

}  // namespace boresight::io
