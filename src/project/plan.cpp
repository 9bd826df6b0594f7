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

std::vector<std::filesystem::path> Plan::files_read() const {
  return flourish::files_read(project_, prepared_);
}

}  // namespace flourish
