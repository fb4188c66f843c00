#include "hatch/draw/drawing.h"

#include "hatch/core/error.h"

namespace hatch {

std::string layerLabel(const Layer& layer) { return std::to_string(layer.pen) + " " + layer.name; }

Layer makeLayer(LayerRole role, double width) {
  static const char* names[] = {"", "outline", "hatch", "cross", "silhouette"};
  Layer layer;
  layer.role = role;
  layer.pen = static_cast<int>(role);
  layer.name = names[layer.pen];
  layer.width = width;
  return layer;
}

double polylineLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

double inchesPerUnit(const std::string& unit) {
  if (unit == "px") return 1.0 / 96.0;
  if (unit == "mm") return 1.0 / 25.4;
  if (unit == "in") return 1.0;
  throw Error(Error::Kind::Usage, "", "unknown page unit '" + unit + "' (use mm, in or px)");
}

}  // namespace hatch
