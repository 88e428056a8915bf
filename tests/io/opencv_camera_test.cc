// io/opencv_camera: the files OpenCV 4.6 wrote (tests/data/opencv/, README.md there) read
// as cv::FileStorage meant them; OpenCV's projection, written out here and as
// cv2.projectPoints computed it, reproduced by our camera model (the convention mapping
// of docs/camera-import.md); exact round trips through camera.csv's own reader; our
// output byte for byte what cv2 was checked to read; one-line refusals.
#include "io/opencv_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "ba/model/camera_model.h"
#include "io/image_set_io.h"
#include "io/number_format.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {

const std::string kDir = testing::DataDir() + "/opencv";

// The numbers make_opencv_files.py gave cv2 (a Python float literal is the same double
// as the C++ one); the pitch its README imports them with.
constexpr int kWidth = 2048, kHeight = 1536;
constexpr double kFx = 2456.7891234567891;
constexpr double kCx = 1023.4567890123457, kCy = 767.89012345678901;
constexpr double kK1 = -0.081234567890123457, kK2 = 0.015678901234567890,
                 kP1 = 2.3456789012345679e-4, kP2 = -1.2345678901234568e-4,
                 kK3 = -0.0012345678901234568;
constexpr double kPixelM = 3.45e-6;

OpenCvCamera Read(const std::string& name) {
  OpenCvCamera camera;
  std::string error;
  EXPECT_TRUE(ReadOpenCvCamera(kDir + "/" + name, &camera, &error)) << error;
  return camera;
}

void ExpectSame(const OpenCvCamera& a, const OpenCvCamera& b) {
  EXPECT_EQ(a.image_width, b.image_width);
  EXPECT_EQ(a.image_height, b.image_height);
  EXPECT_EQ(a.f_px, b.f_px);
  EXPECT_EQ(a.cx_px, b.cx_px);
  EXPECT_EQ(a.cy_px, b.cy_px);
  EXPECT_EQ(a.distortion.k1, b.distortion.k1);
  EXPECT_EQ(a.distortion.k2, b.distortion.k2);
  EXPECT_EQ(a.distortion.k3, b.distortion.k3);
  EXPECT_EQ(a.distortion.p1, b.distortion.p1);
  EXPECT_EQ(a.distortion.p2, b.distortion.p2);
}

OpenCvCamera Expected() {
  OpenCvCamera c;
  c.image_width = kWidth;
  c.image_height = kHeight;
  c.f_px = kFx;
  c.cx_px = kCx;
  c.cy_px = kCy;
  c.distortion.k1 = kK1;
  c.distortion.k2 = kK2;
  c.distortion.k3 = kK3;
  c.distortion.p1 = kP1;
  c.distortion.p2 = kP2;
  return c;
}

TEST(OpenCvCameraTest, ReadsTheYamlAndJsonOpenCvWrote) {
  // Bit for bit: cv2 printed 17 significant digits, the parsers round correctly.
  ExpectSame(Read("calibration.yaml"), Expected());
  ExpectSame(Read("calibration.json"), Expected());
}

TEST(OpenCvCameraTest, FourTermsAreK3ZeroAndZeroExtraTermsAreAccepted) {
  OpenCvCamera four = Expected();
  four.distortion.k3 = 0.0;
  ExpectSame(Read("four_terms.yaml"), four);
  ExpectSame(Read("fourteen_terms_zero.json"), Expected());
}

// OpenCV's projection of a point P = (X, Y, Z) of its camera frame (x right, y down, z
// forward), written out as in OpenCV's documentation of calib3d.
Eigen::Vector2d OpenCvProject(const Eigen::Vector3d& p) {
  const double x = p.x() / p.z(), y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + kK1 * r2 + kK2 * r2 * r2 + kK3 * r2 * r2 * r2;
  const double xd = x * radial + 2.0 * kP1 * x * y + kP2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + kP1 * (r2 + 2.0 * y * y) + 2.0 * kP2 * x * y;
  return {kFx * xd + kCx, kFx * yd + kCy};
}

struct Projection {
  Eigen::Vector3d point;
  Eigen::Vector2d pixel;  // cv2.projectPoints
};

