// The telemetry streams of tests/data/good_telemetry: read as written, round trips exact
// (read(write(S)) == S field by field, write(read(write(S))) byte-identical), the sign
// of a quaternion on the far hemisphere flipped, pose columns allowed only empty, and
// the optional files and columns written only when the set has them.
#include "io/telemetry_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "io/image_set_io.h"
#include "tests/io/test_dirs.h"

namespace boresight::io {
namespace {
namespace fs = std::filesystem;
using testing::DataDir;
using testing::ReadWholeFile;
using testing::ScratchDir;
using testing::WriteWholeFile;

void ExpectSameQuaternion(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  EXPECT_EQ(a.w(), b.w());
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

void ExpectSameTime(const UtcTime& a, const UtcTime& b) {
  EXPECT_EQ(a.jd1, b.jd1);
  EXPECT_EQ(a.jd2, b.jd2);
}

// Every field of the streams, the cameras' clocks and the exposures, compared exactly.
void ExpectSameStreams(const ImageSet& a, const ImageSet& b) {
  ASSERT_EQ(a.cameras.size(), b.cameras.size());
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].time_offset_s, b.cameras[i].time_offset_s);
    EXPECT_EQ(a.cameras[i].sigma_time_offset_s, b.cameras[i].sigma_time_offset_s);
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) {
    EXPECT_EQ(a.images[i].id, b.images[i].id);
    EXPECT_EQ(a.images[i].camera, b.images[i].camera);
    EXPECT_EQ(a.images[i].t_utc, b.images[i].t_utc);
    ExpectSameTime(a.images[i].time, b.images[i].time);
  }
  ASSERT_EQ(a.telemetry.has_value(), b.telemetry.has_value());
  if (!a.telemetry) return;
  const Telemetry &x = *a.telemetry, &y = *b.telemetry;
  EXPECT_EQ(x.attitude.frame, y.attitude.frame);
  ASSERT_EQ(x.attitude.samples.size(), y.attitude.samples.size());
  for (size_t k = 0; k < x.attitude.samples.size(); ++k) {
    const AttitudeSample &p = x.attitude.samples[k], &q = y.attitude.samples[k];
    EXPECT_EQ(p.t_utc, q.t_utc);
    ExpectSameTime(p.time, q.time);
    ExpectSameQuaternion(p.q, q.q);
    EXPECT_EQ(p.sigma_st_arcsec, q.sigma_st_arcsec);
  }
  EXPECT_EQ(x.ephemeris.has_velocity, y.ephemeris.has_velocity);
  ASSERT_EQ(x.ephemeris.samples.size(), y.ephemeris.samples.size());
  for (size_t k = 0; k < x.ephemeris.samples.size(); ++k) {
    const EphemerisSample &p = x.ephemeris.samples[k], &q = y.ephemeris.samples[k];
    EXPECT_EQ(p.t_utc, q.t_utc);
    ExpectSameTime(p.time, q.time);
    EXPECT_EQ(p.position_m, q.position_m);
    EXPECT_EQ(p.velocity_mps, q.velocity_mps);
    EXPECT_EQ(p.sigma_pos_m, q.sigma_pos_m);
  }
  ASSERT_EQ(x.noise.has_value(), y.noise.has_value());
  if (!x.noise) return;
  EXPECT_EQ(x.noise->gm_sigma_arcsec, y.noise->gm_sigma_arcsec);
  EXPECT_EQ(x.noise->gm_tau_s, y.noise->gm_tau_s);
}

std::map<std::string, std::string> FilesOf(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = ReadWholeFile(e.path().string());
  return files;
}

// A copy of tests/data/good_telemetry in `dir`, to edit.
void CopyTelemetrySet(const std::string& dir) {
  fs::copy(DataDir() + "/good_telemetry", dir, fs::copy_options::recursive);
}

ImageSet ReadOrFail(const std::string& dir) {
  ImageSet set;
  std::string error;
  EXPECT_TRUE(ReadImageSet(dir, &set, &error)) << error;
  return set;
}

