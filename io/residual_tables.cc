// Sums of squares per group, then square roots: the RMS of a group is over its used
// residuals only, so one rejected gross error does not hide the fit of the rest.
#include "io/residual_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "io/number_format.h"

namespace boresight::io {
namespace {

void Add(const ObservationResidual& r, ResidualSummary* s) {
  if (r.outlier) {
    ++s->rejected;
    return;
  }
  ++s->used;
  s->rms_col_px += r.res_col_px * r.res_col_px;  // sums until Finish
  s->rms_row_px += r.res_row_px * r.res_row_px;
  s->max_abs_px = std::max(s->max_abs_px, std::hypot(r.res_col_px, r.res_row_px));
}

void Finish(ResidualSummary* s) {
  if (s->used == 0) return;
  s->rms_col_px = std::sqrt(s->rms_col_px / s->used);
  s->rms_row_px = std::sqrt(s->rms_row_px / s->used);
}

// Streamed, not concatenated: GCC 12 warns (-Wrestrict, a false positive) on
// " " + std::to_string(...).
std::string Cells(const ResidualSummary* s, bool counts) {
  std::ostringstream out;
  if (s == nullptr) return counts ? " - | - | - | - | - |" : " - | - | - |";
  if (counts) out << " " << s->used << " | " << s->rejected << " |";
  if (s->used == 0) {
    out << " - | - | - |";
  } else {
    out << " " << FormatWith("%.4f", s->rms_col_px) << " | "
        << FormatWith("%.4f", s->rms_row_px) << " | " << FormatWith("%.4f", s->max_abs_px)
        << " |";
  }
  return out.str();
}

}  // namespace

std::vector<ResidualSummary> SummariseResiduals(const ImageSet& set,
                                                const std::vector<ObservationResidual>& r,
                                                ResidualGrouping grouping) {
  std::map<int, ResidualSummary> groups;
  for (const ObservationResidual& o : r) {
    const Observation& obs = set.observations[o.observation];
    const int index = grouping == ResidualGrouping::kImage ? obs.image : obs.point;
    ResidualSummary& s = groups[index];
    s.index = index;
    Add(o, &s);
  }
  std::vector<ResidualSummary> out;
  for (auto& [index, s] : groups) {
    Finish(&s);
    out.push_back(s);
  }
  return out;
}

ResidualSummary TotalResiduals(const std::vector<ObservationResidual>& r) {
  ResidualSummary s;
  for (const ObservationResidual& o : r) Add(o, &s);
  Finish(&s);
  return s;
}

std::string ResidualTableMarkdown(const ImageSet& set,
                                  const std::vector<ObservationResidual>& after,
                                  const std::vector<ObservationResidual>* before,
                                  ResidualGrouping grouping) {
  const bool by_image = grouping == ResidualGrouping::kImage;
  std::ostringstream md;
  md << "| " << (by_image ? "image" : "point")
     << " | observations | rejected | RMS col | RMS row | max \\|res\\|";
  if (before)
    md << " | before: observations | rejected | RMS col | RMS row | max \\|res\\|";
  md << " |\n|---|---|---|---|---|---";
  if (before) md << "|---|---|---|---|---";
  md << "|\n";
  const std::vector<ResidualSummary> a = SummariseResiduals(set, after, grouping);
  std::map<int, ResidualSummary> b;
  if (before)
    for (const ResidualSummary& s : SummariseResiduals(set, *before, grouping))
      b[s.index] = s;
  auto row = [&](const std::string& name, const ResidualSummary& s,
                 const ResidualSummary* p) {
    md << "| " << name << " |" << Cells(&s, true);
    if (before) md << Cells(p, true);
    md << "\n";
  };
  for (const ResidualSummary& s : a) {
    const auto it = b.find(s.index);
    row(by_image ? set.images[s.index].id : set.points[s.index].id, s,
        it == b.end() ? nullptr : &it->second);
  }
  const ResidualSummary total_before =
      before ? TotalResiduals(*before) : ResidualSummary{};
  row("**all**", TotalResiduals(after), before ? &total_before : nullptr);
  return md.str();
}

}  // namespace boresight::io
