// Reads the nodes, finds the distinct latitudes and longitudes, checks that they form
// a regular grid with every node once, and fills the row-major height array.
#include "io/terrain_io.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "ba/model/units.h"
#include "io/csv_table.h"
#include "io/field_readers.h"

namespace boresight::io {
namespace {

constexpr double kTolDeg = 1e-9;

// Distinct values (within kTolDeg) in ascending order.
std::vector<double> Distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || x - out.back() > kTolDeg) out.push_back(x);
  return out;
}

int IndexOf(const std::vector<double>& axis, double x) {
  const auto it = std::lower_bound(axis.begin(), axis.end(), x - kTolDeg);
  return static_cast<int>(it - axis.begin());
}

bool Regular(const std::vector<double>& axis, const std::string& path, const char* name,
             std::string* error) {
  if (axis.size() < 2) {
    *error = path + ": expected at least 2 distinct " + name + " values, found " +
             std::to_string(axis.size());
    return false;
  }
  const double step = (axis.back() - axis.front()) / (axis.size() - 1);
  for (size_t i = 0; i < axis.size(); ++i)
    if (std::fabs(axis[i] - (axis.front() + i * step)) > 1e3 * kTolDeg) {
      *error = path + ": expected " + name + " values on a regular grid (step " +
               std::to_string(step) + " deg), found " + std::to_string(axis[i]);
      return false;
    }
  return true;
}

}  // namespace

bool ReadTerrainGrid(const std::string& path, TerrainGrid* grid, std::string* error) {
  CsvSchema schema{"terrain grid", {"lat_deg", "lon_deg", "h_m"}, {}};
  CsvTable table;
  if (!table.Read(path, schema, error)) return false;
  struct Node {
    double lat, lon, h;
    int line;
  };
  std::vector<Node> nodes;
  for (const CsvRow& row : table.rows()) {
    Node n{0, 0, 0, row.line()};
    if (!ReadLatitudeDeg(row, "lat_deg", &n.lat, error) ||
        !ReadLongitudeDeg(row, "lon_deg", &n.lon, error) ||
        !row.Number("h_m", NumberRule::kAny, &n.h, error))
      return false;
    nodes.push_back(n);
  }
  std::vector<double> lats, lons;
  for (const Node& n : nodes) {
    lats.push_back(n.lat);
    lons.push_back(n.lon);
  }
  const std::vector<double> lat_axis = Distinct(lats), lon_axis = Distinct(lons);
  if (!Regular(lat_axis, path, "latitude", error) ||
      !Regular(lon_axis, path, "longitude", error))
    return false;
  const int n_lat = static_cast<int>(lat_axis.size()),
            n_lon = static_cast<int>(lon_axis.size());
  // A few rows can span a huge rectangle (N rows on a diagonal: N x N nodes); refuse
  // before allocating it, or a 300 kB file exhausts memory.
  const size_t n_nodes = static_cast<size_t>(n_lat) * n_lon;
  if (n_nodes > 16 * nodes.size()) {
    *error = path + ": expected the " + std::to_string(n_lat) + " x " +
             std::to_string(n_lon) + " = " + std::to_string(n_nodes) +
             " nodes of a regular grid, found " + std::to_string(nodes.size()) + " rows";
    return false;
  }
  std::vector<int> line_of(n_nodes, 0);
  TerrainGrid g;
  g.n_lat = n_lat;
  g.n_lon = n_lon;
  g.lat0_rad = lat_axis.front() * kDegToRad;
  g.lon0_rad = lon_axis.front() * kDegToRad;
  g.dlat_rad = (lat_axis.back() - lat_axis.front()) / (n_lat - 1) * kDegToRad;
  g.dlon_rad = (lon_axis.back() - lon_axis.front()) / (n_lon - 1) * kDegToRad;
  g.heights_m.assign(line_of.size(), 0.0);
  for (const Node& n : nodes) {
    const size_t idx =
        static_cast<size_t>(IndexOf(lat_axis, n.lat)) * n_lon + IndexOf(lon_axis, n.lon);
    if (line_of[idx] != 0) {
      *error = path + ":" + std::to_string(n.line) +
               ": expected each grid node once, found lat " + std::to_string(n.lat) +
               ", lon " + std::to_string(n.lon) + " again (first on line " +
               std::to_string(line_of[idx]) + ")";
      return false;
    }
    line_of[idx] = n.line;
    g.heights_m[idx] = n.h;
  }
  for (size_t i = 0; i < line_of.size(); ++i)
    if (line_of[i] == 0) {
      *error = path + ": expected a node at lat " + std::to_string(lat_axis[i / n_lon]) +
               ", lon " + std::to_string(lon_axis[i % n_lon]) + " deg (the grid is " +
               std::to_string(n_lat) + " x " + std::to_string(n_lon) + "), found none";
      return false;
    }
  *grid = g;
  return true;
}

}  // namespace boresight::io
