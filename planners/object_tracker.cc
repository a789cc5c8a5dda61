#include "ooe/planners/object_tracker.h"

#include <algorithm>
#include <cmath>

#include "ooe/common/config.h"
#include "ooe/common/geometry.h"
#include "ooe/planners/planner_util.h"

namespace ooe::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

bool ObjectTrackerConfig::isValid(std::string* why) const {
  if (!hypotheses.isValid(why)) return false;
  if (dismiss_after_views < 0)
    return invalid(why, "dismiss_after_views", "must be >= 0 (0: never)");
  if (!(view_distance_m > 0 && view_distance_m <= 100))
    return invalid(why, "view_distance_m", "must be in (0, 100] m");
  if (!(min_gain_voxels >= 0 && min_gain_voxels < 1e9))
    return invalid(why, "min_gain_voxels", "must be in [0, 1e9)");
  if (!(localized_clearance_m >= 0 && localized_clearance_m < 100))
    return invalid(why, "localized_clearance_m", "must be in [0, 100) m");
  if (clearance_min_voxels < 1) return invalid(why, "clearance_min_voxels", "must be >= 1");
  if (object_search != "off" && object_search != "frontier" && object_search != "all")
    return invalid(why, "object_search",
                   "must be off, frontier or all, got '" + object_search + "'");
  return true;
}

Params objectTrackerParams() {
  const ObjectTrackerConfig d;
  Params p;
  p.addDouble("cluster_distance_m", d.hypotheses.cluster_distance_m,
              "labelled voxels this close join one object hypothesis [m]", 0.05, 10.0)
      .addDouble("attribution_radius_m", d.hypotheses.attribution_radius_m,
                 "a frontier label's ray this close to an object's centroid points at it [m]", 0.0,
                 10.0)
      .addDouble("proximity_radius_m", d.hypotheses.proximity_radius_m,
                 "labels this close to a localized object's surface labels are its own [m]", 0.0,
                 10.0)
      .addInt("localized_min_voxels", d.hypotheses.localized_min_voxels,
              "labelled surface voxels of a localized object, from the map (n_vox)", 1, 1000000)
      .addDouble("localized_box_xy_m", d.hypotheses.localized_box_xy_m,
                 "... within a box this wide and deep, centred on one of them [m]", 0.05, 100.0)
      .addDouble("localized_box_z_m", d.hypotheses.localized_box_z_m, "... and this tall [m]", 0.05,
                 100.0)
      .addInt("localized_min_surface_voxels", d.hypotheses.localized_min_surface_voxels,
              "labelled surface voxels of its own a localized object needs besides (0: any)", 0,
              1000000)
      .addInt("unconfirmed_after_detections", d.hypotheses.unconfirmed_after_detections,
              "detections after which an object not localized stops counting (0: never)", 0,
              1000000)
      .addInt("confirmed_min_detections", d.hypotheses.confirmed_min_detections,
              "an object whose labels took fewer detections does not count yet (a ghost)", 1,
              1000000)
      .addInt("dismiss_after_views", d.dismiss_after_views,
              "good views without a new label before an object stops counting (0: never)", 0,
              1000000)
      .addDouble("view_distance_m", d.view_distance_m,
                 "a good view starts this close to the object's centroid [m]", 0.1, 100.0)
      .addString("object_search", d.object_search,
                 "open objects out of the tree's view flown to: frontier (seen beyond the map) | "
                 "all | off")
      .addDouble("localized_clearance_m", d.localized_clearance_m,
                 "distance kept from a localized object's labels, where more than "
                 "planner.object_clearance_m [m]; 0 = that alone",
                 0.0, 99.0)
      .addInt("clearance_min_voxels", d.clearance_min_voxels,
              "... also from an object not yet localized whose person-sized box holds this many "
              "labels",
              1, 1000000)
      .addDouble("min_gain_voxels", d.min_gain_voxels,
                 "a tree node that sees fewer voxels (eq. 5's gain) counts as none; 0 = the "
                 "paper",
                 0.0, 1e6)
      .addBool("label_in_region", true,
               "its map labels only inside the bounds, up to the camera's reach (mapper key)")
      .addInt("wavefront_seed_pixels", 5,
              "its map tries this many box pixels for v_center, nearest hit (mapper key)", 1,
              mapping::kMaxWavefrontSeedPixels)
      .addBool("wavefront_depth_gate", true,
               "its map's seed rays skip voxels their pixel saw past (mapper key)")
      .addBool("frontier_projection_along_ray", true,
               "its map moves frontier labels along their detection ray (mapper key)")
      .addCheck([](const Params& q, std::string* why) {
        const std::string& v = q.getString("object_search");
        if (v == "off" || v == "frontier" || v == "all") return true;
        if (why) *why = "object_search: must be off, frontier or all, got '" + v + "'";
        return false;
      });
  return p;
}

