// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/Scene.h>
#include <p2pvs/vision/HolePriors.h>

namespace p2pvs
{

/*!
  `fixture:` the part is never exactly where it is believed to be (docs/detector.md, "The right hole"). The believed
  pose is the true one times `error` in the part's frame: its translation, then a rotation about the part's origin.
  The detector is told the part's holes as priors, predicted from the believed pose, with the tolerance as their
  bound. Off (no priors, the detection as without) unless the section is given.
*/
struct FixtureSpec {
  bool priors = false;       //!< the detector is told the part's holes (the `fixture:` section is present)
  vpHomogeneousMatrix error; //!< pMp_believed: how the believed part pose is off from the true one
  //! m: the believed part's origin is within this of the true one (the bound told to the detector)
  double toleranceTranslation = 0.0;
  double toleranceRotation = 0.0; //!< rad: and its rotation within this angle
  //! m, std of the robot's believed camera position: the Gaussian part of each prediction's uncertainty
  double cameraSigma = 0.0;
};

//! One hole of the part, in the part's frame.
struct DeclaredHole {
  vpHomogeneousMatrix pMh; //!< origin at the mouth's centre, z_h into the part
  double diameter = 0;     //!< m
  std::string name;        //!< for messages
  double depth = 0;        //!< a blind bore's depth to its bottom (m); 0: through
  double chamferWidth = 0; //!< the entry chamfer's radial width (m)
  double chamferDepth = 0; //!< and its depth (m)
};

//! What the sensors predict the holes from: the part's holes, its believed pose and the fixture's tolerance.
struct PartPriorSource {
  std::vector<DeclaredHole> holes; //!< every declared hole of the part, the target among them
  std::size_t target = 0;          //!< the hole the servo is after
  vpHomogeneousMatrix believedWMp; //!< the part's believed pose in the world
  double toleranceTranslation = 0; //!< m
  double toleranceRotation = 0;    //!< rad
  double cameraSigma = 0;          //!< m
};

/*!
  The priors' source of a scene: a part's declared holes in its frame and its target (Scene::part); on the analytic
  wall its holes in the wall's frame, the target the one whose mouth is nearest to wMhTarget. The part is believed at
  its true pose times fixture.error.
*/
PartPriorSource partPriorSource(const Scene &scene, const vpHomogeneousMatrix &wMhTarget, const FixtureSpec &fixture);

//! The true world poses of the scene's declared holes, in the order of PartPriorSource::holes.
std::vector<vpHomogeneousMatrix> declaredHolePoses(const Scene &scene);
//! The index of the declared hole whose mouth is nearest the world point: which hole a detection is, by the truth.
std::size_t nearestDeclaredHole(const Scene &scene, const vpTranslationVector &wP);

/*!
  The declared hole whose mouth is nearest the line of the tool's axis z_t (through the origin of wMt): which hole a
  tool is aligned with, by the truth; its distance (m) in `distance` when given.
*/
std::size_t declaredHoleNearestAxis(const Scene &scene, const vpHomogeneousMatrix &wMt, double *distance = nullptr);

//! The index of the scene's target among declaredHolePoses: the part's target, or the wall's hole nearest wMhTarget.
std::size_t declaredTarget(const Scene &scene, const vpHomogeneousMatrix &wMhTarget);

//! The name of declared hole `i`: the part's, or "hole N" (from 1) on the wall.
std::string declaredHoleName(const Scene &scene, std::size_t i);

/*!
  The priors seen from a camera believed at wMc: each hole's predicted pose, and the bound
  \f[ B_i = T + 2 \sin(R/2)\, |\rho_i| \f]
  of a part whose believed origin is within T of the truth and its rotation within R, rho_i the hole's mouth in the
  part's frame (a rotation about the origin moves it by at most that chord); the camera's std as an isotropic
  covariance.
*/
HolePriors holePriorsAt(const PartPriorSource &source, const vpHomogeneousMatrix &believedWMc);

} // namespace p2pvs
