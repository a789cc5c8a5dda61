#pragma once
// Online object hypotheses: the map's labelled voxels grouped into the objects they stand for,
// from the map alone (no ground truth), so a planner can tell an object already localized from one
// partly seen (docs/mapping.md, "Object hypotheses").
//
//   1. Labelled surface voxels of one class whose centres lie within cluster_distance_m of each
//      other (single linkage) form a cluster. A cluster is localized when a box of the paper's
//      enlarged person size (localized_box_m, §IV-A) centred on one of its voxels holds
//      localized_min_voxels (n_vox) labels: its own and labelled frontier voxels of its class, as
//      the paper's found test counts every labelled voxel in the box, from the map instead of the
//      ground truth; and, with localized_min_surface_voxels, that many of its own surface labels
//      besides (frontier labels say that an object lies beyond the map, not that it resolved it).
//   2. Every label carries its detection ray, from x(t_det) = c_m - direction through c_m (paper
//      Fig. 2; the re-projection keeps the ray). A label of another cluster, or a labelled
//      map-frontier voxel, whose ray passes within attribution_radius_m of a localized object's
//      centroid belongs to that object: the detection was of it (labels on the wall behind a
//      person whose centre ray missed, frontier labels pointing at or past it), and so does a label
//      within proximity_radius_m of its own surface labels (the floor at its feet).
//   3. The other surface labels are clustered again into hypotheses not localized.
//   4. The other frontier labels go to the nearest hypothesis of step 3 ahead of them along their
//      ray within attribution_radius_m, and the rest are grouped as in step 1 into frontier-only
//      hypotheses: objects seen beyond the mapped space.
// A hypothesis not localized is unconfirmed when its voxels took unconfirmed_after_detections
// detections (0: never), a false label that detections keep hitting without it ever growing into
// an object, and tentative while they took fewer than confirmed_min_detections (a single ghost
// detection). open() = neither localized, unconfirmed nor tentative.
// The result depends only on the voxels given (in any order): per class, the localized
// hypotheses, then the others, then the frontier-only ones, each by its smallest voxel index.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ooe/common/geometry.h"
#include "ooe/mapping/semantic_map.h"

namespace ooe::mapping {

struct HypothesisConfig {
  double cluster_distance_m = 1.0;    // Labelled voxels this close (centre to centre) join up [m].
  double attribution_radius_m = 1.0;  // A frontier label's ray passing this close to a surface
                                      // hypothesis's centroid points at it [m].
  double proximity_radius_m = 1.0;    // Labels this close to a localized object's own surface
                                      // labels are its own too [m]; 0: off.
  int localized_min_voxels = 20;      // Labelled surface voxels of a localized object (n_vox).
  double localized_box_xy_m = 1.0;    // ... within a box this wide and deep [m]
  double localized_box_z_m = 2.0;     // ... and this tall, centred on one of them [m].
  int localized_min_surface_voxels = 0;  // ... and at least this many labelled surface voxels of
                                         // its own (0: frontier labels alone may localize it).
  int unconfirmed_after_detections = 0;  // Detections after which a hypothesis not localized is
                                         // unconfirmed (0: never).
  int confirmed_min_detections = 1;      // Fewer detections: tentative (1: every label counts).

  bool isValid(std::string* why) const;
  template <class V>
  void visit(V& v) {
    v("cluster_distance_m", cluster_distance_m, "labelled voxels this close join one object [m]");
    v("attribution_radius_m", attribution_radius_m,
      "a frontier label's ray this close to an object's centroid points at it [m]");
    v("proximity_radius_m", proximity_radius_m,
      "labels this close to a localized object's surface labels are its own [m]; 0: off");
    v("localized_min_voxels", localized_min_voxels,
      "labelled surface voxels of a localized object (n_vox)");
    v("localized_box_xy_m", localized_box_xy_m, "... within a box this wide and deep [m]");
    v("localized_box_z_m", localized_box_z_m, "... and this tall [m]");
    v("localized_min_surface_voxels", localized_min_surface_voxels,
      "labelled surface voxels of its own a localized object needs besides (0: any)");
    v("unconfirmed_after_detections", unconfirmed_after_detections,
      "detections after which an object not localized is unconfirmed (0: never)");
    v("confirmed_min_detections", confirmed_min_detections,
      "fewer detections leave an object tentative (1: every label counts)");
  }
};

struct ObjectHypothesis {
  int class_id = 0;
  int surface_voxels = 0;   // Labelled surface voxels.
  int frontier_voxels = 0;  // Labelled map-frontier voxels attributed to it (or its own).
  int shadow_voxels = 0;    // Labelled surface voxels of other clusters whose ray passes it.
  int box_voxels = 0;       // Most labels in a localized_box_m box centred on one of its own
                            // surface voxels (the localized test's count; 0 for frontier-only).
  AlignedBox extent_W;      // Of its own surface voxels' centres (frontier voxels' if none).
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  // Likewise.
  int detections = 0;                                    // Most detections any of its voxels took.
  double first_detection_s = -1;  // Earliest / latest labelling time of its voxels; -1: unknown
  double last_detection_s = -1;   // (a map from a version 1-2 checkpoint).
  bool localized = false;
  bool unconfirmed = false;
  bool tentative = false;
  std::vector<int> voxels;  // Indices into the voxels given, surface and frontier.

  // Neither localized, unconfirmed nor tentative: what an object-oriented gain should go for.
  bool open() const { return !localized && !unconfirmed && !tentative; }
};

struct ObjectHypotheses {
  std::vector<ObjectHypothesis> hypotheses;
  std::vector<int> of_voxel;  // Per voxel given: its hypothesis index.
};

// Most of h's own labelled surface voxels (of `voxels`, as given to buildHypotheses) inside a box
// xy_m x xy_m x z_m centred on one of them.
int densestSurfaceBox(const std::vector<LabelledVoxel>& voxels, const ObjectHypothesis& h,
                      double xy_m, double z_m);

// Groups `voxels` (as SemanticMap::labelledVoxels() lists them) into hypotheses. config must be
// valid (asserted).
ObjectHypotheses buildHypotheses(const std::vector<LabelledVoxel>& voxels,
                                 const HypothesisConfig& config);

}  // namespace ooe::mapping
