// table.md and runs.csv of a campaign series (see theta_model_series_io.h).
#include "io/theta_model_series_io.h"

#include <sstream>

#include "ba/model/units.h"
#include "io/csv_writer.h"
#include "io/number_format.h"
#include "io/text_file.h"

namespace boresight::io {
namespace {

const char* kAngle[3] = {"t1", "t2", "t3"};

std::string F(const char* fmt, double v) { return FormatWith(fmt, v); }

}  // namespace

std::string ThetaModelSeriesTable(const ThetaModelSeriesOptions& o,
                                  const ThetaModelSeriesSummary& s) {
  std::ostringstream md;
  md << "# Campaign series: --theta_model=" << ThetaModelName(o.ceres.theta_model)
     << "\n\n";
  md << s.runs << " runs (seed " << o.seed
     << ", run k on streams (seed, k)) of a campaign of " << o.campaign.passes
     << " passes over " << F("%g", o.campaign.span_days) << " days at "
     << (o.campaign.sites.empty() ? 1 : o.campaign.sites.size()) << " site(s), "
     << o.scenario.pitches_rad.size() << " images a pass; truth "
     << "--theta_model_true=" << ThetaModelName(o.scenario.theta_model_true)
     << ". Each run: simulate, calibrate with Ceres (the terms and every nuisance with "
        "its "
        "prior), and the Cramer-Rao bound of [theta0; terms] at the run's truth from the "
        "same specification. Arcsec; the rate in arcsec per day.\n\n";
  md << "| term | angle | truth | mean error | MC sd | reported sd | bound | reported / "
        "MC | "
        "MC / bound |\n|---|---|---|---|---|---|---|---|---|\n";
  const std::vector<std::string> simulated = o.scenario.theta_model_true.TermNames();
  for (size_t j = 0; j < s.terms.size(); ++j)
    for (int a = 0; a < 3; ++a) {
      const int i = static_cast<int>(3 * j) + a;
      md << "| " << s.terms[j] << " | " << kAngle[a] << " | ";
      if (j == 0) {
        md << "drawn";
      } else {
        double truth = 0.0;
        for (size_t k = 0; k < simulated.size(); ++k)
          if (simulated[k] == s.terms[j]) truth = o.scenario.theta_terms_true_rad[k][a];
        md << F("%+.4f", truth * kRadToArcsec);
      }
      if (!s.estimated[i]) {
        md << " | held | | | | | |\n";
        continue;
      }
      md << " | " << F("%+.4f", s.mean_error[i] * kRadToArcsec) << " | "
         << F("%.4f", s.mc_sd[i] * kRadToArcsec) << " | "
         << F("%.4f", s.reported_sd[i] * kRadToArcsec) << " | "
         << F("%.4f", s.bound_sd[i] * kRadToArcsec) << " | "
         << F("%.3f", s.reported_sd[i] / s.mc_sd[i]) << " | "
         << F("%.3f", s.mc_sd[i] / s.bound_sd[i]) << " |\n";
    }
  const bool consistent = s.nees_mean >= s.nees_lo99 && s.nees_mean <= s.nees_hi99;
  md << "\nNEES of the " << s.dof
     << " estimated components with the reported covariance: "
     << "mean " << F("%.3f", s.nees_mean) << ", 99 % interval of the mean ["
     << F("%.3f", s.nees_lo99) << ", " << F("%.3f", s.nees_hi99) << "]: "
     << (consistent
             ? "the reported covariance holds"
             : "**outside: the reported covariance does not describe the scatter**")
     << ".\n";
  md << "\nThe MC sd of " << s.runs << " runs is itself uncertain by about "
     << F("%.1f", 100.0 / std::sqrt(2.0 * (s.runs - 1))) << " % (one sd).\n";
  if (o.model_choice) {
    md << "\nModel choice (likelihood-ratio test of the nested models at level "
       << F("%g", o.alpha) << "): ";
    bool first = true;
    for (const auto& [name, count] : s.picked) {
      md << (first ? "" : ", ") << name << " " << count << " of " << s.runs << " ("
         << F("%.1f", 100.0 * count / s.runs) << " %)";
      first = false;
    }
    md << ".\n";
  }
  return md.str();
}

bool WriteThetaModelRunsCsv(const ThetaModelSeriesSummary& s,
                            const std::vector<ThetaModelRun>& runs,
                            const std::string& path, std::string* error) {
  std::vector<std::string> columns{"run", "nees", "picked"};
  for (const std::string& term : s.terms)
    for (const char* a : kAngle) columns.push_back(term + "_" + a + "_error_arcsec");
  CsvWriter w("runs.csv", columns);
  for (const ThetaModelRun& r : runs) {
    w.Integer(r.run);
    w.Number(r.nees);
    if (r.picked.empty())
      w.Empty();
    else
      w.Id(r.picked);
    for (int i = 0; i < r.error.size(); ++i) w.Number(r.error[i] * kRadToArcsec);
    w.EndRow();
  }
  if (!w.ok()) {
    *error = w.error();
    return false;
  }
  return WriteTextFile(path, w.content(), error);
}

}  // namespace boresight::io
