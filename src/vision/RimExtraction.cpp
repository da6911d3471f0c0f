// SPDX-License-Identifier: GPL-2.0-or-later
#include "RimExtraction.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "DepthCloud.h"

namespace p2pvs
{

namespace
{
//! How far from the pixel edge (in pixels along the pair) a projected bore point may lie and still be the edge's.
constexpr double kBoreSideGatePixels = 6;
//! ... and how deep behind the wall it may be, in opening thresholds: a point far deeper is the bore's far side or
//! its bottom, and on a bore drilled at an angle the normal's projection is off the mouth by the depth times the tilt.
constexpr double kBoreSideDepthThresholds = 6;
//! With flying pixels declared, a far pixel with the wall on this many of its four sides is taken as flying, not far.
constexpr int kFlyingWallSides = 3;
} // namespace

void classifyPixels(const Cloud &cloud, const WallPlane &plane, const HoleDetectorParams &params,
                    std::vector<PixelClass> &labels)
{
  labels.assign(cloud.size(), PixelClass::Opening);
  // Single precision and no temporaries: this runs on every pixel of every frame.
  const float nx = static_cast<float>(plane.n.x()), ny = static_cast<float>(plane.n.y()),
              nz = static_cast<float>(plane.n.z()), offset = static_cast<float>(plane.offset);
  const float k = static_cast<float>(params.openingSigmas * params.noise.sigma(1.0));
  const float q = static_cast<float>(params.noise.quantisation);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ &p = cloud[i];
    if (!std::isfinite(p.z))
      continue;
    const float d = nx * p.x + ny * p.y + nz * p.z + offset;
    const float threshold = k * p.z * p.z + q;
    labels[i] = d > threshold ? PixelClass::Opening : (d < -threshold ? PixelClass::Front : PixelClass::Wall);
  }
}

namespace
{
//! The integral image of a width x height mask (one row and column of zeros first): sum(x0..x1, y0..y1) in O(1).
void integrate(int width, int height, const std::vector<PixelClass> &labels, bool closed, const std::uint32_t *mask,
               std::vector<std::uint32_t> &out)
{
  const std::size_t stride = static_cast<std::size_t>(width) + 1;
  out.assign(stride * (static_cast<std::size_t>(height) + 1), 0);
  for (int v = 0; v < height; ++v) {
    std::uint32_t run = 0;
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      run += closed ? mask[i] : static_cast<std::uint32_t>(labels[i] == PixelClass::Wall);
      out[(v + 1) * stride + u + 1] = out[v * stride + u + 1] + run;
    }
  }
}

//! The sum of the integral image over the square of half-size r round (u, v), clipped to the image.
std::uint32_t boxSum(const std::vector<std::uint32_t> &sum, int width, int height, int u, int v, int r)
{
  const std::size_t stride = static_cast<std::size_t>(width) + 1;
  const int u0 = std::max(0, u - r), u1 = std::min(width, u + r + 1), v0 = std::max(0, v - r),
            v1 = std::min(height, v + r + 1);
  return sum[v1 * stride + u1] - sum[v0 * stride + u1] - sum[v1 * stride + u0] + sum[v0 * stride + u0];
}
} // namespace

