// Experiment files (see experiment_io.h). Numbers in runs.csv and summary.csv are the
// shortest round-trip decimals of io/number_format.h; reports round for reading only.
#include "io/experiment_io.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ba/model/units.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
#include "io/gnuplot_runner.h"
#include "io/number_format.h"

namespace boresight::io {
namespace {

std::string Sanitised(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c == ',' || c == '"' || static_cast<unsigned char>(c) < 0x20) c = ' ';
  return out;
}

std::optional<double> Finite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

const char* kAxes[3] = {"1", "2", "3"};

std::vector<std::string> RunsColumns() {
  std::vector<std::string> c = {"row", "run", "status"};
  for (const char* s : {"fuzzy", "iterated", "ceres"})
    for (const char* a : kAxes) c.push_back(std::string(s) + "_e" + a + "_rad");
  for (const char* a : kAxes) c.push_back(std::string("ceres_var") + a + "_rad2");
  c.push_back("ceres_nees");
  for (const char* a : kAxes) c.push_back(std::string("crlb_var") + a + "_rad2");
  c.push_back("failure");
  return c;
}

// runs.csv's interior columns (a set whose camera has interior priors): per parameter
// Ceres' error, its reported variance and the bound's, then the NEES.
const char* const kInteriorNames[7] = {"cx_px", "cy_px", "k1", "k2", "k3", "p1", "p2"};
std::vector<std::string> InteriorRunsColumns() {
  std::vector<std::string> c;
  for (const char* prefix : {"ceres_e_", "ceres_var_", "crlb_var_"})
    for (const char* p : kInteriorNames) c.push_back(std::string(prefix) + p);
  c.push_back("interior_nees");
  return c;
}

std::string Cell(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

// table.md's interior-orientation section: per row, per estimated parameter, the
// Monte-Carlo sd against the bound and the reported sd, and the NEES.
void InteriorMarkdown(const ExperimentReport& r, std::ostringstream& md) {
  bool any = false;
  for (const RowSummary& s : r.summaries) any |= s.interior.has_value();
  if (!any) return;
  md << "\n### Interior orientation (Ceres): Monte-Carlo sd / Cramer-Rao sd / reported "
        "sd, principal point in px, coefficients unitless\n\n| row | runs |";
  for (const char* p : kInteriorNames) md << " " << p << " |";
  md << " NEES mean (95 % interval) |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const std::optional<InteriorSeries>& in = r.summaries[k].interior;
    if (!in) continue;
    md << "| " << r.row_names[k] << " | " << in->n << " |";
    for (int j = 0; j < 7; ++j)
      md << " " << (std::isfinite(in->mean[j])
                        ? Cell(in->sd[j]) + " / " + Cell(in->crlb_sd[j]) + " / " +
                              Cell(in->reported_sd[j])
                        : std::string("held"))
         << " |";
    md << " " << Cell(in->nees_mean, 4) << " (" << Cell(in->nees_lo, 4) << " - "
       << Cell(in->nees_hi, 4) << ", " << in->dof << " parameters) |\n";
  }
  md << "\nThe fuzzy observer and the iterated least squares are the paper's pinhole "
        "models: with lens distortion they are not run ('-').\n";
}

}  // namespace

bool ReadRowsFile(const std::string& path, std::vector<RowSpec>* rows, std::string* error) {
  rows->clear();
  std::ifstream in(path);
  if (!in) {
    *error = path + ": expected a rows file, found nothing readable";
    return false;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    std::istringstream words(line);
    RowSpec row;
    row.line = number;
    std::string n_l;
    if (!(words >> row.name)) continue;  // blank or comment
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (!(words >> n_l)) {
      *error = where + "expected 'NAME N_L [--flag=value ...]', found only '" + row.name + "'";
      return false;
    }
    char* end = nullptr;
    const long v = std::strtol(n_l.c_str(), &end, 10);
    if (end != n_l.c_str() + n_l.size() || v < 1 || v > 1000000) {
      *error = where + "expected N_L as an integer >= 1, found '" + n_l + "'";
      return false;
    }
    row.n_l = static_cast<int>(v);
    for (std::string flag; words >> flag;) {
      if (flag.rfind("--", 0) != 0 || flag.find('=') == std::string::npos) {
        *error = where + "expected a flag --name=value, found '" + flag + "'";
        return false;
      }
      row.flags.push_back(flag);
    }
    for (const RowSpec& other : *rows)
      if (other.name == row.name) {
        *error = where + "expected a new row name, found '" + row.name + "' again (line " +
                 std::to_string(other.line) + ")";
        return false;
      }
    rows->push_back(row);
  }
  if (rows->empty()) {
    *error = path + ": expected at least one row, found none";
    return false;
  }
  return true;
}

namespace {

// Whether the header of a CSV file (its first line that is not a # comment) names
// `column`: the two kinds of paper table have disjoint required columns.
bool HeaderHas(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) {
      if (!f.empty() && f.back() == '\r') f.pop_back();
      if (f == column) return true;
    }
    return false;
  }
  return false;
}