std::vector<Projection> OpenCvProjections() {
  std::vector<Projection> rows;
  std::istringstream in(testing::ReadWholeFile(kDir + "/projections.csv"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    Projection p;
    std::istringstream fields(line);
    char comma;
    fields >> p.point.x() >> comma >> p.point.y() >> comma >> p.point.z() >> comma >>
        p.pixel.x() >> comma >> p.pixel.y();
    EXPECT_TRUE(fields) << line;
    rows.push_back(p);
  }
  return rows;
}

TEST(OpenCvCameraTest, OurProjectionIsOpenCvs) {
  const Camera camera = CameraFromOpenCv(Read("calibration.yaml"), kPixelM);
  const std::vector<Projection> rows = OpenCvProjections();
  ASSERT_EQ(rows.size(), 75u);
  for (const Projection& r : rows) {
    const Eigen::Vector3d& p = r.point;
    // K from OpenCV's C: a half turn about the first axis (docs/camera-import.md).
    const Eigen::Vector3d d_k(p.x(), -p.y(), -p.z());
    // Our normalised coordinates are OpenCV's x, y, to the bit.
    EXPECT_EQ(-d_k.x() / d_k.z(), p.x() / p.z());
    EXPECT_EQ(d_k.y() / d_k.z(), p.y() / p.z());
    Eigen::Vector2d ours;
    ASSERT_TRUE(ProjectToPixel(camera, camera.focal_m, d_k, &ours));
    // 1e-9 px: both are a few double operations on numbers below 3000 px (1e-12 px
    // rounding); a convention slip (a flipped axis, p1/p2 swapped, a half pixel) is
    // 1e-3 px or more at these points.
    const Eigen::Vector2d written_out = OpenCvProject(p);
    EXPECT_NEAR(ours.x(), written_out.x(), 1e-9) << p.transpose();
    EXPECT_NEAR(ours.y(), written_out.y(), 1e-9) << p.transpose();
    EXPECT_NEAR(ours.x(), r.pixel.x(), 1e-9) << p.transpose();
    EXPECT_NEAR(ours.y(), r.pixel.y(), 1e-9) << p.transpose();
    // And back: OpenCV's pixel gives the point's direction (Undistort to 1e-14).
    Eigen::Vector3d ray;
    std::string error;
    ASSERT_TRUE(
        RayInCamera(camera, camera.focal_m, r.pixel.x(), r.pixel.y(), &ray, &error))
        << error;
    EXPECT_LT(ray.normalized().cross(d_k.normalized()).norm(), 1e-12) << p.transpose();
  }
}

TEST(OpenCvCameraTest, RoundTripThroughCameraCsvIsExact) {
  const OpenCvCamera opencv = Read("calibration.yaml");
  Camera camera = CameraFromOpenCv(opencv, kPixelM);
  camera.id = "CAM1";
  std::string text, error;
  ASSERT_TRUE(CameraCsvText({camera}, "camera.csv", &text, &error)) << error;
  testing::ScratchDir scratch("opencv_round_trip");
  const std::string path = scratch.path() + "/camera.csv";
  testing::WriteWholeFile(path, text);
  std::vector<Camera> read;
  ASSERT_TRUE(ReadCameraCsv(path, &read, &error)) << error;
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].focal_m, camera.focal_m);
  const OpenCvCamera back =
      OpenCvFromCamera(read[0], read[0].focal_m, InteriorOf(read[0]));
  ExpectSame(back, opencv);
  // Through the text forms too: 17 significant digits read back to the bit.
  for (const OpenCvFormat format : {OpenCvFormat::kYaml, OpenCvFormat::kJson}) {
    OpenCvCamera again;
    ASSERT_TRUE(ParseOpenCvCamera(OpenCvCameraText(back, format), "mem", &again, &error))
        << error;
    ExpectSame(again, opencv);
  }
}

