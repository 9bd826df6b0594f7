// The engine's plan: opening, resolving and measuring once; laying out and drawing after.
#include "flourish/plan.hpp"

#include <algorithm>
#include <utility>

#include "flourish/render.hpp"
#include "flourish/svg.hpp"

namespace flourish {

Plan Plan::open(const std::optional<std::filesystem::path>& input, const OpenOptions& options) {
  Plan plan;
  plan.project_ = open_input(input, options);
  plan.finish(options);
  return plan;
}

Plan Plan::from_scene(Scene scene, const std::string& name, const std::filesystem::path& dir,
                      const OpenOptions& options) {
  Plan plan;
  plan.project_ = open_scene(std::move(scene), name, dir, options);
  plan.finish(options);
  return plan;
}

void Plan::finish(const OpenOptions& options) {
  prepared_ = prepare_project(project_, options);
  if (options.measure_motifs) motifs_ = measure_motifs(project_, prepared_);
}

SceneLayout Plan::lay_out() const {
  SceneLayout out = prepared_;
  lay_out_prepared(out);
  return out;
}

void Plan::lay_out(Layouter& layouter, SceneLayout& out) const {
  Layout layout = std::move(out.layout);  // its memory, reused by the copy below
  out = prepared_;
  layout = layouter.run(out.input);
  layout.warnings.insert(layout.warnings.begin(), prepared_.layout.warnings.begin(),
                         prepared_.layout.warnings.end());
  out.layout = std::move(layout);
}

Drawing Plan::drawing(const SceneLayout& laid_out) const {
  if (motifs_.size() == prepared_.motifs.size()) return drawing_for(project_, laid_out, motifs_);
  return drawing_for(project_, laid_out);
}

Cut Plan::cut(const SceneLayout& laid_out) const {
  const Drawing d = drawing(laid_out);
  CutInput in;
  in.name = project_.settings_name.empty() ? project_.name : project_.settings_name;
  in.width = d.width;
  in.height = d.height;
  in.mm_per_unit = d.width > 0.0 ? d.width_pt / d.width * (25.4 / 72.0) : 1.0;
  in.settings = project_.scene.cut;
  for (const std::optional<Motif>& m : d.motifs) {
    CutMotif cm;
    if (m) {
      cm.name = m->name;
      cm.geometry = svg::read_svg(m->svg, m->name, {.language = project_.language});
      // The viewBox fitted to the box as librsvg fits it (xMidYMid meet).
      const svg::Document& g = cm.geometry;
      if (g.width > 0.0 && g.height > 0.0) {
        const double s = std::min(m->width / g.width, m->height / g.height);
        cm.to_box = {s, 0, 0, s, (m->width - s * g.width) / 2.0, (m->height - s * g.height) / 2.0};
      }
    }
    in.motifs.push_back(std::move(cm));
  }
  if (d.show.elements) {
    for (const Proxy& p : laid_out.layout.proxies) {
      if (auto t = element_transform(d, p)) in.elements.push_back({*p.motif, *t});
    }
  }
  for (std::size_t k = 0; k < d.curves.size() && k < laid_out.layout.sampled.size(); ++k) {
    const CurveLook& look = d.curves[k];
    CutCurve c;
    c.polyline = laid_out.layout.sampled[k].polyline;
    c.width = look.width + (look.outline ? 2.0 * look.outline_width : 0.0);
    c.closed = c.polyline.size() > 2 && c.polyline.front() == c.polyline.back();
    c.drawn = d.show.curve && look.display == CurveDisplay::solid;
    in.curves.push_back(std::move(c));
  }
  // Their images under the layout's symmetry, as render draws them: only the runs that come
  // within a stroke of the page (the cut is clipped to it), so that a repeat's many images of
  // a long curve are not all united.
  const std::size_t own = in.curves.size();
  for (const Isometry& g : laid_out.layout.symmetry) {
    for (std::size_t k = 0; k < own; ++k) {
      const CutCurve c = in.curves[k];  // a copy: the runs are added to the same list
      if (!c.drawn) continue;
      const double pad = c.width + 1.0;
      auto near = [&](Vec2 a, Vec2 b) {
        return std::max(a.x, b.x) >= -pad && std::min(a.x, b.x) <= d.width + pad &&
               std::max(a.y, b.y) >= -pad && std::min(a.y, b.y) <= d.height + pad;
      };
      CutCurve run{.polyline = {}, .width = c.width, .closed = false, .drawn = true};
      auto flush = [&] {
        if (run.polyline.size() >= 2) in.curves.push_back(run);
        run.polyline.clear();
      };
      for (std::size_t v = 0; v + 1 < c.polyline.size(); ++v) {
        const Vec2 a = g(c.polyline[v]), b = g(c.polyline[v + 1]);
        if (!near(a, b)) {
          flush();
          continue;
        }
        if (run.polyline.empty()) run.polyline.push_back(a);
        run.polyline.push_back(b);
      }
      flush();
    }
  }
  return make_cut(in);
}

std::vector<std::filesystem::path> Plan::files_read() const {
  return flourish::files_read(project_, prepared_);
}

}  // namespace flourish