const char* kXyz[3] = {"x", "y", "z"};

bool ReadGeorefPaperTable(const std::string& path, std::map<std::string, PaperRow>* rows,
                          std::string* error) {
  CsvTable table;
  CsvSchema schema{"paper table", {"row"}, {}};
  for (const char* a : kXyz)
    for (const char* e : {"_min_m", "_max_m"}) {
      schema.required.push_back(std::string("s") + a + e);
      schema.optional.push_back(std::string("m") + a + e);
    }
  schema.optional.insert(schema.optional.end(), {"pitch_deg", "pitch1_deg", "pitch2_deg"});
  if (!table.Read(path, schema, error)) return false;
  const bool means = table.Has("mx_min_m");
  for (const CsvRow& r : table.rows()) {
    std::string name;
    PaperRow p;
    p.georef = true;
    if (!r.Id("row", &name, error)) return false;
    Eigen::Vector3d m_lo = Eigen::Vector3d::Constant(NAN), m_hi = m_lo;
    for (int i = 0; i < 3; ++i) {
      // An empty cell is one the paper's print cut off (Table 3 row 1, sy max).
      auto read = [&](const std::string& column, double* v) {
        std::optional<double> x;
        if (!r.OptionalNumber(column, NumberRule::kNonNegative, &x, error)) return false;
        *v = x ? *x : NAN;
        return true;
      };
      const std::string a = kXyz[i];
      if (!read("s" + a + "_min_m", &p.sd_min_m[i]) || !read("s" + a + "_max_m", &p.sd_max_m[i]))
        return false;
      if (means &&
          (!read("m" + a + "_min_m", &m_lo[i]) || !read("m" + a + "_max_m", &m_hi[i])))
        return false;
    }
    if (means) {
      p.abs_mean_min_m = m_lo;
      p.abs_mean_max_m = m_hi;
    }
    (*rows)[name] = p;
  }
  return true;
}

}  // namespace

bool ReadPaperTable(const std::string& path, std::map<std::string, PaperRow>* rows,
                    std::string* error) {
  rows->clear();
  if (HeaderHas(path, "sx_min_m")) return ReadGeorefPaperTable(path, rows, error);
  CsvTable table;
  const CsvSchema schema{"paper table",
                         {"row", "sigma1_arcsec", "sigma2_arcsec", "sigma3_arcsec"},
                         {"n_l", "m1_arcsec", "m2_arcsec", "m3_arcsec"}};
  if (!table.Read(path, schema, error)) return false;
  for (const CsvRow& r : table.rows()) {
    std::string name;
    PaperRow p;
    if (!r.Id("row", &name, error)) return false;
    for (int i = 0; i < 3; ++i)
      if (!r.Number(std::string("sigma") + kAxes[i] + "_arcsec", NumberRule::kNonNegative,
                    &p.sd_arcsec[i], error))
        return false;
    if (table.Has("n_l")) {
      int n = 0;
      if (!r.PositiveInt("n_l", &n, error)) return false;
      p.n_l = n;
    }
    if (table.Has("m1_arcsec")) {
      Eigen::Vector3d m;
      for (int i = 0; i < 3; ++i)
        if (!r.Number(std::string("m") + kAxes[i] + "_arcsec", NumberRule::kAny, &m[i], error))
          return false;
      p.mean_arcsec = m;
    }
    (*rows)[name] = p;
  }
  return true;
}

std::string RunsCsv(const std::vector<std::string>& row_names,
                    const std::vector<RunRecord>& records) {
  std::vector<std::string> columns = RunsColumns();
  const bool interior = std::any_of(records.begin(), records.end(),
                                    [](const RunRecord& r) { return r.has_interior; });
  if (interior) {
    const std::vector<std::string> more = InteriorRunsColumns();
    columns.insert(columns.end(), more.begin(), more.end());
  }
  CsvWriter out("runs.csv", columns);
  for (const RunRecord& r : records) {
    out.Id(row_names.at(r.row));
    out.Integer(r.run);
    out.Text(r.ok ? "ok" : "failed");
    for (const Eigen::Vector3d* v : {&r.fuzzy_rad, &r.iterated_rad, &r.ceres_rad})
      for (int i = 0; i < 3; ++i) out.OptionalNumber(r.ok ? Finite((*v)[i]) : std::nullopt);
    for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(r.ceres_var_rad2[i]));
    out.OptionalNumber(Finite(r.ceres_nees));
    for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(r.crlb_var_rad2[i]));
    out.Text(Sanitised(r.failure));
    if (interior) {
      for (const RunRecord::Vector7d* v :
           {&r.interior_error, &r.interior_var, &r.interior_crlb_var})
        for (int j = 0; j < 7; ++j) out.OptionalNumber(r.ok ? Finite((*v)[j]) : std::nullopt);
      out.OptionalNumber(Finite(r.interior_nees));
    }
    out.EndRow();
  }
  return out.content();
}