DropoutClosing closeWallDropouts(const Cloud &cloud, std::vector<PixelClass> &labels,
                                 std::vector<std::uint32_t> &scratch, double trigger, int radius)
{
  DropoutClosing out;
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  if (width < 3 || height < 3 || labels.size() != static_cast<std::size_t>(width) * height ||
      cloud.size() != labels.size())
    return out;
  // Lone dropouts: a pixel without depth whose four neighbours are wall. A rim, a band or a shadow makes none; a
  // wall losing a share p of its pixels at random, with a share w read on the wall, some p w^3 of its wall pixels.
  std::size_t wall = 0, lone = 0;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (labels[i] == PixelClass::Wall) {
        ++wall;
        continue;
      }
      if (u == 0 || v == 0 || u + 1 == width || v + 1 == height || std::isfinite(cloud[i].z))
        continue;
      lone += labels[i - 1] == PixelClass::Wall && labels[i + 1] == PixelClass::Wall &&
              labels[i - width] == PixelClass::Wall && labels[i + width] == PixelClass::Wall;
    }
  if (wall == 0)
    return out;
  out.loneDropoutShare = static_cast<double>(lone) / static_cast<double>(wall);
  const int r = radius;
  if (!(trigger > 0) || !(out.loneDropoutShare > trigger) || r < 1)
    return out;
  out.closed = true;
  // Dilation: a pixel with a wall pixel in its square. Erosion: a pixel whose square is all dilated, the image's
  // outside counted as dilated so that the frame's border does not eat the wall.
  scratch.resize(labels.size());
  std::vector<std::uint32_t> sum;
  integrate(width, height, labels, false, nullptr, sum);
  std::uint32_t *dilated = scratch.data();
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      dilated[static_cast<std::size_t>(v) * width + u] = boxSum(sum, width, height, u, v, r) > 0;
  integrate(width, height, labels, true, dilated, sum);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      PixelClass &l = labels[static_cast<std::size_t>(v) * width + u];
      if (l != PixelClass::Opening)
        continue;
      const int u0 = std::max(0, u - r), u1 = std::min(width, u + r + 1), v0 = std::max(0, v - r),
                v1 = std::min(height, v + r + 1);
      const auto inside = static_cast<std::uint32_t>((u1 - u0) * (v1 - v0));
      if (boxSum(sum, width, height, u, v, r) == inside)
        l = PixelClass::Wall;
    }
  return out;
}

void unfattenOpenings(const Cloud &cloud, const CameraIntrinsics &K, const WallPlane &plane,
                      const HoleDetectorParams &params, const std::vector<PixelClass> &labels,
                      std::vector<PixelClass> &rimLabels, std::vector<std::uint32_t> &scratch)
{
  rimLabels = labels;
  const int width = static_cast<int>(cloud.width), height = static_cast<int>(cloud.height);
  const int r = params.fattening.radiusPixels;
  if (r < 1 || width < 3 || height < 3 || labels.size() != static_cast<std::size_t>(width) * height ||
      cloud.size() != labels.size())
    return;
  const double jump = params.fattening.jump;
  // Far: behind the wall by more than the jump (a fattened-over surface's depth); without depth, where its ray is
  // still inside the opening a jump behind the wall: the ray's point there, put back on the wall along n (a bore
  // along the normal is the mouth's shape all the way down), falls on an opening pixel. A pixel without depth just
  // inside the rim where the bore's side is seen (at grazing incidence, or a metal bore's lost depth) is no deeper
  // than that, and was not fattened over.
  const auto openingAt = [&](const Eigen::Vector3d &x) {
    if (!(x.z() > 0))
      return false;
    const long u = std::lround(K.fx * x.x() / x.z() + K.cx), v = std::lround(K.fy * x.y() / x.z() + K.cy);
    return u >= 0 && u < width && v >= 0 && v < height &&
           labels[static_cast<std::size_t>(v) * width + static_cast<std::size_t>(u)] == PixelClass::Opening;
  };
  scratch.resize(labels.size());
  std::uint32_t *far = scratch.data();
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      far[i] = 0;
      if (labels[i] != PixelClass::Opening)
        continue;
      const pcl::PointXYZ &q = cloud[i];
      if (std::isfinite(q.z)) {
        far[i] = plane.signedDistance(Eigen::Vector3d(q.x, q.y, q.z)) > jump;
        continue;
      }
      const Eigen::Vector3d ray = pixelRay(K, u, v);
      const double along = plane.n.dot(ray);
      if (std::abs(along) < 1e-9)
        continue;
      far[i] = openingAt((jump - plane.offset) / along * ray - jump * plane.n);
    }
  // A flying pixel read far opens true wall round it: a flying wall pixel at the rim, with the wall on the one side
  // and a fattened pixel (read as wall) on the other, opens the wall beyond it, a bump of 1 + r px; a flying fattened
  // pixel opens the true wall pixel beside it. Each has the wall on three or four of its sides, which a far pixel
  // the fattening left far (the wall within r of it fattened, the rest of the opening far) has only at a lone corner
  // of the opening's outline (docs/breakmap.md#flying-pixels-read-far).
  if (params.flyingPixels)
    for (int v = 1; v + 1 < height; ++v)
      for (int u = 1; u + 1 < width; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * width + u;
        if (!far[i] || !std::isfinite(cloud[i].z))
          continue;
        const int walls = (labels[i - 1] == PixelClass::Wall) + (labels[i + 1] == PixelClass::Wall) +
                          (labels[i - width] == PixelClass::Wall) + (labels[i + width] == PixelClass::Wall);
        if (walls >= kFlyingWallSides)
          far[i] = 0;
      }
  std::vector<std::uint32_t> sum;
  integrate(width, height, labels, true, far, sum);
  // A wall pixel within r of a far pixel.
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      PixelClass &l = rimLabels[static_cast<std::size_t>(v) * width + u];
      if (l == PixelClass::Wall && boxSum(sum, width, height, u, v, r) > 0)
        l = PixelClass::Opening;
    }
}

