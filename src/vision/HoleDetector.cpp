// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/vision/HoleDetector.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <pcl/console/print.h>

#include "BlindBoreRim.h"
#include "BoreAxis.h"
#include "DepthCloud.h"
#include "DetectionCovariance.h"
#include "FlyingRimCovariance.h"
#include "HolePose.h"
#include "MouthAcrossBore.h"
#include "PixelFootprint.h"
#include "ProfileAxis.h"
#include "RimCircle.h"
#include "RimExtraction.h"
#include "RimSectorCovariance.h"
#include "TargetChoice.h"
#include "WallPlane.h"

namespace p2pvs
{

struct HoleDetector::Impl {
  HoleDetectorParams params;
  Cloud cloud; // kept between frames: the depth path reuses its storage
  std::vector<PixelClass> labels;
  std::vector<std::uint32_t> scratch; // the wall dropouts' closing
  std::vector<RimPoint> rim;
  std::vector<PixelClass> rimLabels; // the labels with the sensor's edge fattening undone (params.fattening)
  std::vector<RimPoint> edgeRim;     // the rim's points on their pixel edges only (a blind bore's shallow bottom)
  std::vector<RimPoint> blindRim;    // the rim with a declared blind bore's bottom taken to its lip (BlindBoreRim.h)

  HoleDetection run(const Cloud &in, const CameraIntrinsics &K, const HoleDetectorParams &active);
  //! The window first when there is one, then the full frame if the window held no hole. cloudOf(window, Kw)
  //! gives the organized cloud of a window of the image (all of it when window is empty) with its intrinsics.
  template <typename CloudOf> HoleDetection search(const CameraIntrinsics &K, CloudOf &&cloudOf);
  HoleDetection fromDepth(const std::vector<std::uint16_t> &window, const std::vector<std::uint16_t> *full,
                          const std::function<const std::vector<std::uint16_t> &()> *fullFrame,
                          const CameraIntrinsics &K, double depthScale, double &excludedMs);
};

namespace
{

HoleDetection failed(HoleDetectionFailure failure, const std::string &why)
{
  HoleDetection d;
  d.found = false;
  d.failure = failure;
  d.reason = std::string(toString(failure)) + (why.empty() ? "" : ": " + why);
  return d;
}

bool usable(const CameraIntrinsics &K)
{
  return K.width > 0 && K.height > 0 && std::isfinite(K.fx) && std::isfinite(K.fy) && K.fx > 0 && K.fy > 0 &&
         std::isfinite(K.cx) && std::isfinite(K.cy);
}

//! PCL prints an error for every rejected sample (collinear points, models outside the limits); here those are
//! expected, and the detection carries its own reason. PCL's verbosity is global: it is restored afterwards.
class QuietPcl
{
public:
  QuietPcl() : m_level(pcl::console::getVerbosityLevel()) { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(m_level); }

private:
  pcl::console::VERBOSITY_LEVEL m_level;
};

//! f's result, its wall-clock time less what f says was not its own (excludedMs, the caller's work it waited on).
template <typename F> HoleDetection timed(F &&f)
{
  const QuietPcl quiet;
  double excludedMs = 0;
  const auto t0 = std::chrono::steady_clock::now();
  HoleDetection d = f(excludedMs);
  d.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() - excludedMs;
  return d;
}

double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

//! The parameters a search runs with: with usable priors, the target's diameter is the one looked for, and its
//! predicted mouth centres the window when no expected position is given. Without priors, params as they are.
HoleDetectorParams withPriors(const HoleDetectorParams &params)
{
  if (!params.priors || !checkPriors(*params.priors).empty())
    return params;
  HoleDetectorParams p = params;
  const HolePrior &target = params.priors->holes[params.priors->target];
  p.expectedDiameter = target.diameter;
  if (!p.expectedPosition)
    p.expectedPosition = vpColVector{target.cMh[0][3], target.cMh[1][3], target.cMh[2][3]};
  return p;
}

//! The search window around the expected position's projection, clipped to the image; none when there is no
//! usable expected position (unset, NaN, behind the camera), or when the clipped window could not hold the
//! whole mouth (its centre off the image) or is most of the image (a fallback would then double the cost).
std::optional<PixelWindow> searchWindowOf(const HoleDetectorParams &p, const CameraIntrinsics &K)
{
  if (!(p.searchWindowDiameters > 0) || !(p.expectedDiameter > 0) || !p.expectedPosition ||
      p.expectedPosition->size() != 3)
    return std::nullopt;
  const vpColVector &e = *p.expectedPosition;
  if (!std::isfinite(e[0]) || !std::isfinite(e[1]) || !std::isfinite(e[2]) || !(e[2] > 0))
    return std::nullopt;
  const double u = K.fx * e[0] / e[2] + K.cx, v = K.fy * e[1] / e[2] + K.cy;
  const double diameter = p.expectedDiameter * std::max(K.fx, K.fy) / e[2]; // px, the largest it can look
  const double half = p.searchWindowDiameters * diameter;
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(half))
    return std::nullopt;
  const double u0 = std::clamp(std::floor(u - half), 0.0, static_cast<double>(K.width));
  const double u1 = std::clamp(std::ceil(u + half) + 1, 0.0, static_cast<double>(K.width));
  const double v0 = std::clamp(std::floor(v - half), 0.0, static_cast<double>(K.height));
  const double v1 = std::clamp(std::ceil(v + half) + 1, 0.0, static_cast<double>(K.height));
  if (u1 - u0 < diameter || v1 - v0 < diameter || u1 - u0 < 8 || v1 - v0 < 8)
    return std::nullopt;
  if ((u1 - u0) * (v1 - v0) > 0.5 * K.width * K.height)
    return std::nullopt;
  return PixelWindow{static_cast<int>(u0), static_cast<int>(v0), static_cast<int>(u1 - u0), static_cast<int>(v1 - v0)};
}

//! The crop's intrinsics: every stage works in pixel coordinates of K, so shifting the principal point by the
//! window's corner makes the crop's points, and the pose found in it, those of the full image.
CameraIntrinsics windowIntrinsics(const CameraIntrinsics &K, const PixelWindow &w)
{
  CameraIntrinsics Kw = K;
  Kw.cx -= w.u0;
  Kw.cy -= w.v0;
  Kw.width = w.width;
  Kw.height = w.height;
  return Kw;
}

//! The thresholds that are written for a full frame, restated for a window holding a fraction of its pixels.
HoleDetectorParams windowParams(const HoleDetectorParams &p, const CameraIntrinsics &K, const PixelWindow &w)
{
  HoleDetectorParams q = p;
  const double fraction = static_cast<double>(w.width) * w.height / (static_cast<double>(K.width) * K.height);
  // minValidPoints says when a frame is too empty to work on; a window is meant to be a small part of the
  // frame, so it needs the same share of valid pixels, not the same count.
  q.minValidPoints = static_cast<int>(std::ceil(p.minValidPoints * fraction));
  // The wall's normal, which is the hole's axis, is fitted on a patch several times narrower than the frame: its
  // tilt error is sqrt(12) sigma_z / (width sqrt(samples)), so the window is sampled more densely than the frame,
  // to planeWindowSamples pixels. As many samples as the frame's grid (some 11 000) would cost as much time as
  // the frame's plane fit, the window's largest stage.
  const double step = std::sqrt(static_cast<double>(w.width) * w.height / std::max(1, p.planeWindowSamples));
  q.planeStride = std::clamp(static_cast<int>(std::floor(step)), 1, std::max(1, p.planeStride));
  // The other thresholds hold as they are: the inlier fraction is of the points sampled (the window is mostly
  // wall, as a frame is), and the rim's minimum cluster size comes from the expected diameter, not the image.
  return q;
}

//! The window's part of an organized cloud, copied into out; the cloud itself when the window is empty.
const Cloud &crop(const Cloud &in, const PixelWindow &w, Cloud &out)
{
  if (w.empty())
    return in;
  out.resize(static_cast<std::size_t>(w.width) * w.height);
  out.width = w.width;
  out.height = w.height;
  out.is_dense = false;
  for (int v = 0; v < w.height; ++v)
    std::copy_n(&in.at(w.u0, w.v0 + v), w.width, &out.at(0, v));
  return out;
}

//! With priors, the declared hole whose predicted mouth is nearest the cluster's rim, when it is a blind bore of
//! declared depth whose predicted axis is within 5 deg of the wall's normal (a bore drilled at an angle has its own
//! mouth, MouthAcrossBore.h); none otherwise.
std::optional<std::size_t> declaredBlindBore(const HoleDetectorParams &p, const WallPlane &plane,
                                             const std::vector<RimPoint> &rim, const std::vector<int> &cluster)
{
  if (!p.priors || cluster.empty())
    return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : cluster)
    mean += rim[static_cast<std::size_t>(i)].onEdge;
  mean /= static_cast<double>(cluster.size());
  std::optional<std::size_t> nearest;
  double best = 0;
  for (std::size_t k = 0; k < p.priors->holes.size(); ++k) {
    const vpHomogeneousMatrix &M = p.priors->holes[k].cMh;
    const double d = (Eigen::Vector3d(M[0][3], M[1][3], M[2][3]) - mean).norm();
    if (!nearest || d < best) {
      nearest = k;
      best = d;
    }
  }
  const HolePrior &h = p.priors->holes[*nearest];
  const double cosTilt = std::abs(h.cMh[0][2] * plane.n.x() + h.cMh[1][2] * plane.n.y() + h.cMh[2][2] * plane.n.z());
  if (!(h.depth > 0) || cosTilt < std::cos(5 * M_PI / 180))
    return std::nullopt;
  return nearest;
}

} // namespace

