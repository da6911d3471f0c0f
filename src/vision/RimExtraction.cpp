// SPDX-License-Identifier: GPL-2.0-or-later
#include "RimExtraction.h"

#include <cmath>

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include "DepthCloud.h"

namespace p2pvs
{

namespace
{
//! The opening threshold at depth z: openingSigmas sigma_z(z) plus one depth step.
double openingThreshold(const HoleDetectorParams &params, double z)
{
  return params.openingSigmas * params.noise.sigma(z) + params.noise.quantisation;
}
} // namespace

void classifyPixels(const Cloud &cloud, const WallPlane &plane, const HoleDetectorParams &params,
                    std::vector<std::uint8_t> &labels)
{
  labels.assign(cloud.size(), Opening);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const pcl::PointXYZ &q = cloud[i];
    if (!std::isfinite(q.z))
      continue;
    const Eigen::Vector3d p(q.x, q.y, q.z);
    const double d = plane.signedDistance(p);
    const double threshold = openingThreshold(params, p.z());
    labels[i] = d > threshold ? Opening : (d < -threshold ? Front : Wall);
  }
}

void extractRimPoints(const Cloud &cloud, const std::vector<std::uint8_t> &labels, const CameraIntrinsics &K,
                      const WallPlane &plane, const HoleDetectorParams &params, std::vector<RimPoint> &rim)
{
  rim.clear();
  const int W = K.width, H = K.height;
  auto add = [&](int uw, int vw, int uo, int vo) {
    Eigen::Vector3d edge, pw, po;
    if (!plane.intersect(pixelRay(K, 0.5 * (uw + uo), 0.5 * (vw + vo)), edge) ||
        !plane.intersect(pixelRay(K, uw, vw), pw) || !plane.intersect(pixelRay(K, uo, vo), po))
      return;
    Eigen::Vector3d p = edge;
    const pcl::PointXYZ &q = cloud[static_cast<std::size_t>(vo) * W + uo];
    if (std::isfinite(q.z)) {
      const Eigen::Vector3d b(q.x, q.y, q.z);
      const double s = plane.signedDistance(b);
      if (s < 2 * openingThreshold(params, b.z()))
        p = b - s * plane.n;
    }
    rim.push_back({p, edge, po - pw, 0.5f * (uw + uo), 0.5f * (vw + vo)});
  };
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::uint8_t a = labels[static_cast<std::size_t>(v) * W + u];
      if (u + 1 < W) {
        const std::uint8_t b = labels[static_cast<std::size_t>(v) * W + u + 1];
        if (a == Wall && b == Opening)
          add(u, v, u + 1, v);
        else if (a == Opening && b == Wall)
          add(u + 1, v, u, v);
      }
      if (v + 1 < H) {
        const std::uint8_t b = labels[static_cast<std::size_t>(v + 1) * W + u];
        if (a == Wall && b == Opening)
          add(u, v, u, v + 1);
        else if (a == Opening && b == Wall)
          add(u, v + 1, u, v);
      }
    }
}

std::vector<std::vector<int>> clusterRim(const std::vector<RimPoint> &rim, double tolerance, int minSize)
{
  std::vector<std::vector<int>> out;
  if (rim.empty())
    return out;
  Cloud::Ptr cloud(new Cloud);
  cloud->resize(rim.size());
  for (std::size_t i = 0; i < rim.size(); ++i)
    (*cloud)[i].getVector3fMap() = rim[i].onEdge.cast<float>();
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(std::max(1, minSize));
  ec.setMaxClusterSize(static_cast<int>(rim.size()));
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  for (const pcl::PointIndices &c : clusters)
    out.emplace_back(c.indices.begin(), c.indices.end());
  return out;
}

} // namespace p2pvs
