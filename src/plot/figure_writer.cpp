// Renders a Figure through PLplot (plot.hpp). Everything PLplot could choke on is checked first,
// because PLplot's error path calls exit().
#include <plstream.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <system_error>

#include "plot.hpp"

namespace iinv::plot {
namespace {

constexpr int palette_size = 11;
// Colour-blind-friendly list (Tableau 10 plus black); index 0 of PLplot's map 0 is the white background.
constexpr std::array<std::array<int, 3>, palette_size + 1> palette_rgb{{
    {255, 255, 255},
    {0, 0, 0},
    {31, 119, 180},
    {255, 127, 14},
    {44, 160, 44},
    {214, 39, 40},
    {148, 103, 189},
    {140, 86, 75},
    {227, 119, 194},
    {127, 127, 127},
    {188, 189, 34},
    {23, 190, 207},
}};

int colour_index(Colour colour) { return 1 + static_cast<int>(colour) % palette_size; }

int marker_code(Marker marker) {
  // PLplot's plpoin glyph codes (Hershey symbols).
  switch (marker) {
    case Marker::none: return -1;
    case Marker::dot: return 1;
    case Marker::cross: return 5;
    case Marker::plus: return 2;
    case Marker::circle: return 4;
    case Marker::square: return 6;
    case Marker::triangle: return 7;
    case Marker::star: return 3;
  }
  return 4;
}

// The legend's symbol for a marker: legends take symbols as text, so each marker is the Unicode character of the same
// shape (the svg and pngcairo drivers render UTF-8), instead of one "*" for every marker.
const char* marker_text(Marker marker) {
  switch (marker) {
    case Marker::none: return "";
    case Marker::dot: return "\u00b7";
    case Marker::cross: return "\u00d7";
    case Marker::plus: return "+";
    case Marker::circle: return "\u25cb";
    case Marker::square: return "\u25a1";
    case Marker::triangle: return "\u25b3";
    case Marker::star: return "*";
  }
  return "*";
}

// PLplot interprets '#' as an escape; a literal '#' is written "##".
std::string literal_text(const std::string& text) {
  std::string escaped;
  for (char character : text) {
    if (character == '#') escaped += '#';
    escaped += character;
  }
  return escaped;
}

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double value) { return std::isfinite(value); });
}

struct Range {
  double low;
  double high;
};

Range padded_extent(double low, double high) {
  if (!(low <= high)) return {0.0, 1.0};
  if (high - low < 1e-300 * std::max(1.0, std::abs(low))) {
    const double half = std::max(std::abs(low) * 0.05, 0.5);
    return {low - half, high + half};
  }
  const double margin = 0.05 * (high - low);
  return {low - margin, high + margin};
}

std::array<Range, 2> panel_ranges(const Panel& panel) {
  double x_low = INFINITY, x_high = -INFINITY, y_low = INFINITY, y_high = -INFINITY;
  for (const Series& series : panel.series) {
    for (double x : series.x) {
      x_low = std::min(x_low, x);
      x_high = std::max(x_high, x);
    }
    if (series.kind == SeriesKind::vertical_lines) continue;
    for (double y : series.y) {
      y_low = std::min(y_low, y);
      y_high = std::max(y_high, y);
    }
  }
  for (const Annotation& annotation : panel.annotations) {
    x_low = std::min(x_low, annotation.x);
    x_high = std::max(x_high, annotation.x);
    y_low = std::min(y_low, annotation.y);
    y_high = std::max(y_high, annotation.y);
  }
  Range x_range = panel.x_range ? Range{(*panel.x_range)[0], (*panel.x_range)[1]} : padded_extent(x_low, x_high);
  Range y_range = panel.y_range ? Range{(*panel.y_range)[0], (*panel.y_range)[1]} : padded_extent(y_low, y_high);
  return {x_range, y_range};
}

void draw_markers(plstream& stream, const Series& series) {
  const int code = marker_code(series.marker);
  if (code < 0 || series.x.empty()) return;
  stream.poin(static_cast<PLINT>(series.x.size()), series.x.data(), series.y.data(), code);
}