TEST(OpenCvCameraTest, WrittenCameraCsvIsReadAsPartOfAWholeSet) {
  // CAM1 of tests/data/good replaced by the imported camera: ReadImageSet reads it.
  testing::ScratchDir scratch("opencv_whole_set");
  const std::string dir = scratch.path() + "/set";
  std::filesystem::copy(testing::DataDir() + "/good", dir,
                        std::filesystem::copy_options::recursive);
  std::vector<Camera> cameras;
  std::string error, text;
  ASSERT_TRUE(ReadCameraCsv(dir + "/camera.csv", &cameras, &error)) << error;
  ASSERT_EQ(cameras[0].id, "CAM1");
  Camera imported = CameraFromOpenCv(Read("calibration.json"), kPixelM);
  imported.id = "CAM1";
  imported.q_ek = cameras[0].q_ek;
  imported.sigma_cx_px = 2.0;
  imported.sigma_k1 = 0.005;
  cameras[0] = imported;
  ASSERT_TRUE(CameraCsvText(cameras, dir + "/camera.csv", &text, &error)) << error;
  testing::WriteWholeFile(dir + "/camera.csv", text);
  // The imported sensor is 2048 x 1536: the good set's measurements beyond it (up to a
  // tenth of its side) are dropped, as the reader refuses them.
  std::istringstream in(testing::ReadWholeFile(dir + "/observations.csv"));
  std::string kept, line;
  while (std::getline(in, line)) {
    double col = 0.0, row = 0.0;
    if (std::sscanf(line.c_str(), "%*[^,],%*[^,],%lf,%lf", &col, &row) == 2 &&
        (col > 1.1 * kWidth || row > kHeight + 0.1 * kWidth))
      continue;
    kept += line + "\n";
  }
  testing::WriteWholeFile(dir + "/observations.csv", kept);
  ImageSet set;
  ASSERT_TRUE(ReadImageSet(dir, &set, &error)) << error;
  const Camera& c = set.cameras[0];
  EXPECT_EQ(c.focal_m, imported.focal_m);
  EXPECT_EQ(c.cols, kWidth);
  EXPECT_EQ(c.rows, kHeight);
  EXPECT_EQ(c.cx_px, kCx);
  EXPECT_EQ(c.cy_px, kCy);
  EXPECT_EQ(c.distortion.k1, kK1);
  EXPECT_EQ(c.distortion.k2, kK2);
  EXPECT_EQ(c.distortion.k3, kK3);
  EXPECT_EQ(c.distortion.p1, kP1);
  EXPECT_EQ(c.distortion.p2, kP2);
  EXPECT_EQ(c.sigma_cx_px, 2.0);
  EXPECT_EQ(c.sigma_k1, 0.005);
}

TEST(OpenCvCameraTest, WritesWhatOpenCvRead) {
  // written_by_boresight.* were read by cv2 4.6 with calibration.yaml's numbers
  // (make_opencv_files.py --check); the writer must still produce them byte for byte.
  const Camera camera = CameraFromOpenCv(Read("calibration.yaml"), kPixelM);
  const OpenCvCamera out = OpenCvFromCamera(camera, camera.focal_m, InteriorOf(camera));
  EXPECT_EQ(OpenCvCameraText(out, OpenCvFormat::kYaml),
            testing::ReadWholeFile(kDir + "/written_by_boresight.yaml"));
  EXPECT_EQ(OpenCvCameraText(out, OpenCvFormat::kJson),
            testing::ReadWholeFile(kDir + "/written_by_boresight.json"));
}

TEST(OpenCvCameraTest, FocalRoundTrip) {
  // fx -> focal_m = fx * pixel_m -> fx': within one ulp always, exact for fx of up to 15
  // significant digits, and focal_m -> fx' -> focal_m exact (docs/camera-import.md).
  std::mt19937_64 rng(20260115);
  std::uniform_real_distribution<double> fx_px(500.0, 3e5), pitch(1e-6, 2e-5);
  int exact17 = 0;
  constexpr int kRuns = 10000;
  for (int i = 0; i < kRuns; ++i) {
    Camera camera;
    camera.pixel_m = pitch(rng);
    const double fx = fx_px(rng);
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.14e", fx);  // 15 significant digits
    const double fx15 = std::stod(buf);
    for (const double f : {fx, fx15}) {
      camera.focal_m = f * camera.pixel_m;
      const double back = OpenCvFromCamera(camera, camera.focal_m, {}).f_px;
      EXPECT_LE(std::fabs(back - f), std::nextafter(f, HUGE_VAL) - f) << FormatNumber(f);
      EXPECT_EQ(back * camera.pixel_m, camera.focal_m) << FormatNumber(f);
      if (f == fx15) {
        EXPECT_EQ(back, f) << FormatNumber(f) << " " << camera.pixel_m;
      }
      if (f == fx) exact17 += back == f;
    }
  }
  // About nine in ten full-precision values come back exactly (the rest: one ulp).
  EXPECT_GT(exact17, kRuns * 8 / 10);
  // A focal_m not made from an fx (a calibrated one): back to one ulp, mostly exact.
  int exact_focal = 0;
  for (int i = 0; i < kRuns; ++i) {
    Camera camera;
    camera.pixel_m = pitch(rng);
    camera.focal_m = fx_px(rng) * 1e-5;
    const double back =
        OpenCvFromCamera(camera, camera.focal_m, {}).f_px * camera.pixel_m;
    EXPECT_LE(std::fabs(back - camera.focal_m),
              std::nextafter(camera.focal_m, HUGE_VAL) - camera.focal_m);
    exact_focal += back == camera.focal_m;
  }
  EXPECT_GT(exact_focal, kRuns * 8 / 10);
}

