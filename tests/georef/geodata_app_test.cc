// The outputs for the next tools through the real executable, with GDAL's own
// command-line tools as the independent client (FLIGHT-DATA.md "Outputs for the next
// tools"): gdaltransform -rpc on `boresight rpc`'s sidecar, next to a blank GeoTIFF of
// the sensor's size that gdal_create makes here, maps each object's pixel to the point
// georef's single-image location (closed form on the ellipsoid) gives, and back; ogrinfo
// reads every layer of objects.gpkg with the feature counts and the reference system the
// run implies (EPSG:4326, or crs.txt's UTM + EGM96 with --output_crs=dataset, geometry
// equal to objects.csv's x_crs, y_crs); the footprints' corners are where gdaltransform
// puts the sensor's corner pixels; the check error line is the catalogue-to-estimate
// vector magnified by the factor its layer name states; adjust's RPCs are its adjusted
// cameras.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/app_test_util.h"
#include "tests/io/gis_tools.h"

namespace boresight {
namespace {

using io::testing::MakeCrsTwin;
using io::testing::RunTool;
using testing::MakeTempDir;
using testing::ReadFile;
using testing::RunBoresight;

const std::string kSource = BORESIGHT_SOURCE_DIR;
const std::string kCampaign = kSource + "/data/examples/campaign";
constexpr double kDeg = M_PI / 180.0;
constexpr double kEarthRadius = 6371e3;  // metres per radian, for mm-level differences

// Rows of a CSV as column -> text, in file order.
std::vector<std::map<std::string, std::string>> ReadRows(const std::string& path) {
  std::istringstream in(ReadFile(path));
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (!line.empty() && line.back() == ',') f.push_back("");
    return f;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size(); ++i) row[header[i]] = i < f.size() ? f[i] : "";
    rows.push_back(row);
  }
  return rows;
}

std::vector<double> Numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// The word after `key` in `text` (up to white space), "" when `key` is absent.
std::string WordAfter(const std::string& text, const std::string& key) {
  const size_t at = text.find(key);
  if (at == std::string::npos) return "";
  std::istringstream in(text.substr(at + key.size()));
  std::string word;
  in >> word;
  return word;
}

// ogrinfo -al -so: layer name -> (feature count, the layer's text). Plain string search,
// not <regex>: GCC 12's regex trips -Wmaybe-uninitialized in the sanitizers' build.
std::map<std::string, std::pair<int, std::string>> Layers(const std::string& gpkg) {
  const std::string info = RunTool("ogrinfo -ro -al -so " + gpkg);
  std::map<std::string, std::pair<int, std::string>> layers;
  size_t at = info.find("Layer name: ");
  while (at != std::string::npos) {
    const size_t next = info.find("Layer name: ", at + 1);
    const std::string block =
        info.substr(at, next == std::string::npos ? next : next - at);
    const std::string name = WordAfter(block, "Layer name: ");
    const std::string count = WordAfter(block, "Feature Count: ");
    EXPECT_FALSE(name.empty() || count.empty()) << block;
    layers[name] = {count.empty() ? -1 : std::stoi(count), block};
    at = next;
  }
  return layers;
}

class GeodataAppTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new std::string(MakeTempDir("geodata"));
    const testing::CommandResult r =
        RunBoresight("calibrate --dataset=" + kCampaign + " --out=" + *scratch_ + "/cal");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*scratch_);
    delete scratch_;
  }
  static std::string Calibration() { return *scratch_ + "/cal/calibration.csv"; }
  static std::string* scratch_;
};
std::string* GeodataAppTest::scratch_ = nullptr;

