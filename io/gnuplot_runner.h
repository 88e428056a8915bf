// Running gnuplot on a script the tool wrote, without a shell: the output directory's
// path comes from --out and may hold any character (a quote in a shell command line
// would break it or run something else).
#ifndef BORESIGHT_IO_GNUPLOT_RUNNER_H_
#define BORESIGHT_IO_GNUPLOT_RUNNER_H_

#include <string>
#include <vector>

namespace boresight::io {

// `text` as a gnuplot single-quoted string: '' for a quote (single quotes are the form
// gnuplot neither unescapes nor runs `backquoted` commands in), control characters as '?'.
std::string GnuplotString(const std::string& text);

// Whether a `gnuplot` executable is on PATH.
bool GnuplotAvailable();

// Runs `gnuplot SCRIPT` with `dir` as its working directory, its output discarded; true
// when it exits 0.
bool RunGnuplot(const std::string& dir, const std::string& script);

// A plot's stem.dat/stem.gp written in `dir`: with run_gnuplot, draws stem.png (added to
// *files when drawn). Returns how report.md names it: "`stem.png`", "`stem.gp` (gnuplot
// failed on it)", or "`stem.dat`/`.gp`" without gnuplot.
std::string DrawnPlotName(const std::string& dir, const std::string& stem,
                          bool run_gnuplot, std::vector<std::string>* files);

}  // namespace boresight::io

#endif  // BORESIGHT_IO_GNUPLOT_RUNNER_H_
