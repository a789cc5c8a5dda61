// Projective (voxel-centric) TSDF integration, as KinectFusion and nvblox integrate: every voxel of
// the camera's frustum is projected once into the depth image and updated from the one pixel its
// centre falls on. A ray caster instead walks every sampled pixel's ray through up to 4 m of voxels
// and visits most voxels many times; here each voxel costs one projection and one depth read, and
// free space and the truncation band come out of the same loop.
//
// The voxels are visited in chunks of up to 4^3 that lie in one block, and their 2^3 sub-chunks. A
// chunk is skipped when it lies off the frustum's side planes, projects outside the image, or lies
// deeper than every pixel of its footprint reaches (the depth plus the truncation distance, or the
// range for a pixel with no return): behind a wall at 1 m the rest of the 4 m frustum costs
// nothing.
//
// One pixel per voxel would carve thin bodies away: an arm, a chair leg or a window frame that
// covers part of a voxel leaves its centre's pixel seeing the wall behind. A voxel whose centre
// pixel sees past it therefore also reads the nearest return over the middle of its footprint (a
// pyramid of 2^l x 2^l minima of the depth image) and takes that surface when it lies within the
// band, as the ray that hits the arm makes its voxel a surface in a ray caster.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "ooe/mapping/map_impl.h"

namespace ooe::mapping {

namespace {

constexpr int kTile = 8;       // Pixels per side of a tile of the reach image.
constexpr int kMinLevels = 5;  // Levels of the nearest-return pyramid: cells up to 32 x 32 pixels.

// floor(c) clamped to [0, n - 1]. Clamped before the cast: a voxel beside the camera's plane
// projects beyond int's range, where the cast is undefined; a NaN goes to 0.
int clampedIndex(double c, int n) {
  if (!(c >= 0.0)) return 0;
  if (c >= n - 1.0) return n - 1;
  return static_cast<int>(c);
}

// Four floats (GCC/Clang vector extension: SSE2 on x86-64).
using Float4 = float __attribute__((vector_size(16)));

// The larger (kMax) or smaller of two values or, lane by lane, of two vectors. The pyramids hold
// no NaN, so the order of a reduction does not change its result.
template <bool kMax, typename T>
inline T pick(T a, T b) {
  if constexpr (kMax)
    return a > b ? a : b;
  else
    return a < b ? a : b;
}

// Columns 0..7 of a row (lo: 0..3, hi: 4..7) reduced in pairs (0, 1), (2, 3), ... to four cells.
template <bool kMax>
inline Float4 pairColumns(Float4 lo, Float4 hi) {
  return pick<kMax>(__builtin_shufflevector(lo, hi, 0, 2, 4, 6),
                    __builtin_shufflevector(lo, hi, 1, 3, 5, 7));
}

// One row of a 2 x 2 reduction: rows a and b of w_src cells into w_dst = ceil(w_src / 2) cells
// (an odd last column pairs with itself); eight source columns at a time.
template <bool kMax>
void reduceRows(const float* a, const float* b, int w_src, int w_dst, float* out) {
  const int groups = w_src / 8;
  for (int g = 0; g < groups; ++g) {
    Float4 a0, a1, b0, b1;
    std::memcpy(&a0, a + 8 * g, sizeof(a0));
    std::memcpy(&a1, a + 8 * g + 4, sizeof(a1));
    std::memcpy(&b0, b + 8 * g, sizeof(b0));
    std::memcpy(&b1, b + 8 * g + 4, sizeof(b1));
    const Float4 o = pairColumns<kMax>(pick<kMax>(a0, b0), pick<kMax>(a1, b1));
    std::memcpy(out + 4 * g, &o, sizeof(o));
  }
  for (int x = 4 * groups; x < w_dst; ++x) {
    const int x0 = 2 * x, x1 = std::min(2 * x + 1, w_src - 1);
    out[x] = pick<kMax>(pick<kMax>(a[x0], a[x1]), pick<kMax>(b[x0], b[x1]));
  }
}

}  // namespace

void SemanticMap::Impl::integrateProjective(const Frame& frame) {
  const PinholeCamera& cam = frame.camera;
  const Transformation& T = frame.T_W_C;
  const Eigen::Vector3d o = T.translation();
  const Eigen::Matrix3d R_C_W = T.linear().transpose();
  const int w_px = std::min(cam.width(), frame.depth_m.width());
  const int h_px = std::min(cam.height(), frame.depth_m.height());
  const int stride_px = frame.depth_m.width();
  const float* depth = frame.depth_m.data();
  const double fx = cam.fx(), fy = cam.fy(), cx = cam.cx(), cy = cam.cy();
  const double range = cam.rangeM(), near = cam.nearM();
  const bool carve = config.carve_no_return;
  const double max_offset2 = config.border_ray_max_offset_m * config.border_ray_max_offset_m;
  const bool constant = config.weighting == "constant";
  const bool keep_occupied = config.border_keeps_occupied;
  const float w_clear = constant ? 1.f : static_cast<float>(1.0 / (range * range));
  stats.pixel_stride = 1;
  ++scan;

  // Two pyramids of the depth image, from one pass over its pixels (eight columns of two rows at
  // a time) into 2 x 2 cells, then 2 x 2 reductions:
  // - reach: how deep along the optical axis a voxel can be and still be updated from a cell's
  //   pixels (a return at z updates up to z + trunc along its ray, so at most that in z; a pixel
  //   without a return clears up to the range); maxima, from 8 x 8-pixel tiles up;
  // - nearest: the nearest return of a cell (+inf: none), cells of 2^l x 2^l, l = 1..kMinLevels.
  // -inf reach / +inf nearest: nothing in the cell says anything (NaN or infinite depths are
  // sensor faults, returns nearer than near_m say nothing).
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  const float range_f = static_cast<float>(range), near_f = static_cast<float>(near);
  const float clear_reach = carve ? range_f : kNone;
  const float inf = std::numeric_limits<float>::infinity();
  const Eigen::Vector2i d1((w_px + 1) / 2, (h_px + 1) / 2);
  nearest_levels.resize(kMinLevels + 1);
  nearest_dims.resize(kMinLevels + 1);
  nearest_dims[0] = Eigen::Vector2i(w_px, h_px);
  nearest_dims[1] = d1;
  std::vector<float>& near1 = nearest_levels[1];
  std::vector<float>& reach1 = reach_half;
  near1.resize(static_cast<size_t>(d1.x()) * d1.y());
  reach1.resize(near1.size());
  {
    const Float4 v_near = near_f - Float4{}, v_range = range_f - Float4{}, v_inf = inf - Float4{},
                 v_trunc = trunc - Float4{}, v_clear = clear_reach - Float4{},
                 v_none = kNone - Float4{}, v_zero = Float4{};
    // Lanes as bits: the selections below are spelled as masks (and, and-not, or), which GCC
    // turns into three instructions where a vector ?: costs it a mask inversion and copies.
    using Int4 = int __attribute__((vector_size(16)));
    const auto bits = [](Float4 f) {
      Int4 i;
      std::memcpy(&i, &f, sizeof(i));
      return i;
    };
    const auto floats = [](Int4 i) {
      Float4 f;
      std::memcpy(&f, &i, sizeof(f));
      return f;
    };
    const Int4 i_none = bits(v_none), i_inf = bits(v_inf), i_clear = bits(v_clear);
    // Four pixels: their returns (-inf for the maximum, +inf for the minimum where none) and
    // whether they clear up to the range (no return). A cell's reach is its farthest return plus
    // the truncation distance (the same float as the farthest of the sums), or the clearing
    // reach where that is farther.
    const auto pixels = [&](const float* z_px, Float4* far, Float4* nearest, Int4* none)
        __attribute__((always_inline)) {
      Float4 z;
      std::memcpy(&z, z_px, sizeof(z));
      const Int4 ret = (z >= v_near) & (z <= v_range);
      const Int4 z_ret = ret & bits(z);
      *far = floats(z_ret | (~ret & i_none));
      *nearest = floats(z_ret | (~ret & i_inf));
      *none = (z <= v_zero) | ((z > v_range) & (z < v_inf));
    };
    const int groups = w_px / 8;  // Whole groups of eight columns; the rest cell by cell.
    for (int y = 0; y < d1.y(); ++y) {
      const float* ra = depth + static_cast<size_t>(2 * y) * stride_px;
      const float* rb = depth + static_cast<size_t>(std::min(2 * y + 1, h_px - 1)) * stride_px;
      float* out_r = reach1.data() + static_cast<size_t>(y) * d1.x();
      float* out_n = near1.data() + static_cast<size_t>(y) * d1.x();
      for (int g = 0; g < groups; ++g) {
        // Eight columns of the two rows: the rows combined per column, then the columns paired.
        Float4 f[4], m[4];
        Int4 c[4];
        pixels(ra + 8 * g, &f[0], &m[0], &c[0]);
        pixels(ra + 8 * g + 4, &f[1], &m[1], &c[1]);
        pixels(rb + 8 * g, &f[2], &m[2], &c[2]);
        pixels(rb + 8 * g + 4, &f[3], &m[3], &c[3]);
        const Float4 far4 = pairColumns<true>(pick<true>(f[0], f[2]), pick<true>(f[1], f[3]));
        const Float4 near4 = pairColumns<false>(pick<false>(m[0], m[2]), pick<false>(m[1], m[3]));
        const Int4 c_lo = c[0] | c[2], c_hi = c[1] | c[3];
        const Int4 none4 = __builtin_shufflevector(c_lo, c_hi, 0, 2, 4, 6) |
                           __builtin_shufflevector(c_lo, c_hi, 1, 3, 5, 7);
        const Float4 reach4 =
            pick<true>(far4 + v_trunc, floats((none4 & i_clear) | (~none4 & i_none)));
        std::memcpy(out_r + 4 * g, &reach4, sizeof(reach4));
        std::memcpy(out_n + 4 * g, &near4, sizeof(near4));
      }
      for (int x = 4 * groups; x < d1.x(); ++x) {
        const int x0 = 2 * x, x1 = std::min(2 * x + 1, w_px - 1);
        float rr = kNone, nn = inf;
        for (const float z : {ra[x0], ra[x1], rb[x0], rb[x1]}) {
          const bool ret = z >= near_f && z <= range_f;
          const bool none = z <= 0.f || (z > range_f && z < inf);
          rr = std::max(rr, none ? clear_reach : (ret ? z + trunc : kNone));
          nn = std::min(nn, ret ? z : inf);
        }
        out_r[x] = rr;
        out_n[x] = nn;
      }
    }
  }
  // 2 x 2 reductions of a level of size dp (max or min).
  const auto reduce = [](const std::vector<float>& src, const Eigen::Vector2i& dp, bool take_max,
                         std::vector<float>* dst) {
    const Eigen::Vector2i dn((dp.x() + 1) / 2, (dp.y() + 1) / 2);
    dst->resize(static_cast<size_t>(dn.x()) * dn.y());
    for (int y = 0; y < dn.y(); ++y) {
      const float* a = src.data() + static_cast<size_t>(2 * y) * dp.x();
      const float* b = src.data() + static_cast<size_t>(std::min(2 * y + 1, dp.y() - 1)) * dp.x();
      float* out = dst->data() + static_cast<size_t>(y) * dn.x();
      if (take_max)
        reduceRows<true>(a, b, dp.x(), dn.x(), out);
      else
        reduceRows<false>(a, b, dp.x(), dn.x(), out);
    }
    return dn;
  };
  for (int l = 2; l <= kMinLevels; ++l)
    nearest_dims[l] = reduce(nearest_levels[l - 1], nearest_dims[l - 1], false, &nearest_levels[l]);
  // Reach: 4 x 4 then 8 x 8 pixels (the tiles, reach level 0), then coarser levels of 2 x 2
  // maxima for chunks that cover much of the image (the buffers are kept from frame to frame).
  const Eigen::Vector2i d2 = reduce(reach1, d1, true, &reach_quarter);
  if (reach_levels.empty()) reach_levels.emplace_back();
  reach_dims.assign(1, reduce(reach_quarter, d2, true, &reach_levels[0]));
  while (reach_dims.back().x() > 2 || reach_dims.back().y() > 2) {
    const size_t l = reach_dims.size();
    if (reach_levels.size() <= l) reach_levels.emplace_back();
    reach_dims.push_back(reduce(reach_levels[l - 1], reach_dims.back(), true, &reach_levels[l]));
  }
  reach_levels.resize(reach_dims.size());
  float reach_all = kNone;
  for (float t : reach_levels.back()) reach_all = std::max(reach_all, t);
  // The reach over pixels [px0, px1] x [py0, py1] (inclusive, inside the image), from the finest
  // level where the rectangle spans at most 4 x 4 cells: an upper bound of the exact maximum.
  const auto reachOver = [&](int px0, int px1, int py0, int py1) {
    const int levels = static_cast<int>(reach_levels.size());
    for (int l = 0;; ++l) {
      const int cell = kTile << l;
      const int x0 = px0 / cell, x1 = px1 / cell, y0 = py0 / cell, y1 = py1 / cell;
      if ((x1 - x0 + 1) * (y1 - y0 + 1) > 16 && l + 1 < levels) continue;
      const std::vector<float>& t = reach_levels[l];
      const int w = reach_dims[l].x();
      float m = kNone;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) m = std::max(m, t[static_cast<size_t>(y) * w + x]);
      return m;
    }
  };
  if (!(reach_all > 0.f)) return;

