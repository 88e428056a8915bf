// The outputs of a campaign series (ba/experiment/theta_model_series.h): table.md, per
// term and angle the truth, the mean error, the Monte-Carlo sd, the mean reported sd
// and the bound (arcsec; the rate arcsec per day), with the NEES and its 99 % interval
// and, with the model-choice test, how often each model was picked; and runs.csv, one
// row per run.
#ifndef BORESIGHT_IO_THETA_MODEL_SERIES_IO_H_
#define BORESIGHT_IO_THETA_MODEL_SERIES_IO_H_

#include <string>
#include <vector>

#include "ba/experiment/theta_model_series.h"

namespace boresight::io {

std::string ThetaModelSeriesTable(const ThetaModelSeriesOptions& options,
                                  const ThetaModelSeriesSummary& summary);

bool WriteThetaModelRunsCsv(const ThetaModelSeriesSummary& summary,
                            const std::vector<ThetaModelRun>& runs,
                            const std::string& path, std::string* error);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_THETA_MODEL_SERIES_IO_H_
