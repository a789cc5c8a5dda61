#pragma once
// An orthographic floor plan of a scenario (`ooe render --top`): x right, y up; the world's solid
// voxels (sim/free_space.h) by the height of their top (dark: the floor, light: 2.5 m and up;
// a roof from 0.25 m above the bounds' top is left out),
// each object's extent filled orange and its ground-truth box outlined red, the exploration
// bounds blue, the start green with a line along its heading.

#include <cmath>
#include <opencv2/core.hpp>

#include "ooe/scenarios/scenario.h"

namespace ooe::runner {

// World point (x, y) to the plan's pixel (column, row).
struct TopView {
  double x0 = 0, y1 = 0, m_per_px = 0.05;  // x of column 0's left edge, y of row 0's top edge.
  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::floor((x - x0) / m_per_px)),
            static_cast<int>(std::floor((y1 - y) / m_per_px))};
  }
};

// How far beyond the bounds the plan shows the world [m].
inline constexpr double kTopViewReachM = 2.0;

// The plan (BGR) of the world (up to kTopViewReachM beyond the bounds) and the bounds, with 0.5 m
// around, at m_per_px metres per pixel (one voxel a pixel); *view receives the mapping. Throws
// InputError for a plan over 8192 pixels a side.
cv::Mat renderTopView(const scenarios::Scenario& scenario, const scenarios::LoadedWorld& world,
                      double m_per_px, TopView* view);

}  // namespace ooe::runner
