// popen for the tools; points.csv rewritten line by line (the columns of the good sets:
// point_id, role, lat_deg, lon_deg, h_m, then the sigmas).
#include "tests/io/gis_tools.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/io/test_dirs.h"

namespace boresight::io::testing {

std::string RunTool(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return "";
  }
  std::string out;
  char buf[4096];
  for (size_t n; (n = std::fread(buf, 1, sizeof(buf), pipe)) > 0;) out.append(buf, n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << " failed:\n"
                                                             << out;
  return out;
}

std::vector<Triple> Cs2cs(const std::string& from, const std::string& to,
                          const std::vector<Triple>& rows) {
  const std::string input = (std::filesystem::temp_directory_path() /
                             ("boresight_cs2cs_" + std::to_string(::getpid()) + ".txt"))
                                .string();
  {
    std::ofstream in(input);
    in.precision(17);
    for (const Triple& r : rows) in << r[0] << " " << r[1] << " " << r[2] << "\n";
  }
  std::istringstream out(RunTool("cs2cs -f %.9f " + from + " " + to + " < " + input));
  std::filesystem::remove(input);
  std::vector<Triple> result;
  for (Triple t; out >> t[0] >> t[1] >> t[2];) result.push_back(t);
  EXPECT_EQ(result.size(), rows.size()) << "cs2cs " << from << " " << to;
  return result;
}

namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

}  // namespace

void MakeCrsTwin(const std::string& wgs84_dir, const std::string& crs,
                 const std::string& dest) {
  namespace fs = std::filesystem;
  fs::copy(wgs84_dir, dest, fs::copy_options::recursive);
  std::istringstream in(ReadWholeFile(wgs84_dir + "/points.csv"));
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);
  ASSERT_EQ(line, "point_id,role,lat_deg,lon_deg,h_m,sigma_e_m,sigma_n_m,sigma_u_m");
  std::vector<Triple> llh;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    rows.push_back(Split(line));
    ASSERT_EQ(rows.back().size(), 8u) << line;
    if (!rows.back()[2].empty())
      llh.push_back({std::stod(rows.back()[2]), std::stod(rows.back()[3]),
                     std::stod(rows.back()[4])});
  }
  const std::vector<Triple> xyh = Cs2cs("EPSG:4979", crs, llh);
  ASSERT_EQ(xyh.size(), llh.size());
  std::ostringstream out;
  out.precision(17);
  out << "point_id,role,x_crs,y_crs,h_crs,sigma_e_m,sigma_n_m,sigma_u_m\n";
  size_t k = 0;
  for (const std::vector<std::string>& r : rows) {
    out << r[0] << "," << r[1] << ",";
    if (r[2].empty()) {
      out << ",,";
    } else {
      out << xyh[k][0] << "," << xyh[k][1] << "," << xyh[k][2];
      ++k;
    }
    out << "," << r[5] << "," << r[6] << "," << r[7] << "\n";
  }
  WriteWholeFile(dest + "/points.csv", out.str());
  WriteWholeFile(dest + "/crs.txt", crs + "\n");
}

}  // namespace boresight::io::testing