bool ReadRunsCsv(const std::string& path, const std::vector<std::string>& row_names,
                 std::vector<RunRecord>* records, std::string* error) {
  CsvTable table;
  const CsvSchema schema{"runs.csv", RunsColumns(), InteriorRunsColumns()};
  if (!table.Read(path, schema, error)) return false;
  for (const CsvRow& r : table.rows()) {
    RunRecord rec;
    std::string name;
    if (!r.Id("row", &name, error)) return false;
    rec.row = -1;
    for (size_t i = 0; i < row_names.size(); ++i)
      if (row_names[i] == name) rec.row = static_cast<int>(i);
    if (rec.row < 0) {
      *error = r.ColumnError("row", "a row of the experiment's rows file", Quote(name));
      return false;
    }
    double run = 0;
    if (!r.Number("run", NumberRule::kNonNegative, &run, error)) return false;
    rec.run = static_cast<int>(run);
    const std::string status(r.Text("status"));
    if (status != "ok" && status != "failed") {
      *error = r.ColumnError("status", "ok or failed", Quote(status));
      return false;
    }
    rec.ok = status == "ok";
    auto read3 = [&](const std::string& prefix, const std::string& suffix,
                     Eigen::Vector3d* v) {
      for (int i = 0; i < 3; ++i) {
        std::optional<double> x;
        if (!r.OptionalNumber(prefix + kAxes[i] + suffix, NumberRule::kAny, &x, error))
          return false;
        (*v)[i] = x ? *x : NAN;
      }
      return true;
    };
    if (!read3("fuzzy_e", "_rad", &rec.fuzzy_rad) ||
        !read3("iterated_e", "_rad", &rec.iterated_rad) ||
        !read3("ceres_e", "_rad", &rec.ceres_rad) ||
        !read3("ceres_var", "_rad2", &rec.ceres_var_rad2) ||
        !read3("crlb_var", "_rad2", &rec.crlb_var_rad2))
      return false;
    // The interior columns when the file has them; a record with any of them set has
    // interior orientation, and then the pinhole solvers' columns may be empty.
    if (table.Has("ceres_e_cx_px")) {
      const std::vector<std::string> names = InteriorRunsColumns();
      for (size_t c = 0; c < names.size(); ++c) {
        std::optional<double> x;
        if (!r.OptionalNumber(names[c], NumberRule::kAny, &x, error)) return false;
        const double v = x ? *x : NAN;
        if (c < 7) rec.interior_error[c] = v;
        else if (c < 14) rec.interior_var[c - 7] = v;
        else if (c < 21) rec.interior_crlb_var[c - 14] = v;
        else rec.interior_nees = v;
        rec.has_interior |= x.has_value() && c < 7;
      }
    }
    const bool pinhole_run = !rec.has_interior || rec.fuzzy_rad.allFinite();
    if (!rec.ok) {  // as RunRecord holds them: zero errors for a failed run
      rec.fuzzy_rad = rec.iterated_rad = rec.ceres_rad = Eigen::Vector3d::Zero();
    } else if ((pinhole_run && (!rec.fuzzy_rad.allFinite() || !rec.iterated_rad.allFinite())) ||
               !rec.ceres_rad.allFinite()) {
      *error = r.RowError("every error column of an ok run", "an empty field");
      return false;
    }
    std::optional<double> nees;
    if (!r.OptionalNumber("ceres_nees", NumberRule::kNonNegative, &nees, error)) return false;
    rec.ceres_nees = nees ? *nees : NAN;
    rec.failure = std::string(r.Text("failure"));
    records->push_back(rec);
  }
  const std::string objects =
      (std::filesystem::path(path).parent_path() / "objects.csv").string();
  std::error_code ec;
  if (std::filesystem::exists(objects, ec))
    return ReadObjectsCsv(objects, row_names, records, error);
  return true;
}

std::string ObjectsCsv(const std::vector<std::string>& row_names,
                       const std::vector<RunRecord>& records) {
  CsvWriter out("objects.csv",
                {"row", "run", "solver", "object", "err_x_m", "err_y_m", "err_z_m"});
  for (const RunRecord& r : records) {
    if (!r.ok) continue;
    for (const RunRecord::ObjectErrors& e : r.georef)
      for (size_t j = 0; j < e.error_m.size(); ++j) {
        out.Id(row_names.at(r.row));
        out.Integer(r.run);
        out.Id(e.solver);
        out.Integer(static_cast<int>(j) + 1);
        for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(e.error_m[j][i]));
        out.EndRow();
      }
  }
  return out.content();
}

