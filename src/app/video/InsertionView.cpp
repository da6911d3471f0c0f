// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/InsertionView.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpMath.h>

#include "video/OutsideView.h"

namespace p2pvs
{

namespace
{
const Rgb kWallColour{0.80, 0.78, 0.72};
const Rgb kSectionColour{0.62, 0.50, 0.42};
const Rgb kToolColour{0.62, 0.66, 0.74};
const cv::Vec3b kBackground(238, 236, 232); // BGR
constexpr int kPlates = 36;                 // over the half turn
constexpr double kSkin = 5e-5;              // m, the section's coloured skin, just in front of y = 0

vpColVector vec(double x, double y, double z)
{
  return vpColVector({x, y, z});
}

// A box with axes x, y, z (unit, right-handed) at centre c.
Primitive box(const vpColVector &x, const vpColVector &y, const vpColVector &z, const vpColVector &c, double sx,
              double sy, double sz, const Rgb &colour, const char *name)
{
  Primitive p;
  p.shape = Primitive::Shape::Box;
  for (unsigned int i = 0; i < 3; ++i) {
    p.wMp[i][0] = x[i];
    p.wMp[i][1] = y[i];
    p.wMp[i][2] = z[i];
    p.wMp[i][3] = c[i];
  }
  p.sizeX = sx;
  p.sizeY = sy;
  p.sizeZ = sz;
  p.colour = colour;
  p.name = name;
  return p;
}

// An axis-aligned box of H from its two corners.
Primitive alignedBox(double x0, double x1, double y0, double y1, double z0, double z1, const Rgb &colour,
                     const char *name)
{
  return box(vec(1, 0, 0), vec(0, 1, 0), vec(0, 0, 1), vec(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)), x1 - x0,
             y1 - y0, z1 - z0, colour, name);
}

// The tangential span [lo, hi] of a plate at angle phi whose inner face is at radius rhoIn and whose outer corners
// reach rhoOut: wide enough to close the gap to its neighbours, cut where it would cross y = 0 (the section).
void tangentialSpan(int i, double rhoIn, double rhoOut, double &lo, double &hi)
{
  const double dphi = M_PI / kPlates, phi = i * dphi;
  const double half = 1.02 * rhoOut * std::tan(0.5 * dphi);
  if (i == 0) { // the end plates: one-sided, from the section on
    lo = 0;
    hi = 1.02 * rhoOut * std::tan(dphi);
    return;
  }
  if (i == kPlates) {
    lo = -1.02 * rhoOut * std::tan(dphi);
    hi = 0;
    return;
  }
  lo = -half;
  hi = half;
  // A point (radial r >= rhoIn, tangential t) has y = r sin(phi) + t cos(phi) >= 0.
  if (std::cos(phi) > 0)
    lo = std::max(lo, -rhoIn * std::tan(phi));
  else
    hi = std::min(hi, -rhoIn * std::tan(phi));
}

// Plates whose inner faces are tangent to the cylinder rho = rhoIn, rhoIn .. rhoIn + thick, over z0 .. z1.
void cylinderLayer(std::vector<Primitive> &out, double rhoIn, double thick, double z0, double z1)
{
  if (!(z1 > z0))
    return;
  for (int i = 0; i <= kPlates; ++i) {
    const double phi = i * M_PI / kPlates;
    const vpColVector n = vec(std::cos(phi), std::sin(phi), 0), t = vec(-std::sin(phi), std::cos(phi), 0);
    double lo, hi;
    tangentialSpan(i, rhoIn, rhoIn + thick, lo, hi);
    const vpColVector c = n * (rhoIn + 0.5 * thick) + t * (0.5 * (lo + hi)) + vec(0, 0, 0.5 * (z0 + z1));
    out.push_back(box(n, t, vec(0, 0, 1), c, thick, hi - lo, z1 - z0, kWallColour, "bore wall"));
  }
}

// Plates whose inner faces are tangent to the chamfer's cone, from (R + w, 0) to (R, h) in (rho, z).
void chamferLayer(std::vector<Primitive> &out, double R, double w, double h)
{
  const double l = std::hypot(w, h), thick = std::max(l, 1e-3);
  for (int i = 0; i <= kPlates; ++i) {
    const double phi = i * M_PI / kPlates;
    const vpColVector er = vec(std::cos(phi), std::sin(phi), 0), t = vec(-std::sin(phi), std::cos(phi), 0);
    const vpColVector ez = vec(0, 0, 1);
    const vpColVector n = (er * h + ez * w) / l;  // into the wall's material
    const vpColVector g = (er * -w + ez * h) / l; // along the cone, into the bore (n x t = g)
    double lo, hi;
    tangentialSpan(i, R, R + w + thick, lo, hi);
    const vpColVector c = er * (R + w) + g * (0.5 * l) + n * (0.5 * thick) + t * (0.5 * (lo + hi));
    out.push_back(box(n, t, g, c, thick, hi - lo, l, kWallColour, "chamfer"));
  }
}
} // namespace