TEST(TelemetryReaderTest, ReadsTheGoodTelemetrySet) {
  const ImageSet set = ReadOrFail(DataDir() + "/good_telemetry");
  ASSERT_TRUE(set.telemetry.has_value());
  const Telemetry& t = *set.telemetry;

  EXPECT_EQ(t.attitude.frame, AttitudeFrame::kEarthFixed);
  ASSERT_EQ(t.attitude.samples.size(), 68u);         // 4 windows of 17 samples
  const AttitudeSample& a8 = t.attitude.samples[8];  // I1's exposure time
  EXPECT_EQ(a8.t_utc, "2026-06-21T10:15:03.250000Z");
  EXPECT_EQ(a8.q.w(), 0.5107884560572351);  // tests/data/good's C_JE of I1, untouched
  EXPECT_EQ(a8.q.x(), 0.488973571022674);
  EXPECT_EQ(a8.sigma_st_arcsec, Eigen::Vector3d(0.4, 0.4, 4));
  EXPECT_EQ(t.attitude.samples[17].t_utc, "2026-06-21T10:15:08.250000Z");

  EXPECT_TRUE(t.ephemeris.has_velocity);
  ASSERT_EQ(t.ephemeris.samples.size(), 31u);
  const EphemerisSample& e0 = t.ephemeris.samples[0];
  EXPECT_EQ(e0.t_utc, "2026-06-21T10:14:59.000000Z");
  EXPECT_EQ(e0.position_m, Eigen::Vector3d(7047631.968982258, 0, -84372.98470642281));
  EXPECT_EQ(e0.velocity_mps, Eigen::Vector3d(89.78221979768145, 0, 7499.462590946648));
  EXPECT_EQ(e0.sigma_pos_m, 2.0);

  ASSERT_TRUE(t.noise.has_value());
  EXPECT_EQ(t.noise->gm_sigma_arcsec, Eigen::Vector3d(1, 1, 5));
  EXPECT_EQ(t.noise->gm_tau_s, 300.0);

  EXPECT_EQ(set.cameras[0].time_offset_s, 0.012);
  EXPECT_EQ(set.cameras[0].sigma_time_offset_s, 0.002);
  EXPECT_TRUE(set.cameras[0].HasClock());
  EXPECT_FALSE(set.cameras[1].HasClock());

  // images.csv gives the exposures only; their pose fields stay at the defaults.
  ASSERT_EQ(set.images.size(), 4u);
  EXPECT_EQ(set.images[2].camera, 1);
  EXPECT_EQ(set.images[2].t_utc, "2026-06-21T10:15:17.250000Z");
  EXPECT_EQ(set.images[2].position_m, Eigen::Vector3d::Zero());
  EXPECT_EQ(set.images[2].sigma_pos_m, 0.0);
  EXPECT_EQ(set.images[2].sigma_st_arcsec, Eigen::Vector3d::Zero());
  EXPECT_EQ(set.observations.size(), 8u);
}

TEST(TelemetryReaderTest, SetsWithoutStreamsHaveNone) {
  const ImageSet set = ReadOrFail(DataDir() + "/good");
  EXPECT_FALSE(set.telemetry.has_value());
  EXPECT_FALSE(set.cameras[0].HasClock());
}

TEST(TelemetryReaderTest, AttitudeNoiseIsOptional) {
  ScratchDir scratch("tlm_no_noise");
  const std::string dir = scratch.path() + "/set";
  CopyTelemetrySet(dir);
  fs::remove(dir + "/attitude_noise.csv");
  const ImageSet set = ReadOrFail(dir);
  ASSERT_TRUE(set.telemetry.has_value());
  EXPECT_FALSE(set.telemetry->noise.has_value());
}