ObjectTrackerConfig objectTrackerConfig(const Params& p) {
  ObjectTrackerConfig c;
  c.hypotheses.cluster_distance_m = p.getDouble("cluster_distance_m");
  c.hypotheses.attribution_radius_m = p.getDouble("attribution_radius_m");
  c.hypotheses.proximity_radius_m = p.getDouble("proximity_radius_m");
  c.hypotheses.localized_min_voxels = p.getInt("localized_min_voxels");
  c.hypotheses.localized_box_xy_m = p.getDouble("localized_box_xy_m");
  c.hypotheses.localized_box_z_m = p.getDouble("localized_box_z_m");
  c.hypotheses.localized_min_surface_voxels = p.getInt("localized_min_surface_voxels");
  c.hypotheses.unconfirmed_after_detections = p.getInt("unconfirmed_after_detections");
  c.hypotheses.confirmed_min_detections = p.getInt("confirmed_min_detections");
  c.dismiss_after_views = p.getInt("dismiss_after_views");
  c.view_distance_m = p.getDouble("view_distance_m");
  c.object_search = p.getString("object_search");
  c.localized_clearance_m = p.getDouble("localized_clearance_m");
  c.clearance_min_voxels = p.getInt("clearance_min_voxels");
  c.min_gain_voxels = p.getDouble("min_gain_voxels");
  return c;
}

uint64_t ObjectTracker::OpenLabelView::key(const VoxelIndex& v) {
  constexpr int64_t kOff = 1 << 20;
  return (static_cast<uint64_t>(v.x() + kOff) << 42) | (static_cast<uint64_t>(v.y() + kOff) << 21) |
         static_cast<uint64_t>(v.z() + kOff);
}

int ObjectTracker::OpenLabelView::label(const VoxelIndex& i) const {
  if (open.empty() || open.find(key(i)) == open.end()) return 0;
  return base->label(i);
}

ObjectTracker::ObjectTracker(const ObjectTrackerConfig& config, const PlannerConfig& planner,
                             const Region& region_W)
    : config_(config),
      cos_half_h_fov_(std::cos(0.5 * planner.camera_h_fov_deg * kPi / 180.0)),
      tan_half_v_fov_(std::tan(0.5 * planner.camera_v_fov_deg * kPi / 180.0)),
      region_(region_W) {
  region_.box.max.z() =
      std::min(region_.box.max.z(), planner.ceiling_m + planner.camera_range_m * tan_half_v_fov_);
}

void ObjectTracker::setKeepOut(const PlannerConfig& planner, const MapView& map,
                               Traversability* trav) const {
  const double extra = config_.localized_clearance_m - planner.object_clearance_m;
  if (!(extra > 0) || wide_clearance_.empty()) {
    setKeepOutFromMap(planner, map, trav);
    return;
  }
  setKeepOutFromMap(planner, map, trav, [&](const VoxelIndex& v) {
    return wide_clearance_.count(OpenLabelView::key(v)) > 0 ? extra : 0.0;
  });
}

