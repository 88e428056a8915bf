// Reading the good set, exact round trips (read(write(S)) == S field by field,
// write(read(write(S))) byte-identical) and the writer's refusal of unwritable values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
namespace fs = std::filesystem;
using testing::DataDir;
using testing::ReadWholeFile;
using testing::ScratchDir;

void ExpectQuaternionEq(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  EXPECT_EQ(a.w(), b.w());
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

// Every field, compared exactly (doubles with ==).
void ExpectSameSet(const ImageSet& a, const ImageSet& b) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    const Camera &x = a.cameras[i], &y = b.cameras[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.focal_m, y.focal_m);
    EXPECT_EQ(x.pixel_m, y.pixel_m);
    EXPECT_EQ(x.cols, y.cols);
    EXPECT_EQ(x.rows, y.rows);
    EXPECT_EQ(x.cx_px, y.cx_px);
    EXPECT_EQ(x.cy_px, y.cy_px);
    ExpectQuaternionEq(x.q_ek, y.q_ek);
    EXPECT_EQ(x.sigma_focal_rel, y.sigma_focal_rel);
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    const Image &x = a.images[i], &y = b.images[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.camera_id, y.camera_id);
    EXPECT_EQ(x.camera, y.camera);
    EXPECT_EQ(x.t_utc, y.t_utc);
    EXPECT_EQ(x.time.jd1, y.time.jd1);
    EXPECT_EQ(x.time.jd2, y.time.jd2);
    EXPECT_EQ(x.position_m, y.position_m);
    EXPECT_EQ(x.sigma_pos_m, y.sigma_pos_m);
    EXPECT_EQ(x.attitude_frame, y.attitude_frame);
    ExpectQuaternionEq(x.q_attitude, y.q_attitude);
    EXPECT_EQ(x.sigma_st_arcsec, y.sigma_st_arcsec);
  }
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    const Point &x = a.points[i], &y = b.points[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.has_position, y.has_position);
    EXPECT_EQ(x.lat_deg, y.lat_deg);
    EXPECT_EQ(x.lon_deg, y.lon_deg);
    EXPECT_EQ(x.h_m, y.h_m);
    EXPECT_EQ(x.sigma_e_m, y.sigma_e_m);
    EXPECT_EQ(x.sigma_n_m, y.sigma_n_m);
    EXPECT_EQ(x.sigma_u_m, y.sigma_u_m);
  }
  ASSERT_EQ(a.observations.size(), b.observations.size());
  for (size_t i = 0; i < a.observations.size(); ++i) {
    const Observation &x = a.observations[i], &y = b.observations[i];
    EXPECT_EQ(x.image_id, y.image_id);
    EXPECT_EQ(x.point_id, y.point_id);
    EXPECT_EQ(x.image, y.image);
    EXPECT_EQ(x.point, y.point);
    EXPECT_EQ(x.col_px, y.col_px);
    EXPECT_EQ(x.row_px, y.row_px);
    EXPECT_EQ(x.sigma_px, y.sigma_px);
  }
  ASSERT_EQ(a.eop.rows().size(), b.eop.rows().size());
  for (size_t i = 0; i < a.eop.rows().size(); ++i) {
    const EopRow &x = a.eop.rows()[i], &y = b.eop.rows()[i];
    EXPECT_EQ(x.date, y.date);
    EXPECT_EQ(x.mjd, y.mjd);
    EXPECT_EQ(x.ut1_utc_s, y.ut1_utc_s);
    EXPECT_EQ(x.xp_arcsec, y.xp_arcsec);
    EXPECT_EQ(x.yp_arcsec, y.yp_arcsec);
  }
  ASSERT_EQ(a.truth.has_value(), b.truth.has_value());
  if (!a.truth) return;
  ASSERT_EQ(a.truth->cameras.size(), b.truth->cameras.size());
  for (size_t i = 0; i < a.truth->cameras.size(); ++i) {
    const auto &x = a.truth->cameras[i], &y = b.truth->cameras[i];
    EXPECT_EQ(x.camera_id, y.camera_id);
    EXPECT_EQ(x.t1_arcsec, y.t1_arcsec);
    EXPECT_EQ(x.t2_arcsec, y.t2_arcsec);
    EXPECT_EQ(x.t3_arcsec, y.t3_arcsec);
    EXPECT_EQ(x.focal_m, y.focal_m);
  }
  ASSERT_EQ(a.truth->points.size(), b.truth->points.size());
  for (size_t i = 0; i < a.truth->points.size(); ++i) {
    const auto &x = a.truth->points[i], &y = b.truth->points[i];
    EXPECT_EQ(x.point_id, y.point_id);
    EXPECT_EQ(x.lat_deg, y.lat_deg);
    EXPECT_EQ(x.lon_deg, y.lon_deg);
    EXPECT_EQ(x.h_m, y.h_m);
  }
  ASSERT_EQ(a.truth->images.size(), b.truth->images.size());
  for (size_t i = 0; i < a.truth->images.size(); ++i) {
    const auto &x = a.truth->images[i], &y = b.truth->images[i];
    EXPECT_EQ(x.image_id, y.image_id);
    EXPECT_EQ(x.position_m, y.position_m);
    ExpectQuaternionEq(x.q_je, y.q_je);
  }
}