bool ReadObjectsCsv(const std::string& path, const std::vector<std::string>& row_names,
                    std::vector<RunRecord>* records, std::string* error) {
  CsvTable table;
  const CsvSchema schema{"objects.csv",
                         {"row", "run", "solver", "object", "err_x_m", "err_y_m", "err_z_m"},
                         {}};
  if (!table.Read(path, schema, error)) return false;
  std::map<std::pair<int, int>, RunRecord*> by_key;
  for (RunRecord& r : *records) by_key[{r.row, r.run}] = &r;
  for (const CsvRow& r : table.rows()) {
    std::string name, solver;
    double run = 0, object = 0;
    if (!r.Id("row", &name, error) || !r.Number("run", NumberRule::kNonNegative, &run, error) ||
        !r.Id("solver", &solver, error) ||
        !r.Number("object", NumberRule::kPositive, &object, error))
      return false;
    int row = -1;
    for (size_t i = 0; i < row_names.size(); ++i)
      if (row_names[i] == name) row = static_cast<int>(i);
    auto it = by_key.find({row, static_cast<int>(run)});
    if (it == by_key.end() || !it->second->ok) {
      *error = r.RowError("an ok run of runs.csv", "row " + name + " run " +
                                                       std::to_string(static_cast<int>(run)));
      return false;
    }
    std::vector<RunRecord::ObjectErrors>& georef = it->second->georef;
    if (georef.empty() || georef.back().solver != solver) georef.push_back({solver, {}});
    if (static_cast<size_t>(object) != georef.back().error_m.size() + 1) {
      *error = r.ColumnError("object", "object " +
                                           std::to_string(georef.back().error_m.size() + 1),
                             std::to_string(static_cast<int>(object)));
      return false;
    }
    Eigen::Vector3d e;
    for (int i = 0; i < 3; ++i) {
      std::optional<double> x;
      if (!r.OptionalNumber(std::string("err_") + kXyz[i] + "_m", NumberRule::kAny, &x, error))
        return false;
      e[i] = x ? *x : NAN;
    }
    georef.back().error_m.push_back(e);
  }
  return true;
}

std::string FormatArcsec(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  const double a = std::abs(v);
  if (a >= 99.95) std::snprintf(buf, sizeof(buf), "%.0f", v);
  else if (a >= 9.995) std::snprintf(buf, sizeof(buf), "%.1f", v);
  else std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

std::string FormatTriple(const Eigen::Vector3d& v) {
  return FormatArcsec(v[0]) + " / " + FormatArcsec(v[1]) + " / " + FormatArcsec(v[2]);
}

namespace {

// "-" for a solver that was not run (its statistics are NaN).
// What a row changes against the flagfile: its rows-file flags (the N_L column is its
// other setting), or that it runs the flagfile as it is.
std::string RowSettings(const ExperimentReport& r, size_t k) {
  if (k >= r.row_flags.size() || r.row_flags[k].empty()) return "the flagfile's";
  std::string cell;
  std::istringstream flags(r.row_flags[k]);
  for (std::string f; flags >> f;) cell += (cell.empty() ? "`" : " `") + f + "`";
  return cell;
}

std::string Ratios(const Eigen::Vector3d& v) {
  if (!v.allFinite()) return "- / - / -";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f / %.2f / %.2f", v[0], v[1], v[2]);
  return buf;
}

bool Budget(const ExperimentReport& r) { return r.error_source != "all"; }

}  // namespace

std::string SummaryCsv(const ExperimentReport& report) {
  std::vector<std::string> columns = {"row", "n_l", "solver", "n", "failed"};
  for (const char* a : kAxes) columns.push_back(std::string("mean") + a + "_arcsec");
  for (const char* a : kAxes) columns.push_back(std::string("sd") + a + "_arcsec");
  for (const char* a : kAxes) columns.push_back(std::string("efficiency") + a);
  columns.insert(columns.end(), {"nees_mean", "nees_lo", "nees_hi", "flag"});
  CsvWriter out("summary.csv", columns);
  for (size_t k = 0; k < report.row_names.size(); ++k) {
    const RowSummary& s = report.summaries[k];
    auto row = [&](const std::string& solver, const std::optional<Eigen::Vector3d>& mean,
                   const Eigen::Vector3d& sd, const std::optional<Eigen::Vector3d>& eff,
                   bool nees) {
      out.Id(report.row_names[k]);
      out.Integer(report.n_l[k]);
      out.Text(solver);
      out.Integer(s.n);
      out.Integer(s.failed);
      for (int i = 0; i < 3; ++i)
        out.OptionalNumber(mean ? Finite((*mean)[i] * kRadToArcsec) : std::nullopt);
      for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(sd[i] * kRadToArcsec));
      for (int i = 0; i < 3; ++i) out.OptionalNumber(eff ? Finite((*eff)[i]) : std::nullopt);
      out.OptionalNumber(nees ? Finite(s.nees_mean) : std::nullopt);
      out.OptionalNumber(nees ? Finite(s.nees_lo) : std::nullopt);
      out.OptionalNumber(nees ? Finite(s.nees_hi) : std::nullopt);
      out.Text(nees && s.flagged ? Sanitised(s.reason) : "");
      out.EndRow();
    };
    const bool crlb = s.has_crlb;
    auto eff = [&](const Eigen::Vector3d& e) {
      return crlb ? std::optional<Eigen::Vector3d>(e) : std::nullopt;
    };
    if (report.paper[k] && !report.paper[k]->georef) {
      const PaperRow& p = *report.paper[k];
      std::optional<Eigen::Vector3d> mean;
      if (p.mean_arcsec) mean = *p.mean_arcsec * kArcsecToRad;
      row("paper", mean, p.sd_arcsec * kArcsecToRad, std::nullopt, false);
    }
    row("fuzzy", s.fuzzy.mean_rad, s.fuzzy.sd_rad, eff(s.efficiency_fuzzy), false);
    row("iterated", s.iterated.mean_rad, s.iterated.sd_rad, eff(s.efficiency_iterated), false);
    row("ceres", s.ceres.mean_rad, s.ceres.sd_rad, eff(s.efficiency_ceres), !Budget(report));
    if (crlb) row("crlb", std::nullopt, s.crlb_sd_rad, std::nullopt, false);
  }
  return out.content();
}