std::vector<Primitive> boreCutaway(const BoreGeometry &bore, double shownDepth, double halfWidth)
{
  std::vector<Primitive> out;
  const double R = 0.5 * bore.diameter, w = bore.chamferWidth, h = bore.chamferDepth;
  const bool bottom = shownDepth >= bore.depth;
  const double zEnd = bottom ? bore.depth + std::max(0.01, 0.2 * R) : shownDepth; // the drawn block's far end
  const double zBore = std::min(bore.depth, zEnd);
  // Plates out to 1.8 times their inner radius, and past 1.25 (R + w) axis-aligned blocks: their corner at 1.77
  // (R + w) from the axis is inside the plates, and they lie wholly in the wall's material.
  const double X0 = 1.25 * (R + w), X1 = std::max(halfWidth, 1.2 * X0) * 1.5;
  cylinderLayer(out, R + w, 0.8 * (R + w), 0, zEnd);
  cylinderLayer(out, R, 0.8 * R, h, zBore);
  if (w > 0 && h > 0)
    chamferLayer(out, R, w, h);
  for (double s : {-1.0, 1.0})
    out.push_back(alignedBox(s > 0 ? X0 : -X1, s > 0 ? X1 : -X0, 0, X1, 0, zEnd, kWallColour, "wall"));
  out.push_back(alignedBox(-X0, X0, X0, X1, 0, zEnd, kWallColour, "wall"));
  if (bottom)
    out.push_back(alignedBox(-X1, X1, 0, X1, bore.depth, zEnd, kWallColour, "bottom"));
  // The section y = 0, in its own colour: a skin just in front of it over the material's cross-section.
  for (double s : {-1.0, 1.0}) {
    const double a = s > 0 ? R + w : -X1, b = s > 0 ? X1 : -(R + w);
    out.push_back(alignedBox(a, b, -kSkin, 0, 0, zEnd, kSectionColour, "section"));
    const double c = s > 0 ? R : -(R + w), d = s > 0 ? R + w : -R;
    if (zBore > h)
      out.push_back(alignedBox(c, d, -kSkin, 0, h, zBore, kSectionColour, "section"));
    if (w > 0 && h > 0) {
      // The chamfer plate's end face: a parallelogram from the cone into the material.
      const double l = std::hypot(w, h), thick = std::max(l, 1e-3);
      const vpColVector er = vec(s, 0, 0), ez = vec(0, 0, 1), ty = vec(0, 1, 0);
      const vpColVector n = (er * h + ez * w) / l, g = (er * -w + ez * h) / l;
      // Right-handed on both sides: n x y_h is g for s = 1 and -g for s = -1.
      const vpColVector c2 = er * (R + w) + g * (0.5 * l) + n * (0.5 * thick) + ty * (-0.5 * kSkin);
      out.push_back(box(n, ty, g * s, c2, thick, kSkin, l, kSectionColour, "section"));
    }
    if (bottom)
      out.push_back(
          alignedBox(s > 0 ? 0 : -X1, s > 0 ? X1 : 0, -kSkin, 0, bore.depth, zEnd, kSectionColour, "section"));
  }
  return out;
}

