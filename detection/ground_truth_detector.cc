#include "ooe/detection/ground_truth_detector.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "ooe/common/config.h"
#include "ooe/common/status.h"

namespace ooe::detection {

namespace {

struct Accumulator {
  int pixels = 0;
  int min_col = 0, min_row = 0, max_col = -1, max_row = -1;
  double depth_sum = 0.0;
  int depth_count = 0;
  float min_depth = std::numeric_limits<float>::infinity();
};

// v_extent of the header: expected extent from the object's world box projected into the image.
double extentFraction(const Frame& frame, const AlignedBox& box_W, const ObjectObservation& o) {
  const Transformation T_C_W = frame.T_W_C.inverse();
  const PinholeCamera& cam = frame.camera;
  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  double v_min = u_min, v_max = -u_min;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p_W((corner & 1) ? box_W.max.x() : box_W.min.x(),
                              (corner & 2) ? box_W.max.y() : box_W.min.y(),
                              (corner & 4) ? box_W.max.z() : box_W.min.z());
    const Eigen::Vector3d p_C = T_C_W * p_W;
    Eigen::Vector2d uv;
    if (p_C.z() < cam.nearM() || !cam.project(p_C, &uv)) return 1.0;  // Straddles the camera.
    u_min = std::min(u_min, uv.x());
    u_max = std::max(u_max, uv.x());
    v_min = std::min(v_min, uv.y());
    v_max = std::max(v_max, uv.y());
  }
  const double w_expected = u_max - u_min, h_expected = v_max - v_min;
  if (!(w_expected > 0 && h_expected > 0)) return 1.0;
  const double w_inside =
      std::max(0.0, std::min<double>(u_max, cam.width()) - std::max(0.0, u_min));
  const double h_visible = o.max_row - o.min_row + 1;
  return std::min(1.0, h_visible / h_expected) * std::clamp(w_inside / w_expected, 0.0, 1.0);
}

// Poisson count by inversion on uniform01 (portable; mean up to 100, isValid bounds it).
int poisson(Rng& rng, double mean) {
  if (mean <= 0) return 0;
  const double limit = std::exp(-mean);
  int k = 0;
  double p = uniform01(rng);
  while (p > limit) {
    ++k;
    p *= uniform01(rng);
  }
  return k;
}

}  // namespace

