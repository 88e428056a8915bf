// The per-image and per-point residual tables of a bundle report, as ISIS jigsaw's
// bundle output has them: per image (or point) the observations used, those rejected,
// the RMS of the column and row residuals and the largest |residual| (px, over the used
// ones), after the adjustment and, where the command has them, before it (at the
// model values). Rows in set order; an image or point without residuals has no row.
#ifndef BORESIGHT_IO_RESIDUAL_TABLES_H_
#define BORESIGHT_IO_RESIDUAL_TABLES_H_

#include <string>
#include <vector>

#include "ba/estimation/estimation_problem.h"  // ObservationResidual
#include "ba/model/image_set.h"

namespace boresight::io {

struct ResidualSummary {
  int index = -1;    // image or point index into the set; -1 for the total
  int used = 0;      // residuals not marked outlier
  int rejected = 0;  // marked outlier
  double rms_col_px = 0.0, rms_row_px = 0.0;
  double max_abs_px = 0.0;  // largest hypot(col, row) of the used ones
};

enum class ResidualGrouping { kImage, kPoint };

// One summary per image (or point) that has residuals, in set order.
std::vector<ResidualSummary> SummariseResiduals(const ImageSet& set,
                                                const std::vector<ObservationResidual>& r,
                                                ResidualGrouping grouping);
// All residuals together.
ResidualSummary TotalResiduals(const std::vector<ObservationResidual>& r);

// The Markdown table by image or point: after, and before when `before` is given
// (a row before has "-" where the group had no residual at the model).
std::string ResidualTableMarkdown(const ImageSet& set,
                                  const std::vector<ObservationResidual>& after,
                                  const std::vector<ObservationResidual>* before,
                                  ResidualGrouping grouping);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_RESIDUAL_TABLES_H_