namespace {

// "lo - hi", m; "?" for a value the paper's print does not give.
std::string Range(double lo, double hi) {
  auto f = [](double v) { return std::isfinite(v) ? FormatArcsec(v) : std::string("?"); };
  if (!std::isfinite(lo) && !std::isfinite(hi)) return "-";
  return f(lo) + " - " + f(hi);
}

std::string SolverTitle(const std::string& solver) {
  if (solver == "multi") return "intersection of the lines of sight, refined with Ceres";
  if (solver == "single_ceres") return "one image on the ellipsoid, Ceres";
  if (solver == "single_fuzzy") return "one image on the ellipsoid, eqs. (4)-(5), fuzzy observer";
  return solver;
}

// The geo-referencing tables: one per solver, the sd and the |mean| per axis as the
// range over the objects, beside the paper's.
void GeorefMarkdown(const ExperimentReport& r, std::ostringstream& md) {
  std::vector<std::string> solvers;
  for (const RowSummary& s : r.summaries)
    for (const ObjectSeries& o : s.objects)
      if (std::find(solvers.begin(), solvers.end(), o.solver) == solvers.end())
        solvers.push_back(o.solver);
  if (solvers.empty()) return;
  md << "## " << r.title << ": geo-referencing errors of the objects, m\n\n"
     << r.runs << " runs per row, seed " << r.seed << ", error sources: " << r.error_source
     << ". Each cell: smallest - largest over the objects of the per-object statistic of "
        "its WGS84 geocentric X, Y, Z error (estimate - truth) over the runs. The "
        "calibration before is the fuzzy observer with the row's N_L on the row's "
        "calibration set (same seed and run: same camera).\n\n";
  md << "Rows, with what each changes against the flagfile (N_L aside):\n\n";
  for (size_t k = 0; k < r.row_names.size(); ++k)
    md << "- " << r.row_names[k] << ": " << RowSettings(r, k) << "\n";
  md << "\n";
  for (const std::string& solver : solvers) {
    for (int what = 0; what < 2; ++what) {
      md << "### " << (what == 0 ? "sd" : "|mean|") << ": " << SolverTitle(solver) << " ("
         << solver << ")\n\n| row | N_L | paper X | X | paper Y | Y | paper Z | Z | runs "
         << "ok/failed |\n|---|---|---|---|---|---|---|---|---|\n";
      for (size_t k = 0; k < r.row_names.size(); ++k) {
        const RowSummary& s = r.summaries[k];
        const ObjectSeries* o = nullptr;
        for (const ObjectSeries& x : s.objects)
          if (x.solver == solver) o = &x;
        if (o == nullptr) continue;
        const std::optional<PaperRow>& p = r.paper[k];
        const bool paper = p && p->georef && r.error_source == "all";
        md << "| " << r.row_names[k] << " | " << r.n_l[k];
        for (int i = 0; i < 3; ++i) {
          std::string paper_cell = "-", ours;
          if (what == 0) {
            if (paper) paper_cell = Range(p->sd_min_m[i], p->sd_max_m[i]);
            ours = Range(o->sd_min_m[i], o->sd_max_m[i]);
          } else {
            if (paper && p->abs_mean_min_m)
              paper_cell = Range((*p->abs_mean_min_m)[i], (*p->abs_mean_max_m)[i]);
            ours = Range(o->abs_mean_min_m[i], o->abs_mean_max_m[i]);
          }
          md << " | " << paper_cell << " | " << ours;
        }
        md << " | " << s.n << "/" << s.failed << " |\n";
      }
      md << "\n";
    }
  }
  md << "Per-object values: objects_summary.csv; every run's errors: objects.csv.\n\n";
}

}  // namespace