// q and -q are one rotation: a sample on the far side of the previous one is flipped
// onto its hemisphere, and the flip carries on to the samples after it.
TEST(TelemetryReaderTest, FlipsASampleOnTheFarHemisphere) {
  ScratchDir scratch("tlm_flip");
  const std::string path = scratch.path() + "/attitude.csv";
  WriteWholeFile(path,
                 "t_utc,qw_ie,qx_ie,qy_ie,qz_ie,sigma_st1_arcsec,sigma_st2_arcsec,"
                 "sigma_st3_arcsec\n"
                 "2026-06-21T10:15:00Z,0.6,0.8,0,0,1,1,1\n"
                 "2026-06-21T10:15:01Z,-0.6,-0.8,-0,-0,1,1,1\n"  // the same rotation
                 "2026-06-21T10:15:02Z,-0.8,-0.6,0,0,1,1,1\n"    // near the flipped one
                 "2026-06-21T10:15:03Z,0,0,0.6,0.8,1,1,1\n");    // dot 0: kept as is
  AttitudeStream stream;
  std::string error;
  ASSERT_TRUE(ReadAttitudeCsv(path, EopTable(), &stream, &error)) << error;
  ASSERT_EQ(stream.samples.size(), 4u);
  EXPECT_EQ(stream.frame, AttitudeFrame::kInertial);
  ExpectSameQuaternion(stream.samples[0].q, Eigen::Quaterniond(0.6, 0.8, 0, 0));
  ExpectSameQuaternion(stream.samples[1].q, Eigen::Quaterniond(0.6, 0.8, 0, 0));
  ExpectSameQuaternion(stream.samples[2].q, Eigen::Quaterniond(0.8, 0.6, 0, 0));
  ExpectSameQuaternion(stream.samples[3].q, Eigen::Quaterniond(0, 0, 0.6, 0.8));
  EXPECT_GT(stream.samples[1].q.w(), 0.0);

  // The flipped signs are what is written, so a second read flips nothing.
  const std::string written = scratch.path() + "/written.csv";
  ASSERT_TRUE(WriteAttitudeCsv(stream, written, &error)) << error;
  EXPECT_EQ(ReadWholeFile(written),
            "t_utc,qw_ie,qx_ie,qy_ie,qz_ie,sigma_st1_arcsec,sigma_st2_arcsec,"
            "sigma_st3_arcsec\n"
            "2026-06-21T10:15:00Z,0.6,0.8,0,0,1,1,1\n"
            "2026-06-21T10:15:01Z,0.6,0.8,0,0,1,1,1\n"
            "2026-06-21T10:15:02Z,0.8,0.6,-0,-0,1,1,1\n"
            "2026-06-21T10:15:03Z,0,0,0.6,0.8,1,1,1\n");
}

TEST(TelemetryReaderTest, AcceptsEmptyPoseColumnsWithStreams) {
  ScratchDir scratch("tlm_empty_pose");
  const std::string dir = scratch.path() + "/set";
  CopyTelemetrySet(dir);
  WriteWholeFile(dir + "/images.csv",
                 "image_id,camera_id,t_utc,x_m,y_m,z_m,sigma_pos_m,qw_ie,qx_je,"
                 "sigma_st1_arcsec\n"
                 "I1,CAM1,2026-06-21T10:15:03.250000Z,,,,,,,\n"
                 "I2,CAM1,2026-06-21T10:15:10.250000Z,,,,,,,\n"
                 "I3,CAM2,2026-06-21T10:15:17.250000Z,,,,,,,\n"
                 "I4,CAM1,2026-06-21T10:15:24.250000Z,,,,,,,\n");
  const ImageSet set = ReadOrFail(dir);
  EXPECT_EQ(set.images.size(), 4u);
  EXPECT_TRUE(set.telemetry.has_value());
}

TEST(TelemetryRoundTripTest, ReadWriteIsExactAndStable) {
  ScratchDir scratch("tlm_roundtrip");
  ImageSet s0 = ReadOrFail(DataDir() + "/good_telemetry"), s1, s2;
  std::string error;
  const std::string w1 = scratch.path() + "/w1", w2 = scratch.path() + "/w2";
  fs::create_directory(w1);
  fs::create_directory(w2);
  ASSERT_TRUE(WriteImageSet(s0, w1, &error)) << error;
  ASSERT_TRUE(ReadImageSet(w1, &s1, &error)) << error;
  ExpectSameStreams(s0, s1);
  ASSERT_TRUE(WriteImageSet(s1, w2, &error)) << error;
  ASSERT_TRUE(ReadImageSet(w2, &s2, &error)) << error;
  ExpectSameStreams(s1, s2);
  const auto files = FilesOf(w1);
  EXPECT_EQ(files, FilesOf(w2));
  for (const char* name : {"attitude.csv", "ephemeris.csv", "attitude_noise.csv"})
    EXPECT_EQ(files.count(name), 1u) << name;

  const std::string images = files.at("images.csv");
  EXPECT_EQ(images.substr(0, images.find('\n')), "image_id,camera_id,t_utc");
  const std::string camera = files.at("camera.csv");
  EXPECT_EQ(camera.substr(0, camera.find('\n')),
            "camera_id,focal_m,pixel_m,cols,rows,cx_px,cy_px,qw_ek,qx_ek,qy_ek,qz_ek,"
            "sigma_focal_rel,time_offset_s,sigma_time_offset_s");
  EXPECT_EQ(ReadWholeFile(w1 + "/attitude_noise.csv"),
            "gm_sigma1_arcsec,gm_sigma2_arcsec,gm_sigma3_arcsec,gm_tau_s\n1,1,5,300\n");
  // The fixture's data lines are written as the writer writes them.
  const std::string source = ReadWholeFile(DataDir() + "/good_telemetry/ephemeris.csv");
  EXPECT_EQ(files.at("ephemeris.csv"), source.substr(source.find('\n') + 1));
}