template <typename CloudOf> HoleDetection HoleDetector::Impl::search(const CameraIntrinsics &K, CloudOf &&cloudOf)
{
  if (params.priors) {
    const std::string bad = checkPriors(*params.priors);
    if (!bad.empty())
      return failed(HoleDetectionFailure::BadInput, bad);
  }
  const HoleDetectorParams active = withPriors(params);
  const std::optional<PixelWindow> w = searchWindowOf(active, K);
  if (!w)
    return run(cloudOf(PixelWindow{}, K), K, active);
  const CameraIntrinsics Kw = windowIntrinsics(K, *w);
  HoleDetection d = run(cloudOf(*w, Kw), Kw, windowParams(active, K, *w));
  d.window = *w;
  d.fromWindow = true;
  // With priors, a window's ambiguity is final: the whole frame holds the same openings and more, and none of them
  // leaves the gates it fits.
  if (d.found || (active.priors && d.failure == HoleDetectionFailure::Ambiguous))
    return d;
  // Nothing in the window: the hole moved more than predicted, an occluder, a wrong prediction. The full frame
  // gives the same answer as without a window.
  HoleDetection full = run(cloudOf(PixelWindow{}, K), K, active);
  full.window = *w;
  full.windowReason = d.reason;
  return full;
}

HoleDetection HoleDetector::Impl::run(const Cloud &in, const CameraIntrinsics &K, const HoleDetectorParams &active)
{
  std::size_t valid = 0;
  for (const pcl::PointXYZ &p : in)
    valid += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.z > 0;
  if (static_cast<int>(valid) < active.minValidPoints)
    return failed(HoleDetectionFailure::TooFewPoints, std::to_string(valid) + " valid points");

  std::string why;
  const std::optional<WallPlane> plane = fitWallPlane(in, active, why);
  if (!plane)
    return failed(HoleDetectionFailure::NoPlane, why);

  classifyPixels(in, *plane, active, labels);
  const DropoutClosing dropouts = closeWallDropouts(in, labels, scratch);
  const std::vector<PixelClass> *rimOf = &labels;
  if (active.fattening.radiusPixels > 0) {
    unfattenOpenings(in, K, *plane, active, labels, rimLabels, scratch);
    rimOf = &rimLabels;
  }
  extractRimPoints(in, *rimOf, K, *plane, active, rim);
  // At the wall's far depth: the cluster tolerance and the smallest rim then hold for the farthest hole in view.
  const double footprint = pixelFootprint(plane->zFar, *plane, K);
  const double rExpected = 0.5 * active.expectedDiameter;
  // A hole's rim has about 8 R edge points for a radius of R pixels; far fewer is a speck of noise.
  const int minRim = static_cast<int>(active.minRimFraction * 2 * M_PI * rExpected * (1 - active.diameterTolerance) /
                                      (footprint * 1.5));
  const auto clusters = clusterRim(rim, active.rimClusterPixels * footprint, std::max(8, minRim));

  //! A rim that fits a hole, with the rim points it was fitted on (the radius prior may fit them again).
  struct Opening {
    RimCircle circle;
    const std::vector<int> *rim;
    const std::vector<RimPoint> *points; //!< rim or edgeRim
  };
  std::vector<Opening> holes;
  std::string bestWhy = "no rim of a hole's size";
  std::optional<RimCheck> bestFailed;
  // Where no bore is sought, the wall's normal is the axis before any circle is fitted: the circle is weighed
  // against the known diameter at once, rather than fitted free and then again (below).
  // With a declared chamfer the free fit says which edge the rim is, so the prior waits for it; with priors the
  // diameter is one of the gates: every opening is fitted free first.
  const bool priorFirst =
      !active.fitBoreAxis && active.diameterSigma > 0 && !(active.chamferWidth > 0) && !active.priors;
  // The gates' view of a free circle: its centre with the detector's own covariance, its diameter.
  const auto gateOf = [&](const RimCircle &c) {
    GateCandidate g;
    g.centre = c.centre;
    g.covariance = detectionCovariance(*plane, c, AxisSource::WallNormal, nullptr, MouthSource::Rim,
                                       active.boreMaxTiltDeg * M_PI / 180.0)
                       .topLeftCorner<3, 3>();
    g.diameter = 2 * c.radius;
    g.diameterSigma = 2 * std::sqrt(c.radiusVariance);
    return g;
  };
  const auto fitsAnyGate = [&](const RimCircle &c) {
    const GateCandidate g = gateOf(c);
    for (const HolePrior &h : active.priors->holes)
      if (fitsGate(g, h, *active.priors, active.noise.quantisation / std::sqrt(12.0)))
        return true;
    return false;
  };
  // One hole's rim split in two clusters must not count twice.
  const auto addOpening = [&](const RimCircle &c, const std::vector<int> &cluster,
                              const std::vector<RimPoint> *points) {
    bool merged = false;
    for (Opening &h : holes)
      if ((h.circle.centre - c.centre).norm() < h.circle.radius) {
        if (c.inliers > h.circle.inliers)
          h = {c, &cluster, points};
        merged = true;
      }
    if (!merged)
      holes.push_back({c, &cluster, points});
  };
  bool edgeRimMade = false;
  std::optional<std::size_t> blindRimOf; // the declared hole blindRim was made for
  for (const auto &cluster : clusters) {
    // With priors, a rim nearest a declared blind bore drilled along the wall's normal is fitted first with its bottom
    // taken to the lip (BlindBoreRim.h, docs/detector.md#a-blind-bores-bottom); if that fits no gate, as any other.
    if (const std::optional<std::size_t> blind = declaredBlindBore(active, *plane, rim, cluster)) {
      if (blindRimOf != blind) {
        blindBoreRim(rim, *plane, active, active.priors->holes[*blind], blindRim);
        blindRimOf = blind;
      }
      const RimFit fit = fitRimCircle(blindRim, cluster, *plane, K, active);
      if (fit.circle && fitsAnyGate(*fit.circle)) {
        addOpening(*fit.circle, cluster, &blindRim);
        continue;
      }
    }
    RimFit fit = fitRimCircle(rim, cluster, *plane, K, active, priorFirst);
    if (priorFirst && !fit.circle)
      fit = fitRimCircle(rim, cluster, *plane, K, active);
    const std::vector<RimPoint> *points = &rim;
    // With priors, a rim that fits no declared hole is fitted again on its pixel edges alone: a blind bore's bottom
    // close behind the mouth passes for its side (within the bore-side depth gate, RimExtraction.cpp), and its
    // points, projected on the wall, pull the circle inwards (docs/detector.md#a-shallow-blind-bore).
    if (active.priors && (!fit.circle || !fitsAnyGate(*fit.circle))) {
      if (!edgeRimMade) {
        edgeRim = rim;
        for (RimPoint &q : edgeRim) {
          q.p = q.onEdge;
          q.fromDepth = false;
          q.depth = 0;
        }
        edgeRimMade = true;
      }
      RimFit edge = fitRimCircle(edgeRim, cluster, *plane, K, active);
      if (edge.circle && fitsAnyGate(*edge.circle)) {
        fit = std::move(edge);
        points = &edgeRim;
      }
    }
    if (!fit.circle) {
      if (!bestFailed || fit.failed > *bestFailed) { // the most hole-like rim explains the failure best
        bestFailed = fit.failed;
        bestWhy = std::move(fit.why);
      }
      continue;
    }
    addOpening(*fit.circle, cluster, points);
  }
  if (holes.empty()) {
    return failed(HoleDetectionFailure::NoHoleSizedOpening, std::to_string(clusters.size()) + " rim clusters" +
                                                                (dropouts.closed ? " (wall dropouts closed)" : "") +
                                                                "; the most hole-like: " + bestWhy);
  }

  std::size_t best = 0;
  std::vector<HoleOpening> openings;
  if (active.priors) {
    std::vector<GateCandidate> gated;
    for (const Opening &h : holes)
      gated.push_back(gateOf(h.circle));
    // Nothing is known of a position to better than the depth's step.
    TargetChoice choice = chooseTarget(gated, *active.priors, active.noise.quantisation / std::sqrt(12.0));
    for (HoleOpening &o : choice.openings)
      o.normal = vpTranslationVector(plane->n.x(), plane->n.y(), plane->n.z());
    if (!choice.chosen) {
      HoleDetection f = failed(choice.failure, choice.why);
      f.openings = std::move(choice.openings);
      f.candidates = static_cast<int>(holes.size());
      return f;
    }
    best = *choice.chosen;
    openings = std::move(choice.openings);
  } else if (active.expectedPosition) {
    const vpColVector &e = *active.expectedPosition;
    if (e.size() != 3)
      return failed(HoleDetectionFailure::BadInput, "the expected position needs 3 coordinates");
    const Eigen::Vector3d expected(e[0], e[1], e[2]);
    for (std::size_t i = 1; i < holes.size(); ++i)
      if ((holes[i].circle.centre - expected).norm() < (holes[best].circle.centre - expected).norm())
        best = i;
  } else if (holes.size() > 1) {
    return failed(HoleDetectionFailure::Ambiguous,
                  std::to_string(holes.size()) + " openings fit and no expected position is set");
  }
  RimCircle mouth = holes[best].circle;

  HoleDetection d;
  // The edge whose radius the free circle is nearer to; the radius prior is then that edge's.
  HoleDetectorParams edgeParams = active;
  if (active.chamferWidth > 0) {
    const bool outer = mouth.radius > rExpected + 0.5 * active.chamferWidth;
    d.edge = outer ? RimEdge::OuterChamfer : RimEdge::Bore;
    if (outer)
      edgeParams.expectedDiameter += 2 * active.chamferWidth;
  }
  Eigen::Vector3d axis = plane->n, centre = mouth.centre;
  AxisSource source = AxisSource::WallNormal;
  MouthSource mouthSource = MouthSource::Rim;
  std::optional<BoreAxis> bore;
  std::optional<MouthAcrossBore> across;
  if (active.fitBoreAxis) {
    std::string boreWhy;
    bore = fitBoreAxis(in, labels, K, *plane, mouth, active, boreWhy);
    // A bore declared at an angle to the wall whose side is too little in view for its cylinder: its axis from the
    // mouth, a cut of the bore's known profile by the part's surface (ProfileAxis.h), started from the prior's axis.
    std::optional<Eigen::Vector3d> declaredTilt;
    if (!bore && active.priors && active.mouthProfileAxis) {
      const HolePrior &target = active.priors->holes[active.priors->target];
      const vpHomogeneousMatrix &cMt = target.cMh;
      const Eigen::Vector3d priorAxis(cMt[0][2], cMt[1][2], cMt[2][2]);
      // Tilted even with the part turned by its whole rotation tolerance: a straight hole of a part believed a few
      // degrees off is not taken for a tilted one.
      if (std::acos(std::clamp(priorAxis.dot(plane->n), -1.0, 1.0)) >
          active.boreMinTiltDeg * M_PI / 180.0 + target.axisBound)
        declaredTilt = priorAxis;
    }
    if (declaredTilt) {
      BoreProfile profile;
      profile.radius = rExpected;
      // The lip the wall occludes the bore with is the bore's own edge, r = R, chamfer or not: a 1 mm chamfer lies
      // within the wall's opening threshold (3 sigma_z, 2.8 mm at 0.5 m) and is not told from the face.
      std::string mouthWhy;
      bore = boreAxisFromMouth(in, labels, *holes[best].points, *holes[best].rim, K, *plane, mouth, *declaredTilt,
                               profile, active, mouthWhy);
      if (bore)
        d.axisFromMouth = true;
      else
        boreWhy += "; " + mouthWhy;
    }
    if (bore) {
      d.boreFitted = true;
      const double tilt = std::acos(std::clamp(bore->axis.dot(plane->n), -1.0, 1.0));
      if (tilt > active.boreMinTiltDeg * M_PI / 180.0) {
        axis = bore->axis;
        d.axisFromBore = true;
        source = AxisSource::Bore;
        // The rim of a tilted bore is biased towards the tilt: where the bore's side is seen, its first
        // millimetres, projected on the wall along the wall's normal, lie off the mouth by their depth times the
        // tilt's tangent (RimExtraction.h). Put back along the bore's axis they lie on the mouth; the cylinder's
        // axis meets the wall at the mouth's centre too, less precisely (HoleDetectorParams::tiltedMouth).
        if (active.tiltedMouth == TiltedMouth::RimAcrossBore && !d.axisFromMouth)
          across = mouthAcrossBore(*holes[best].points, *holes[best].rim, *plane, bore->axis, mouth, K, active);
        if (across) {
          centre = across->centre;
          mouthSource = MouthSource::RimAcrossBore;
          d.mouthFromBore = true;
        } else if (active.tiltedMouth != TiltedMouth::RimCircle || d.axisFromMouth) {
          centre = bore->mouth;
          mouthSource = MouthSource::Bore;
          d.mouthFromBore = true;
        }
      } else {
        d.boreNote = "bore axis " + std::to_string(tilt * 180 / M_PI) + " deg from the wall normal: normal kept";
      }
    } else {
      d.boreNote = boreWhy;
      source = AxisSource::Unknown;
    }
  }
  // The wall's normal is the axis: the mouth is a circle of the hole's known diameter (diameterSigma).
  if (source == AxisSource::WallNormal && active.diameterSigma > 0 && !priorFirst) {
    const RimFit refit = fitRimCircle(*holes[best].points, *holes[best].rim, *plane, K, edgeParams, true);
    if (refit.circle) {
      mouth = *refit.circle;
      centre = mouth.centre;
    }
  }
  d.cMh = holeFrame(centre, axis);
  d.rimCentre = vpTranslationVector(mouth.centre.x(), mouth.centre.y(), mouth.centre.z());
  for (unsigned r = 0; r < 3; ++r)
    for (unsigned c = 0; c < 4; ++c)
      if (!std::isfinite(d.cMh[r][c]))
        return failed(HoleDetectionFailure::BadInput, "non-finite pose");
  // A wall that loses lone pixels mirrors the projector, and a mirror shows depths behind it too (docs/d435.md#
  // materials): those within the inlier distance pulled the plane's offset (WallPull.h).
  WallPlane wall = *plane;
  if (dropouts.closed)
    wall.covariance(2, 2) += plane->inlierPull * plane->inlierPull;
  Eigen::Matrix<double, 6, 6> S =
      detectionCovariance(wall, mouth, source, bore ? &*bore : nullptr, mouthSource,
                          active.boreMaxTiltDeg * M_PI / 180.0, across ? &*across : nullptr);
  // The camera's edge artefacts (fattening, flying pixels) are declared: the rim is undone or gated, never exactly.
  const bool edgeArtefacts = active.fattening.radiusPixels > 0 || active.flyingPixels;
  // With flying pixels declared the rim is the pixel edges' only: where the bore's side is seen and where pixels fly
  // it is off in a way its residuals do not show (FlyingRimCovariance.h). The radius the model moves is no
  // distortion left unexplained (the radius terms below).
  EdgeOnlyRimTerm edgeOnly;
  if (!d.mouthFromBore && active.flyingPixels)
    edgeOnly = edgeOnlyRimTerm(*holes[best].points, *holes[best].rim, plane->n, mouth, active.circleThresholdPixels,
                               edgeOnlyRimModel(active));
  // Where the rim's radius is off the hole's: in the wall, or, where the edge-only rim's model moved the centre by half
  // a pixel or more, along the model's move (its pattern, of another size than the model's, moves the centre along it).
  const auto radiusOff = [&](double x) -> Eigen::Matrix3d {
    const double shift = edgeOnly.centreShift.norm();
    if (shift >= 0.5 * mouth.footprint)
      return x * x / (shift * shift) * edgeOnly.centreShift * edgeOnly.centreShift.transpose();
    return x * x * (Eigen::Matrix3d::Identity() - plane->n * plane->n.transpose());
  };
  if (source == AxisSource::Unknown && active.expectedDiameter > 0) {
    // The free circle (no radius prior: the axis, and so the mouth's shape, is unknown) trades its radius against
    // its centre where only part of the rim is measured in depth; how far its radius is off the known one bounds
    // how far that moved the centre, in the wall (on the approach's whole frames it was 0.7 to 1 mm off at 0.9 m,
    // 2 to 3 times the fit's own spread: RenderedNees.AWholeFrameDetectionAlongTheApproachIsConsistent).
    S.topLeftCorner<3, 3>() += radiusOff(mouth.radius - active.expectedDiameter / 2 - edgeOnly.radiusShift);
  } else if (!d.mouthFromBore) {
    // A rim of another radius than the hole's, beyond the fit's spread, was eroded or grown on one side (a
    // fattened edge opposite the stereo shadow): the centre moved by about as much, which the fit cannot see.
    // With the camera's edge artefacts declared, a free radius off the hole's is that distortion itself, not noise
    // about it: the whole of it, as for the free circle above.
    const double x = edgeArtefacts && !mouth.radiusPinned && active.expectedDiameter > 0
                         ? mouth.radius - active.expectedDiameter / 2 - edgeOnly.radiusShift
                         : mouth.radiusExcess;
    S.topLeftCorner<3, 3>() += radiusOff(x);
    if (mouth.radiusPinned && edgeArtefacts) {
      // Held to the known radius, a rim that the camera's edge artefacts (undone or gated, never exactly) left
      // ragged on one side hides its distortion from the radius: its centre moves by up to the rim's spread, which
      // the fit, taking the residuals as independent, divides by the points' number (docs/detector.md).
      S.topLeftCorner<3, 3>() +=
          0.5 * mouth.rms * mouth.rms * (Eigen::Matrix3d::Identity() - plane->n * plane->n.transpose());
    }
  }
  if (!d.mouthFromBore && edgeArtefacts) {
    // The camera's edge artefacts leave the rim ragged over runs of points, not point by point (RimSectorCovariance.h).
    const Eigen::Matrix3d sectors =
        rimSectorCovariance(*holes[best].points, *holes[best].rim, plane->n, mouth, active.circleThresholdPixels,
                            edgeOnly.pattern.empty() ? nullptr : &edgeOnly.pattern);
    S.topLeftCorner<3, 3>() += sectors;
    if (active.flyingPixels)
      S.topLeftCorner<3, 3>() += edgeOnlyRimShare(edgeOnly, sectors);
  }
  if (dropouts.closed && mouth.inliers > 0) {
    // A closed wall's rim is ragged where few of its pixels were measured, and the raggedness is shared by the rim
    // points of one closing square (2r + 1 pixels along the rim): the centre's variance from the circle's residuals
    // with that many fewer independent points, 2 rms^2 (2r + 1) / inliers along each direction in the wall.
    const double share = 2.0 * mouth.rms * mouth.rms * (2 * kDropoutClosingPixels + 1) / mouth.inliers;
    S.topLeftCorner<3, 3>() += share * (Eigen::Matrix3d::Identity() - plane->n * plane->n.transpose());
  }
  if (!S.allFinite())
    return failed(HoleDetectionFailure::BadInput, "non-finite covariance");
  d.covariance.resize(6, 6);
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned c = 0; c < 6; ++c)
      d.covariance[r][c] = S(static_cast<int>(r), static_cast<int>(c));
  d.found = true;
  d.radius = d.edge == RimEdge::OuterChamfer ? mouth.radius - active.chamferWidth : mouth.radius;
  d.planeInliers = plane->inliers;
  d.planeRms = plane->rms;
  d.rimPoints = mouth.points;
  d.circleInliers = mouth.inliers;
  d.circleRms = mouth.rms;
  d.candidates = static_cast<int>(holes.size());
  d.openings = std::move(openings);
  return d;
}

