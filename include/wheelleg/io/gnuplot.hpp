#pragma once
/// @file gnuplot.hpp
/// Runs gnuplot (Debian `gnuplot-nox`) as a subprocess on a script and the data files it
/// reads, and returns the SVG it writes. The run happens in a private temporary folder that
/// is removed afterwards; the script must write `figure.svg` (kGnuplotOutput).
#include <string>
#include <utility>
#include <vector>

namespace wheelleg::io {

inline constexpr const char* kGnuplotOutput = "figure.svg";

/// The terminal line every figure uses: SVG of `width` x `height` px, fixed size, sans 12,
/// white background, no mouse script (so the SVG needs no JavaScript).
std::string gnuplot_svg_terminal(int width, int height);

/// The head of every report figure's script: the terminal, UTF-8, comma-separated data, a
/// light grid and a boxed key.
std::string gnuplot_figure_head(int width, int height);

/// Runs `gnuplot plot.gp` with `files` (name -> content) beside the script. Throws
/// std::runtime_error with gnuplot's stderr when gnuplot is missing or fails, or writes no SVG.
std::string run_gnuplot(const std::string& script, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace wheelleg::io