// Every file of a written set, by relative path, for byte comparisons.
std::map<std::string, std::string> FilesOf(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = ReadWholeFile(e.path().string());
  return files;
}

ImageSet ReadGood() {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(ReadImageSet(DataDir() + "/good", &set, &error)) << error;
  return set;
}

TEST(ImageSetReaderTest, ReadsTheGoodSet) {
  const ImageSet set = ReadGood();
  ASSERT_EQ(set.cameras.size(), 2u);
  EXPECT_EQ(set.cameras[0].id, "CAM1");
  EXPECT_EQ(set.cameras[0].pixel_m, 6.5e-06);
  EXPECT_EQ(set.cameras[0].cols, 4096);
  EXPECT_EQ(set.cameras[0].rows, 3072);
  EXPECT_EQ(set.cameras[1].sigma_focal_rel, 0.0);
  EXPECT_EQ(set.cameras[1].q_ek.z(), 0.7071067811865476);  // unit to 4 eps: untouched

  ASSERT_EQ(set.images.size(), 4u);
  const Image& i3 = set.images[2];
  EXPECT_EQ(i3.id, "I3");
  EXPECT_EQ(i3.camera, 1);
  EXPECT_EQ(i3.t_utc, "2026-06-21T10:15:17.250000Z");
  EXPECT_EQ(i3.sigma_pos_m, 2.0);  // written "+2"
  EXPECT_EQ(i3.attitude_frame, AttitudeFrame::kEarthFixed);
  EXPECT_EQ(i3.q_attitude.x(), 0.5107884560572351);
  EXPECT_EQ(i3.sigma_st_arcsec, Eigen::Vector3d(0.4, 0.4, 4));
  EXPECT_EQ(i3.position_m, Eigen::Vector3d(7048137, 0, 0));

  ASSERT_EQ(set.points.size(), 5u);
  EXPECT_EQ(set.points[2].role, PointRole::kCheck);
  EXPECT_EQ(set.points[2].sigma_e_m, 0.33);
  const Point& o1 = set.points[3];
  EXPECT_EQ(o1.role, PointRole::kObject);
  EXPECT_TRUE(o1.has_position);
  EXPECT_FALSE(o1.sigma_e_m.has_value());
  EXPECT_EQ(o1.sigma_u_m, 5.0);
  const Point& o2 = set.points[4];
  EXPECT_FALSE(o2.has_position);
  EXPECT_FALSE(o2.sigma_u_m.has_value());

  ASSERT_EQ(set.observations.size(), 8u);
  EXPECT_EQ(set.observations[7].image, 2);
  EXPECT_EQ(set.observations[7].point, 3);
  EXPECT_EQ(set.observations[3].col_px, 3090.125);

  ASSERT_EQ(set.eop.rows().size(), 3u);
  EXPECT_EQ(set.eop.rows()[0].mjd, 61211.0);  // 2026-06-20
  EXPECT_EQ(set.eop.rows()[2].date, "2026-06-22");
  EXPECT_EQ(set.eop.rows()[1].xp_arcsec, 0.1551);

  ASSERT_TRUE(set.truth.has_value());
  EXPECT_EQ(set.truth->cameras[0].t3_arcsec, 300.0);
  EXPECT_EQ(set.truth->points[4].point_id, "O2");
  EXPECT_EQ(set.truth->images[1].position_m, Eigen::Vector3d(7048136, -2, 1));
}

