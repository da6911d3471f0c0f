// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/RobotDrawing.h"

#include <cmath>

namespace p2pvs
{

namespace
{
const Rgb kCameraGrey{0.15, 0.15, 0.17};
const Rgb kNozzle{0.75, 0.75, 0.78};
const Rgb kBracket{0.35, 0.35, 0.38};
constexpr double kKinematicNozzle = 0.25; // m, the KR120's flange-to-tip distance, for a tool without an arm
} // namespace

Primitive cylinderBetween(const vpTranslationVector &a, const vpTranslationVector &b, double diameter,
                          const Rgb &colour, const std::string &name)
{
  const vpColVector d({b[0] - a[0], b[1] - a[1], b[2] - a[2]});
  const double len = d.frobeniusNorm();
  vpColVector z = len > 1e-12 ? d / len : vpColVector({0, 0, 1});
  // Any x perpendicular to z: the rotation about a cylinder's own axis does not show.
  vpColVector helper = std::abs(z[0]) < 0.9 ? vpColVector({1, 0, 0}) : vpColVector({0, 1, 0});
  vpColVector x = vpColVector::crossProd(helper, z);
  x.normalize();
  const vpColVector y = vpColVector::crossProd(z, x);
  vpHomogeneousMatrix M;
  for (unsigned int i = 0; i < 3; ++i) {
    M[i][0] = x[i];
    M[i][1] = y[i];
    M[i][2] = z[i];
    M[i][3] = 0.5 * (a[i] + b[i]);
  }
  Primitive p;
  p.shape = Primitive::Shape::Cylinder;
  p.wMp = M;
  p.sizeX = p.sizeY = diameter;
  p.sizeZ = std::max(len, 1e-4);
  p.colour = colour;
  p.name = name;
  return p;
}

std::vector<Primitive> kr120Primitives(const Kr120Params &params, const std::array<vpHomogeneousMatrix, 6> &wMl)
{
  std::vector<Primitive> out;
  out.reserve(params.shapes.size());
  for (const Kr120Shape &s : params.shapes) {
    const vpHomogeneousMatrix &wMlink = s.link == 0 ? params.wMb : wMl[static_cast<size_t>(s.link - 1)];
    Primitive p;
    p.shape = s.cylinder ? Primitive::Shape::Cylinder : Primitive::Shape::Box;
    p.wMp = wMlink * s.lMs;
    p.sizeX = s.size[0];
    p.sizeY = s.size[1];
    p.sizeZ = s.size[2];
    p.colour = {s.colour[0], s.colour[1], s.colour[2]};
    p.name = s.link == 0 ? "base" : "link_" + std::to_string(s.link);
    out.push_back(p);
  }
  return out;
}

std::vector<Primitive> toolPrimitives(const vpHomogeneousMatrix &wMc, const vpHomogeneousMatrix &wMt,
                                      const vpHomogeneousMatrix *wMf)
{
  std::vector<Primitive> out;
  // D435: 90 x 25 x 25 mm, its long side along the camera's x (the stereo baseline).
  Primitive cam;
  cam.wMp = wMc * vpHomogeneousMatrix(0, 0, -0.0125, 0, 0, 0); // the lens sits on the front face
  cam.sizeX = 0.09;
  cam.sizeY = 0.025;
  cam.sizeZ = 0.025;
  cam.colour = kCameraGrey;
  cam.name = "d435";
  out.push_back(cam);
  const vpTranslationVector tip = wMt.getTranslationVector();
  const vpTranslationVector base =
      wMf ? wMf->getTranslationVector()
          : (wMt * vpHomogeneousMatrix(0, 0, -kKinematicNozzle, 0, 0, 0)).getTranslationVector();
  out.push_back(cylinderBetween(base, tip, 0.03, kNozzle, "nozzle"));
  const vpTranslationVector camBack = (wMc * vpHomogeneousMatrix(0, 0, -0.025, 0, 0, 0)).getTranslationVector();
  out.push_back(cylinderBetween(camBack, base + (tip - base) * 0.5, 0.02, kBracket, "bracket"));
  return out;
}

std::vector<Primitive> robotPrimitives(const vpHomogeneousMatrix &wMt, const ArmDrawing *arm,
                                       const vpHomogeneousMatrix &cMt)
{
  const vpHomogeneousMatrix wMc = wMt * cMt.inverse();
  if (arm) {
    std::vector<Primitive> out = kr120Primitives(*arm->params, arm->linkFrames);
    const std::vector<Primitive> tool = toolPrimitives(wMc, wMt, &arm->wMf);
    out.insert(out.end(), tool.begin(), tool.end());
    return out;
  }
  return toolPrimitives(wMc, wMt);
}

std::vector<Primitive> robotPrimitives(const Rig &rig, const vpHomogeneousMatrix &cMt)
{
  if (rig.arm) {
    const ArmDrawing arm = rig.arm();
    return robotPrimitives(rig.robot->wMt(), &arm, cMt);
  }
  return robotPrimitives(rig.robot->wMt(), nullptr, cMt);
}

std::vector<vpTranslationVector> corners(const std::vector<Primitive> &primitives)
{
  std::vector<vpTranslationVector> out;
  for (const Primitive &p : primitives)
    for (int i = 0; i < 8; ++i) {
      const vpHomogeneousMatrix pMc(0.5 * p.sizeX * ((i & 1) ? 1 : -1), 0.5 * p.sizeY * ((i & 2) ? 1 : -1),
                                    0.5 * p.sizeZ * ((i & 4) ? 1 : -1), 0, 0, 0);
      out.push_back((p.wMp * pMc).getTranslationVector());
    }
  return out;
}

} // namespace p2pvs
