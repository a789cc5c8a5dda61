#pragma once
// The object term of "ours_tracked": which labelled voxels still lead to an object not yet found.
// The paper's g_obj (eq. 4) counts every labelled map-frontier voxel, so it also leads back to
// people already localized (their frontier labels outlive the find) and never to a person seen
// only in part (its labelled surface voxels do not count). Once per planning step the tracker
// groups the map's labels into object hypotheses (mapping/object_hypotheses.h) and keeps those
// still open: not localized, unconfirmed, tentative or dismissed. Labels outside the planner's
// region (the bounds, from the floor up to what the camera sees from the flight ceiling) are left
// out first: no gain ray reaches them. Its view() shows the labels of open
// hypotheses only, surface and frontier, and the gain counts them all (ObjectTerm::kLabelled):
// "objects of interest partially seen and not yet accurately identified" (paper, abstract).
//
// Dismissal ends a hypothesis that was seen well and did not grow: a planning step that starts
// within view_distance_m of its centroid, with the centroid inside the camera's field of view and
// no occupied voxel on the line of sight before it, is a good view; after dismiss_after_views of
// them without a new labelled voxel, the hypothesis no longer counts (a false label on a wall that
// no detection confirms would otherwise hold the vehicle for the rest of the mission). Any new
// voxel opens it again. Hypotheses are matched between steps by class and centroid distance.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "ooe/common/params.h"
#include "ooe/mapping/object_hypotheses.h"
#include "ooe/planners/config.h"
#include "ooe/planners/map_view.h"
#include "ooe/planners/planner.h"
#include "ooe/planners/traversability.h"

namespace ooe::planners {

struct ObjectTrackerConfig {
  // The hypotheses' defaults, except that an object whose labels took a single detection (a ghost
  // of the detector) does not count yet, and that n_vox labels must lie in a box 0.6 m wide, not
  // the found test's 1.0 m: the map's box is centred where the labels are densest, the found
  // test's on the person's true position, so a box at a body's edge held labels on the wall
  // behind it that the found test does not count. 0.6 m is the found test's box less a voxel on
  // each side: a found-test box centred within a voxel of it holds all its labels
  // (docs/planners.md).
  // Half of those n_vox labels must be the object's own surface labels: labelled map-frontier
  // voxels say that an object lies beyond the mapped space, not that the map resolved it (a
  // person in a room seen through its door otherwise counts as localized from the frontier labels
  // at the edge of the room's unknown part, 1.2 m before it, and its labels stop leading there).
  mapping::HypothesisConfig hypotheses{
      .localized_box_xy_m = 0.6, .localized_min_surface_voxels = 10, .confirmed_min_detections = 2};
  int dismiss_after_views = 3;   // Good views without growth before a hypothesis is dismissed
                                 // (0: never).
  double view_distance_m = 3.5;  // A good view is this close to the centroid [m].
  // Which open objects out of the tree's view the planner flies to (RrtStarPlanner step 3b):
  // "frontier" (those seen only beyond the mapped space), "all", or "off".
  std::string object_search = "frontier";
  // Keep this far (vehicle centre to voxel centre) from the labelled surface voxels of a localized
  // object, where more than planner.object_clearance_m (0: that alone). The planner flies past
  // people it found on its way to others, and the 0.2 m map puts a thin person's labels at its
  // axis: the default figure's hands reach 0.57 m from it, 0.97 m with the 0.4 m collision
  // sphere (docs/planners.md).
  double localized_clearance_m = 1.0;
  // ... kept also from the labels of an object not yet localized whose person-sized box (the found
  // test's, 1.0 x 1.0 x 2.0 m) holds this many (n_vox: a body the map resolves, as the shared
  // hypotheses localize it), while the vehicle goes on looking at it.
  int clearance_min_voxels = 20;
  // A tree node whose gain (eq. 5: unknown voxels seen plus beta times labelled ones) is below
  // this counts as none (0: the paper). The receding horizon otherwise spends steps on the last
  // few unknown voxels of a mapped area (values of 1e-3 and less, for minutes) before its
  // dead-end policy's frontier search takes it to the unknown at large (docs/planners.md).
  double min_gain_voxels = 20.0;