void extractRimPoints(const Cloud &cloud, const std::vector<PixelClass> &labels, const CameraIntrinsics &K,
                      const WallPlane &plane, const HoleDetectorParams &params, std::vector<RimPoint> &rim)
{
  rim.clear();
  const int W = K.width, H = K.height;
  auto add = [&](int uw, int vw, int uo, int vo) {
    Eigen::Vector3d edge, pw, po;
    if (!plane.intersect(pixelRay(K, 0.5 * (uw + uo), 0.5 * (vw + vo)), edge) ||
        !plane.intersect(pixelRay(K, uw, vw), pw) || !plane.intersect(pixelRay(K, uo, vo), po))
      return;
    // The bore's side seen behind the edge: the pixel one further in along the pair, whose label, unlike the
    // opening pixel's, was not decided by its own depth noise (the opening pixel's depth is past the threshold
    // because of it as often as not), projected on the wall along the normal: on the mouth's circle if it shows the
    // bore's side, within a few pixels of the edge.
    // With flying pixels (params.flyingPixels) no depth at the rim is the bore's side's for sure: a flying pixel reads
    // a depth drawn between the wall and the far surface on either side of the true edge, and one taken as the bore's
    // side, weighing some hundred pixel edges (rimEdgePixels), pulls the circle by its own error. The rim point is the
    // pixel edge's (docs/detector.md#flying-pixels-at-the-rim).
    if (params.flyingPixels) {
      rim.push_back({edge, edge, po - pw, 0.5f * (uw + uo), 0.5f * (vw + vo), false, 0.0});
      return;
    }
    double depth = 0;
    const auto project = [&](int u, int v, Eigen::Vector3d &out) {
      if (u < 0 || u >= W || v < 0 || v >= H)
        return false;
      const pcl::PointXYZ &q = cloud[static_cast<std::size_t>(v) * W + u];
      if (!std::isfinite(q.z))
        return false;
      const Eigen::Vector3d b(q.x, q.y, q.z);
      const double s = plane.signedDistance(b);
      const Eigen::Vector3d c = b - s * plane.n;
      // A fattened pixel (params.fattening) reads the wall: its depth is no bore side's.
      const double nearest = params.fattening.radiusPixels > 0 ? openingThreshold(params, b.z()) : 0.0;
      if (!(s > nearest) || s > kBoreSideDepthThresholds * openingThreshold(params, b.z()) ||
          (c - edge).norm() > kBoreSideGatePixels * (po - pw).norm())
        return false;
      out = c;
      depth = s;
      return true;
    };
    Eigen::Vector3d p = edge;
    bool fromDepth = project(2 * uo - uw, 2 * vo - vw, p);
    const pcl::PointXYZ &q = cloud[static_cast<std::size_t>(vo) * W + uo];
    if (!fromDepth && std::isfinite(q.z)) {
      const Eigen::Vector3d b(q.x, q.y, q.z);
      const double s = plane.signedDistance(b);
      const bool fattened = params.fattening.radiusPixels > 0 && !(s > openingThreshold(params, b.z()));
      if (s < 2 * openingThreshold(params, b.z()) && !fattened) {
        p = b - s * plane.n;
        depth = s;
        fromDepth = true;
      }
    }
    rim.push_back({p, edge, po - pw, 0.5f * (uw + uo), 0.5f * (vw + vo), fromDepth, fromDepth ? depth : 0.0});
  };
  for (int v = 0; v < H; ++v) {
    const PixelClass *row = labels.data() + static_cast<std::size_t>(v) * W;
    const PixelClass *below = v + 1 < H ? row + W : nullptr;
    for (int u = 0; u < W; ++u) {
      const PixelClass a = row[u];
      if (u + 1 < W && isRimPair(a, row[u + 1])) {
        if (a == PixelClass::Wall)
          add(u, v, u + 1, v);
        else
          add(u + 1, v, u, v);
      }
      if (below && isRimPair(a, below[u])) {
        if (a == PixelClass::Wall)
          add(u, v, u, v + 1);
        else
          add(u, v + 1, u, v);
      }
    }
  }
}

