// SPDX-License-Identifier: GPL-2.0-or-later
// Milliseconds per 848x480 D435-like frame at 0.6 m (frontal, 50 mm hole) for the HoleDetector, beside baselines
// measured in the same run: the depth-to-cloud conversion, a full-resolution plane segmentation alone, and the naive
// PCL pipeline a first design would use (full-resolution RANSAC plane + normals + BoundaryEstimation + circle RANSAC,
// no cropping). Prints Google Benchmark's table, then ratios and each pipeline's accuracy against the truth.
// BM_HoleDetectorWindow is the servo's case: the expected position known (here 1 cm off the truth, as a prediction from
// the last frame would be), and the search window of 3 diameters around it; the summary prints its ratio to the full
// frame's BM_HoleDetector, measured in the same run. For one core: taskset -c 0 bench_hole_detector.
#include <benchmark/benchmark.h>

#include "support/BenchReport.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <vector>

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <p2pvs/vision/HoleDetector.h>

#include "support/SyntheticDepth.h"

namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using p2pvs::CameraIntrinsics;

struct Frames {
  CameraIntrinsics K;
  vpHomogeneousMatrix cMh;
  std::vector<std::vector<std::uint16_t>> depth;
  std::vector<Cloud::Ptr> clouds;
};

Cloud::Ptr toCloud(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K)
{
  Cloud::Ptr cloud(new Cloud(K.width, K.height));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < K.height; ++v)
    for (int u = 0; u < K.width; ++u) {
      const double z = depth[v * K.width + u] * 0.001;
      cloud->at(u, v) =
          z > 0 ? pcl::PointXYZ((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z) : pcl::PointXYZ(nan, nan, nan);
    }
  cloud->is_dense = false;
  return cloud;
}

const Frames &frames()
{
  static const Frames all = [] {
    Frames f;
    const p2pvs::test::SyntheticScene scene{{p2pvs::test::SyntheticHole{}}};
    const vpHomogeneousMatrix wMc = p2pvs::test::scanPose(0.6, 0, 0, 0);
    f.cMh = wMc.inverse() * p2pvs::test::holePose(scene.holes[0]);
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      p2pvs::test::SensorEffects e;
      e.seed = seed;
      f.depth.push_back(p2pvs::test::renderDepth(scene, wMc, f.K, e));
      f.clouds.push_back(toCloud(f.depth.back(), f.K));
    }
    return f;
  }();
  return all;
}

// Accuracy of the last frame each benchmark processed, for the summary.
std::map<std::string, std::pair<double, double>> g_accuracy; // centre mm, axis deg; NaN when not found

void record(const std::string &name, bool found, const vpHomogeneousMatrix &cMh)
{
  double centre = std::numeric_limits<double>::quiet_NaN(), axis = centre;
  if (found) {
    p2pvs::test::poseErrors(cMh, frames().cMh, centre, axis);
    centre *= 1000;
  }
  g_accuracy[name] = {centre, axis};
}

void BM_DepthToCloud(benchmark::State &state)
{
  const Frames &f = frames();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(toCloud(f.depth[i++ % f.depth.size()], f.K));
}

void BM_PlaneFullResolution(benchmark::State &state)
{
  const Frames &f = frames();
  std::size_t i = 0;
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.005);
    seg.setInputCloud(f.clouds[i++ % f.clouds.size()]);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    seg.segment(inliers, coefficients);
    benchmark::DoNotOptimize(coefficients.values.data());
  }
}

void runDetector(benchmark::State &state, const std::string &name, bool bore, double window = 0)
{
  const Frames &f = frames();
  p2pvs::HoleDetectorParams params;
  params.fitBoreAxis = bore;
  if (window > 0) {
    params.searchWindowDiameters = window;
    vpColVector expected(3);
    expected[0] = f.cMh[0][3] + 0.01;
    expected[1] = f.cMh[1][3] - 0.01;
    expected[2] = f.cMh[2][3];
    params.expectedPosition = expected;
  }
  p2pvs::HoleDetector detector(params);
  std::size_t i = 0;
  p2pvs::HoleDetection d;
  int fromWindow = 0;
  for (auto _ : state) {
    d = detector.detect(f.depth[i++ % f.depth.size()], f.K);
    fromWindow += d.fromWindow;
  }
  if (window > 0 && fromWindow != static_cast<int>(state.iterations()))
    state.SkipWithError("the window missed the hole: the full frame was searched too");
  record(name, d.found, d.cMh);
}
void BM_HoleDetector(benchmark::State &state)
{
  runDetector(state, "BM_HoleDetector", true);
}
void BM_HoleDetectorNoBoreFit(benchmark::State &state)
{
  runDetector(state, "BM_HoleDetectorNoBoreFit", false);
}
void BM_HoleDetectorWindow(benchmark::State &state)
{
  runDetector(state, "BM_HoleDetectorWindow", true, 3);
}
void BM_HoleDetectorWindowNoBoreFit(benchmark::State &state)
{
  runDetector(state, "BM_HoleDetectorWindowNoBoreFit", false, 3);
}