TEST_F(GeodataAppTest, GdaltransformOnTheRpcReproducesTheSingleImageLocation) {
  const std::string s = *scratch_;
  testing::CommandResult r =
      RunBoresight("georef --dataset=" + kCampaign + " --calibration=" + Calibration() +
                   " --method=single --single_solver=closed_form --out=" + s + "/geo");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunBoresight("rpc --dataset=" + kCampaign + " --calibration=" + Calibration() +
                   " --out=" + s + "/rpc_only");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;  // every fit <= 0.01 px
  EXPECT_NE(ReadFile(s + "/rpc_only/report.md").find("| I01 | "), std::string::npos);
  const auto camera = ReadRows(kCampaign + "/camera.csv").at(0);
  // The sidecar beside a blank image of the sensor's size, as GDAL expects it.
  std::map<std::string, bool> images;
  for (const auto& row : ReadRows(kCampaign + "/images.csv")) {
    const std::string id = row.at("image_id");
    ASSERT_TRUE(std::filesystem::exists(s + "/geo/rpc/" + id + "_RPC.TXT")) << id;
    RunTool("gdal_create -q -of GTiff -outsize " + camera.at("cols") + " " +
            camera.at("rows") + " -bands 1 -ot Byte " + s + "/rpc_only/rpc/" + id +
            ".tif");
    images[id] = true;
  }
  std::map<std::string, std::map<std::string, std::string>> first_observation;
  for (const auto& o : ReadRows(kCampaign + "/observations.csv"))
    first_observation.emplace(o.at("point_id"), o);
  int compared = 0;
  for (const auto& object : ReadRows(s + "/geo/objects.csv")) {
    if (object.at("located") != "1") continue;
    const auto& o = first_observation.at(object.at("point_id"));
    const std::string tif = s + "/rpc_only/rpc/" + o.at("image_id") + ".tif";
    const double lat = std::stod(object.at("lat_deg")),
                 lon = std::stod(object.at("lon_deg"));
    const double h = std::stod(object.at("height_used_m"));
    // GDAL's pixel/line: the tool's col/row + 0.5 (its raster corner convention).
    const double pixel = std::stod(o.at("col_px")) + 0.5,
                 line = std::stod(o.at("row_px")) + 0.5;
    // Pixel -> ground at the height georef used, GDAL's iteration run to 1e-9 px (its
    // default stops within 0.1 px): within 1 mm (the fit's error, 1e-8 px here, is
    // ~1e-7 m; what is left is gdaltransform's printed digits).
    char input[128];
    std::snprintf(input, sizeof(input), "%.6f %.6f", pixel, line);
    const std::vector<double> ground =
        Numbers(RunTool("echo '" + std::string(input) +
                        "' | gdaltransform -rpc -to RPC_HEIGHT=" + std::to_string(h) +
                        " -to RPC_PIXEL_ERROR_THRESHOLD=1e-9 " + tif));
    ASSERT_EQ(ground.size(), 3u);
    EXPECT_NEAR((ground[1] - lat) * kDeg * kEarthRadius, 0.0, 1e-3)
        << object.at("point_id");
    EXPECT_NEAR((ground[0] - lon) * kDeg * kEarthRadius * std::cos(lat * kDeg), 0.0, 1e-3)
        << object.at("point_id");
    // Ground -> pixel is the RPC itself (no iteration): within the 0.01 px bound.
    std::snprintf(input, sizeof(input), "%.12f %.12f %.6f", lon, lat, h);
    const std::vector<double> px = Numbers(
        RunTool("echo '" + std::string(input) + "' | gdaltransform -i -rpc " + tif));
    ASSERT_EQ(px.size(), 3u);
    EXPECT_NEAR(px[0], pixel, 0.01) << object.at("point_id");
    EXPECT_NEAR(px[1], line, 0.01) << object.at("point_id");
    ++compared;
  }
  EXPECT_EQ(compared, 17);  // the campaign's 16 objects and its check point
}