std::vector<ObjectObservation> observeObjects(const Frame& frame,
                                              const std::vector<AlignedBox>& object_bounds_W) {
  const InstanceImage& ids = frame.instance_ids;
  const DepthImage& depth = frame.depth_m;
  const bool has_depth =
      depth.width() == ids.width() && depth.height() == ids.height() && !depth.empty();
  const int W = ids.width(), H = ids.height();
  std::vector<Accumulator> acc;
  for (int row = 0; row < H; ++row) {
    const uint16_t* id_row = ids.data() + static_cast<size_t>(row) * W;
    const float* depth_row = has_depth ? depth.data() + static_cast<size_t>(row) * W : nullptr;
    for (int col = 0; col < W; ++col) {
      // Most pixels are background or world (ids 0, 1): skip sixteen, else four, at a time.
      static_assert(instanceIdOfObject(0) == 2);
      if ((col & 15) == 0 && col + 16 <= W) {
        uint64_t q[4];
        std::memcpy(q, id_row + col, sizeof(q));
        if (((q[0] | q[1] | q[2] | q[3]) & 0xFFFEFFFEFFFEFFFEull) == 0) {
          col += 15;
          continue;
        }
      }
      if ((col & 3) == 0 && col + 4 <= W) {
        uint64_t four;
        std::memcpy(&four, id_row + col, sizeof(four));
        if ((four & 0xFFFEFFFEFFFEFFFEull) == 0) {
          col += 3;
          continue;
        }
      }
      const uint16_t id = id_row[col];
      if (id < instanceIdOfObject(0)) continue;
      if (id >= acc.size()) acc.resize(id + 1);
      Accumulator& a = acc[id];
      if (a.pixels == 0) {
        a.min_col = a.max_col = col;
        a.min_row = a.max_row = row;
      } else {
        a.min_col = std::min(a.min_col, col);
        a.max_col = std::max(a.max_col, col);
        a.max_row = row;  // Rows are visited in order.
      }
      ++a.pixels;
      if (depth_row != nullptr && depth_row[col] > 0) {
        a.depth_sum += depth_row[col];
        ++a.depth_count;
        a.min_depth = std::min(a.min_depth, depth_row[col]);
      }
    }
  }

  std::vector<ObjectObservation> out;
  for (size_t id = instanceIdOfObject(0); id < acc.size(); ++id) {
    const Accumulator& a = acc[id];
    if (a.pixels == 0) continue;
    ObjectObservation o;
    o.object_index = objectOfInstanceId(static_cast<uint16_t>(id));
    o.pixels = a.pixels;
    o.min_col = a.min_col;
    o.min_row = a.min_row;
    o.max_col = a.max_col;
    o.max_row = a.max_row;
    o.distance_m = a.depth_count > 0 ? a.depth_sum / a.depth_count : 0.0;
    o.min_depth_m = a.depth_count > 0 ? a.min_depth : 0.0;
    const bool known = o.object_index < static_cast<int>(object_bounds_W.size());
    if (has_depth && a.depth_count < a.pixels) {
      // Some pixels lie beyond the depth range (colour and ids see farther than depth): the
      // distance comes from the object's known box, else it is at least the depth range.
      o.distance_m =
          known ? std::max(frame.camera.nearM(),
                           (frame.T_W_C.inverse() * object_bounds_W[o.object_index].center()).z())
                : std::max(o.distance_m, frame.camera.rangeM());
    }
    if (has_depth) {
      int occluders = 0;
      for (int row = a.min_row; row <= a.max_row; ++row) {
        const uint16_t* id_row = ids.data() + static_cast<size_t>(row) * W;
        const float* depth_row = depth.data() + static_cast<size_t>(row) * W;
        for (int col = a.min_col; col <= a.max_col; ++col) {
          const uint16_t other = id_row[col];
          if (other != id && other != kInstanceBackground && depth_row[col] > 0 &&
              depth_row[col] < a.min_depth)
            ++occluders;
        }
      }
      o.occluder_pixels = occluders;
    }
    o.visible_fraction = static_cast<double>(o.pixels) / (o.pixels + o.occluder_pixels);
    if (known) o.visible_fraction *= extentFraction(frame, object_bounds_W[o.object_index], o);
    out.push_back(o);
  }
  return out;
}

GroundTruthDetector::GroundTruthDetector(const GroundTruthConfig& config,
                                         const DetectorContext& context)
    : config_(config), context_(context), rng_(makeRng(context.seed, "ground_truth")) {
  if (context_.classes.empty())
    throw InputError("classes: the scenario needs at least one class for the detector");
  if (!config_.false_positive_class.empty())
    false_positive_class_id_ = classIdOf(context_, config_.false_positive_class,
                                         "detector.ground_truth.false_positive_class");
}

double GroundTruthDetector::distanceT(double distance_m) const {
  const double span = config_.far_distance_m - config_.near_distance_m;
  return std::clamp((distance_m - config_.near_distance_m) / span, 0.0, 1.0);
}

double GroundTruthDetector::missProbability(double distance_m, double visible_fraction) const {
  const double t = distanceT(distance_m);
  const double p_dist = config_.miss_probability_near +
                        t * (config_.miss_probability_far - config_.miss_probability_near);
  const double hidden = 1.0 - std::clamp(visible_fraction, 0.0, 1.0);
  return 1.0 - (1.0 - p_dist) * (1.0 - config_.occlusion_miss_gain * hidden);
}

double GroundTruthDetector::confidence(double distance_m, double visible_fraction) const {
  const double a = config_.confidence_visibility_weight;
  const double v = std::clamp(visible_fraction, 0.0, 1.0);
  return config_.confidence_max * ((1.0 - a) + a * v) *
         (1.0 - config_.confidence_distance_drop * distanceT(distance_m));
}