/*
  The connected components of the graph joining rim points closer than the tolerance: what PCL's Euclidean cluster
  extraction finds with a k-d tree, found here with a grid of cells one tolerance wide, so that a point's neighbours
  are in its own cell and the 26 around it. The arithmetic is FLANN's (single precision, squared distance strictly
  below the squared tolerance), the clusters are PCL's: each one's indices ascending, the largest first, clusters of
  one size in PCL's order.
*/
std::vector<std::vector<int>> clusterRim(const std::vector<RimPoint> &rim, double tolerance, int minSize)
{
  std::vector<std::vector<int>> out;
  if (rim.empty())
    return out;
  const int n = static_cast<int>(rim.size());
  const float tol = static_cast<float>(tolerance);
  const float radius2 = static_cast<float>(static_cast<double>(tol) * static_cast<double>(tol));
  if (!(tol > 0) || !std::isfinite(tol))
    return out;
  std::vector<Eigen::Vector3f> p(rim.size());
  for (int i = 0; i < n; ++i)
    p[i] = rim[i].onEdge.cast<float>();

  // Cells: a key packing three 21-bit cell coordinates, sorted with the points' indices.
  constexpr std::int64_t kBias = 1 << 20;
  const auto cellOf = [&](const Eigen::Vector3f &q) {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<std::int64_t>(std::floor(q[k] / tol)), -kBias + 2, kBias - 2);
    return c;
  };
  const auto keyOf = [&](const std::array<std::int64_t, 3> &c) {
    return ((c[0] + kBias) << 42) | ((c[1] + kBias) << 21) | (c[2] + kBias);
  };
  std::vector<std::pair<std::int64_t, int>> cells(rim.size());
  for (int i = 0; i < n; ++i)
    cells[i] = {keyOf(cellOf(p[i])), i};
  std::sort(cells.begin(), cells.end());

  std::vector<int> parent(rim.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 0; i < n; ++i) {
    const std::array<std::int64_t, 3> c = cellOf(p[i]);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::int64_t key = keyOf({c[0] + dx, c[1] + dy, c[2] + dz});
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, 0));
          for (; it != cells.end() && it->first == key; ++it) {
            const int j = it->second;
            if (j <= i)
              continue;
            const float ex = p[i].x() - p[j].x(), ey = p[i].y() - p[j].y(), ez = p[i].z() - p[j].z();
            float d2 = 0;
            d2 += ex * ex;
            d2 += ey * ey;
            d2 += ez * ez;
            if (d2 < radius2) {
              const int a = root(i), b = root(j);
              if (a != b)
                parent[std::max(a, b)] = std::min(a, b); // a component's root is its smallest index
            }
          }
        }
  }
  // Components in the order of their smallest index, as PCL's seeds are taken; indices ascending within each.
  std::vector<int> slot(rim.size(), -1);
  std::vector<std::vector<int>> all;
  for (int i = 0; i < n; ++i) {
    const int r = root(i);
    if (slot[r] < 0) {
      slot[r] = static_cast<int>(all.size());
      all.emplace_back();
    }
    all[slot[r]].push_back(i);
  }
  const std::size_t smallest = static_cast<std::size_t>(std::max(1, minSize));
  for (std::vector<int> &c : all)
    if (c.size() >= smallest)
      out.push_back(std::move(c));
  // PCL's own sort, on the same sequence of sizes: the same order, ties included.
  std::sort(out.rbegin(), out.rend(),
            [](const std::vector<int> &a, const std::vector<int> &b) { return a.size() < b.size(); });
  return out;
}

} // namespace p2pvs
