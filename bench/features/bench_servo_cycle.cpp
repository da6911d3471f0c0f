// SPDX-License-Identifier: GPL-2.0-or-later
// Per-cycle cost of the point-to-plane servo (buildFrom + interaction + control law + saturation) through vpServo,
// beside ViSP's canonical PBVS cycle (vpFeatureTranslation + vpFeatureThetaU, CURRENT), the direct 5x5 form and
// the fixed-size, allocation-free path of the campaigns (FixedSizePointToPlaneServo + applyTo).
// Prints Google Benchmark's table, then each time as a ratio of the PBVS baseline measured in the same run.
#include <benchmark/benchmark.h>

#include "support/BenchReport.h"

#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <vector>

#include <visp3/core/vpEigenConversion.h>
#include <visp3/core/vpMath.h>
#include <visp3/visual_features/vpFeatureThetaU.h>
#include <visp3/visual_features/vpFeatureTranslation.h>
#include <visp3/vs/vpServo.h>

#include <p2pvs/features/FixedSizePointToPlaneServo.h>
#include <p2pvs/features/PointToPlaneServo.h>
#include <p2pvs/features/vpBetaSaturation.h>

namespace
{

const vpHomogeneousMatrix kCdMh(0, 0.15, 0.6, 0, 0, 0);
const vpHomogeneousMatrix kCMt(0, 0.15, 0, 0, 0, 0);

// A ring of hole poses around the paper's start, so that no cycle sees the same input as the one before.
std::vector<vpHomogeneousMatrix> poses()
{
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<vpHomogeneousMatrix> out;
  for (int i = 0; i < 64; ++i)
    out.emplace_back(0.11 + u(rng), 0.005 + u(rng), 0.9 + u(rng), vpMath::rad(27) + u(rng), vpMath::rad(8) + u(rng),
                     u(rng));
  return out;
}

vpBetaSaturation paperPolicy()
{
  return vpBetaSaturation(0.004, 0.05, vpMath::rad(40), 0.001, 0.001);
}

void runPointToPlane(benchmark::State &state, p2pvs::ControlForm form)
{
  const std::vector<vpHomogeneousMatrix> ring = poses();
  p2pvs::PointToPlaneServo servo(form, kCMt, kCdMh);
  vpBetaSaturation beta = paperPolicy();
  size_t i = 0;
  for (auto _ : state) {
    vpColVector v = beta.twist(servo.rawToolCorrection(ring[i++ % ring.size()]));
    benchmark::DoNotOptimize(v.data);
  }
}

void BM_PointToPlane_vpServo_5x6(benchmark::State &state)
{
  runPointToPlane(state, p2pvs::ControlForm::PseudoInverseTool);
}
void BM_PointToPlane_direct_5x5(benchmark::State &state)
{
  runPointToPlane(state, p2pvs::ControlForm::LockedRoll5x5);
}

// The same cycle on fixed-size types without allocation: FixedSizePointToPlaneServo and SaturationPolicy::applyTo().
void BM_PointToPlane_fixed_size_5x6(benchmark::State &state)
{
  const std::vector<vpHomogeneousMatrix> ring = poses();
  std::vector<Eigen::Matrix3d> R(ring.size());
  std::vector<Eigen::Vector3d> t(ring.size());
  for (size_t k = 0; k < ring.size(); ++k) {
    Eigen::Matrix4d M;
    vp::visp2eigen(ring[k], M);
    R[k] = M.topLeftCorner<3, 3>();
    t[k] = M.topRightCorner<3, 1>();
  }
  p2pvs::FixedSizePointToPlaneServo servo(p2pvs::ControlForm::PseudoInverseTool, kCMt, kCdMh);
  vpBetaSaturation beta = paperPolicy();
  double correction[6];
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % ring.size();
    beta.applyTo(servo.rawToolCorrection(R[k], t[k]).data(), correction);
    benchmark::DoNotOptimize(correction);
  }
}

// ViSP's canonical position-based servo on the same poses: s = (c*tc, theta u of c*Rc), CURRENT, pseudo-inverse.
void BM_PBVS_baseline(benchmark::State &state)
{
  const std::vector<vpHomogeneousMatrix> ring = poses();
  vpFeatureTranslation t(vpFeatureTranslation::cdMc);
  vpFeatureThetaU tu(vpFeatureThetaU::cdRc);
  vpServo task;
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.setLambda(1.0);
  task.addFeature(t);
  task.addFeature(tu);
  vpBetaSaturation beta = paperPolicy();
  size_t i = 0;
  for (auto _ : state) {
    const vpHomogeneousMatrix cdMc = kCdMh * ring[i++ % ring.size()].inverse();
    t.buildFrom(cdMc);
    tu.buildFrom(cdMc);
    vpColVector v = beta.twist(task.computeControlLaw());
    benchmark::DoNotOptimize(v.data);
  }
}

BENCHMARK(BM_PBVS_baseline);
BENCHMARK(BM_PointToPlane_vpServo_5x6);
BENCHMARK(BM_PointToPlane_direct_5x5);
BENCHMARK(BM_PointToPlane_fixed_size_5x6);

//! Each time as a ratio of ViSP's PBVS cycle measured in the same run.
void printRatios(const p2pvs::bench::TimesReporter &reporter)
{
  const p2pvs::bench::BenchTimes *base = reporter.find("BM_PBVS_baseline");
  if (!base)
    return;
  std::cout << "\nper-cycle time as a ratio of ViSP's PBVS cycle (" << std::fixed << std::setprecision(2)
            << base->real / 1000 << " us, the same run):\n";
  for (const auto &[name, t] : reporter.times())
    std::cout << "  " << std::left << std::setw(32) << name << std::right << std::setw(8) << t.real / base->real
              << "x  (" << t.real / 1000 << " us)\n";
}

} // namespace

int main(int argc, char **argv)
{
  benchmark::Initialize(&argc, argv);
  p2pvs::bench::TimesReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printRatios(reporter);
  benchmark::Shutdown();
  return 0;
}
