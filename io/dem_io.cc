// GDAL's C API behind an RAII handle; its error handler is silenced while the raster is
// read, so that the one line printed is ours and names the file.
#include "io/dem_io.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "ba/model/units.h"
#include "io/crs_transform.h"
#include "io/gdal_quiet.h"

namespace boresight::io {
namespace {

// Above this many posts (512 MB of heights) a raster is refused before it is read.
constexpr double kMaxPosts = 64.0 * 1024 * 1024;

struct DatasetCloser {
  void operator()(void* ds) const { GDALClose(static_cast<GDALDatasetH>(ds)); }
};
using Dataset = std::unique_ptr<void, DatasetCloser>;

// The raster's reference system as WKT2 (keeps a vertical part WKT1 may lose).
std::string WktOf(OGRSpatialReferenceH srs) {
  char* wkt = nullptr;
  const char* options[] = {"FORMAT=WKT2_2019", nullptr};
  if (OSRExportToWktEx(srs, &wkt, options) != OGRERR_NONE || wkt == nullptr) {
    CPLFree(wkt);
    return "";
  }
  std::string out = wkt;
  CPLFree(wkt);
  return out;
}

// Geodetic -> the raster's (x, y) and the ellipsoidal height of its height 0, through
// the one PROJ transformation chosen on read.
class DemFrame : public TerrainFrame {
 public:
  DemFrame(std::shared_ptr<const CrsTransform> crs, std::string path)
      : crs_(std::move(crs)), path_(std::move(path)) {}
  bool FromGeodetic(double lat_rad, double lon_rad, double* north, double* east,
                    double* zero_height_m, std::string* error) const override {
    double h = 0.0;
    if (!crs_->FromWgs84(lat_rad * kRadToDeg, lon_rad * kRadToDeg, 0.0, east, north, &h,
                         error)) {
      char buf[128];
      std::snprintf(buf, sizeof(buf),
                    "point at lat %.6f, lon %.6f deg: ", lat_rad * kRadToDeg,
                    lon_rad * kRadToDeg);
      *error = buf + ("expected a point the reference system of the DEM " + path_ +
                      " takes, found " + *error);
      return false;
    }
    // h is the raster's height of the ellipsoid point (in its vertical unit): its height
    // 0 lies -h above it.
    *zero_height_m = -h * crs_->vertical_unit_m();
    return true;
  }