std::string ObjectSummaryCsv(const ExperimentReport& report) {
  std::vector<std::string> columns = {"row", "n_l", "solver", "object", "n"};
  for (const char* a : kXyz) columns.push_back(std::string("mean_") + a + "_m");
  for (const char* a : kXyz) columns.push_back(std::string("sd_") + a + "_m");
  CsvWriter out("objects_summary.csv", columns);
  for (size_t k = 0; k < report.row_names.size(); ++k)
    for (const ObjectSeries& o : report.summaries[k].objects)
      for (size_t j = 0; j < o.n.size(); ++j) {
        out.Id(report.row_names[k]);
        out.Integer(report.n_l[k]);
        out.Id(o.solver);
        out.Integer(static_cast<int>(j) + 1);
        out.Integer(o.n[j]);
        for (int i = 0; i < 3; ++i)
          out.OptionalNumber(o.n[j] > 0 ? Finite(o.mean_m[j][i]) : std::nullopt);
        for (int i = 0; i < 3; ++i) out.OptionalNumber(Finite(o.sd_m[j][i]));
        out.EndRow();
      }
  return out.content();
}

std::string MarkdownTable(const ExperimentReport& r) {
  std::ostringstream md;
  const bool budget = Budget(r);
  GeorefMarkdown(r, md);
  md << "## " << r.title << ": residual boresight angles after calibration, arcsec\n\n";
  md << r.runs << " runs per row, seed " << r.seed << ", error sources: " << r.error_source
     << ". Each cell: sd of t1 / t2 / t3 over the runs (sample sd). Residual = "
        "theta_true - theta_estimated.\n\n";
  md << "| row | settings (against the flagfile) | N_L | paper | fuzzy observer (N_L) | "
        "iterated LS (N_L) | Ceres full LS | CRLB | runs ok/failed |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const RowSummary& s = r.summaries[k];
    std::string paper = "-";
    if (budget && r.paper_budget_sd_arcsec) paper = FormatTriple(*r.paper_budget_sd_arcsec);
    else if (!budget && r.paper[k] && !r.paper[k]->georef)
      paper = FormatTriple(r.paper[k]->sd_arcsec);
    md << "| " << r.row_names[k] << " | " << RowSettings(r, k) << " | " << r.n_l[k]
       << " | " << paper << " | " << FormatTriple(s.fuzzy.sd_rad * kRadToArcsec) << " | "
       << FormatTriple(s.iterated.sd_rad * kRadToArcsec) << " | "
       << FormatTriple(s.ceres.sd_rad * kRadToArcsec) << " | "
       << (s.has_crlb ? FormatTriple(s.crlb_sd_rad * kRadToArcsec) : "-") << " | " << s.n
       << "/" << s.failed << " |\n";
  }
  if (budget) {
    md << "\nError budget: only the named source is on; the weights of every solver are "
          "those of the full scenario. The paper's column is its one budget figure for "
          "Table 1 conditions (sd of t3 only where it gives only that). The CRLB column is "
          "that source's share of the full bound, (P F_s P) with P the bound and F_s the "
          "source's information: the shares of all sources add up to the bound "
          "(linearisation has none).\n";
  }
  md << "\n### Means t1 / t2 / t3, arcsec\n\n| row | paper | fuzzy | iterated LS | Ceres |\n"
        "|---|---|---|---|---|\n";
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const RowSummary& s = r.summaries[k];
    const std::string paper = !budget && r.paper[k] && r.paper[k]->mean_arcsec
                                  ? FormatTriple(*r.paper[k]->mean_arcsec)
                                  : "-";
    md << "| " << r.row_names[k] << " | " << paper << " | "
       << FormatTriple(s.fuzzy.mean_rad * kRadToArcsec) << " | "
       << FormatTriple(s.iterated.mean_rad * kRadToArcsec) << " | "
       << FormatTriple(s.ceres.mean_rad * kRadToArcsec) << " |\n";
  }
  if (!budget) {
    // Ceres' reported sd / MC sd repeats the Ceres efficiency column whenever the
    // reported sd is the bound's to rounding (the usual case: both are the inverse
    // information, at the estimate and at the truth): shown only where it differs.
    bool reported_differs = false;
    double reported_vs_bound = 0.0;  // largest |reported sd / CRLB sd - 1|
    for (const RowSummary& s : r.summaries) {
      if (s.n_nees == 0 || !s.has_crlb) continue;
      const Eigen::Vector3d reported =
          s.ceres_reported_sd_rad.cwiseQuotient(s.ceres.sd_rad);
      if (Ratios(reported) != Ratios(s.efficiency_ceres)) reported_differs = true;
      for (int i = 0; i < 3; ++i)
        reported_vs_bound =
            std::max(reported_vs_bound,
                     std::abs(s.ceres_reported_sd_rad[i] / s.crlb_sd_rad[i] - 1.0));
    }
    const bool any_nees = std::any_of(r.summaries.begin(), r.summaries.end(),
                                      [](const RowSummary& s) { return s.n_nees > 0; });
    const bool reported_column = any_nees && reported_differs;
    md << "\n### Consistency: efficiency = CRLB sd / Monte-Carlo sd (t1 / t2 / t3), NEES "
          "of Ceres' covariance\n\n"
          "| row | fuzzy | iterated LS | Ceres |"
       << (reported_column ? " Ceres reported sd / MC sd |" : "")
       << " NEES mean [95 % interval] | Ceres efficiency within 1 ± 0.10 |\n"
       << "|---|---|---|---|" << (reported_column ? "---|" : "") << "---|---|\n";
    for (size_t k = 0; k < r.row_names.size(); ++k) {
      const RowSummary& s = r.summaries[k];
      md << "| " << r.row_names[k] << " | ";
      if (s.has_crlb) {
        md << Ratios(s.efficiency_fuzzy) << " | " << Ratios(s.efficiency_iterated) << " | "
           << Ratios(s.efficiency_ceres) << " | ";
      } else {
        md << "- | - | - | ";
      }
      char nees[96] = "-";
      if (s.n_nees > 0)
        std::snprintf(nees, sizeof(nees), "%.2f [%.2f, %.2f]%s", s.nees_mean, s.nees_lo,
                      s.nees_hi, s.nees_consistent ? "" : " outside");
      if (reported_column)
        md << (s.n_nees > 0
                   ? Ratios(s.ceres_reported_sd_rad.cwiseQuotient(s.ceres.sd_rad))
                   : std::string("-"))
           << " | ";
      md << nees << " | "
         << (!s.has_crlb         ? "no bound"
             : !s.flagged        ? "yes"
             : s.beyond_sampling ? "**no**: " + s.reason
                                 : "not resolved: " + s.reason)
         << " |\n";
    }
    md << "\nThe last column judges the Ceres column as shown: yes when every axis's "
          "efficiency is within 0.90-1.10; otherwise each axis beyond it is named with "
          "its efficiency, **no** when one of them is also outside the 95 % sampling "
          "interval of an efficiency from that many runs (1 / the interval of a sample "
          "sd over the true sd), not resolved when all of them are inside it (more runs "
          "would tell).";
    if (any_nees && !reported_column)
      md << " Ceres' reported sd / MC sd is not a column of its own: in every row it "
            "equals the Ceres efficiency as printed (the reported sd is within "
         << FormatWith("%.2g", 100.0 * reported_vs_bound)
         << " % of the bound's on every axis: both are the inverse information, at the "
            "estimate and at the truth); the NEES checks the reported covariance against "
            "the scatter.";
    md << "\n";
  }
  InteriorMarkdown(r, md);
  md << "\nSolvers: fuzzy observer = our reconstruction of the paper's fuzzy state observer "
        "(gain kalman, P carried over passes; docs/fuzzy-observer.md), N_L passes; "
        "iterated LS = the paper's least squares of eq. (1), N_L linearise-and-solve steps "
        "(N_L = 1: one linear step); Ceres = collinearity residuals with every nuisance "
        "quantity (star-tracker attitude, GPS position, marker coordinates, focal length) "
        "estimated with its prior; CRLB = inverse Fisher information of the Ceres model at "
        "the truth of each run (pixel rounding as Gaussian variance p^2/12), averaged as "
        "variances over the runs. Rows with the same scenario share their simulated runs "
        "(stream (seed, k) for run k).\n\nAssumptions of the base scenario:\n";
  for (const std::string& a : r.assumptions) md << "- " << a << "\n";
  return md.str();
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