TEST(ImageSetReaderTest, ReadsInertialAttitudes) {
  ScratchDir scratch("inertial");
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet(DataDir() + "/good_inertial", dir);
  ImageSet set;
  std::string error;
  ASSERT_TRUE(ReadImageSet(dir, &set, &error)) << error;
  EXPECT_EQ(set.images[3].attitude_frame, AttitudeFrame::kInertial);
  EXPECT_EQ(set.images[3].q_attitude.x(), 1.0);
}

TEST(ImageSetReaderTest, EopAndTruthAreOptional) {
  ScratchDir scratch("optional");
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet("", dir);
  fs::remove(dir + "/eop.csv");
  fs::remove_all(dir + "/truth");
  ImageSet set;
  std::string error;
  ASSERT_TRUE(ReadImageSet(dir, &set, &error)) << error;
  EXPECT_TRUE(set.eop.empty());
  EXPECT_FALSE(set.truth.has_value());
}

TEST(ImageSetReaderTest, NormalisesQuaternionsWithinTolerance) {
  ScratchDir scratch("normalise");
  const std::string dir = scratch.path() + "/set";
  testing::MakeOverlaySet("", dir);
  std::string camera = ReadWholeFile(dir + "/camera.csv");
  camera.replace(camera.find(",1,0,0,0,"), 9, ",1.0000005,0,0,0,");
  testing::WriteWholeFile(dir + "/camera.csv", camera);
  ImageSet set;
  std::string error;
  ASSERT_TRUE(ReadImageSet(dir, &set, &error)) << error;
  EXPECT_EQ(set.cameras[0].q_ek.w(), 1.0);
}

TEST(ImageSetReaderTest, RejectsAMissingDirectory) {
  ImageSet set;
  std::string error;
  EXPECT_FALSE(ReadImageSet(DataDir() + "/no_such_set", &set, &error));
  EXPECT_EQ(error, DataDir() + "/no_such_set: expected an image-set directory, found nothing");
}

TEST(ImageSetRoundTripTest, ReadWriteIsExactAndStable) {
  for (const std::string& overlay : {std::string(""), DataDir() + "/good_inertial"}) {
    SCOPED_TRACE(overlay);
    ScratchDir scratch("roundtrip");
    const std::string source = scratch.path() + "/source";
    testing::MakeOverlaySet(overlay, source);
    ImageSet s0, s1, s2;
    std::string error;
    ASSERT_TRUE(ReadImageSet(source, &s0, &error)) << error;
    const std::string w1 = scratch.path() + "/w1", w2 = scratch.path() + "/w2";
    fs::create_directory(w1);
    fs::create_directory(w2);
    ASSERT_TRUE(WriteImageSet(s0, w1, &error)) << error;
    ASSERT_TRUE(ReadImageSet(w1, &s1, &error)) << error;
    ExpectSameSet(s0, s1);
    ASSERT_TRUE(WriteImageSet(s1, w2, &error)) << error;
    ASSERT_TRUE(ReadImageSet(w2, &s2, &error)) << error;
    ExpectSameSet(s1, s2);
    EXPECT_EQ(FilesOf(w1), FilesOf(w2));
  }
}