  // The nearest return in the 2 x 2 cells of level l around image point (u, v): at least the
  // cell's half-width around it, at most 1.5 cells.
  const auto nearestAround = [&](int l, double u, double v) {
    const double c = static_cast<double>(1 << l);
    const Eigen::Vector2i& dl = nearest_dims[l];
    const int x0 = clampedIndex(u / c - 0.5, dl.x());
    const int y0 = clampedIndex(v / c - 0.5, dl.y());
    const int x1 = std::min(x0 + 1, dl.x() - 1), y1 = std::min(y0 + 1, dl.y() - 1);
    float m = inf;
    for (const int y : {y0, y1})
      for (const int x : {x0, x1}) {
        float z;
        if (l == 0) {
          z = depth[static_cast<size_t>(y) * stride_px + x];
          if (!(z >= near_f && z <= range_f)) z = inf;
        } else {
          z = nearest_levels[l][static_cast<size_t>(y) * dl.x() + x];
        }
        m = std::min(m, z);
      }
    return m;
  };

  // The frustum's bounding box in voxels: the camera and the image corners at the deepest reach.
  Eigen::Vector3d lo = o, hi = o;
  for (const double u : {0.0, static_cast<double>(w_px)})
    for (const double v : {0.0, static_cast<double>(h_px)}) {
      const Eigen::Vector3d p_C((u - cx) / fx * reach_all, (v - cy) / fy * reach_all, reach_all);
      const Eigen::Vector3d p_W = T * p_C;
      lo = lo.cwiseMin(p_W);
      hi = hi.cwiseMax(p_W);
    }
  const Eigen::Vector3i v_lo = indexOf(lo - Eigen::Vector3d::Constant(r)),
                        v_hi = indexOf(hi + Eigen::Vector3d::Constant(r));
  const int cs = std::min(4, n);  // Chunk edge in voxels (divides the block edge).
  // A voxel whose cube reaches into the frustum is updated even when its centre lies outside, as a
  // ray caster updates every voxel a ray crosses: near the camera half a voxel is a wide angle
  // (at 0.3 m, 18 deg), and without it the space beside and around the vehicle stays unknown.
  // Bounding-sphere radius of a chunk grown by a voxel's (for its footprint in the image).
  const double rho = 0.5 * std::sqrt(3.0) * (cs + 1) * r;
  const double x_l = -cx / fx, x_r = (w_px - cx) / fx, y_t = -cy / fy, y_b = (h_px - cy) / fy;
  const Eigen::Vector3d n_l = Eigen::Vector3d(1, 0, -x_l).normalized();
  const Eigen::Vector3d n_r = Eigen::Vector3d(-1, 0, x_r).normalized();
  const Eigen::Vector3d n_t = Eigen::Vector3d(0, 1, -y_t).normalized();
  const Eigen::Vector3d n_b = Eigen::Vector3d(0, -1, y_b).normalized();
  Eigen::Matrix<double, 4, 3> N;  // Rows: the inward normals of the side planes.
  N.row(0) = n_l;
  N.row(1) = n_r;
  N.row(2) = n_t;
  N.row(3) = n_b;
  const auto floorDiv = [](int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); };
  const Eigen::Vector3i c_lo(floorDiv(v_lo.x(), cs), floorDiv(v_lo.y(), cs),
                             floorDiv(v_lo.z(), cs));
  const Eigen::Vector3i c_hi(floorDiv(v_hi.x(), cs), floorDiv(v_hi.y(), cs),
                             floorDiv(v_hi.z(), cs));
  // One voxel step along each world axis, in the camera frame, and the change it makes to the
  // signed distances to the four side planes (inside >= 0).
  const Eigen::Vector3d step_x = R_C_W.col(0) * r, step_y = R_C_W.col(1) * r,
                        step_z = R_C_W.col(2) * r;
  const Eigen::Vector4d plane_x = N * step_x, plane_y = N * step_y, plane_z = N * step_z;
  // Half a voxel's extent along each plane normal and along the optical axis (the support of an
  // axis-aligned cube): a box of voxels whose centres span e voxels reaches (e + 1) times this
  // beyond its centre.
  const Eigen::Vector4d sup_v =
      0.5 * (plane_x.cwiseAbs() + plane_y.cwiseAbs() + plane_z.cwiseAbs());
  const double sup_v_z =
      0.5 * (std::fabs(step_x.z()) + std::fabs(step_y.z()) + std::fabs(step_z.z()));
  const int ss = std::max(1, cs / 2);  // Sub-chunk edge in voxels.
  const double w_d = w_px, h_d = h_px;

  // The reach over the image footprint of a sphere of radius rho_s around c_C whose nearest
  // voxel lies at depth z_near: reach_all where the footprint is unbounded (the sphere reaches the
  // camera's plane), -inf where it lies off the image.
  const auto footprintReach = [&](const Eigen::Vector3d& c_C, double rho_s, double z_near) {
    if (z_near <= 1e-3) return reach_all;
    const double z_far = c_C.z() + rho_s;
    const double z_n = c_C.z() - rho_s;
    if (z_n <= 1e-3) return reach_all;
    const double x_a = c_C.x() - rho_s, x_b = c_C.x() + rho_s;
    const double y_a = c_C.y() - rho_s, y_b = c_C.y() + rho_s;
    const double u0 = cx + fx * std::min(x_a / z_n, x_a / z_far);
    const double u1 = cx + fx * std::max(x_b / z_n, x_b / z_far);
    const double vv0 = cy + fy * std::min(y_a / z_n, y_a / z_far);
    const double vv1 = cy + fy * std::max(y_b / z_n, y_b / z_far);
    if (u1 < 0.0 || u0 >= w_d || vv1 < 0.0 || vv0 >= h_d) return kNone;
    return reachOver(static_cast<int>(std::max(u0, 0.0)), static_cast<int>(std::min(u1, w_d - 1)),
                     static_cast<int>(std::max(vv0, 0.0)),
                     static_cast<int>(std::min(vv1, h_d - 1)));
  };

  for (int chz = c_lo.z(); chz <= c_hi.z(); ++chz)
    for (int chy = c_lo.y(); chy <= c_hi.y(); ++chy)
      for (int chx = c_lo.x(); chx <= c_hi.x(); ++chx) {
        const Eigen::Vector3i v0(chx * cs, chy * cs, chz * cs);
        const Eigen::Vector3d centre_C =
            R_C_W * ((v0.cast<double>() + Eigen::Vector3d::Constant(0.5 * cs)) * r - o);
        // Cull: off the side planes, behind the camera, beyond the deepest reach, off the image,
        // behind the surfaces.
        const Eigen::Vector4d d_c = N * centre_C;
        if (((d_c + cs * sup_v).array() < 0.0).any()) continue;
        const double z_near = centre_C.z() - cs * sup_v_z;
        if (centre_C.z() + cs * sup_v_z <= 0.0 || z_near > reach_all) continue;
        const float chunk_reach = footprintReach(centre_C, rho, z_near);
        if (z_near > chunk_reach) continue;
        Block* b = nullptr;  // Allocated at the chunk's first update.
        // Updates voxel vi at p_C from pixel (col, row); `centred`: its centre projects there
        // (at image point (u, v)).
        // Inlined: called once per voxel, an out-of-line call was a third of the integrator.
        const auto update = [&](const Eigen::Vector3d& p_C, const Eigen::Vector3i& vi, int col,
                                int row, bool centred, double u, double v)
            __attribute__((always_inline)) {
          const float z = depth[static_cast<size_t>(row) * stride_px + col];
          const double z_v = p_C.z();
          // A border pixel's ray (non-centred updates): its length per unit depth and the
          // voxel centre's distance along it; computed once, where first needed.
          double ray_norm = 0.0, along = 0.0;
          const auto borderRay = [&] {
            const double xn = (col + 0.5 - cx) / fx, yn = (row + 0.5 - cy) / fy;
            ray_norm = std::sqrt(xn * xn + yn * yn + 1.0);
            along = (p_C.x() * xn + p_C.y() * yn + z_v) / ray_norm;
          };
          if (!centred && max_offset2 > 0.0 && z_v > 0.0) {
            // The ray must pass near the centre (border_ray_max_offset_m).
            borderRay();
            if (p_C.squaredNorm() - along * along > max_offset2) return;
          }
          float sdf, w;
          if (z >= near_f && z <= range_f) {
            // Beyond the band: the distance along the ray exceeds the one along the axis.
            if (z_v - z > trunc) return;
            if (centred) {
              // Projective distance along the voxel's own ray: the surface lies at z / z_v of it.
              sdf = static_cast<float>(p_C.norm() * (z / z_v - 1.0));
            } else {
              // Along the pixel's ray, as a ray caster measures a voxel it crosses off-centre.
              if (ray_norm == 0.0) borderRay();
              sdf = static_cast<float>(z * ray_norm - along);
            }
            if (sdf < -trunc) return;
            w = dropoffWeight(sdf, constant ? 1.f : 1.f / (z * z));
            if (w <= 0.f) return;
          } else if (z <= 0.f || (z > range_f && z < inf)) {
            // No return: nothing within range along this ray (carve_no_return).
            if (!carve || p_C.squaredNorm() > range * range) return;
            sdf = trunc;
            w = w_clear;
          } else {
            return;  // NaN, infinite, or nearer than near_m: says nothing.
          }
          if (centred && sdf > half_voxel) {
            // The centre sees past the voxel: the nearest return over the middle of its
            // footprint (cells of about a third of its projected width).
            const double third_px = fx * r / (3.0 * z_v);
            int l = 0;
            while (l < kMinLevels && static_cast<double>(2 << l) <= third_px) ++l;
            const float z_min = nearestAround(l, u, v);
            if (z_min < z) {
              const float sdf_min = static_cast<float>(p_C.norm() * (z_min / z_v - 1.0));
              if (sdf_min >= -trunc && sdf_min < sdf) {
                const float w_min = dropoffWeight(sdf_min, constant ? 1.f : 1.f / (z_min * z_min));
                if (w_min > 0.f) {
                  sdf = sdf_min;
                  w = w_min;
                }
              }
            }
          }
          if (b == nullptr) b = allocate(blockOf(vi));
          const int lin = linearOf(vi);
          if (!centred && keep_occupied && sdf > half_voxel) {
            // The border ray passes up to a voxel from the centre and may only graze the surface
            // the voxel holds: it does not push a voxel that reads occupied towards free
            // (border_keeps_occupied).
            if (classOf(b->tsdf[lin]) == VoxelClass::kOccupied) return;
          }
          updateTsdfIn(b, lin, vi, sdf, w);
        };
        // Sub-chunks of ss^3 voxels, culled against the side planes and the chunk's reach (culled
        // by their own footprint's reach too, 10 % fewer voxels were projected, at a cost of more
        // time than that saved: four divisions and a pyramid read per sub-chunk).
        for (int sz = 0; sz < cs; sz += ss)
          for (int sy = 0; sy < cs; sy += ss)
            for (int sx = 0; sx < cs; sx += ss) {
              const Eigen::Vector3i s0 = v0 + Eigen::Vector3i(sx, sy, sz);
              const Eigen::Vector3d sc_C =
                  R_C_W * ((s0.cast<double>() + Eigen::Vector3d::Constant(0.5 * ss)) * r - o);
              if (((N * sc_C + ss * sup_v).array() < 0.0).any()) continue;
              if (sc_C.z() - ss * sup_v_z > chunk_reach || sc_C.z() + ss * sup_v_z <= 0.0) continue;
              const Eigen::Vector3d p0_C =
                  R_C_W * ((s0.cast<double>() + Eigen::Vector3d::Constant(0.5)) * r - o);
              const Eigen::Vector4d d0 = N * p0_C;
              for (int k = 0; k < ss; ++k)
                for (int j = 0; j < ss; ++j) {
                  Eigen::Vector3d p_C = p0_C + step_y * j + step_z * k;
                  Eigen::Vector4d d = d0 + plane_y * j + plane_z * k;
                  for (int i = 0; i < ss; ++i, p_C += step_x, d += plane_x) {
                    // The voxel's cube misses the frustum.
                    if (((d + sup_v).array() < 0.0).any() || p_C.z() <= -sup_v_z) continue;
                    ++stats.voxels_projected;
                    const Eigen::Vector3i vi = s0 + Eigen::Vector3i(i, j, k);
                    const double z_v = p_C.z();
                    if (z_v > 0.0) {
                      const double inv_z = 1.0 / z_v;
                      const double u = fx * p_C.x() * inv_z + cx, v = fy * p_C.y() * inv_z + cy;
                      if (u >= 0.0 && u < w_d && v >= 0.0 && v < h_d) {
                        update(p_C, vi, static_cast<int>(u), static_cast<int>(v), true, u, v);
                      } else {
                        // The voxel reaches into the frustum but its centre does not: the
                        // border pixel nearest its projection.
                        update(p_C, vi, clampedIndex(u, w_px), clampedIndex(v, h_px), false, u, v);
                      }
                    } else {
                      // Around the camera itself: the principal point's pixel.
                      update(p_C, vi, clampedIndex(cx, w_px), clampedIndex(cy, h_px), false, cx,
                             cy);
                    }
                  }
                }
            }
      }
}

}  // namespace ooe::mapping