Detection GroundTruthDetector::classOf(int object_index) const {
  Detection d;
  // Objects the context does not describe are reported as the first class.
  int class_id = 0;
  if (object_index >= 0 && object_index < static_cast<int>(context_.object_class_ids.size()))
    class_id = context_.object_class_ids[object_index];
  if (class_id < 0 || class_id >= static_cast<int>(context_.classes.size())) class_id = 0;
  d.class_id = class_id;
  d.class_name = context_.classes[class_id];
  d.object_index = object_index;
  return d;
}

Detections GroundTruthDetector::detect(const Frame& frame) {
  Detections out;
  const double W = frame.instance_ids.width(), H = frame.instance_ids.height();
  for (const ObjectObservation& o : observeObjects(frame, context_.object_bounds_W)) {
    if (o.pixels < config_.min_visible_px || o.distance_m > config_.max_distance_m) continue;
    if (config_.noise && uniform01(rng_) < missProbability(o.distance_m, o.visible_fraction))
      continue;
    Detection d = classOf(o.object_index);
    d.x = o.min_col;
    d.y = o.min_row;
    d.w = o.max_col - o.min_col + 1;
    d.h = o.max_row - o.min_row + 1;
    if (config_.noise) {
      const double cu = d.centerU() + config_.jitter_center_px * standardNormal(rng_);
      const double cv = d.centerV() + config_.jitter_center_px * standardNormal(rng_);
      const double w = d.w * std::max(0.0, 1.0 + config_.jitter_size_frac * standardNormal(rng_));
      const double h = d.h * std::max(0.0, 1.0 + config_.jitter_size_frac * standardNormal(rng_));
      // Clip to the image, keeping at least one pixel inside it.
      const double x0 = std::clamp(cu - 0.5 * w, 0.0, W - 1.0);
      const double y0 = std::clamp(cv - 0.5 * h, 0.0, H - 1.0);
      const double x1 = std::clamp(cu + 0.5 * w, x0 + 1.0, W);
      const double y1 = std::clamp(cv + 0.5 * h, y0 + 1.0, H);
      d.x = x0;
      d.y = y0;
      d.w = x1 - x0;
      d.h = y1 - y0;
    }
    d.confidence = confidence(o.distance_m, o.visible_fraction);
    out.push_back(d);
  }
  if (config_.noise && W > 0 && H > 0) {
    const int count = poisson(rng_, config_.false_positives_per_frame);
    for (int i = 0; i < count; ++i) {
      const double lo = config_.false_positive_min_px, hi = config_.false_positive_max_px + 1.0;
      const double w = std::min(W, std::floor(uniform(rng_, lo, hi)));
      const double h = std::min(H, std::floor(uniform(rng_, lo, hi)));
      const double conf = uniform(rng_, config_.false_positive_confidence_min,
                                  config_.false_positive_confidence_max);
      for (int attempt = 0; attempt < 8; ++attempt) {
        const double x = std::floor(uniform(rng_, 0.0, W - w + 1.0));
        const double y = std::floor(uniform(rng_, 0.0, H - h + 1.0));
        const int cc = std::min<int>(W - 1, static_cast<int>(x + 0.5 * w));
        const int cr = std::min<int>(H - 1, static_cast<int>(y + 0.5 * h));
        if (frame.instance_ids.at(cc, cr) >= instanceIdOfObject(0)) continue;  // On an object.
        Detection d;
        d.x = x;
        d.y = y;
        d.w = w;
        d.h = h;
        d.class_id = false_positive_class_id_;
        d.class_name = context_.classes[false_positive_class_id_];
        d.confidence = conf;
        d.object_index = -1;
        out.push_back(d);
        break;
      }
    }
  }
  return out;
}

DetectorRegistration groundTruthDetector() {
  return builtInDetector<GroundTruthDetector>("ground_truth", &DetectorConfig::ground_truth);
}

}  // namespace ooe::detection