  bool isValid(std::string* why) const;
};

// The parameters of planner.ours_tracked (registered with the planner) and the config they give.
Params objectTrackerParams();
ObjectTrackerConfig objectTrackerConfig(const Params& params);

// What the last update saw.
struct ObjectTrackerStats {
  int hypotheses = 0, open = 0, localized = 0, unconfirmed = 0, tentative = 0, dismissed = 0;
  int outside_voxels = 0;  // Labels left out: outside the region.
  int open_voxels = 0;     // Labelled voxels the view shows.
};

class ObjectTracker {
 public:
  // region_W: the planner's bounds (PlannerContext::region()).
  ObjectTracker(const ObjectTrackerConfig& config, const PlannerConfig& planner,
                const Region& region_W);

  // Regroups the labels of `map` and updates dismissals for the vehicle at `current`. view() is
  // valid until the next update and reads `map`, which must outlive it.
  void update(const MapView& map, const Viewpoint& current);
  const MapView& view() const { return view_; }
  // The labels of the open objects the object search goes for (object_search), in index order,
  // and a digest of them (changes when the set does).
  const std::vector<VoxelIndex>& searchVoxels() const { return search_voxels_; }
  uint64_t searchDigest() const { return search_digest_; }
  const ObjectTrackerStats& stats() const { return stats_; }
  // The step's keep-out (planner_util.h's setKeepOutFromMap) with the extra clearance of the
  // localized objects' labels (localized_clearance_m), as of the last update.
  void setKeepOut(const PlannerConfig& planner, const MapView& map, Traversability* trav) const;
  const mapping::ObjectHypotheses& hypotheses() const { return hypotheses_; }
  const ObjectTrackerConfig& config() const { return config_; }

 private:
  // A MapView that forwards everything to its base but shows only the open labels.
  class OpenLabelView : public MapView {
   public:
    const MapView* base = nullptr;
    std::unordered_set<uint64_t> open;  // Packed indices of the labels shown.
    static uint64_t key(const VoxelIndex& v);
    double voxelSize() const override { return base->voxelSize(); }
    VoxelClass voxelClass(const VoxelIndex& i) const override { return base->voxelClass(i); }
    bool isMapFrontier(const VoxelIndex& i) const override { return base->isMapFrontier(i); }
    int label(const VoxelIndex& i) const override;
    bool distance(const Eigen::Vector3d& p_W, double* d) const override {
      return base->distance(p_W, d);
    }
    void voxelClasses(const VoxelIndex& lo, const Eigen::Vector3i& dims,
                      uint8_t* out) const override {
      base->voxelClasses(lo, dims, out);
    }
    // Every labelled surface voxel is kept clear of, found or not.
    std::vector<VoxelIndex> labelledSurfaceVoxels(double min_confidence) const override {
      return base->labelledSurfaceVoxels(min_confidence);
    }
    std::vector<mapping::LabelledVoxel> labelledVoxels() const override {
      return base->labelledVoxels();
    }
  };
  struct Record {
    int class_id = 0;
    Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();
    int voxels = 0;  // Labelled voxels when last grown.
    int views = 0;   // Good views since.
  };
  bool goodView(const MapView& map, const Viewpoint& from, const Eigen::Vector3d& p_W) const;

  ObjectTrackerConfig config_;
  double cos_half_h_fov_, tan_half_v_fov_;
  Region region_;
  std::vector<Record> records_;
  mapping::ObjectHypotheses hypotheses_;
  OpenLabelView view_;
  std::vector<VoxelIndex> search_voxels_;
  uint64_t search_digest_ = 0;
  // Packed indices of the surface labels kept localized_clearance_m from: localized objects' and
  // those of objects with clearance_min_voxels in a box.
  std::unordered_set<uint64_t> wide_clearance_;
  ObjectTrackerStats stats_;
};

}  // namespace ooe::planners
