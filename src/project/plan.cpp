// The engine's plan: opening, resolving and measuring once; laying out and drawing after.
#include "flourish/plan.hpp"

#include <utility>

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
  out.name = prepared_.name;
  out.scene = prepared_.scene;
  out.motifs = prepared_.motifs;
  out.style = prepared_.style;
  out.motif_dir = prepared_.motif_dir;
  out.motif_root = prepared_.motif_root;
  out.motif_source = prepared_.motif_source;
  out.motif_pointer = prepared_.motif_pointer;
  out.input = prepared_.input;
  out.layout = layouter.run(out.input);
  out.layout.warnings.insert(out.layout.warnings.begin(), prepared_.layout.warnings.begin(),
                             prepared_.layout.warnings.end());
}

Drawing Plan::drawing(const SceneLayout& laid_out) const {
  if (motifs_.size() == prepared_.motifs.size()) return drawing_for(project_, laid_out, motifs_);
  return drawing_for(project_, laid_out);
}

std::vector<std::filesystem::path> Plan::files_read() const {
  return flourish::files_read(project_, prepared_);
}

}  // namespace flourish