void draw_series(plstream& stream, const Series& series, const Range& y_range) {
  stream.col0(colour_index(series.kind == SeriesKind::filled_polygon ? series.colour : series.colour));
  stream.width(series.line_width);
  stream.lsty(series.dashed ? 2 : 1);
  const auto count = static_cast<PLINT>(series.x.size());
  switch (series.kind) {
    case SeriesKind::line:
      if (count >= 2) stream.line(count, series.x.data(), series.y.data());
      draw_markers(stream, series);
      break;
    case SeriesKind::step: {
      std::vector<double> xs, ys;
      const std::size_t values = series.y.size();
      for (std::size_t i = 0; i < values; ++i) {
        if (i + 1 < series.x.size()) {
          xs.insert(xs.end(), {series.x[i], series.x[i + 1]});
          ys.insert(ys.end(), {series.y[i], series.y[i]});
        }
      }
      if (xs.size() >= 2) stream.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      if (series.x.size() == values && values > 0) {  // the last value has no right edge: mark it
        double last_x = series.x.back(), last_y = series.y.back();
        stream.poin(1, &last_x, &last_y, 1);
      }
      Series markers = series;
      markers.x.resize(values);
      draw_markers(stream, markers);
      break;
    }
    case SeriesKind::scatter: draw_markers(stream, series); break;
    case SeriesKind::polygon:
    case SeriesKind::filled_polygon: {
      if (count >= 3 && series.kind == SeriesKind::filled_polygon) {
        stream.fill(count, series.x.data(), series.y.data());
        stream.col0(colour_index(Colour::black));
      }
      std::vector<double> xs = series.x, ys = series.y;
      if (!xs.empty()) {
        xs.push_back(xs.front());
        ys.push_back(ys.front());
      }
      if (xs.size() >= 2) stream.line(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
      stream.col0(colour_index(series.colour));
      draw_markers(stream, series);
      break;
    }
    case SeriesKind::vertical_lines:
      for (double x : series.x) stream.join(x, y_range.low, x, y_range.high);
      break;
  }
  stream.lsty(1);
  stream.width(1.0);
}

void draw_legend(plstream& stream, const Panel& panel) {
  std::vector<const Series*> labelled;
  for (const Series& series : panel.series)
    if (!series.label.empty()) labelled.push_back(&series);
  if (labelled.empty() || !panel.show_legend) return;
  const auto n = labelled.size();
  std::vector<PLINT> options(n), text_colours(n), line_colours(n), line_styles(n), symbol_colours(n),
      symbol_numbers(n, 1), box_colours(n, 0), box_patterns(n, 0);
  std::vector<PLFLT> line_widths(n), symbol_scales(n, 1.0), box_scales(n, 1.0), box_line_widths(n, 1.0);
  std::vector<std::string> texts(n), symbol_strings(n);
  std::vector<const char*> text_pointers(n), symbol_pointers(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Series& series = *labelled[i];
    const bool has_line = series.kind != SeriesKind::scatter;
    const bool has_symbol = series.marker != Marker::none;
    options[i] = (has_line ? PL_LEGEND_LINE : 0) | (has_symbol ? PL_LEGEND_SYMBOL : 0);
    if (options[i] == 0) options[i] = PL_LEGEND_LINE;
    text_colours[i] = colour_index(Colour::black);
    line_colours[i] = colour_index(series.colour);
    symbol_colours[i] = colour_index(series.colour);
    line_styles[i] = series.dashed ? 2 : 1;
    line_widths[i] = series.line_width;
    texts[i] = literal_text(series.label);
    symbol_strings[i] = marker_text(series.marker);
    text_pointers[i] = texts[i].c_str();
    symbol_pointers[i] = symbol_strings[i].c_str();
  }
  PLFLT legend_width = 0.0, legend_height = 0.0;
  stream.legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.01, 0.01, 0.08, 0, 1, 1, 0, 0,
                static_cast<PLINT>(n), options.data(), 0.8, 0.7, 1.6, 0.0, text_colours.data(), text_pointers.data(),
                box_colours.data(), box_patterns.data(), box_scales.data(), box_line_widths.data(), line_colours.data(),
                line_styles.data(), line_widths.data(), symbol_colours.data(), symbol_scales.data(),
                symbol_numbers.data(), symbol_pointers.data());
}

void draw_table(plstream& stream, const Panel& panel) {
  stream.adv(0);
  stream.vpor(0.02, 0.98, 0.02, 0.92);
  stream.wind(0.0, 1.0, 0.0, 1.0);
  stream.col0(colour_index(Colour::black));
  if (!panel.title.empty()) stream.mtex("t", 1.0, 0.5, 0.5, literal_text(panel.title).c_str());
  std::size_t columns = 0;
  for (const auto& row : panel.table_rows) columns = std::max(columns, row.size());
  const double row_height = 1.0 / static_cast<double>(panel.table_rows.size() + 1);
  const double column_width = 1.0 / static_cast<double>(std::max<std::size_t>(columns, 1));
  stream.schr(0.0, std::clamp(row_height * 12.0, 0.4, 1.0));
  for (std::size_t r = 0; r < panel.table_rows.size(); ++r) {
    const double y = 1.0 - row_height * (static_cast<double>(r) + 0.8);
    for (std::size_t c = 0; c < panel.table_rows[r].size(); ++c) {
      const double x = column_width * (static_cast<double>(c) + 0.05);
      stream.ptex(x, y, 1.0, 0.0, 0.0, literal_text(panel.table_rows[r][c]).c_str());
    }
    if (r == 0) stream.join(0.0, y - 0.3 * row_height, 1.0, y - 0.3 * row_height);
  }
  stream.schr(0.0, 1.0);
}