std::string JsonVector(const Eigen::Vector3d& v, double scale) {
  std::string out = "[";
  for (int i = 0; i < 3; ++i) {
    const double x = v[i] * scale;
    out += (i ? ", " : "") + (std::isfinite(x) ? FormatNumber(x) : std::string("null"));
  }
  return out + "]";
}

std::string JsonNumber(double x) { return std::isfinite(x) ? FormatNumber(x) : "null"; }

std::string JsonSolver(const SolverStats& s) {
  return "{\"mean_arcsec\": " + JsonVector(s.mean_rad, kRadToArcsec) +
         ", \"sd_arcsec\": " + JsonVector(s.sd_rad, kRadToArcsec) + "}";
}

}  // namespace

std::string ExperimentJson(const ExperimentReport& r,
                           const std::vector<std::pair<std::string, std::string>>& flags,
                           const std::vector<std::pair<std::string, std::string>>& extra) {
  std::ostringstream j;
  j << "{\n  \"title\": " << JsonString(r.title) << ",\n  \"runs\": " << r.runs
    << ",\n  \"seed\": " << r.seed << ",\n  \"error_source\": " << JsonString(r.error_source)
    << ",\n";
  for (const auto& [key, value] : extra) j << "  " << JsonString(key) << ": " << value << ",\n";
  j << "  \"flags\": {";
  for (size_t i = 0; i < flags.size(); ++i)
    j << (i ? ",\n    " : "\n    ") << JsonString(flags[i].first) << ": "
      << JsonString(flags[i].second);
  j << "\n  },\n  \"assumptions\": [";
  for (size_t i = 0; i < r.assumptions.size(); ++i)
    j << (i ? ",\n    " : "\n    ") << JsonString(r.assumptions[i]);
  j << "\n  ],\n  \"rows\": [";
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const RowSummary& s = r.summaries[k];
    j << (k ? ",\n    {" : "\n    {") << "\"row\": " << JsonString(r.row_names[k])
      << ", \"n_l\": " << r.n_l[k] << ", \"flags\": " << JsonString(r.row_flags[k])
      << ", \"n\": " << s.n << ", \"failed\": " << s.failed;
    if (r.paper[k] && !r.paper[k]->georef)
      j << ", \"paper_sd_arcsec\": " << JsonVector(r.paper[k]->sd_arcsec, 1.0);
    j << ", \"fuzzy\": " << JsonSolver(s.fuzzy) << ", \"iterated\": " << JsonSolver(s.iterated)
      << ", \"ceres\": " << JsonSolver(s.ceres);
    if (s.has_crlb)
      j << ", \"crlb_sd_arcsec\": " << JsonVector(s.crlb_sd_rad, kRadToArcsec)
        << ", \"efficiency_ceres\": " << JsonVector(s.efficiency_ceres, 1.0);
    j << ", \"nees_mean\": " << JsonNumber(s.nees_mean) << ", \"nees_interval\": ["
      << JsonNumber(s.nees_lo) << ", " << JsonNumber(s.nees_hi) << "]"
      << ", \"flagged\": " << (s.flagged ? "true" : "false")
      << ", \"reason\": " << JsonString(s.reason);
    if (!s.objects.empty()) {
      j << ", \"georef\": [";
      for (size_t g = 0; g < s.objects.size(); ++g) {
        const ObjectSeries& o = s.objects[g];
        j << (g ? ", " : "") << "{\"solver\": " << JsonString(o.solver)
          << ", \"sd_min_m\": " << JsonVector(o.sd_min_m, 1.0)
          << ", \"sd_max_m\": " << JsonVector(o.sd_max_m, 1.0)
          << ", \"abs_mean_min_m\": " << JsonVector(o.abs_mean_min_m, 1.0)
          << ", \"abs_mean_max_m\": " << JsonVector(o.abs_mean_max_m, 1.0) << "}";
      }
      j << "]";
    }
    j << "}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

std::string PlotData(const ExperimentReport& r) {
  std::ostringstream d;
  d << "# sd of t3 (arcsec) per row: index row N_L paper fuzzy iterated ceres crlb ('?' = "
       "none)\n";
  auto v = [](double x) { return std::isfinite(x) && x > 0 ? FormatNumber(x) : "?"; };
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const RowSummary& s = r.summaries[k];
    const double paper = Budget(r) ? (r.paper_budget_sd_arcsec ? (*r.paper_budget_sd_arcsec)[2] : NAN)
                                   : (r.paper[k] && !r.paper[k]->georef ? r.paper[k]->sd_arcsec[2] : NAN);
    d << k + 1 << " " << r.row_names[k] << " " << r.n_l[k] << " " << v(paper) << " "
      << v(s.fuzzy.sd_rad[2] * kRadToArcsec) << " " << v(s.iterated.sd_rad[2] * kRadToArcsec)
      << " " << v(s.ceres.sd_rad[2] * kRadToArcsec) << " "
      << v(s.has_crlb ? s.crlb_sd_rad[2] * kRadToArcsec : NAN) << "\n";
  }
  return d.str();
}