// --- Refusals: one line, the file (and the line YAML gives), what was expected, found.

const char kYaml[] =
    "%YAML:1.0\n"                                                   // 1
    "---\n"                                                         // 2
    "image_width: 2048\n"                                           // 3
    "image_height: 1536\n"                                          // 4
    "camera_matrix: !!opencv-matrix\n"                              // 5
    "   rows: 3\n"                                                  // 6
    "   cols: 3\n"                                                  // 7
    "   dt: d\n"                                                    // 8
    "   data: [ 2000., 0., 1000., 0., 2000., 700., 0., 0., 1. ]\n"  // 9
    "distortion_coefficients: !!opencv-matrix\n"                    // 10
    "   rows: 1\n"                                                  // 11
    "   cols: 5\n"                                                  // 12
    "   dt: d\n"                                                    // 13
    "   data: [ -0.05, 0.01, 0., 0., 0. ]\n";                       // 14

const char kJson[] = R"({
  "image_width": 2048,
  "image_height": 1536,
  "camera_matrix": { "type_id": "opencv-matrix", "rows": 3, "cols": 3, "dt": "d",
    "data": [ 2000.0, 0.0, 1000.0, 0.0, 2000.0, 700.0, 0.0, 0.0, 1.0 ] },
  "distortion_coefficients": { "type_id": "opencv-matrix", "rows": 1, "cols": 5,
    "dt": "d", "data": [ -0.05, 0.01, 0.0, 0.0, 0.0 ] }
}
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string ErrorOf(const std::string& text, const std::string& name) {
  OpenCvCamera camera;
  std::string error;
  EXPECT_FALSE(ParseOpenCvCamera(text, name, &camera, &error)) << name;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  return error;
}

TEST(OpenCvCameraTest, TheBaseFilesAreGood) {
  const std::vector<std::pair<std::string, std::string>> files = {{kYaml, "cal.yaml"},
                                                                  {kJson, "cal.json"}};
  for (const auto& [text, name] : files) {
    OpenCvCamera c;
    std::string error;
    ASSERT_TRUE(ParseOpenCvCamera(text, name, &c, &error)) << error;
    EXPECT_EQ(c.f_px, 2000.0);
    EXPECT_EQ(c.cy_px, 700.0);
    EXPECT_EQ(c.distortion.k1, -0.05);
  }
  // OpenCV 2.x wrote no `---` after its header; a header-less YAML is read too.
  OpenCvCamera c;
  std::string error;
  EXPECT_TRUE(ParseOpenCvCamera(Replace(kYaml, "---\n", ""), "old.yaml", &c, &error))
      << error;
  EXPECT_TRUE(
      ParseOpenCvCamera(Replace(kYaml, "%YAML:1.0\n", ""), "bare.yaml", &c, &error))
      << error;
  EXPECT_TRUE(
      ParseOpenCvCamera("\xEF\xBB\xBF" + std::string(kJson), "bom.json", &c, &error))
      << error;
}

