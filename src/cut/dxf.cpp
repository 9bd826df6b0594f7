// The cut as DXF, written with libdime: release 12 (AC1009), the version every cutter's
// software reads. R12 has no unit header: its numbers are millimetres by the convention
// LightBurn, Silhouette Studio and Cricut Design Space follow. y points up, as CAD expects.
#include <dime/Layer.h>
#include <dime/Model.h>
#include <dime/Output.h>
#include <dime/entities/Polyline.h>
#include <dime/entities/Vertex.h>
#include <dime/sections/EntitiesSection.h>
#include <dime/sections/HeaderSection.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "flourish/cut.hpp"

namespace flourish {
namespace {

// libdime holds coordinates as floats and writes them with six significant digits: a point
// is kept only where it differs from the previous one as written, so that no segment of the
// file has zero length.
std::vector<dimeVec3f> as_written(const std::vector<Vec2>& points, double height, bool closed) {
  std::vector<dimeVec3f> out;
  std::string last;
  for (Vec2 p : points) {
    const float x = static_cast<float>(p.x), y = static_cast<float>(height - p.y);
    char text[64];
    std::snprintf(text, sizeof text, "%g %g", static_cast<double>(x), static_cast<double>(y));
    if (text == last) continue;
    last = text;
    float rx = 0.0f, ry = 0.0f;
    std::sscanf(text, "%g %g", &rx, &ry);
    out.emplace_back(rx, ry, 0.0f);
  }
  if (closed) {
    while (out.size() > 1 && out.back().x == out.front().x && out.back().y == out.front().y) {
      out.pop_back();
    }
  }
  return out;
}

// One POLYLINE of VERTEXes on `layer`, closed or open; the entities section owns it.
void add_polyline(dimeEntitiesSection& entities, const dimeLayer* layer,
                  const std::vector<dimeVec3f>& points, bool closed) {
  auto* line = new dimePolyline;
  line->setLayer(layer);
  line->setFlags(closed ? dimePolyline::CLOSED : 0);
  std::vector<dimeVertex*> vertices;
  vertices.reserve(points.size());
  for (const dimeVec3f& p : points) {
    auto* v = new dimeVertex;
    v->setCoords(p);
    v->setLayer(layer);
    vertices.push_back(v);
  }
  line->setCoordVertices(vertices.data(), static_cast<int>(vertices.size()));
  entities.insertEntity(line);
}

}  // namespace

std::string cut_dxf(const Cut& cut) {
  dimeModel model;
  auto* header = new dimeHeaderSection(model.getMemHandler());
  dimeParam version;
  version.string_data = "AC1009";
  int group = 1;
  header->setVariable("$ACADVER", &group, &version, 1, model.getMemHandler());
  model.insertSection(header);
  auto* entities = new dimeEntitiesSection(model.getMemHandler());
  model.insertSection(entities);
  const dimeLayer* engrave = model.addLayer("ENGRAVE");
  const dimeLayer* score = model.addLayer("SCORE");
  const dimeLayer* cutting = model.addLayer("CUT");
  for (const auto& region : cut.engrave) {
    for (const auto& contour : region) {
      const auto points = as_written(contour, cut.height, true);
      if (points.size() >= 3) add_polyline(*entities, engrave, points, true);
    }
  }
  for (const auto& line : cut.score) {
    const auto points = as_written(line, cut.height, false);
    if (points.size() >= 2) add_polyline(*entities, score, points, false);
  }
  for (const auto& contour : cut.cut) {
    if (cut.overlap > 0.0) {
      // Vinyl: an open polyline back to the start and on past it, the blade's overlap.
      std::vector<Vec2> run = contour;
      run.push_back(contour.front());
      const std::vector<Vec2> tail = overlap_tail(contour, cut.overlap);
      run.insert(run.end(), tail.begin(), tail.end());
      const auto points = as_written(run, cut.height, false);
      if (points.size() >= 4) add_polyline(*entities, cutting, points, false);
      continue;
    }
    const auto points = as_written(contour, cut.height, true);
    if (points.size() >= 3) add_polyline(*entities, cutting, points, true);
  }

  char* buffer = nullptr;
  std::size_t size = 0;
  FILE* memory = open_memstream(&buffer, &size);
  if (memory == nullptr) throw std::runtime_error("cut_dxf: no memory for the DXF");
  bool written = false;
  {
    dimeOutput out;
    written = out.setFileHandle(memory) && model.write(&out);
  }
  std::fclose(memory);
  std::string text(buffer != nullptr ? buffer : "", size);
  std::free(buffer);
  if (!written) throw std::runtime_error("cut_dxf: libdime could not write the DXF");
  return text;
}

}  // namespace flourish