bool ObjectTracker::goodView(const MapView& map, const Viewpoint& from,
                             const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d d = p_W - from.position;
  const double range = d.norm();
  if (!(range <= config_.view_distance_m)) return false;
  const double h = std::hypot(d.x(), d.y());
  if (h < 1e-9) return false;
  if ((d.x() * std::cos(from.yaw_rad) + d.y() * std::sin(from.yaw_rad)) < cos_half_h_fov_ * h)
    return false;
  if (std::abs(d.z()) > tan_half_v_fov_ * h) return false;
  // Line of sight: no occupied voxel before the last half metre (the object's own voxels).
  const double vs = map.voxelSize();
  const int steps = static_cast<int>(std::floor((range - 0.5) / (0.5 * vs)));
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Vector3d p = from.position + d * (k * 0.5 * vs / range);
    if (map.voxelClass(map.indexOf(p)) == VoxelClass::kOccupied) return false;
  }
  return true;
}

void ObjectTracker::update(const MapView& map, const Viewpoint& current) {
  stats_ = ObjectTrackerStats{};
  std::vector<mapping::LabelledVoxel> voxels = map.labelledVoxels();
  const size_t all = voxels.size();
  voxels.erase(std::remove_if(
                   voxels.begin(), voxels.end(),
                   [&](const mapping::LabelledVoxel& v) { return !region_.contains(v.center_W); }),
               voxels.end());
  stats_.outside_voxels = static_cast<int>(all - voxels.size());
  hypotheses_ = mapping::buildHypotheses(voxels, config_.hypotheses);
  view_.base = &map;
  view_.open.clear();
  search_voxels_.clear();
  wide_clearance_.clear();
  stats_.hypotheses = static_cast<int>(hypotheses_.hypotheses.size());
  const double match2 =
      config_.hypotheses.cluster_distance_m * config_.hypotheses.cluster_distance_m;
  const mapping::HypothesisConfig person;  // The found test's box.
  for (const mapping::ObjectHypothesis& h : hypotheses_.hypotheses) {
    if (h.localized ||
        (h.surface_voxels >= config_.clearance_min_voxels &&
         mapping::densestSurfaceBox(voxels, h, person.localized_box_xy_m,
                                    person.localized_box_z_m) >= config_.clearance_min_voxels))
      for (int i : h.voxels)
        if (!voxels[i].frontier) wide_clearance_.insert(OpenLabelView::key(voxels[i].index));
    if (h.localized) {
      ++stats_.localized;
      continue;
    }
    if (h.unconfirmed) {
      ++stats_.unconfirmed;
      continue;
    }
    if (h.tentative) {
      ++stats_.tentative;
      continue;
    }
    const int n = static_cast<int>(h.voxels.size());
    bool dismissed = false;
    if (config_.dismiss_after_views > 0) {
      Record* r = nullptr;
      for (Record& x : records_)
        if (x.class_id == h.class_id && (x.centroid_W - h.centroid_W).squaredNorm() <= match2) {
          r = &x;
          break;
        }
      if (r == nullptr) {
        records_.push_back(Record{h.class_id, h.centroid_W, n, 0});
        r = &records_.back();
      } else if (n > r->voxels) {
        *r = Record{h.class_id, h.centroid_W, n, 0};  // Grew: open again.
      }
      if (r->views < config_.dismiss_after_views && goodView(map, current, h.centroid_W))
        ++r->views;
      dismissed = r->views >= config_.dismiss_after_views;
    }
    if (dismissed) {
      ++stats_.dismissed;
      continue;
    }
    ++stats_.open;
    const bool search = config_.object_search == "all" ||
                        (config_.object_search == "frontier" && h.surface_voxels == 0);
    for (int i : h.voxels) {
      view_.open.insert(OpenLabelView::key(voxels[i].index));
      if (search) search_voxels_.push_back(voxels[i].index);
    }
  }
  stats_.open_voxels = static_cast<int>(view_.open.size());
  std::sort(search_voxels_.begin(), search_voxels_.end(),
            [](const VoxelIndex& a, const VoxelIndex& b) {
              return OpenLabelView::key(a) < OpenLabelView::key(b);
            });
  // FNV-1a over the sorted keys.
  search_digest_ = 1469598103934665603ull;
  for (const VoxelIndex& v : search_voxels_) {
    search_digest_ ^= OpenLabelView::key(v);
    search_digest_ *= 1099511628211ull;
  }
}

}  // namespace ooe::planners