TEST(OpenCvCameraTest, RefusesYamlWithTheLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Replace(kYaml, "image_height: 1536\n", ""),
       "cal.yaml: expected key image_height, found no such key"},
      {Replace(kYaml, "image_width: 2048", "image_width: 2048.5"),
       "cal.yaml:3: image_width: expected a positive integer, found '2048.5'"},
      {Replace(kYaml, "image_width: 2048", "image_width: -2"),
       "cal.yaml:3: image_width: expected a positive integer, found '-2'"},
      {Replace(Replace(kYaml, "cols: 3", "cols: 4"), "1. ]", "1., 0., 0., 0. ]"),
       "cal.yaml:5: camera_matrix: expected a 3x3 matrix, found 3x4"},
      {Replace(kYaml, "1. ]", "1., 0. ]"),
       "cal.yaml:9: camera_matrix: data: expected rows x cols = 3 x 3 = 9 numbers, found "
       "10"},
      {Replace(kYaml, "[ 2000.,", "[ abc,"),
       "cal.yaml:9: camera_matrix: data[0]: expected a number, found 'abc'"},
      {Replace(kYaml, "[ 2000.,", "[ \"2000\","),
       "cal.yaml:9: camera_matrix: data[0]: expected a number, found the string '2000'"},
      {Replace(kYaml, "1000.,", ".Inf,"),
       "cal.yaml:9: camera_matrix: data[2]: expected a finite number, found '.Inf'"},
      {Replace(kYaml, "1000.,", "1e999,"),
       "cal.yaml:9: camera_matrix: data[2]: expected a finite number, found '1e999'"},
      {Replace(kYaml, "0., 2000., 700.", "0., 2010., 700."),
       "cal.yaml:5: camera_matrix: expected fx = fy within 1e-6 relative (square pixels: "
       "a "
       "camera has one pixel pitch), found fx = 2000, fy = 2010"},
      {Replace(kYaml, "[ 2000., 0.,", "[ 2000., 0.5,"),
       "cal.yaml:9: camera_matrix: expected no skew (K[0][1] = 0 within 1e-6 fx), found "
       "K[0][1] = 0.5"},
      {Replace(kYaml, "0., 0., 1. ]", "0., 0., 2. ]"),
       "cal.yaml:9: camera_matrix: expected a pinhole matrix [fx 0 cx; 0 fy cy; 0 0 1], "
       "found K[2][2] = 2"},
      {Replace(kYaml, "[ 2000., 0., 1000., 0., 2000.", "[ -2000., 0., 1000., 0., -2000."),
       "cal.yaml:5: camera_matrix: expected fx > 0 and fy > 0, found fx = -2000, fy = "
       "-2000"},
      {Replace(kYaml, "   dt: d\n   data: [ 2000.", "   dt: 3d\n   data: [ 2000."),
       "cal.yaml:8: camera_matrix: dt: expected d or f (one channel; also u, c, w, s, "
       "i), "
       "found '3d'"},
      {Replace(kYaml, "camera_matrix: !!opencv-matrix",
               "camera_matrix: !!opencv-nd-matrix"),
       "cal.yaml:5: camera_matrix: expected the tag !!opencv-matrix, found "
       "!!opencv-nd-matrix"},
      {Replace(kYaml, "   rows: 3\n", "   rows: 3\n   sizes: [ 3, 3 ]\n"),
       "cal.yaml:5: camera_matrix: expected only rows, cols, dt and data in an "
       "opencv-matrix, found key 'sizes'"},
      {Replace(kYaml, "   rows: 3\n", ""),
       "cal.yaml:5: camera_matrix: expected key rows, found no such key"},
      {Replace(kYaml,
               "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   "
               "data: [ 2000., 0., 1000., 0., 2000., 700., 0., 0., 1. ]\n",
               "camera_matrix: [ 2000., 0., 1000. ]\n"),
       "cal.yaml:5: camera_matrix: expected an opencv-matrix (rows, cols, dt, data), "
       "found "
       "a list"},
      {Replace(kYaml, "   cols: 5\n", "   cols: 6\n") + "",
       "cal.yaml:14: distortion_coefficients: data: expected rows x cols = 1 x 6 = 6 "
       "numbers, found 5"},
      {Replace(Replace(kYaml, "   rows: 1\n   cols: 5\n", "   rows: 1\n   cols: 6\n"),
               "0., 0., 0. ]", "0., 0., 0., 0. ]"),
       "cal.yaml:10: distortion_coefficients: expected 4, 5, 8, 12 or 14 coefficients "
       "(k1 "
       "k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tauX tauY]]]]), found 6"},
      {Replace(Replace(kYaml, "   rows: 1\n   cols: 5\n", "   rows: 2\n   cols: 5\n"),
               "0., 0., 0. ]", "0., 0., 0., 0., 0., 0., 0., 0. ]"),
       "cal.yaml:10: distortion_coefficients: expected a 1xN or Nx1 matrix, found 2x5"},
      {Replace(Replace(kYaml, "   rows: 1\n   cols: 5\n", "   rows: 8\n   cols: 1\n"),
               "0., 0., 0. ]", "0., 0., 0., 0., 0.002, 0. ]"),
       "cal.yaml:14: distortion_coefficients: expected every term after k3 = 0 "
       "(boresight "
       "models k1 k2 p1 p2 k3 only: not OpenCV's rational k4 k5 k6, thin-prism s1 s2 s3 "
       "s4 "
       "or tilt tauX tauY terms), found k5 = 0.002"},
      {std::string(kYaml) + "image_width: 1024\n",
       "cal.yaml:15: expected each key once in a map, found 'image_width' again (first "
       "on "
       "line 3)"},
      {Replace(kYaml, "1. ]", "1. "),
       "cal.yaml:10: expected YAML (a file that does not start with '{' is read as "
       "YAML), "
       "found a syntax error: end of sequence flow not found"},
  };
  for (const auto& [text, expected] : cases)
    EXPECT_EQ(ErrorOf(text, "cal.yaml"), expected);
}