std::vector<Primitive> toolCutawayShapes(const ToolGeometry &tool, const vpHomogeneousMatrix &hMt)
{
  // A frame on the tool's axis whose x is x_h projected on the cross-section (the rotation about a cylinder's own
  // axis does not show, but it decides where the polygon's vertices sit).
  const vpColVector z = vec(hMt[0][2], hMt[1][2], hMt[2][2]);
  vpColVector x = vec(1, 0, 0) - z * z[0];
  if (x.frobeniusNorm() < 1e-6)
    x = vec(0, 1, 0) - z * z[1];
  x.normalize();
  const vpColVector y = vpColVector::crossProd(z, x);
  const vpColVector tip = vec(hMt[0][3], hMt[1][3], hMt[2][3]);
  std::vector<Primitive> out;
  auto cylinder = [&](double za, double zb, double diameter) {
    Primitive p = box(x, y, z, tip + z * (0.5 * (za + zb)), diameter, diameter, zb - za, kToolColour, "tool");
    p.shape = Primitive::Shape::Cylinder;
    out.push_back(p);
  };
  const double r = tool.tipRadius, a = 0.5 * tool.diameter;
  cylinder(-tool.length, -r, tool.diameter);
  constexpr int kSteps = 4;
  for (int k = 0; k < kSteps; ++k) {
    // The rim's profile: rho = a - r + sqrt(r^2 - u^2) at u = z + r (z from -r to 0), at each step's middle.
    const double za = -r + r * k / kSteps, zb = -r + r * (k + 1) / kSteps, u = 0.5 * (za + zb) + r;
    cylinder(za, zb, 2 * (a - r + std::sqrt(std::max(0.0, r * r - u * u))));
  }
  return out;
}

namespace
{
// Nothing but extras: the renderer always draws a wall, so a 1 mm one is put far behind the camera.
Scene closeScene()
{
  Scene s;
  s.wall.wMs = vpHomogeneousMatrix(0, -10, 0, 0, 0, 0);
  s.wall.width = s.wall.height = s.wall.thickness = 0.001;
  s.floor.enabled = false;
  return s;
}

double spanOf(const InsertionSpec &spec)
{
  return 1.3 * spec.physics.bore.diameter;
}

CameraModel closeCamera(const InsertionSpec &spec, unsigned int width, unsigned int height)
{
  return pinholeCamera(width, height, 2 * std::atan(0.5 * spanOf(spec) / InsertionCloseView::kDistance));
}

std::string fmt(const char *f, double a, double b = 0, double c = 0, double d = 0)
{
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}
} // namespace

InsertionCloseView::InsertionCloseView(const InsertionSpec &spec, unsigned int width, unsigned int height)
    : m_spec(spec), m_camera(closeCamera(spec, width, height)), m_span(spanOf(spec)),
      m_wall(boreCutaway(spec.physics.bore, std::min(spec.physics.bore.depth, spec.depth + m_span), m_span)),
      m_renderer(closeScene(), m_camera)
{
}

vpHomogeneousMatrix InsertionCloseView::hMv(double tipDepth) const
{
  // The mouth, or the tip once it is in, a little above the picture's middle: the bore ahead shows.
  const double vspan = m_span * m_camera.height / m_camera.width;
  const double zc = std::max(0.0, tipDepth) + 0.1 * vspan;
  const vpColVector target = vec(0, 0, zc);
  const vpColVector dir = vec(0, std::cos(kElevation), std::sin(kElevation));
  return lookAt(target - dir * kDistance, target, vec(0, 0, -1)); // the tool comes down the picture
}

bool InsertionCloseView::project(const vpTranslationVector &hP, cv::Point2d &uv) const
{
  const vpTranslationVector p = m_hMv.inverse() * hP;
  if (p[2] <= 1e-6)
    return false;
  const vpCameraParameters &K = m_camera.intrinsics;
  uv = {K.get_u0() + K.get_px() * p[0] / p[2], K.get_v0() + K.get_py() * p[1] / p[2]};
  return true;
}