HoleDetector::HoleDetector(const HoleDetectorParams &params) : m_impl(std::make_unique<Impl>())
{
  m_impl->params = params;
}
HoleDetector::~HoleDetector() = default;
HoleDetector::HoleDetector(HoleDetector &&) noexcept = default;
HoleDetector &HoleDetector::operator=(HoleDetector &&) noexcept = default;

const HoleDetectorParams &HoleDetector::params() const
{
  return m_impl->params;
}
void HoleDetector::setParams(const HoleDetectorParams &params)
{
  m_impl->params = params;
}

std::optional<PixelWindow> HoleDetector::searchWindow(const CameraIntrinsics &K) const
{
  if (!usable(K))
    return std::nullopt;
  return searchWindowOf(withPriors(m_impl->params), K);
}

HoleDetection HoleDetector::Impl::fromDepth(const std::vector<std::uint16_t> &window,
                                            const std::vector<std::uint16_t> *full,
                                            const std::function<const std::vector<std::uint16_t> &()> *fullFrame,
                                            const CameraIntrinsics &K, double depthScale, double &excludedMs)
{
  const auto sized = [&](const std::vector<std::uint16_t> &depth) {
    return depth.size() == static_cast<std::size_t>(K.width) * K.height;
  };
  if (!usable(K) || !(depthScale > 0))
    return failed(HoleDetectionFailure::BadInput, "unusable intrinsics or depth scale");
  if (!sized(window))
    return failed(HoleDetectionFailure::BadInput, "depth image has " + std::to_string(window.size()) +
                                                      " pixels, intrinsics say " + std::to_string(K.width) + "x" +
                                                      std::to_string(K.height));
  bool badFull = false;
  HoleDetection d = search(K, [&](const PixelWindow &w, const CameraIntrinsics &Kw) -> const Cloud & {
    const std::vector<std::uint16_t> *depth = &window;
    if (w.empty() && !full) {
      const auto t0 = std::chrono::steady_clock::now();
      full = &(*fullFrame)();
      excludedMs += msSince(t0);
    }
    if (w.empty())
      depth = full;
    badFull = badFull || !sized(*depth);
    if (badFull) { // an empty cloud: too few points, replaced below by the reason
      this->cloud.clear();
      return this->cloud;
    }
    depthToCloud(*depth, K, depthScale, w.u0, w.v0, Kw, this->cloud);
    return this->cloud;
  });
  if (badFull)
    return failed(HoleDetectionFailure::BadInput, "the full frame's depth image has " + std::to_string(full->size()) +
                                                      " pixels, intrinsics say " + std::to_string(K.width) + "x" +
                                                      std::to_string(K.height));
  return d;
}

