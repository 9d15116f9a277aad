#include "report/lattice.hpp"

#include <fmt/format.h>
#include <graphviz/gvc.h>

namespace iinv::report {

namespace {

bool reduces_with_nothing(const prover::DirectionResult& d) {
  for (const calc::ResourceCounts& c : d.least.least_additions) {
    if (c.empty() && d.least.value == 0) return true;
  }
  return false;
}

// Graphviz labels: wrap at item boundaries so long additions stay readable.
std::string wrap_label(const std::string& s, std::size_t width = 34) {
  std::string out, line;
  std::size_t start = 0;
  while (start < s.size()) {
    std::size_t comma = s.find(", ", start);
    const std::string item = s.substr(start, comma == std::string::npos ? std::string::npos : comma + 2 - start);
    if (!line.empty() && line.size() + item.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += item;
    start = comma == std::string::npos ? s.size() : comma + 2;
  }
  return out + line;
}

// The first least addition, and how many others tie with it.
std::string short_least(const calc::ResourceTable& r, const prover::Optimum& least) {
  std::string first =
      least.least_additions.empty() ? "{}" : "{" + calc::format_counts(r, least.least_additions.front()) + "}";
  const std::size_t others = least.least_additions.size() > 0 ? least.least_additions.size() - 1 : 0;
  if (others > 0) first += fmt::format(" or {} other{}", others, others > 1 ? "s" : "");
  return fmt::format("+{} (cost {})", first, least.value);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Lattice build_lattice(const calc::ResourceTable& r, const calc::SkillTable& skills,
                      const std::vector<calc::Protocol>& protocols, bool with_additions,
                      const prover::ProverOptions& options) {
  const std::size_t n = protocols.size();
  std::vector<std::vector<bool>> le(n, std::vector<bool>(n, false));
  std::vector<std::vector<std::uint64_t>> bits(n, std::vector<std::uint64_t>(n, 0));
  std::vector<std::vector<std::string>> additions(n, std::vector<std::string>(n));
  Lattice l;
  for (std::size_t i = 0; i < n; ++i) {
    le[i][i] = true;
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const prover::DirectionResult d = prover::least_reduction(r, skills, protocols[i], protocols[j], options);
      l.unknown = l.unknown || d.unknown || !d.least.complete;
      le[i][j] = reduces_with_nothing(d);
      bits[i][j] = d.channels.unmatched_bits;
      additions[i][j] = short_least(r, d.least);
    }
  }
  // Equivalence classes of the preorder, in input order.
  std::vector<std::size_t> class_of(n, SIZE_MAX);
  std::vector<std::size_t> representative;
  for (std::size_t i = 0; i < n; ++i) {
    if (class_of[i] != SIZE_MAX) continue;
    class_of[i] = l.classes.size();
    representative.push_back(i);
    l.classes.push_back({protocols[i].name});
    for (std::size_t j = i + 1; j < n; ++j) {
      if (class_of[j] == SIZE_MAX && le[i][j] && le[j][i]) {
        class_of[j] = class_of[i];
        l.classes.back().push_back(protocols[j].name);
      }
    }
  }
  const std::size_t m = l.classes.size();
  auto below = [&](std::size_t a, std::size_t b) { return a != b && le[representative[a]][representative[b]]; };
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) {
      if (!below(a, b)) {
        if (with_additions && a != b && !below(b, a)) {
          const std::size_t i = representative[a], j = representative[b];
          l.edges.push_back({a, b, bits[i][j], true,
                             wrap_label(additions[i][j] + (bits[i][j] ? fmt::format(", k* = {}", bits[i][j]) : ""))});
        }
        continue;
      }
      // Keep only covering pairs: no class strictly between.
      bool covered = true;
      for (std::size_t c = 0; c < m && covered; ++c) covered = !(below(a, c) && below(c, b));
      if (!covered) continue;
      std::uint64_t k = 0;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
          if (class_of[i] == a && class_of[j] == b) k = std::max(k, bits[i][j]);
        }
      }
      l.edges.push_back({a, b, k, false, k ? fmt::format("k* = {}", k) : ""});
    }
  }
  return l;
}

std::string lattice_dot(const Lattice& l) {
  std::string out =
      "digraph reductions {\n  rankdir=BT;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
      "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  for (std::size_t i = 0; i < l.classes.size(); ++i) {
    std::string label;
    for (const std::string& name : l.classes[i]) label += (label.empty() ? "" : " =\\n") + name;
    out += fmt::format("  c{} [label={}];\n", i, quote(label));
  }
  for (const Lattice::Edge& e : l.edges) {
    // Dashed edges annotate; only the order's own edges decide the layout.
    out += fmt::format("  c{} -> c{} [{}{}];\n", e.below, e.above,
                       e.dashed ? "style=dashed, color=gray50, fontcolor=gray35, constraint=false, " : "penwidth=1.5, ",
                       "label=" + quote(e.label));
  }
  return out + "}\n";
}

std::string render_graph(const std::string& dot, const std::string& format, std::string& out) {
  GVC_t* gvc = gvContext();
  if (!gvc) return "Graphviz could not start";
  Agraph_t* g = agmemread(dot.c_str());
  if (!g) {
    gvFreeContext(gvc);
    return "Graphviz could not read the diagram";
  }
  std::string err;
  if (gvLayout(gvc, g, "dot") != 0) {
    err = "Graphviz layout failed";
  } else {
    char* data = nullptr;
    unsigned int length = 0;
    if (gvRenderData(gvc, g, format.c_str(), &data, &length) != 0 || !data) err = "Graphviz could not render " + format;
    else out.assign(data, length);
    if (data) gvFreeRenderData(data);
    gvFreeLayout(gvc, g);
  }
  agclose(g);
  gvFreeContext(gvc);
  return err;
}

}  // namespace iinv::report