TEST(TelemetryRoundTripTest, AwkwardValuesSurvive) {
  ImageSet set = ReadOrFail(DataDir() + "/good_telemetry");
  Telemetry& t = *set.telemetry;
  t.attitude.frame = AttitudeFrame::kInertial;
  t.attitude.samples[3].q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  t.attitude.samples[3].sigma_st_arcsec.x() = 0.1 + 0.2;
  t.ephemeris.has_velocity = false;  // the velocities are then neither written nor read
  for (EphemerisSample& e : t.ephemeris.samples) e.velocity_mps = Eigen::Vector3d::Zero();
  t.ephemeris.samples[5].position_m.x() = std::nextafter(7e6, 8e6);
  t.ephemeris.samples[6].t_utc = "";  // written from the parsed time
  t.noise->gm_tau_s = 1e-300;
  set.cameras[1].time_offset_s = -1.0 / 3.0;
  set.eop = EopTable();  // the inertial samples need no table to be read back
  ScratchDir scratch("tlm_awkward");
  std::string error;
  ASSERT_TRUE(WriteImageSet(set, scratch.path(), &error)) << error;
  ImageSet back;
  ASSERT_TRUE(ReadImageSet(scratch.path(), &back, &error)) << error;
  t.ephemeris.samples[6].t_utc = "2026-06-21T10:15:05.000000000Z";
  ExpectSameStreams(set, back);
  const std::string attitude = ReadWholeFile(scratch.path() + "/attitude.csv");
  EXPECT_EQ(attitude.substr(0, attitude.find('\n')),
            "t_utc,qw_ie,qx_ie,qy_ie,qz_ie,sigma_st1_arcsec,sigma_st2_arcsec,"
            "sigma_st3_arcsec");
  const std::string ephemeris = ReadWholeFile(scratch.path() + "/ephemeris.csv");
  EXPECT_EQ(ephemeris.substr(0, ephemeris.find('\n')), "t_utc,x_m,y_m,z_m,sigma_pos_m");
}

TEST(TelemetryWriterTest, SetsWithoutClockOrStreamsKeepTheirColumns) {
  ImageSet set = ReadOrFail(DataDir() + "/good");
  ScratchDir scratch("tlm_old_set");
  std::string error;
  ASSERT_TRUE(WriteImageSet(set, scratch.path(), &error)) << error;
  const std::string camera = ReadWholeFile(scratch.path() + "/camera.csv");
  EXPECT_EQ(camera.substr(0, camera.find('\n')),
            "camera_id,focal_m,pixel_m,cols,rows,cx_px,cy_px,qw_ek,qx_ek,qy_ek,qz_ek,"
            "sigma_focal_rel");
  for (const char* name : {"attitude.csv", "ephemeris.csv", "attitude_noise.csv"})
    EXPECT_FALSE(fs::exists(scratch.path() + "/" + name)) << name;
}

TEST(TelemetryWriterTest, RefusesWhatCouldNotBeReadBack) {
  ImageSet set = ReadOrFail(DataDir() + "/good_telemetry");
  set.telemetry->ephemeris.samples[2].sigma_pos_m = std::nan("");
  ScratchDir scratch("tlm_refuse");
  std::string error;
  EXPECT_FALSE(WriteImageSet(set, scratch.path(), &error));
  EXPECT_EQ(error, scratch.path() +
                       "/ephemeris.csv: row 3: column sigma_pos_m: expected a "
                       "finite number, found nan");
}

}  // namespace
}  // namespace boresight::io