std::string PlotScript(const ExperimentReport& r) {
  // Rows are categories, each its own scenario: points side by side within a row and
  // the bound as a bar across it, no line from one row to the next; the labels slanted
  // so that long row names do not run into each other.
  std::ostringstream g;
  g << "# gnuplot script: sd of t3 per row of " << GnuplotString(r.title)
    << " (run: gnuplot t3_sd.gp)\n"
    << "set terminal png size 1000,600\nset output 't3_sd.png'\n"
    << "set datafile missing '?'\nset logscale y\nset grid ytics mytics\n"
    << "set key outside top center horizontal\n"
    << "set title "
    << GnuplotString(r.title + ": sd of t3 after calibration (" + std::to_string(r.runs) +
                     " runs, errors " + r.error_source + ")")
    << "\n"
    << "set xlabel 'row (N_L): each row its own scenario, so no line joins them'\n"
    << "set ylabel 'sd of t3, arcsec (log scale)'\nset xrange [0.5:"
    << r.row_names.size() + 0.5 << "]\nset xtics rotate by 35 right nomirror\n"
    << "set bmargin 8\n"
    << "plot 't3_sd.dat' using ($1-0.24):4:xtic(stringcolumn(2).' "
       "('.stringcolumn(3).')') "
       "with points pt 7 ps 1.5 title 'paper', \\\n"
    << "     '' using ($1-0.08):5 with points pt 5 ps 1.3 title 'fuzzy observer', \\\n"
    << "     '' using ($1+0.08):6 with points pt 9 ps 1.5 title 'iterated LS', \\\n"
    << "     '' using ($1+0.24):7 with points pt 11 ps 1.5 title 'Ceres full LS', \\\n"
    << "     '' using 1:8:(0.4) with xerrorbars pt 0 lw 2 lc rgb 'black' "
       "title 'CRLB (bar across each row)'\n";
  return g.str();
}

}  // namespace boresight::io