TEST(OpenCvCameraTest, RefusesJson) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Replace(kJson, "\"image_width\": 2048,", ""),
       "cal.json: expected key image_width, found no such key"},
      {Replace(kJson, "\"image_width\": 2048", "\"image_width\": 2048.0"),
       "cal.json: image_width: expected a positive integer, found '2048.0'"},
      {Replace(kJson, "\"rows\": 3, ", ""),
       "cal.json: camera_matrix: expected key rows, found no such key"},
      {Replace(kJson, "[ 2000.0,", "[ \"2000\","),
       "cal.json: camera_matrix: data[0]: expected a number, found the string '2000'"},
      {Replace(kJson, "[ 2000.0,", "[ null,"),
       "cal.json: camera_matrix: data[0]: expected a number, found null"},
      {Replace(kJson, "1000.0,", ".Inf,"),
       "cal.json:5: expected a finite number, found '.Inf'"},
      {Replace(kJson, "1000.0,", "1e999,"),
       "cal.json: expected JSON numbers within the range of a double, found number "
       "overflow parsing '1e999'"},
      {Replace(kJson, "\"type_id\": \"opencv-matrix\", \"rows\": 3",
               "\"type_id\": \"opencv-nd-matrix\", \"rows\": 3"),
       "cal.json: camera_matrix: type_id: expected opencv-matrix, found the string "
       "'opencv-nd-matrix'"},
      {Replace(kJson, "700.0,", "700.0,,"),
       "cal.json:5: expected JSON (the file starts with '{'), found syntax error while "
       "parsing value - unexpected ','; expected '[', '{', or a literal"},
      {Replace(kJson, "\"image_height\": 1536,",
               "\"image_height\": 1536, \"image_height\": 1,"),
       "cal.json: expected each key once in an object, found 'image_height' twice"},
  };
  for (const auto& [text, expected] : cases)
    EXPECT_EQ(ErrorOf(text, "cal.json"), expected);
}

TEST(OpenCvCameraTest, RefusesWhatIsNeitherYamlNorJson) {
  EXPECT_EQ(
      ErrorOf("<?xml version=\"1.0\"?>\n<opencv_storage>\n</opencv_storage>\n", "c.xml"),
      "c.xml:1: expected an OpenCV FileStorage file in YAML or JSON, found XML (not "
      "read here: cv::FileStorage converts it, writing a .yaml or .json)");
  EXPECT_EQ(ErrorOf("camera_id,focal_m\nCAM1,1.5\n", "camera.csv"),
            "camera.csv:1: expected an OpenCV FileStorage file (a YAML or JSON map of "
            "image_width, image_height, camera_matrix, distortion_coefficients), found "
            "'camera_id,focal_m CAM1,1.5'");
  EXPECT_EQ(ErrorOf("", "empty.yaml"),
            "empty.yaml: expected an OpenCV FileStorage file (a YAML or JSON map of "
            "image_width, image_height, camera_matrix, distortion_coefficients), found "
            "nothing");
  EXPECT_EQ(
      ErrorOf(std::string("PK\x03\x04\0\0", 6), "cal.zip"),
      "cal.zip:1: expected a text file (OpenCV FileStorage YAML or JSON), found byte "
      "0x03");
}

