// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/PartPriors.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace p2pvs
{

std::vector<vpHomogeneousMatrix> declaredHolePoses(const Scene &scene)
{
  std::vector<vpHomogeneousMatrix> poses;
  if (scene.part)
    for (std::size_t i = 0; i < scene.part->holes.size(); ++i)
      poses.push_back(scene.part->wMh(i));
  else
    for (const Hole &h : scene.holes)
      poses.push_back(h.wMh);
  return poses;
}

std::size_t nearestDeclaredHole(const Scene &scene, const vpTranslationVector &wP)
{
  const std::vector<vpHomogeneousMatrix> poses = declaredHolePoses(scene);
  std::size_t nearest = 0;
  for (std::size_t k = 1; k < poses.size(); ++k)
    if ((poses[k].getTranslationVector() - wP).frobeniusNorm() <
        (poses[nearest].getTranslationVector() - wP).frobeniusNorm())
      nearest = k;
  return nearest;
}

std::size_t declaredHoleNearestAxis(const Scene &scene, const vpHomogeneousMatrix &wMt, double *distance)
{
  const std::vector<vpHomogeneousMatrix> poses = declaredHolePoses(scene);
  const vpTranslationVector o = wMt.getTranslationVector();
  const vpColVector z = wMt.getRotationMatrix().getCol(2);
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const vpTranslationVector d = poses[k].getTranslationVector() - o;
    const double along = d[0] * z[0] + d[1] * z[1] + d[2] * z[2];
    const double across = std::sqrt(std::max(0.0, d.sumSquare() - along * along));
    if (across < best) {
      best = across;
      nearest = k;
    }
  }
  if (distance)
    *distance = best;
  return nearest;
}

std::size_t declaredTarget(const Scene &scene, const vpHomogeneousMatrix &wMhTarget)
{
  return scene.part ? scene.part->target : nearestDeclaredHole(scene, wMhTarget.getTranslationVector());
}

std::string declaredHoleName(const Scene &scene, std::size_t i)
{
  return scene.part ? scene.part->holes.at(i).name : "hole " + std::to_string(i + 1);
}

PartPriorSource partPriorSource(const Scene &scene, const vpHomogeneousMatrix &wMhTarget, const FixtureSpec &fixture)
{
  PartPriorSource p;
  vpHomogeneousMatrix wMp = scene.wall.wMs;
  if (scene.part) {
    // A part declares its holes in its own frame, and its target.
    wMp = scene.part->wMp;
    for (const PartHole &h : scene.part->holes)
      p.holes.push_back({h.pMh, h.diameter, h.name, h.through ? 0.0 : h.depth, h.chamferWidth, h.chamferDepth});
    p.target = scene.part->target;
  } else {
    // The analytic wall: its holes in the wall's frame, the target the one at wMhTarget.
    const vpHomogeneousMatrix pMw = wMp.inverse();
    for (std::size_t i = 0; i < scene.holes.size(); ++i)
      p.holes.push_back({pMw * scene.holes[i].wMh, scene.holes[i].diameter, "hole " + std::to_string(i + 1)});
    p.target = nearestDeclaredHole(scene, wMhTarget.getTranslationVector());
  }
  p.believedWMp = wMp * fixture.error;
  p.toleranceTranslation = fixture.toleranceTranslation;
  p.toleranceRotation = fixture.toleranceRotation;
  p.cameraSigma = fixture.cameraSigma;
  return p;
}

HolePriors holePriorsAt(const PartPriorSource &source, const vpHomogeneousMatrix &believedWMc)
{
  HolePriors priors;
  priors.target = source.target;
  const vpHomogeneousMatrix cMp = believedWMc.inverse() * source.believedWMp;
  for (const DeclaredHole &h : source.holes) {
    HolePrior p;
    p.cMh = cMp * h.pMh;
    p.diameter = h.diameter;
    p.centreBound = source.toleranceTranslation +
                    2 * std::sin(0.5 * source.toleranceRotation) * h.pMh.getTranslationVector().frobeniusNorm();
    if (source.cameraSigma > 0) {
      p.centreCovariance.eye(3);
      p.centreCovariance *= source.cameraSigma * source.cameraSigma;
    }
    p.name = h.name;
    p.depth = h.depth;
    p.chamferWidth = h.chamferWidth;
    p.chamferDepth = h.chamferDepth;
    p.axisBound = source.toleranceRotation;
    priors.holes.push_back(p);
  }
  return priors;
}

} // namespace p2pvs
