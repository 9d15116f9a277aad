#include <fmt/format.h>

#include "design/design_output.hpp"
#include "plot/plot.hpp"

namespace iinv::design {

std::string write_front_picture(const DesignResult& r, const std::filesystem::path& path) {
  if (r.front.empty()) return "no front to draw: no team serves";
  plot::Figure figure;
  figure.width_pixels = 800;
  figure.height_pixels = 560;
  plot::Panel& panel = figure.add_panel("design " + r.query.text, "added communication k* [bits]", "total cost");
  // One series per body count, so the legend reads "2 bodies", "3 bodies"; the mark's shape is the count.
  const plot::Marker marks[] = {plot::Marker::circle, plot::Marker::square, plot::Marker::triangle,
                                plot::Marker::star,   plot::Marker::cross,  plot::Marker::plus};
  std::map<std::uint64_t, std::size_t> series_of;
  double top = 0, right = 0;
  for (const FrontPoint& p : r.front) {
    auto [it, inserted] = series_of.emplace(p.bodies, panel.series.size());
    if (inserted) {
      const std::size_t k = panel.series.size();
      panel.series.push_back(plot::scatter_series({}, {},
                                                  fmt::format("{} bod{}", p.bodies, p.bodies == 1 ? "y" : "ies"),
                                                  static_cast<plot::Colour>(1 + k % 10), marks[k % 6]));
    }
    plot::Series& s = panel.series[it->second];
    s.x.push_back(static_cast<double>(p.bits));
    s.y.push_back(static_cast<double>(p.cost));
    panel.annotations.push_back(
        {static_cast<double>(p.bits), static_cast<double>(p.cost), "  " + r.tasks[p.task].task});
    top = std::max(top, static_cast<double>(p.cost));
    right = std::max(right, static_cast<double>(p.bits));
  }
  panel.x_range = std::array<double, 2>{-0.5, right + std::max(1.0, right * 0.6)};
  panel.y_range = std::array<double, 2>{0.0, top * 1.15 + 1};
  try {
    plot::write_figure(figure, path);
  } catch (const plot::PlotError& e) {
    return e.what();
  }
  return "";
}

}  // namespace iinv::design
