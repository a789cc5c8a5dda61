#pragma once
// A detector's output: a box in pixels (paper §III-B: (x, y, w, h), (x, y) the top-left corner),
// a class and a confidence. Shared by detection/ (producer) and mapping/ (Wavefront Raycast).

#include <string>
#include <vector>

namespace ooe {

// Class ids are indices into the scenario's class list ("person" = 0 by default, as COCO).
// The map stores class_id + 1 per voxel, 0 meaning unlabelled.
struct Detection {
  double x = 0, y = 0, w = 0, h = 0;  // Top-left corner and size, continuous pixel coordinates.
  int class_id = 0;
  std::string class_name = "person";
  double confidence = 0.0;  // In [0, 1].
  int object_index = -1;    // Ground-truth object this came from (-1: unknown / false positive).

  double centerU() const { return x + 0.5 * w; }
  double centerV() const { return y + 0.5 * h; }
  bool contains(double u, double v) const { return u >= x && u < x + w && v >= y && v < y + h; }
};

using Detections = std::vector<Detection>;

// Intersection over union of two boxes.
double iou(const Detection& a, const Detection& b);

}  // namespace ooe
