#include "ooe/detection/config.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ooe/common/config.h"
#include "ooe/detection/detector.h"

namespace ooe::detection {

bool GroundTruthConfig::isValid(std::string* why) const {
  if (min_visible_px < 1) return invalid(why, "min_visible_px", "must be >= 1");
  if (!(max_distance_m > 0)) return invalid(why, "max_distance_m", "must be > 0");
  if (!(max_distance_m < 1e6)) return invalid(why, "max_distance_m", "must be < 1e6");
  if (!(near_distance_m >= 0 && near_distance_m < far_distance_m))
    return invalid(why, "near_distance_m", "must be in [0, far_distance_m)");
  if (!(far_distance_m < 1e6)) return invalid(why, "far_distance_m", "must be < 1e6");
  for (auto [name, p] :
       {std::pair{"miss_probability_near", miss_probability_near},
        std::pair{"miss_probability_far", miss_probability_far},
        std::pair{"occlusion_miss_gain", occlusion_miss_gain},
        std::pair{"confidence_max", confidence_max},
        std::pair{"confidence_visibility_weight", confidence_visibility_weight},
        std::pair{"confidence_distance_drop", confidence_distance_drop},
        std::pair{"false_positive_confidence_min", false_positive_confidence_min},
        std::pair{"false_positive_confidence_max", false_positive_confidence_max}}) {
    if (!(p >= 0 && p <= 1)) return invalid(why, name, "must be in [0, 1]");
  }
  if (!(jitter_center_px >= 0)) return invalid(why, "jitter_center_px", "must be >= 0");
  if (!(jitter_size_frac >= 0 && jitter_size_frac < 1))
    return invalid(why, "jitter_size_frac", "must be in [0, 1)");
  if (!(false_positives_per_frame >= 0 && false_positives_per_frame <= 100))
    return invalid(why, "false_positives_per_frame", "must be in [0, 100]");
  if (false_positive_min_px < 1) return invalid(why, "false_positive_min_px", "must be >= 1");
  if (false_positive_max_px < false_positive_min_px)
    return invalid(why, "false_positive_max_px", "must be >= false_positive_min_px");
  if (false_positive_confidence_max < false_positive_confidence_min)
    return invalid(why, "false_positive_confidence_max",
                   "must be >= false_positive_confidence_min");
  return true;
}

bool ColorClassConfig::isValid(std::string* why) const {
  if (class_name.empty()) return invalid(why, "class_name", "must not be empty");
  if (hsv_min.size() != 3) return invalid(why, "hsv_min", "must have 3 values (H, S, V)");
  if (hsv_max.size() != 3) return invalid(why, "hsv_max", "must have 3 values (H, S, V)");
  for (int i = 0; i < 3; ++i) {
    const double hi = i == 0 ? 180 : 255;
    if (!(hsv_min[i] >= 0 && hsv_min[i] <= hi))
      return invalid(why, "hsv_min", "H must be in [0, 180], S and V in [0, 255]");
    if (!(hsv_max[i] >= 0 && hsv_max[i] <= hi))
      return invalid(why, "hsv_max", "H must be in [0, 180], S and V in [0, 255]");
    if (hsv_min[i] > hsv_max[i]) return invalid(why, "hsv_min", "must not exceed hsv_max");
  }
  return true;
}

bool ColorConfig::isValid(std::string* why) const {
  if (classes.empty()) return invalid(why, "classes", "needs at least one colour class");
  for (size_t i = 0; i < classes.size(); ++i) {
    std::string inner;
    if (!classes[i].isValid(&inner))
      return invalidNested(why, "classes[" + std::to_string(i) + "]", inner);
  }
  if (min_area_px < 1) return invalid(why, "min_area_px", "must be >= 1");
  if (open_kernel_px < 0 || open_kernel_px > 31)
    return invalid(why, "open_kernel_px", "must be in [0, 31]");
  if (close_kernel_px < 0 || close_kernel_px > 31)
    return invalid(why, "close_kernel_px", "must be in [0, 31]");
  if (!(area_scale_px > 0)) return invalid(why, "area_scale_px", "must be > 0");
  return true;
}

bool DnnConfig::isValid(std::string* why) const {
  if (opencv_threads < 0 || opencv_threads > 256)
    return invalid(why, "opencv_threads", "must be in [0, 256]");
  if (input_size_px < 32 || input_size_px % 32 != 0)
    return invalid(why, "input_size_px", "must be a multiple of 32, >= 32");
  if (!(confidence_threshold >= 0 && confidence_threshold <= 1))
    return invalid(why, "confidence_threshold", "must be in [0, 1]");
  if (!(nms_threshold >= 0 && nms_threshold <= 1))
    return invalid(why, "nms_threshold", "must be in [0, 1]");
  if (class_names.empty()) return invalid(why, "class_names", "must list at least one class");
  for (const auto& name : class_names) {
    if (name.empty() || name.front() == ':' || name.back() == ':')
      return invalid(why, "class_names", "entries are 'name' or 'name:scenario_class'");
  }
  return true;
}

bool HogConfig::isValid(std::string* why) const {
  if (class_name.empty()) return invalid(why, "class_name", "must not be empty");
  if (!(upscale >= 0.5 && upscale <= 8)) return invalid(why, "upscale", "must be in [0.5, 8]");
  if (!std::isfinite(hit_threshold)) return invalid(why, "hit_threshold", "must be finite");
  if (win_stride_px < 1 || win_stride_px > 64)
    return invalid(why, "win_stride_px", "must be in [1, 64]");
  if (!(scale_step > 1.0 && scale_step <= 2.0))
    return invalid(why, "scale_step", "must be in (1, 2]");
  if (!(group_threshold >= 0 && group_threshold <= 100))
    return invalid(why, "group_threshold", "must be in [0, 100]");
  if (!(confidence_scale > 0 && std::isfinite(confidence_scale)))
    return invalid(why, "confidence_scale", "must be > 0");
  return true;
}

bool DetectorConfig::isValid(std::string* why) const {
  // The chosen type's checks come with its registration (detector.h).
  bool known = false;
  for (const DetectorRegistration& r : detectorRegistrations()) {
    if (r.type != type) continue;
    known = true;
    if (r.check && !r.check(*this, why)) return false;
  }
  if (!known) {
    std::string names;
    for (const auto& t : detectorTypes()) names += (names.empty() ? "" : ", ") + t;
    return invalid(why, "type", "must be one of " + names + ", got '" + type + "'");
  }
  return sectionsValid(params, why);
}

}  // namespace ooe::detection
