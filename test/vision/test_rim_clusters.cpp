// SPDX-License-Identifier: GPL-2.0-or-later
// clusterRim against PCL's Euclidean cluster extraction (k-d tree, FLANN), which it replaces: the same clusters, in
// the same order, with the same indices, on rims made to be hard for a grid (points on cell boundaries, chains that
// only join through a neighbouring cell, clusters of equal size, a tolerance that is not a round number).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include "RimExtraction.h"

using p2pvs::RimPoint;

namespace
{

std::vector<std::vector<int>> pclClusters(const std::vector<RimPoint> &rim, double tolerance, int minSize)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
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
  std::vector<std::vector<int>> out;
  for (const pcl::PointIndices &c : clusters)
    out.emplace_back(c.indices.begin(), c.indices.end());
  return out;
}

RimPoint at(const Eigen::Vector3d &p)
{
  RimPoint r;
  r.p = r.onEdge = p;
  r.toOpening = Eigen::Vector3d::UnitX();
  r.u = r.v = 0;
  return r;
}

} // namespace

TEST(RimClusters, SameAsPclOnRandomRims)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const double tolerance = 0.0013 + 0.0007 * (trial % 5); // m, as 2.5 pixel footprints at 0.4 to 1 m
    std::uniform_real_distribution<double> box(-0.03, 0.03), jitter(-0.6 * tolerance, 0.6 * tolerance);
    std::vector<RimPoint> rim;
    // Rings of about a hole's size, some broken into arcs, plus scattered specks.
    const int rings = 1 + trial % 4;
    for (int r = 0; r < rings; ++r) {
      const Eigen::Vector3d c(box(rng), box(rng), 0.6 + 0.1 * r);
      const double radius = 0.01 + 0.015 * (r % 2);
      const int n = 40 + 20 * r;
      for (int k = 0; k < n; ++k) {
        const double a = 2 * M_PI * k / n;
        if (trial % 3 == 0 && a > 4.5 && a < 5.2)
          continue; // a gap that splits the ring
        rim.push_back(at(c + Eigen::Vector3d(radius * std::cos(a) + jitter(rng), radius * std::sin(a), jitter(rng))));
      }
    }
    for (int k = 0; k < 30; ++k)
      rim.push_back(at(Eigen::Vector3d(box(rng), box(rng), 0.6 + box(rng))));
    // Points exactly on multiples of the tolerance (grid cell boundaries), and pairs of equal-sized clusters.
    for (int k = 0; k < 6; ++k)
      rim.push_back(at(Eigen::Vector3d(k * tolerance, 2 * tolerance, 0.5)));
    for (int k = 0; k < 6; ++k)
      rim.push_back(at(Eigen::Vector3d(k * 0.9 * tolerance, -0.05, 0.5)));
    std::shuffle(rim.begin(), rim.end(), rng);
    for (const int minSize : {1, 5, 8}) {
      const auto mine = p2pvs::clusterRim(rim, tolerance, minSize);
      const auto theirs = pclClusters(rim, tolerance, minSize);
      ASSERT_EQ(mine.size(), theirs.size()) << "trial " << trial << ", min size " << minSize;
      for (std::size_t c = 0; c < mine.size(); ++c)
        EXPECT_EQ(mine[c], theirs[c]) << "trial " << trial << ", cluster " << c;
    }
  }
}

TEST(RimClusters, EmptyAndDegenerate)
{
  EXPECT_TRUE(p2pvs::clusterRim({}, 0.002, 8).empty());
  const std::vector<RimPoint> one{at(Eigen::Vector3d(0, 0, 0.6))};
  EXPECT_EQ(p2pvs::clusterRim(one, 0.002, 1).size(), 1u);
  EXPECT_TRUE(p2pvs::clusterRim(one, 0.0, 1).empty());
}