void BM_NaivePipeline(benchmark::State &state)
{
  const Frames &f = frames();
  std::size_t i = 0;
  bool found = false;
  vpHomogeneousMatrix cMh;
  for (auto _ : state) {
    const Cloud::Ptr &organized = f.clouds[i++ % f.clouds.size()];
    Cloud::Ptr cloud(new Cloud);
    pcl::Indices kept;
    pcl::removeNaNFromPointCloud(*organized, *cloud, kept);

    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.005); // 3 sigma_z at 0.6 m plus a depth step
    seg.setInputCloud(cloud);
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients plane;
    seg.segment(*inliers, plane);
    Cloud::Ptr wall(new Cloud);
    pcl::ExtractIndices<pcl::PointXYZ> extract;
    extract.setInputCloud(cloud);
    extract.setIndices(inliers);
    extract.filter(*wall);

    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(wall);
    ne.setSearchMethod(tree);
    ne.setKSearch(20);
    ne.compute(*normals);
    pcl::PointCloud<pcl::Boundary> boundary;
    pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> be;
    be.setInputCloud(wall);
    be.setInputNormals(normals);
    be.setSearchMethod(tree);
    be.setKSearch(20);
    be.compute(boundary);
    Cloud::Ptr edge(new Cloud);
    for (std::size_t k = 0; k < boundary.size(); ++k)
      if (boundary[k].boundary_point)
        edge->push_back((*wall)[k]);

    pcl::SACSegmentation<pcl::PointXYZ> circle;
    circle.setOptimizeCoefficients(true);
    circle.setModelType(pcl::SACMODEL_CIRCLE3D);
    circle.setMethodType(pcl::SAC_RANSAC);
    circle.setDistanceThreshold(0.002);
    circle.setRadiusLimits(0.02, 0.03);
    circle.setMaxIterations(10000);
    circle.setInputCloud(edge);
    pcl::PointIndices rim;
    pcl::ModelCoefficients c; // centre (3), radius, normal (3)
    circle.segment(rim, c);
    found = c.values.size() == 7 && plane.values.size() == 4;
    if (found) {
      double n[3] = {plane.values[0], plane.values[1], plane.values[2]};
      if (plane.values[3] > 0)
        for (double &x : n)
          x = -x;
      cMh.eye();
      for (int r = 0; r < 3; ++r) {
        cMh[r][2] = n[r];
        cMh[r][3] = c.values[r];
      }
    }
    benchmark::DoNotOptimize(c.values.data());
  }
  record("BM_NaivePipeline/iterations:2", found, cMh);
}

BENCHMARK(BM_DepthToCloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlaneFullResolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleDetector)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleDetectorNoBoreFit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleDetectorWindow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleDetectorWindowNoBoreFit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NaivePipeline)->Unit(benchmark::kMillisecond)->Iterations(2);

//! Each time, and as a ratio of the detector's measured in the same run.
void printRatios(const p2pvs::bench::TimesReporter &reporter)
{
  std::cout << std::fixed << std::setprecision(2) << "\nms per 848x480 frame at 0.6 m, and as a ratio of the "
            << "detector (> 1: slower than the detector)\n";
  const p2pvs::bench::BenchTimes *detector = reporter.find("BM_HoleDetector");
  for (const auto &[name, t] : reporter.times()) {
    std::cout << "  " << std::left << std::setw(28) << name << std::right << std::setw(10) << t.real << " ms";
    if (detector)
      std::cout << std::setw(10) << t.real / detector->real << "x";
    const auto a = g_accuracy.find(name);
    if (a != g_accuracy.end())
      std::cout << "   centre error " << a->second.first << " mm, axis error " << a->second.second << " deg";
    std::cout << "\n";
  }
  const p2pvs::bench::BenchTimes *window = reporter.find("BM_HoleDetectorWindow");
  if (detector && window)
    std::cout << "search window (3 diameters, servo's case) vs full frame: " << window->real << " ms vs "
              << detector->real << " ms per frame, " << detector->real / window->real << "x faster\n";
}

} // namespace

int main(int argc, char **argv)
{
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  benchmark::Initialize(&argc, argv);
  frames();
  p2pvs::bench::TimesReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter);
  benchmark::Shutdown();
  return 0;
}