TEST(OpenCvCameraTest, RefusesDeepNestingWithAMessage) {
  // 100 nested maps and lists (the root one included) are walked; one more is refused
  // before the recursion that builds the tree (a JSON 100,000 deep overflowed the stack
  // before the limit). yaml-cpp stops at 500 levels itself.
  auto nested = [](int levels, bool json) {
    std::string text = json ? "" : "camera_matrix: ";
    for (int i = json ? 0 : 1; i < levels; ++i) text += json ? "{\"a\": " : "[";
    text += "1";
    for (int i = json ? 0 : 1; i < levels; ++i) text += json ? "}" : "]";
    return text + "\n";
  };
  const std::string too_deep =
      "expected at most 100 levels of nested maps and lists (a calibration has 3), found "
      "more";
  EXPECT_EQ(ErrorOf(nested(100, false), "d.yaml"),
            "d.yaml: expected key image_width, found no such key");
  EXPECT_EQ(ErrorOf(nested(101, false), "d.yaml"), "d.yaml:1: " + too_deep);
  EXPECT_EQ(ErrorOf(nested(100, true), "d.json"),
            "d.json: expected key image_width, found no such key");
  EXPECT_EQ(ErrorOf(nested(101, true), "d.json"), "d.json: " + too_deep);
  EXPECT_EQ(ErrorOf(nested(200000, true), "d.json"), "d.json: " + too_deep);
  EXPECT_EQ(ErrorOf(std::string(100000, '['), "d.yaml"),
            "d.yaml:1: " + too_deep + " than yaml-cpp parses (500 levels)");
}

// Ten levels of ten YAML aliases each: 10^10 values named in ten lines, under `key`.
std::string AliasBomb(const std::string& key) {
  std::string text = "l0: &l0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int level = 1; level <= 9; ++level) {
    // (Appended, not "l" + std::to_string(): GCC 12 warns falsely on that, -Wrestrict.)
    std::string name = "l", alias = "*l";
    name += std::to_string(level);
    alias += std::to_string(level - 1);
    text += (level == 9 ? key : name) + ": &" + name + " [";
    for (int i = 0; i < 10; ++i) {
      if (i > 0) text += ", ";
      text += alias;
    }
    text += "]\n";
  }
  return text;
}

TEST(OpenCvCameraTest, RefusesAliasBombsAndReadsPastOtherKeys) {
  // yaml-cpp shares aliased nodes; walking them is what would not end.
  EXPECT_EQ(ErrorOf(AliasBomb("camera_matrix"), "bomb.yaml"),
            "bomb.yaml:1: expected at most 100000 values under the four keys, found more "
            "(YAML aliases repeating nodes?)");
  // Keys other than the four are never walked: the same bomb under another key, and a
  // large list of a calibration tool's, are read past.
  std::string image_points = "image_points: [";
  for (int i = 0; i < 200000; ++i) image_points += i ? ", 1.5" : "1.5";
  image_points += "]\n";
  for (const std::string& extra : {AliasBomb("per_view"), image_points}) {
    OpenCvCamera c;
    std::string error;
    EXPECT_TRUE(ParseOpenCvCamera(std::string(kYaml) + extra, "big.yaml", &c, &error))
        << error;
  }
  std::string json = kJson;
  json.insert(1, "\"image_points\": [" +
                     image_points.substr(15, image_points.size() - 17) + "],\n");
  OpenCvCamera c;
  std::string error;
  EXPECT_TRUE(ParseOpenCvCamera(json, "big.json", &c, &error)) << error;
  // But not under the four keys.
  json = Replace(kJson, "[ 2000.0, 0.0, 1000.0, 0.0, 2000.0, 700.0, 0.0, 0.0, 1.0 ]",
                 "[" + image_points.substr(15, image_points.size() - 17) + "]");
  EXPECT_EQ(ErrorOf(json, "big.json"),
            "big.json: expected at most 100000 values under the four keys, found more");
}

TEST(OpenCvCameraTest, ParserMessagesStayOneLine) {
  // yaml-cpp names the bad escape character as it is (here its end-of-input 0x04).
  EXPECT_EQ(
      ErrorOf("\"{\\\"\\", "e.yaml"),
      "e.yaml:1: expected YAML (a file that does not start with '{' is read as YAML), "
      "found a syntax error: unknown escape character: \\x04");
}

TEST(OpenCvCameraTest, ReadRefusesWhatIsNotAFile) {
  OpenCvCamera c;
  std::string error;
  EXPECT_FALSE(ReadOpenCvCamera(kDir + "/no-such.yaml", &c, &error));
  EXPECT_EQ(error,
            kDir + "/no-such.yaml: expected an OpenCV calibration file, found nothing");
  EXPECT_FALSE(ReadOpenCvCamera(kDir, &c, &error));
  EXPECT_EQ(error, kDir + ": expected an OpenCV calibration file, found a directory");
}

}  // namespace
}  // namespace boresight::io
