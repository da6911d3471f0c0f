// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/OutsideView.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace p2pvs
{

namespace
{
vpColVector unit(const vpColVector &v)
{
  const double n = v.frobeniusNorm();
  if (!(n > 1e-12))
    throw std::invalid_argument("outside view: degenerate direction");
  return v / n;
}
vpColVector col(const vpTranslationVector &t)
{
  return vpColVector({t[0], t[1], t[2]});
}
} // namespace

vpHomogeneousMatrix lookAt(const vpColVector &eye, const vpColVector &target, const vpColVector &up)
{
  const vpColVector z = unit(target - eye);
  const vpColVector x = unit(vpColVector::crossProd(z, up)); // right
  const vpColVector y = vpColVector::crossProd(z, x);        // down
  vpHomogeneousMatrix M;
  for (unsigned int i = 0; i < 3; ++i) {
    M[i][0] = x[i];
    M[i][1] = y[i];
    M[i][2] = z[i];
    M[i][3] = eye[i];
  }
  return M;
}

CameraModel pinholeCamera(unsigned int width, unsigned int height, double hfov)
{
  CameraModel c;
  c.width = width;
  c.height = height;
  const double f = 0.5 * width / std::tan(0.5 * hfov);
  c.intrinsics.initPersProjWithoutDistortion(f, f, 0.5 * width, 0.5 * height);
  return c;
}

vpHomogeneousMatrix fitOutsideView(const std::vector<vpTranslationVector> &points, const vpColVector &upIn,
                                   const vpColVector &towardWallIn, const CameraModel &camera, double fill)
{
  if (points.empty())
    throw std::invalid_argument("outside view: nothing to show");
  const vpColVector up = unit(upIn);
  // The robot-to-wall direction, flattened onto the floor.
  const vpColVector d = unit(towardWallIn - up * vpColVector::dotProd(towardWallIn, up));
  const vpColVector side = vpColVector::crossProd(up, d);
  // From the side, a little behind the robot and above: the arm shows its profile and the wall's face (with the
  // hole) is seen at some 55 degrees instead of edge-on.
  const vpColVector back = unit(-0.55 * d + 0.85 * side + 0.45 * up);

  vpColVector lo(3, 1e300), hi(3, -1e300);
  for (const auto &p : points)
    for (unsigned int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  const vpColVector target = 0.5 * (lo + hi);
  // Orientation first (it does not depend on the distance along `back`), then the distance that fits every point.
  const vpHomogeneousMatrix R = lookAt(target + back, target, up);
  const double tx = fill * 0.5 * camera.width / camera.intrinsics.get_px();
  const double ty = fill * 0.5 * camera.height / camera.intrinsics.get_py();
  double dist = 0.5;
  for (const auto &p : points) {
    const vpColVector q = col(p) - target;
    const double x = R[0][0] * q[0] + R[1][0] * q[1] + R[2][0] * q[2];
    const double y = R[0][1] * q[0] + R[1][1] * q[1] + R[2][1] * q[2];
    const double z = R[0][2] * q[0] + R[1][2] * q[1] + R[2][2] * q[2];
    dist = std::max({dist, std::abs(x) / tx - z, std::abs(y) / ty - z, 0.3 - z});
  }
  return lookAt(target - dist * vpColVector({R[0][2], R[1][2], R[2][2]}), target, up);
}

namespace
{
Scene withoutExtras(Scene s)
{
  s.extras.clear();
  return s;
}

// A scene of extras only: the renderer always draws a wall, so a 1 mm one is put behind the viewpoint, where the
// near plane clips it.
Scene extrasOnly(const vpHomogeneousMatrix &wMv)
{
  Scene s;
  s.wall.wMs = wMv * vpHomogeneousMatrix(0, 0, -10, 0, 0, 0);
  s.wall.width = s.wall.height = s.wall.thickness = 0.001;
  s.floor.enabled = false;
  return s;
}
} // namespace

OutsideView::OutsideView(const Scene &scene, const CameraModel &camera, const vpHomogeneousMatrix &wMv)
    : m_scene(withoutExtras(scene), camera), m_robot(extrasOnly(wMv), camera, FaceCulling::backFaces), m_wMv(wMv)
{
}

bool OutsideView::projectCorners(const std::vector<Primitive> &extras, std::vector<cv::Point2d> &uv) const
{
  uv.clear();
  const vpHomogeneousMatrix vMw = m_wMv.inverse();
  const vpCameraParameters &K = camera().intrinsics;
  for (const Primitive &p : extras) {
    // The unit box and the unit cylinder both lie inside the box of the primitive's sizes.
    const vpHomogeneousMatrix vMp = vMw * p.wMp;
    for (int i = 0; i < 8; ++i) {
      const vpTranslationVector c =
          vMp * vpTranslationVector(0.5 * p.sizeX * ((i & 1) ? 1 : -1), 0.5 * p.sizeY * ((i & 2) ? 1 : -1),
                                    0.5 * p.sizeZ * ((i & 4) ? 1 : -1));
      if (c[2] < 2 * OsmesaRenderer::nearPlane)
        return false;
      uv.emplace_back(K.get_u0() + K.get_px() * c[0] / c[2], K.get_v0() + K.get_py() * c[1] / c[2]);
    }
  }
  return true;
}

ImageWindow OutsideView::windowOf(bool inFront, const std::vector<cv::Point2d> &uv) const
{
  const CameraModel &cam = camera();
  if (!inFront)
    return ImageWindow::all(cam.width, cam.height); // clipped faces may reach anywhere
  if (uv.empty())
    return {};
  double uMin = 1e300, uMax = -1e300, vMin = 1e300, vMax = -1e300;
  for (const cv::Point2d &p : uv) {
    uMin = std::min(uMin, p.x);
    uMax = std::max(uMax, p.x);
    vMin = std::min(vMin, p.y);
    vMax = std::max(vMax, p.y);
  }
  // A pixel is drawn when its centre (u, v integer) is inside a projected triangle, so inside the corners' box; two
  // pixels more on each side for the rasteriser's fixed-point snapping.
  const double W = cam.width, H = cam.height;
  if (uMax < -2 || vMax < -2 || uMin > W + 2 || vMin > H + 2)
    return {};
  const auto lo = [](double x, double n) { return static_cast<unsigned int>(std::clamp(std::floor(x) - 2, 0.0, n)); };
  const auto hi = [](double x, double n) { return static_cast<unsigned int>(std::clamp(std::ceil(x) + 3, 0.0, n)); };
  const unsigned int u0 = lo(uMin, W), v0 = lo(vMin, H), u1 = hi(uMax, W), v1 = hi(vMax, H);
  return u1 > u0 && v1 > v0 ? ImageWindow{u0, v0, u1 - u0, v1 - v0} : ImageWindow{};
}

ImageWindow OutsideView::window(const std::vector<Primitive> &extras) const
{
  std::vector<cv::Point2d> uv;
  const bool inFront = projectCorners(extras, uv);
  return windowOf(inFront, uv);
}

void OutsideView::render(const std::vector<Primitive> &extras, cv::Mat &out)
{
  const int W = static_cast<int>(camera().width), H = static_cast<int>(camera().height);
  CV_Assert(out.cols == W && out.rows == H && out.type() == CV_8UC3);
  if (m_backgroundBgr.empty()) {
    m_scene.render(m_wMv, m_background, true);
    m_backgroundBgr.create(H, W, CV_8UC3);
    const std::uint8_t *rgb = m_background.rgb.data();
    for (int y = 0; y < H; ++y) {
      std::uint8_t *o = m_backgroundBgr.ptr<std::uint8_t>(y);
      for (int x = 0; x < W; ++x, rgb += 3, o += 3) { // RGB to BGR
        o[0] = rgb[2];
        o[1] = rgb[1];
        o[2] = rgb[0];
      }
    }
  }
  std::vector<cv::Point2d> uv;
  const bool inFront = projectCorners(extras, uv);
  // A robot at rest (waiting for the servo, converged) gives the last picture again: when no corner of its shapes
  // moved by kStill of a pixel, no pixel centre can have changed sides of an edge but by that much.
  bool still = inFront && m_lastInFront && !m_last.empty() && uv.size() == m_lastCorners.size();
  for (size_t i = 0; still && i < uv.size(); ++i)
    still = std::abs(uv[i].x - m_lastCorners[i].x) < kStill && std::abs(uv[i].y - m_lastCorners[i].y) < kStill;
  if (still) {
    m_last.copyTo(out);
    ++m_reused;
    return;
  }
  m_lastCorners = uv;
  m_lastInFront = inFront;
  // Only the robot moves, and it covers a part of the picture: the rest is the kept scene, and the robot is rendered
  // in the window its corners project to (the renderer's pixels there are those of a whole-frame render). The kept
  // picture gets the scene back where the last robot was, then the robot where it is now.
  if (m_last.empty()) {
    m_backgroundBgr.copyTo(m_last);
  } else if (!m_lastWindow.empty()) {
    const cv::Rect last(int(m_lastWindow.u0), int(m_lastWindow.v0), int(m_lastWindow.width), int(m_lastWindow.height));
    m_backgroundBgr(last).copyTo(m_last(last));
  }
  const ImageWindow win = windowOf(inFront, uv);
  m_lastWindow = win;
  if (!win.empty()) {
    m_robot.setExtras(extras);
    m_robot.render(m_wMv, win, m_frame, true);
    const float *robotDepth = m_frame.depth.data(), *sceneDepth = m_background.depth.data();
    const std::uint8_t *robot = m_frame.rgb.data();
    for (unsigned int y = win.v0; y < win.v1(); ++y) {
      std::uint8_t *o = m_last.ptr<std::uint8_t>(static_cast<int>(y));
      for (unsigned int x = win.u0; x < win.u1(); ++x) {
        const size_t i = size_t(y) * W + x;
        const float r = robotDepth[i], s = sceneDepth[i];
        if (r > 0 && (s == 0 || r < s)) {
          o[3 * x] = robot[3 * i + 2]; // RGB to BGR
          o[3 * x + 1] = robot[3 * i + 1];
          o[3 * x + 2] = robot[3 * i];
        }
      }
    }
  }
  m_last.copyTo(out); // a view into the video frame: not contiguous
}

bool OutsideView::project(const vpTranslationVector &wP, cv::Point2d &uv) const
{
  const vpTranslationVector p = m_wMv.inverse() * wP;
  if (p[2] <= 1e-6)
    return false;
  const vpCameraParameters &K = camera().intrinsics;
  uv = {K.get_u0() + K.get_px() * p[0] / p[2], K.get_v0() + K.get_py() * p[1] / p[2]};
  return true;
}

} // namespace p2pvs
