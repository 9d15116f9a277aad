// Convenience constructors for the common series kinds (plot.hpp).
#include <algorithm>
#include <cmath>

#include "plot.hpp"

namespace iinv::plot {

Panel& Figure::add_panel(std::string title, std::string x_label, std::string y_label) {
  Panel panel;
  panel.title = std::move(title);
  panel.x_label = std::move(x_label);
  panel.y_label = std::move(y_label);
  panels.push_back(std::move(panel));
  return panels.back();
}

Series line_series(std::vector<double> x, std::vector<double> y, std::string label, Colour colour) {
  Series series;
  series.kind = SeriesKind::line;
  series.x = std::move(x);
  series.y = std::move(y);
  series.label = std::move(label);
  series.colour = colour;
  return series;
}

Series step_series(std::vector<double> x, std::vector<double> y, std::string label, Colour colour) {
  Series series = line_series(std::move(x), std::move(y), std::move(label), colour);
  series.kind = SeriesKind::step;
  return series;
}

Series scatter_series(std::vector<double> x, std::vector<double> y, std::string label, Colour colour, Marker marker) {
  Series series = line_series(std::move(x), std::move(y), std::move(label), colour);
  series.kind = SeriesKind::scatter;
  series.marker = marker == Marker::none ? Marker::circle : marker;
  return series;
}

Series polygon_series(std::vector<double> x, std::vector<double> y, std::string label, Colour colour, bool filled,
                      Marker marker) {
  Series series = line_series(std::move(x), std::move(y), std::move(label), colour);
  series.kind = filled ? SeriesKind::filled_polygon : SeriesKind::polygon;
  series.marker = marker;
  return series;
}

Series vertical_lines_series(std::vector<double> x, std::string label, Colour colour, bool dashed) {
  Series series;
  series.kind = SeriesKind::vertical_lines;
  series.y.assign(x.size(), 0.0);  // unused, kept the same length so validation is uniform
  series.x = std::move(x);
  series.label = std::move(label);
  series.colour = colour;
  series.dashed = dashed;
  return series;
}

Series histogram_series(const std::vector<double>& values, int bin_count, std::string label, Colour colour,
                        std::optional<std::array<double, 2>> range) {
  if (bin_count < 1) throw PlotError("histogram: bin_count must be at least 1, got " + std::to_string(bin_count));
  double low = 0.0;
  double high = 1.0;
  if (range) {
    low = (*range)[0];
    high = (*range)[1];
  } else {
    bool seen = false;
    for (double value : values) {
      if (!std::isfinite(value)) continue;
      low = seen ? std::min(low, value) : value;
      high = seen ? std::max(high, value) : value;
      seen = true;
    }
  }
  if (!(std::isfinite(low) && std::isfinite(high)) || high < low)
    throw PlotError("histogram: the range must be finite with low <= high");
  // A degenerate range (all values equal) gets a unit-wide bin so the bar is visible.
  if (high == low) {
    low -= 0.5;
    high += 0.5;
  }
  const double bin_width = (high - low) / bin_count;
  std::vector<double> counts(static_cast<std::size_t>(bin_count), 0.0);
  for (double value : values) {
    if (!std::isfinite(value) || value < low || value > high) continue;
    auto bin = static_cast<std::size_t>(std::floor((value - low) / bin_width));
    bin = std::min(bin, counts.size() - 1);  // the top edge belongs to the last bin
    counts[bin] += 1.0;
  }
  // The outline of the bars, from the axis up and back down, as one polyline.
  std::vector<double> outline_x{low};
  std::vector<double> outline_y{0.0};
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double left = low + bin_width * static_cast<double>(i);
    const double right = low + bin_width * static_cast<double>(i + 1);
    outline_x.insert(outline_x.end(), {left, right});
    outline_y.insert(outline_y.end(), {counts[i], counts[i]});
  }
  outline_x.push_back(high);
  outline_y.push_back(0.0);
  return line_series(std::move(outline_x), std::move(outline_y), std::move(label), colour);
}

}  // namespace iinv::plot