TEST_F(GeodataAppTest, OgrinfoReadsEveryLayerWithItsCountsAndSystem) {
  const std::string s = *scratch_;
  const testing::CommandResult r =
      RunBoresight("georef --dataset=" + kCampaign + " --calibration=" + Calibration() +
                   " --out=" + s + "/geo_gpkg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int located = 0, with_sd = 0, checks = 0;
  std::map<std::string, std::string> check_row;
  for (const auto& object : ReadRows(s + "/geo_gpkg/objects.csv")) {
    if (object.at("located") != "1") continue;
    ++located;
    with_sd += !object.at("sd_e_m").empty();
    if (!object.at("err_e_m").empty()) {
      ++checks;
      check_row = object;
    }
  }
  ASSERT_EQ(checks, 1);
  const auto layers = Layers(s + "/geo_gpkg/objects.gpkg");
  ASSERT_EQ(layers.size(), 4u);
  EXPECT_EQ(layers.at("objects").first, located);
  EXPECT_EQ(layers.at("error_ellipses_95").first, with_sd);
  EXPECT_EQ(layers.at("footprints").first, 2);  // two images
  std::string check_layer;
  for (const auto& [name, layer] : layers)
    if (name.rfind("check_errors_x", 0) == 0) check_layer = name;
  ASSERT_FALSE(check_layer.empty());
  EXPECT_EQ(layers.at(check_layer).first, 1);
  for (const auto& [name, layer] : layers)
    EXPECT_NE(layer.second.find("ID[\"EPSG\",4326]"), std::string::npos) << name;
  // The footprints: each image's outer pixel corners on the ellipsoid (georef's height
  // source here), in the order (0, 0), (cols, 0), (cols, rows), (0, rows) of GDAL's
  // raster coordinates, where gdaltransform -rpc at height 0 puts them (1 mm).
  const auto camera = ReadRows(kCampaign + "/camera.csv").at(0);
  const std::string prints = RunTool("ogrinfo -ro -q " + s +
                                     "/geo_gpkg/objects.gpkg footprints | grep -E "
                                     "'image_id|surface|POLYGON'");
  std::istringstream lines(prints);
  std::string image;
  int footprints = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("image_id (String) = ") != std::string::npos) {
      image = line.substr(line.find("= ") + 2);
      continue;
    }
    if (line.find("surface (String) = ") != std::string::npos) {
      EXPECT_EQ(line.substr(line.find("= ") + 2), "ellipsoid");
      continue;
    }
    std::string ring = line.substr(line.find("((") + 2);
    for (char& c : ring)
      if (c == ',' || c == ')') c = ' ';
    const std::vector<double> v = Numbers(ring);
    ASSERT_EQ(v.size(), 10u) << line;  // four corners, closed
    const std::string tif = s + "/geo_gpkg/rpc/" + image + ".tif";
    RunTool("gdal_create -q -of GTiff -outsize " + camera.at("cols") + " " +
            camera.at("rows") + " -bands 1 -ot Byte " + tif);
    const std::string c = camera.at("cols"), r = camera.at("rows");
    const std::vector<double> g =
        Numbers(RunTool("printf '0 0\n" + c + " 0\n" + c + " " + r + "\n0 " + r +
                        "\n' | gdaltransform -rpc -to RPC_HEIGHT=0 -to "
                        "RPC_PIXEL_ERROR_THRESHOLD=1e-9 " +
                        tif));
    ASSERT_EQ(g.size(), 12u);
    for (int k = 0; k < 4; ++k) {
      const double lat = v[2 * k + 1];
      EXPECT_NEAR((g[3 * k] - v[2 * k]) * kDeg * kEarthRadius * std::cos(lat * kDeg), 0.0,
                  1e-3)
          << image << " corner " << k;
      EXPECT_NEAR((g[3 * k + 1] - lat) * kDeg * kEarthRadius, 0.0, 1e-3)
          << image << " corner " << k;
    }
    ++footprints;
  }
  EXPECT_EQ(footprints, 2);

  // The line: from the catalogue position (points.csv) to it + scale x the error.
  const double scale = std::stod(check_layer.substr(14));
  std::map<std::string, std::string> catalogue;
  for (const auto& p : ReadRows(kCampaign + "/points.csv"))
    if (p.at("point_id") == check_row.at("point_id")) catalogue = p;
  ASSERT_FALSE(catalogue.empty());
  const std::string wkt = RunTool("ogrinfo -ro -q " + s + "/geo_gpkg/objects.gpkg " +
                                  check_layer + " | grep LINESTRING");
  std::string numbers = wkt.substr(wkt.find('(') + 1);
  for (char& c : numbers)
    if (c == ',' || c == ')') c = ' ';
  const std::vector<double> v = Numbers(numbers);
  ASSERT_EQ(v.size(), 4u) << wkt;
  const double lat0 = std::stod(catalogue.at("lat_deg")),
               lon0 = std::stod(catalogue.at("lon_deg"));
  EXPECT_NEAR(v[0], lon0, 1e-9);
  EXPECT_NEAR(v[1], lat0, 1e-9);
  const double east = (v[2] - v[0]) * kDeg * kEarthRadius * std::cos(lat0 * kDeg);
  const double north = (v[3] - v[1]) * kDeg * kEarthRadius;
  // A sphere's metres per degree against the ellipsoid's: 0.5 % at 50 deg.
  EXPECT_NEAR(east, scale * std::stod(check_row.at("err_e_m")),
              5e-3 * scale *
                  std::hypot(std::stod(check_row.at("err_e_m")),
                             std::stod(check_row.at("err_n_m"))));
  EXPECT_NEAR(north, scale * std::stod(check_row.at("err_n_m")),
              5e-3 * scale *
                  std::hypot(std::stod(check_row.at("err_e_m")),
                             std::stod(check_row.at("err_n_m"))));
}

