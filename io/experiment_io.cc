// Experiment files (see experiment_io.h). Numbers in runs.csv and summary.csv are the
// shortest round-trip decimals of io/number_format.h; reports round for reading only.
#include "io/experiment_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ba/model/units.h"
#include "io/csv_table.h"
#include "io/csv_writer.h"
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

bool ReadPaperTable(const std::string& path, std::map<std::string, PaperRow>* rows,
                    std::string* error) {
  rows->clear();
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
  CsvWriter out("runs.csv", RunsColumns());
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
    out.EndRow();
  }
  return out.content();
}

bool ReadRunsCsv(const std::string& path, const std::vector<std::string>& row_names,
                 std::vector<RunRecord>* records, std::string* error) {
  CsvTable table;
  const CsvSchema schema{"runs.csv", RunsColumns(), {}};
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
    if (!rec.ok) {  // as RunRecord holds them: zero errors for a failed run
      rec.fuzzy_rad = rec.iterated_rad = rec.ceres_rad = Eigen::Vector3d::Zero();
    } else if (!rec.fuzzy_rad.allFinite() || !rec.iterated_rad.allFinite() ||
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

std::string Ratios(const Eigen::Vector3d& v) {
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
    const bool crlb = s.has_crlb && !Budget(report);
    auto eff = [&](const Eigen::Vector3d& e) {
      return crlb ? std::optional<Eigen::Vector3d>(e) : std::nullopt;
    };
    if (report.paper[k]) {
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

std::string MarkdownTable(const ExperimentReport& r) {
  std::ostringstream md;
  const bool budget = Budget(r);
  md << "## " << r.title << ": residual boresight angles after calibration, arcsec\n\n";
  md << r.runs << " runs per row, seed " << r.seed << ", error sources: " << r.error_source
     << ". Each cell: sd of t1 / t2 / t3 over the runs (sample sd). Residual = "
        "theta_true - theta_estimated.\n\n";
  md << "| row | N_L | paper | fuzzy observer (N_L) | iterated LS (N_L) | Ceres full LS | "
        "CRLB | runs ok/failed |\n|---|---|---|---|---|---|---|---|\n";
  for (size_t k = 0; k < r.row_names.size(); ++k) {
    const RowSummary& s = r.summaries[k];
    std::string paper = "-";
    if (budget && r.paper_budget_sd_arcsec) paper = FormatTriple(*r.paper_budget_sd_arcsec);
    else if (!budget && r.paper[k]) paper = FormatTriple(r.paper[k]->sd_arcsec);
    md << "| " << r.row_names[k] << " | " << r.n_l[k] << " | " << paper << " | "
       << FormatTriple(s.fuzzy.sd_rad * kRadToArcsec) << " | "
       << FormatTriple(s.iterated.sd_rad * kRadToArcsec) << " | "
       << FormatTriple(s.ceres.sd_rad * kRadToArcsec) << " | "
       << (s.has_crlb && !budget ? FormatTriple(s.crlb_sd_rad * kRadToArcsec) : "-") << " | "
       << s.n << "/" << s.failed << " |\n";
  }
  if (budget) {
    md << "\nError budget: only the named source is on; the weights of every solver are "
          "those of the full scenario. The paper's column is its one budget figure for "
          "Table 1 conditions (sd of t3 only where it gives only that); no bound is shown "
          "because the bound describes all sources together.\n";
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
    md << "\n### Consistency: efficiency = CRLB sd / Monte-Carlo sd (t1 / t2 / t3), NEES "
          "of Ceres' covariance\n\n"
          "| row | fuzzy | iterated LS | Ceres | Ceres reported sd / MC sd | NEES mean "
          "[95 % interval] | Ceres within 10 % of the bound |\n"
          "|---|---|---|---|---|---|---|\n";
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
      md << (s.n_nees > 0 ? Ratios(s.ceres_reported_sd_rad.cwiseQuotient(s.ceres.sd_rad))
                          : std::string("-"))
         << " | " << nees << " | "
         << (!s.has_crlb ? "no bound" : s.flagged ? "**no**: " + s.reason : "yes") << " |\n";
    }
  }
  md << "\nSolvers: fuzzy observer = our reconstruction of the paper's fuzzy state observer "
        "(gain kalman, P carried over passes; shared/paper/fuzzy-observer.md), N_L passes; "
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
    if (r.paper[k]) j << ", \"paper_sd_arcsec\": " << JsonVector(r.paper[k]->sd_arcsec, 1.0);
    j << ", \"fuzzy\": " << JsonSolver(s.fuzzy) << ", \"iterated\": " << JsonSolver(s.iterated)
      << ", \"ceres\": " << JsonSolver(s.ceres);
    if (s.has_crlb)
      j << ", \"crlb_sd_arcsec\": " << JsonVector(s.crlb_sd_rad, kRadToArcsec)
        << ", \"efficiency_ceres\": " << JsonVector(s.efficiency_ceres, 1.0);
    j << ", \"nees_mean\": " << JsonNumber(s.nees_mean) << ", \"nees_interval\": ["
      << JsonNumber(s.nees_lo) << ", " << JsonNumber(s.nees_hi) << "]"
      << ", \"flagged\": " << (s.flagged ? "true" : "false")
      << ", \"reason\": " << JsonString(s.reason) << "}";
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
                                   : (r.paper[k] ? r.paper[k]->sd_arcsec[2] : NAN);
    d << k + 1 << " " << r.row_names[k] << " " << r.n_l[k] << " " << v(paper) << " "
      << v(s.fuzzy.sd_rad[2] * kRadToArcsec) << " " << v(s.iterated.sd_rad[2] * kRadToArcsec)
      << " " << v(s.ceres.sd_rad[2] * kRadToArcsec) << " "
      << v(s.has_crlb && !Budget(r) ? s.crlb_sd_rad[2] * kRadToArcsec : NAN) << "\n";
  }
  return d.str();
}

std::string PlotScript(const ExperimentReport& r) {
  std::ostringstream g;
  g << "# gnuplot script: sd of t3 per row of " << r.title << " (run: gnuplot t3_sd.gp)\n"
    << "set terminal png size 960,560\nset output 't3_sd.png'\n"
    << "set datafile missing '?'\nset logscale y\nset grid\nset key outside right\n"
    << "set title '" << r.title << ": sd of t3 after calibration (" << r.runs
    << " runs, errors " << r.error_source << ")'\n"
    << "set xlabel 'row (N_L)'\nset ylabel 'sd of t3, arcsec'\nset xrange [0.5:"
    << r.row_names.size() + 0.5 << "]\n"
    << "plot 't3_sd.dat' using 1:4:xtic(stringcolumn(2).' ('.stringcolumn(3).')') with "
       "linespoints pt 7 title 'paper', \\\n"
    << "     '' using 1:5 with linespoints pt 5 title 'fuzzy observer', \\\n"
    << "     '' using 1:6 with linespoints pt 9 title 'iterated LS', \\\n"
    << "     '' using 1:7 with linespoints pt 11 title 'Ceres full LS', \\\n"
    << "     '' using 1:8 with lines dt 2 lw 2 title 'CRLB'\n";
  return g.str();
}

}  // namespace boresight::io