HoleDetection HoleDetector::detect(const std::vector<std::uint16_t> &depth, const CameraIntrinsics &K,
                                   double depthScale)
{
  return timed(
      [&](double &excludedMs) { return m_impl->fromDepth(depth, &depth, nullptr, K, depthScale, excludedMs); });
}

HoleDetection HoleDetector::detect(const std::vector<std::uint16_t> &windowDepth,
                                   const std::function<const std::vector<std::uint16_t> &()> &fullFrame,
                                   const CameraIntrinsics &K, double depthScale)
{
  if (!fullFrame)
    return failed(HoleDetectionFailure::BadInput, "no full frame to fall back on");
  return timed([&](double &excludedMs) {
    return m_impl->fromDepth(windowDepth, nullptr, &fullFrame, K, depthScale, excludedMs);
  });
}

HoleDetection HoleDetector::detect(const Cloud &cloud, const CameraIntrinsics &K)
{
  return timed([&](double &) {
    if (cloud.empty())
      return failed(HoleDetectionFailure::BadInput, "empty cloud");
    if (!usable(K) || cloud.height < 2 || static_cast<int>(cloud.width) != K.width ||
        static_cast<int>(cloud.height) != K.height || cloud.size() != static_cast<std::size_t>(K.width) * K.height)
      return failed(HoleDetectionFailure::BadInput, "the cloud is not organized as the intrinsics' image");
    return m_impl->search(K, [&](const PixelWindow &w, const CameraIntrinsics &) -> const Cloud & {
      return crop(cloud, w, m_impl->cloud);
    });
  });
}

HoleDetection HoleDetector::detect(const Cloud &cloud)
{
  return timed([&](double &) {
    if (cloud.empty())
      return failed(HoleDetectionFailure::BadInput, "empty cloud");
    if (cloud.height < 2 || cloud.size() != static_cast<std::size_t>(cloud.width) * cloud.height)
      return failed(HoleDetectionFailure::BadInput, "the cloud is not organized");
    const std::optional<CameraIntrinsics> K = estimateIntrinsics(cloud);
    if (!K)
      return failed(HoleDetectionFailure::TooFewPoints, "cannot recover the intrinsics from the cloud");
    return m_impl->search(*K, [&](const PixelWindow &w, const CameraIntrinsics &) -> const Cloud & {
      return crop(cloud, w, m_impl->cloud);
    });
  });
}

} // namespace p2pvs