TEST(ImageSetRoundTripTest, AwkwardNumbersSurvive) {
  ImageSet set = ReadGood();
  // Values whose shortest decimal is long, tiny, huge or subnormal.
  set.observations[0].col_px = 0.1 + 0.2;
  set.observations[0].row_px = std::nextafter(1000.0, 2000.0);
  set.points[0].h_m = -1e-300;
  set.points[0].lat_deg = std::numeric_limits<double>::denorm_min();
  // A long shortest decimal at an orbit's radius (images.csv refuses a radius beyond
  // 50,000 km).
  set.images[0].position_m.x() = std::nextafter(7048137.0, 1e7);
  set.cameras[0].q_ek = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  ScratchDir scratch("awkward");
  std::string error;
  ASSERT_TRUE(WriteImageSet(set, scratch.path(), &error)) << error;
  ImageSet back;
  ASSERT_TRUE(ReadImageSet(scratch.path(), &back, &error)) << error;
  ExpectSameSet(set, back);
  EXPECT_NE(ReadWholeFile(scratch.path() + "/observations.csv").find("0.30000000000000004"),
            std::string::npos);
}

TEST(ImageSetWriterTest, WritesEarthFixedColumnsAndSkipsEmptyEop) {
  ImageSet set = ReadGood();
  set.eop = EopTable();
  set.truth.reset();
  ScratchDir scratch("writer");
  std::string error;
  ASSERT_TRUE(WriteImageSet(set, scratch.path(), &error)) << error;
  EXPECT_FALSE(fs::exists(scratch.path() + "/eop.csv"));
  EXPECT_FALSE(fs::exists(scratch.path() + "/truth"));
  const std::string images = ReadWholeFile(scratch.path() + "/images.csv");
  EXPECT_EQ(images.substr(0, images.find('\n')),
            "image_id,camera_id,t_utc,x_m,y_m,z_m,sigma_pos_m,qw_je,qx_je,qy_je,qz_je,"
            "sigma_st1_arcsec,sigma_st2_arcsec,sigma_st3_arcsec");
  EXPECT_EQ(ReadWholeFile(scratch.path() + "/points.csv"),
            "point_id,role,lat_deg,lon_deg,h_m,sigma_e_m,sigma_n_m,sigma_u_m\n"
            "C1,control,0.01,-0.005,120,1,1,1.5\n"
            "C2,control,-0.015,0.01,95.5,1,1,1.5\n"
            "K1,check,0.002,0.003,101,0.33,0.33,0.5\n"
            "O1,object,0.0051,0.0012,100,,,5\n"
            "O2,object,,,,,,\n");
}

TEST(ImageSetWriterTest, RefusesWhatCouldNotBeReadBack) {
  struct Case {
    const char* name;
    void (*spoil)(ImageSet*);
    const char* error_tail;
  };
  const Case cases[] = {
      {"comma", [](ImageSet* s) { s->points[1].id = "C,2"; },
       "points.csv: row 2: column point_id: expected text without commas (the format has "
       "no quoting), found 'C,2'"},
      {"hash", [](ImageSet* s) { s->cameras[0].id = "#1"; },
       "camera.csv: row 1: column camera_id: expected a first field not starting with '#', "
       "found '#1'"},
      {"nan", [](ImageSet* s) { s->observations[2].sigma_px = std::nan(""); },
       "observations.csv: row 3: column sigma_px: expected a finite number, found nan"},
      {"empty", [](ImageSet* s) { s->images[0].camera_id = ""; },
       "images.csv: row 1: column camera_id: expected an id, found an empty one"},
      {"mixed", [](ImageSet* s) { s->images[1].attitude_frame = AttitudeFrame::kInertial; },
       "images.csv: image 'I2': expected every image with the attitude frame of the first "
       "(one images.csv has _ie or _je columns), found a mixed set"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ImageSet set = ReadGood();
    c.spoil(&set);
    ScratchDir scratch(std::string("refuse_") + c.name);
    std::string error;
    EXPECT_FALSE(WriteImageSet(set, scratch.path(), &error));
    EXPECT_EQ(error, scratch.path() + "/" + c.error_tail);
  }
}

TEST(ImageSetWriterTest, ReportsAnUnwritableDirectory) {
  const ImageSet set = ReadGood();
  std::string error;
  EXPECT_FALSE(WriteImageSet(set, "/nonexistent_dir_for_boresight", &error));
  EXPECT_EQ(error, "/nonexistent_dir_for_boresight/camera.csv: expected a writable file, "
                   "found No such file or directory");
}

}  // namespace
}  // namespace boresight::io