void InsertionCloseView::render(const InsertionCycle &ic, cv::Mat &out)
{
  const int W = static_cast<int>(m_camera.width), H = static_cast<int>(m_camera.height);
  CV_Assert(out.cols == W && out.rows == H && out.type() == CV_8UC3);
  m_hMv = hMv(ic.depth);
  std::vector<Primitive> shapes = m_wall;
  const std::vector<Primitive> tool = toolCutawayShapes(m_spec.physics.tool, ic.hMt);
  shapes.insert(shapes.end(), tool.begin(), tool.end());
  m_renderer.setExtras(shapes);
  m_renderer.render(m_hMv, m_frame, true);
  const float *depth = m_frame.depth.data();
  const std::uint8_t *rgb = m_frame.rgb.data();
  for (int v = 0; v < H; ++v) {
    cv::Vec3b *o = out.ptr<cv::Vec3b>(v); // a view into the video frame: not contiguous
    for (int u = 0; u < W; ++u, ++depth, rgb += 3)
      o[u] = *depth > 0 ? cv::Vec3b(rgb[2], rgb[1], rgb[0]) : kBackground;
  }

  const double fs = std::clamp(H / 900.0, 0.35, 0.6);
  const int thick = std::max(1, H / 300);
  // The contact's resultant force on the tool, drawn from the tip's centre (it acts where the contacts are).
  const auto &f = ic.contact.force;
  const double fn = std::hypot(f[0], f[1], f[2]);
  cv::Point2d tipUv, endUv;
  const vpTranslationVector tip(ic.hMt[0][3], ic.hMt[1][3], ic.hMt[2][3]);
  const double perNewton = 0.1 * m_span / 20; // a tenth of the picture for 20 N
  if (fn > 0.05 && project(tip, tipUv)) {
    const double len = std::min(fn, 60.0) * perNewton;
    const vpTranslationVector end(tip[0] + f[0] / fn * len, tip[1] + f[1] / fn * len, tip[2] + f[2] / fn * len);
    if (project(end, endUv))
      cv::arrowedLine(out, tipUv, endUv, cv::Scalar(30, 30, 220), thick + 1, cv::LINE_AA, 0, 0.2);
  }
  // A 10 mm scale bar at the section's plane, bottom left.
  const double pxPerM = m_camera.intrinsics.get_px() / kDistance;
  const int bar = static_cast<int>(std::lround(0.01 * pxPerM)), x0 = W / 30, yb = H - H / 20;
  cv::line(out, {x0, yb}, {x0 + bar, yb}, cv::Scalar(20, 20, 20), thick + 1);
  cv::putText(out, "10 mm", {x0, yb - 6}, cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  // The phase's numbers, bottom right, over a light band.
  const auto &F = ic.wrench.force;
  const std::string lines[] = {
      std::string("stage ") + toString(ic.stage) +
          fmt(", tip %.2f mm deep (believed %.2f mm)", 1e3 * ic.depth, 1e3 * ic.depthEstimated),
      fmt("off axis %.3f mm, tilt %.3f deg", 1e3 * ic.lateral, vpMath::deg(ic.tilt)),
      fmt("wrist |F| %.1f N; contact %.1f N at %.0f points", std::hypot(F[0], F[1], F[2]), ic.contact.normalForce,
          ic.contact.contacts)};
  int base = 0;
  const int lh = cv::getTextSize("Ag", cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base).height + base + 4;
  int y = H - 3 * lh;
  for (const std::string &s : lines) {
    const cv::Size ts = cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, fs, 1, &base);
    const int x = W - ts.width - 8;
    const cv::Rect band = cv::Rect(x - 4, y - ts.height - 4, ts.width + 8, lh) & cv::Rect(0, 0, W, H);
    if (!band.empty()) {
      cv::Mat b = out(band);
      b = b * 0.35 + cv::Scalar(165, 165, 165);
    }
    cv::putText(out, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, fs, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
    y += lh;
  }
}

} // namespace p2pvs
