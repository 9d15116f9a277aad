#pragma once
/// A small plotting API over PLplot: line, step and scatter series, histograms, filled or outlined
/// polygons with markers, text tables, titles and labels, written to SVG or PNG.
///
/// Usage:
///   iinv::plot::Figure figure;
///   auto& panel = figure.add_panel("potential", "theta [rad]", "U [m]");
///   panel.series.push_back(iinv::plot::line_series(thetas, values, "U(theta)"));
///   iinv::plot::write_figure(figure, "out.svg");   // or "out.png"
///
/// The format follows the file extension: `.svg` (PLplot's svg device) or `.png` (pngcairo).
/// The file is written to a temporary name in the same directory and renamed into place, so a reader
/// never sees a half-written picture. Inputs are validated before PLplot is called (PLplot exits the
/// process on some errors), and every problem is reported as a `PlotError`, never an abort.
/// PLplot keeps global state, so figures must be written from one thread at a time (write_figure
/// takes a process-wide lock).

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace iinv::plot {

/// Thrown for invalid figures (non-finite data, mismatched lengths) and unwritable paths.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The palette: index into a fixed, colour-blind-friendly list (black first); wraps around.
enum class Colour { black = 0, blue, orange, green, red, purple, brown, pink, grey, olive, cyan };

/// Marker glyphs for scatter points and polygon vertices.
enum class Marker { none, dot, cross, plus, circle, square, triangle, star };

/// How a series' points are drawn.
enum class SeriesKind {
  line,            ///< straight segments between consecutive points
  step,            ///< y[i] holds on [x[i], x[i+1]); x may have one more entry than y (bin edges),
                   ///< otherwise the last value is drawn as a single marker
  scatter,         ///< markers only
  polygon,         ///< closed outline through the points
  filled_polygon,  ///< closed, filled, with an outline
  vertical_lines,  ///< a vertical line at each x (y ignored), e.g. to mark equilibria
};

/// One data series of a panel. Texts are literal (PLplot's '#' escapes are neutralised).
struct Series {
  SeriesKind kind = SeriesKind::line;
  std::vector<double> x;
  std::vector<double> y;
  std::string label;  ///< shown in the legend when not empty
  Colour colour = Colour::black;
  Marker marker = Marker::none;  ///< drawn at every point (also for line, step and polygons)
  double line_width = 1.0;
  bool dashed = false;
};

/// A text drawn at a data position of a panel.
struct Annotation {
  double x = 0.0;
  double y = 0.0;
  std::string text;
  Colour colour = Colour::black;
};

/// One plot: axes, labels, series, annotations; or a table of text when `table_rows` is not empty.
struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::vector<Annotation> annotations;
  std::optional<std::array<double, 2>> x_range;  ///< default: the data's extent with a margin
  std::optional<std::array<double, 2>> y_range;
  bool equal_aspect = false;  ///< one unit in x equals one unit in y (for shapes)
  bool show_legend = true;    ///< legend of the labelled series, top right
  /// Table-as-plot: when not empty the panel draws these rows of cells (first row = header) instead of axes.
  std::vector<std::vector<std::string>> table_rows;
};

/// A page of panels laid out in a grid, row by row.
struct Figure {
  std::vector<Panel> panels;
  int columns = 1;  ///< panels per row; rows follow from the panel count
  int width_pixels = 800;
  int height_pixels = 600;

  /// Appends an empty panel with the given texts and returns it.
  Panel& add_panel(std::string title, std::string x_label = {}, std::string y_label = {});
};

/// A line through (x[i], y[i]).
Series line_series(std::vector<double> x, std::vector<double> y, std::string label = {}, Colour colour = Colour::black);
/// A step function: value y[i] on [x[i], x[i+1]).
Series step_series(std::vector<double> x, std::vector<double> y, std::string label = {}, Colour colour = Colour::black);
/// Markers at (x[i], y[i]).
Series scatter_series(std::vector<double> x, std::vector<double> y, std::string label = {},
                      Colour colour = Colour::blue, Marker marker = Marker::circle);
/// A closed polygon through the vertices (filled when `filled`), vertices marked with `marker`.
Series polygon_series(std::vector<double> x, std::vector<double> y, std::string label = {},
                      Colour colour = Colour::blue, bool filled = false, Marker marker = Marker::none);
/// Vertical lines at each x, e.g. equilibria on a potential plot.
Series vertical_lines_series(std::vector<double> x, std::string label = {}, Colour colour = Colour::red,
                             bool dashed = true);

/// A histogram of `values` with `bin_count` equal bins over [low, high] (default: the values' range),
/// drawn as a step outline; values outside the range are ignored. Throws PlotError for bin_count < 1.
Series histogram_series(const std::vector<double>& values, int bin_count, std::string label = {},
                        Colour colour = Colour::blue, std::optional<std::array<double, 2>> range = {});

/// Checks the figure (non-empty, matching lengths, finite numbers, positive sizes); throws PlotError.
void validate_figure(const Figure& figure);

/// Writes the figure to `path` (.svg or .png, by extension) atomically; throws PlotError.
void write_figure(const Figure& figure, const std::filesystem::path& path);

}  // namespace iinv::plot