void draw_panel(plstream& stream, const Panel& panel) {
  if (!panel.table_rows.empty()) {
    draw_table(stream, panel);
    return;
  }
  const auto [x_range, y_range] = panel_ranges(panel);
  stream.col0(colour_index(Colour::black));
  stream.env(x_range.low, x_range.high, y_range.low, y_range.high, panel.equal_aspect ? 1 : 0, 0);
  stream.lab(literal_text(panel.x_label).c_str(), literal_text(panel.y_label).c_str(),
             literal_text(panel.title).c_str());
  for (const Series& series : panel.series) draw_series(stream, series, y_range);
  for (const Annotation& annotation : panel.annotations) {
    stream.col0(colour_index(annotation.colour));
    stream.ptex(annotation.x, annotation.y, 1.0, 0.0, 0.0, literal_text(annotation.text).c_str());
  }
  draw_legend(stream, panel);
}

std::mutex& plplot_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

void validate_figure(const Figure& figure) {
  if (figure.panels.empty()) throw PlotError("figure has no panels");
  if (figure.columns < 1) throw PlotError("figure columns must be at least 1");
  if (figure.width_pixels < 16 || figure.height_pixels < 16 || figure.width_pixels > 20000 ||
      figure.height_pixels > 20000)
    throw PlotError("figure size must be between 16 and 20000 pixels per side");
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const Panel& panel = figure.panels[p];
    const std::string where = "panel " + std::to_string(p) + " ('" + panel.title + "')";
    for (const auto* range : {&panel.x_range, &panel.y_range}) {
      if (*range && !(std::isfinite((**range)[0]) && std::isfinite((**range)[1]) && (**range)[0] < (**range)[1]))
        throw PlotError(where + ": an axis range must be finite with low < high");
    }
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const Series& series = panel.series[s];
      const std::string which = where + " series " + std::to_string(s) + " ('" + series.label + "')";
      const bool sizes_ok = series.kind == SeriesKind::step
                                ? (series.x.size() == series.y.size() || series.x.size() == series.y.size() + 1)
                                : series.x.size() == series.y.size();
      if (!sizes_ok) throw PlotError(which + ": x and y have different lengths");
      if (!all_finite(series.x) || !all_finite(series.y)) throw PlotError(which + ": contains a non-finite value");
      if (!std::isfinite(series.line_width) || series.line_width <= 0.0)
        throw PlotError(which + ": line width must be positive");
    }
    for (const Annotation& annotation : panel.annotations)
      if (!std::isfinite(annotation.x) || !std::isfinite(annotation.y))
        throw PlotError(where + ": an annotation has a non-finite position");
  }
}

void write_figure(const Figure& figure, const std::filesystem::path& path) {
  validate_figure(figure);
  const std::string extension = path.extension().string();
  std::string device;
  if (extension == ".svg") device = "svg";
  else if (extension == ".png") device = "pngcairo";
  else throw PlotError(path.string() + ": unknown picture format '" + extension + "' (use .svg or .png)");

  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(static_cast<long>(::getpid()));
  {
    // Checked here because PLplot exits the process when it cannot open its output file.
    std::ofstream probe(temporary);
    if (!probe) throw PlotError(path.string() + ": cannot write (does the directory exist?)");
  }
  const int rows = static_cast<int>((figure.panels.size() + static_cast<std::size_t>(figure.columns) - 1) /
                                    static_cast<std::size_t>(figure.columns));
  {
    std::lock_guard<std::mutex> lock(plplot_mutex());
    plstream stream;
    stream.sdev(device.c_str());
    stream.sfnam(temporary.c_str());
    stream.spage(0.0, 0.0, figure.width_pixels, figure.height_pixels, 0, 0);
    std::array<PLINT, palette_size + 1> red{}, green{}, blue{};
    for (std::size_t i = 0; i < palette_rgb.size(); ++i) {
      red[i] = palette_rgb[i][0];
      green[i] = palette_rgb[i][1];
      blue[i] = palette_rgb[i][2];
    }
    stream.scmap0(red.data(), green.data(), blue.data(), static_cast<PLINT>(red.size()));
    stream.ssub(figure.columns, rows);
    stream.init();
    for (const Panel& panel : figure.panels) draw_panel(stream, panel);
  }  // the stream's destructor ends the plot and closes the file
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw PlotError(path.string() + ": cannot move the picture into place");
  }
}

}  // namespace iinv::plot