TEST_F(GeodataAppTest, OutputCrsDatasetWritesCrsTxtsSystem) {
  const std::string s = *scratch_;
  MakeCrsTwin(kCampaign, "EPSG:32636+5773", s + "/utm");
  const testing::CommandResult r =
      RunBoresight("georef --dataset=" + s + "/utm --calibration=" + Calibration() +
                   " --output_crs=dataset --out=" + s + "/geo_utm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto layers = Layers(s + "/geo_utm/objects.gpkg");
  ASSERT_EQ(layers.size(), 4u);
  for (const auto& [name, layer] : layers) {
    EXPECT_NE(layer.second.find("WGS 84 / UTM zone 36N"), std::string::npos) << name;
    EXPECT_NE(layer.second.find("EGM96 height"), std::string::npos) << name;
  }
  // The points' geometry is objects.csv's x_crs, y_crs, h_crs (PROJ both ways).
  const std::string dump = RunTool(
      "ogrinfo -ro -q " + s + "/geo_utm/objects.gpkg objects | grep -E 'id \\(|POINT'");
  std::map<std::string, std::vector<double>> geometry;
  std::istringstream in(dump);
  std::string id;
  for (std::string line; std::getline(in, line);) {
    if (line.find("id (String) = ") != std::string::npos)
      id = line.substr(line.find("= ") + 2);
    else if (line.find("POINT") != std::string::npos)
      geometry[id] = Numbers(line.substr(line.find('(') + 1));
  }
  int compared = 0;
  for (const auto& object : ReadRows(s + "/geo_utm/objects.csv")) {
    if (object.at("located") != "1") continue;
    const std::vector<double>& g = geometry.at(object.at("point_id"));
    ASSERT_EQ(g.size(), 3u) << object.at("point_id");
    EXPECT_NEAR(g[0], std::stod(object.at("x_crs")), 1e-3);
    EXPECT_NEAR(g[1], std::stod(object.at("y_crs")), 1e-3);
    EXPECT_NEAR(g[2], std::stod(object.at("h_crs")), 1e-3);
    ++compared;
  }
  EXPECT_EQ(compared, 17);
}

// adjust's RPCs are its adjusted cameras: gdaltransform -i takes each object's adjusted
// position to the pixel the adjustment predicts for it (the measured pixel + its
// residual in residuals.csv), within 1e-3 px (2e-10 px found); the measured poses'
// RPC (boresight rpc with adjust's calibration.csv) misses it by 1.07 px on this set.
TEST_F(GeodataAppTest, AdjustsRpcsAreItsAdjustedCameras) {
  const std::string s = *scratch_;
  const testing::CommandResult r =
      RunBoresight("adjust --dataset=" + kCampaign + " --nocompare --out=" + s + "/adj");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto layers = Layers(s + "/adj/objects.gpkg");
  EXPECT_EQ(layers.size(), 4u);
  EXPECT_EQ(layers.at("footprints").first, 2);
  EXPECT_NE(ReadFile(s + "/adj/report.md").find("adjusted attitude and position"),
            std::string::npos);
  const auto camera = ReadRows(kCampaign + "/camera.csv").at(0);
  for (const char* id : {"I01", "I02"}) {
    ASSERT_TRUE(std::filesystem::exists(s + "/adj/rpc/" + std::string(id) + "_RPC.TXT"));
    RunTool("gdal_create -q -of GTiff -outsize " + camera.at("cols") + " " +
            camera.at("rows") + " -bands 1 -ot Byte " + s + "/adj/rpc/" + id + ".tif");
  }
  std::map<std::string, std::map<std::string, std::string>> objects;
  for (const auto& o : ReadRows(s + "/adj/objects.csv")) objects[o.at("point_id")] = o;
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::string>>
      measured;
  for (const auto& o : ReadRows(kCampaign + "/observations.csv"))
    measured[{o.at("image_id"), o.at("point_id")}] = o;
  int compared = 0;
  for (const auto& res : ReadRows(s + "/adj/residuals.csv")) {
    const auto object = objects.find(res.at("point_id"));
    if (object == objects.end() || object->second.at("role") != "object") continue;
    const auto& o = measured.at({res.at("image_id"), res.at("point_id")});
    char input[128];
    std::snprintf(input, sizeof(input), "%s %s %s", object->second.at("lon_deg").c_str(),
                  object->second.at("lat_deg").c_str(), object->second.at("h_m").c_str());
    const std::vector<double> px =
        Numbers(RunTool("echo '" + std::string(input) + "' | gdaltransform -i -rpc " + s +
                        "/adj/rpc/" + res.at("image_id") + ".tif"));
    ASSERT_EQ(px.size(), 3u);
    EXPECT_NEAR(px[0] - 0.5, std::stod(o.at("col_px")) + std::stod(res.at("res_col_px")),
                1e-3)
        << res.at("image_id") << " " << res.at("point_id");
    EXPECT_NEAR(px[1] - 0.5, std::stod(o.at("row_px")) + std::stod(res.at("res_row_px")),
                1e-3)
        << res.at("image_id") << " " << res.at("point_id");
    ++compared;
  }
  EXPECT_EQ(compared, 32);  // 16 objects in two images
}

}  // namespace
}  // namespace boresight