 private:
  std::shared_ptr<const CrsTransform> crs_;
  std::string path_;
};

}  // namespace

bool ParseDemVertical(const std::string& text, DemVertical* vertical) {
  if (text.empty())
    *vertical = DemVertical::kUnstated;
  else if (text == "ellipsoid")
    *vertical = DemVertical::kEllipsoid;
  else if (text == "egm96")
    *vertical = DemVertical::kEgm96;
  else
    return false;
  return true;
}

bool ReadDem(const std::string& path, DemVertical vertical, TerrainGrid* grid,
             std::string* error) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  const std::string where = path + ": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = where + "expected a DEM raster, found " +
             (std::filesystem::exists(path, ec) ? "a directory" : "no file");
    return false;
  }
  QuietGdal quiet;
  Dataset ds(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr,
                        nullptr));
  if (!ds) {
    *error = where + "expected a raster GDAL can open, found a file no GDAL driver reads";
    return false;
  }
  const int nx = GDALGetRasterXSize(ds.get()), ny = GDALGetRasterYSize(ds.get());
  if (GDALGetRasterCount(ds.get()) < 1 || nx < 2 || ny < 2) {
    *error = where + "expected a raster band of at least 2 x 2 posts, found " +
             std::to_string(GDALGetRasterCount(ds.get())) + " band(s) of " +
             std::to_string(nx) + " x " + std::to_string(ny);
    return false;
  }
  if (static_cast<double>(nx) * ny > kMaxPosts) {
    *error = where + "expected at most " + std::to_string(static_cast<long>(kMaxPosts)) +
             " posts, found " + std::to_string(nx) + " x " + std::to_string(ny);
    return false;
  }
  double gt[6];
  if (GDALGetGeoTransform(ds.get(), gt) != CE_None) {
    *error = where + "expected a georeferenced raster (a geotransform), found none";
    return false;
  }
  if (gt[2] != 0.0 || gt[4] != 0.0 || !(gt[1] > 0.0) || !(gt[5] != 0.0) ||
      !std::isfinite(gt[0]) || !std::isfinite(gt[3]) || !std::isfinite(gt[5])) {
    *error = where +
             "expected a north-up geotransform (no rotation, x increasing), found "
             "a rotated or degenerate one";
    return false;
  }
  OGRSpatialReferenceH srs = GDALGetSpatialRef(ds.get());
  const std::string wkt = srs != nullptr ? WktOf(srs) : "";
  if (wkt.empty()) {
    *error = where + "expected a raster with a reference system, found none";
    return false;
  }
  std::string vertical_crs;
  if (!OSRIsCompound(srs)) {
    if (vertical == DemVertical::kUnstated) {
      *error = where +
               "expected a vertical reference system, found none stated (give "
               "--dem_vertical=ellipsoid|egm96)";
      return false;
    }
    if (vertical == DemVertical::kEgm96) vertical_crs = "EPSG:5773";
  }
  std::string why;
  std::shared_ptr<const CrsTransform> crs = CrsTransform::Create(wkt, vertical_crs, &why);
  if (!crs) {
    *error = where + why;
    return false;
  }
  // Posts in the vertical system's unit (a NAVD88 height in US feet, say) become metres
  // here; the frame's offset likewise.
  const double unit_m = crs->vertical_unit_m();
  GDALRasterBandH band = GDALGetRasterBand(ds.get(), 1);
  const std::string unit = GDALGetRasterUnitType(band);
  if (!unit.empty() && unit != "m" && unit != "metre" && unit != "meter" &&
      unit != "metres" && unit != "meters") {
    *error = where + "expected heights in metres, found the unit '" + unit + "'";
    return false;
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  const double scale = GDALGetRasterScale(band, nullptr),
               offset = GDALGetRasterOffset(band, nullptr);
  std::vector<double> raw(static_cast<size_t>(nx) * ny);
  if (GDALRasterIO(band, GF_Read, 0, 0, nx, ny, raw.data(), nx, ny, GDT_Float64, 0, 0) !=
      CE_None) {
    *error = where + "expected readable raster data, found a read error (" +
             CPLGetLastErrorMsg() + ")";
    return false;
  }
  TerrainGrid g;
  g.n_lat = ny;
  g.n_lon = nx;
  g.dlon_rad = gt[1];
  g.lon0_rad = gt[0] + 0.5 * gt[1];
  g.dlat_rad = std::fabs(gt[5]);
  // Row 0 of the raster is its top: the southern row is the last for a north-up one.
  const bool north_up = gt[5] < 0.0;
  g.lat0_rad = north_up ? gt[3] + (ny - 0.5) * gt[5] : gt[3] + 0.5 * gt[5];
  g.heights_m.resize(raw.size());
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) {
      const double v = raw[static_cast<size_t>(r) * nx + c];
      const int i = north_up ? ny - 1 - r : r;
      double& h = g.heights_m[static_cast<size_t>(i) * nx + c];
      if (has_nodata && (v == nodata || (std::isnan(v) && std::isnan(nodata)))) {
        h = std::nan("");
        continue;
      }
      if (!std::isfinite(v)) {
        *error = where + "expected a finite height at every post (the band declares no " +
                 "no-data value for it), found " + (std::isnan(v) ? "NaN" : "Inf") +
                 " at row " + std::to_string(r) + ", column " + std::to_string(c) +
                 " (from 0 at the top left)";
        return false;
      }
      h = (v * scale + offset) * unit_m;
    }
  g.frame = std::make_shared<DemFrame>(crs, path);
  g.name = path;
  *grid = std::move(g);
  return true;
}

}  // namespace boresight::io
