#pragma once
// The ground-truth detector: boxes from the simulator's instance-id image, so it sees exactly the
// visible pixels of each object, degraded by a seeded noise model (GroundTruthConfig, config.h).
//
// Per frame, for each object k with visible pixels (instance id k + 2, common/frame.h):
//  1. Measure: n = visible pixels; box = the tight box of those pixels, (x, y) = (min col,
//     min row), w = max col - min col + 1, h likewise (pixel i covers [i, i + 1)); distance
//     d = mean depth (along the optical axis) of its pixels with a return (no depth image:
//     d = 0). Colour and ids see farther than depth (common/camera.h): when some of its pixels
//     have no return, d is the optical-axis depth of the centre of its world box
//     (DetectorContext::object_bounds_W), or without the box at least the depth range.
//  2. Visible fraction v in [0, 1], the complement of occlusion:
//       v = v_box * v_extent
//     v_box = n / (n + m), m = pixels inside the box that belong to something else (world or
//     another object) strictly nearer than the object's nearest visible point: occluders drawn over
//     it (an object beyond the depth range: every returning foreign pixel is nearer). v_extent
//     (only when DetectorContext::object_bounds_W is given, and the object is fully in front of the
//     camera): the object's world box projected into the image gives its expected extent; v_extent
//     = min(1, h / h_expected) * (expected width inside the image / expected width). It catches
//     what v_box cannot: a wall hiding the lower body, or the image border cutting the object (the
//     height ratio is used because a world-aligned box overestimates the width of a turned person,
//     not its height).
//  3. Detectable only if n >= min_visible_px and d <= max_distance_m (always applied).
//  4. Miss (noise on): with t = clamp((d - near_distance_m) / (far_distance_m - near_distance_m)),
//       p_dist = miss_probability_near + t * (miss_probability_far - miss_probability_near)
//       p_miss = 1 - (1 - p_dist) * (1 - occlusion_miss_gain * (1 - v))
//     one uniform01 draw u per detectable object; missed when u < p_miss. With
//     occlusion_miss_gain = 0 and near = far, p_miss is exactly that constant.
//  5. Jitter (noise on): centre += jitter_center_px * N(0, 1) in u and v;
//     w, h *= 1 + jitter_size_frac * N(0, 1) (each its own draw); clipped to the image, at least
//     1 px.
//  6. Confidence (always): confidence_max * ((1 - a) + a * v) * (1 - b * t),
//     a = confidence_visibility_weight, b = confidence_distance_drop.
//  7. False positives (noise on): a Poisson(false_positives_per_frame) count of boxes with sides
//     uniform in [false_positive_min_px, false_positive_max_px], placed uniformly with their centre
//     on background (not on an object's pixel; up to 8 tries), class false_positive_class,
//     confidence uniform in [false_positive_confidence_min, max], object_index -1.
// Draws come from one generator seeded with deriveSeed(context.seed, "ground_truth"), in object
// order then false positives: the same seed and frames give the same boxes.

#include <limits>
#include <vector>

#include "ooe/common/rng.h"
#include "ooe/detection/detector.h"

namespace ooe::detection {

// What the id image says about one object in one frame (steps 1 and 2 above).
struct ObjectObservation {
  int object_index = -1;
  int pixels = 0;                // Visible pixels, n.
  int min_col = 0, min_row = 0;  // Tight box of the visible pixels (inclusive).
  int max_col = -1, max_row = -1;
  double distance_m = 0.0;        // d of step 1 [m].
  double min_depth_m = 0.0;       // Nearest visible point.
  int occluder_pixels = 0;        // m: nearer foreign pixels inside the box.
  double visible_fraction = 1.0;  // v.
};

// Steps 1-2 for every object with visible pixels, in object order.
std::vector<ObjectObservation> observeObjects(const Frame& frame,
                                              const std::vector<AlignedBox>& object_bounds_W = {});

class GroundTruthDetector : public Detector {
 public:
  // Throws InputError when false_positive_class is not a scenario class.
  GroundTruthDetector(const GroundTruthConfig& config, const DetectorContext& context);
  std::string name() const override { return "ground_truth"; }
  Detections detect(const Frame& frame) override;
  bool usesRgb() const override { return false; }  // Instance ids and depth only.
  // max_distance_m (step 3) bounds d, which is at least the nearest depth of the object's box.
  double maxDistanceM() const override { return config_.max_distance_m; }

  // Step 4: miss probability of an object at distance d with visible fraction v.
  double missProbability(double distance_m, double visible_fraction) const;
  // Step 6.
  double confidence(double distance_m, double visible_fraction) const;

 private:
  double distanceT(double distance_m) const;
  Detection classOf(int object_index) const;

  GroundTruthConfig config_;
  DetectorContext context_;
  int false_positive_class_id_ = 0;
  Rng rng_;
};

// The registration of "ground_truth" (the ground-truth detector with its noise model; section
// detector.ground_truth).
DetectorRegistration groundTruthDetector();

}  // namespace ooe::detection
