// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpColVector.h>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/OsmesaRenderer.h>

namespace p2pvs
{

//! Camera pose wMv at eye, looking at target, image up along `up` (ViSP convention: z forward, y down).
vpHomogeneousMatrix lookAt(const vpColVector &eye, const vpColVector &target, const vpColVector &up);

/*!
  A fixed viewpoint that shows every point: from beside and above the line from the robot to the wall (direction
  `towardWall`), looking at the middle of the points' bounding box, backed off just enough that each point projects
  inside `fill` (0..1) of the image. Taken from the scene's own geometry, so no pose is typed per run.
*/
vpHomogeneousMatrix fitOutsideView(const std::vector<vpTranslationVector> &points, const vpColVector &up,
                                   const vpColVector &towardWall, const CameraModel &camera, double fill = 0.85);

//! Horizontal field of view of the outside view (rad): 50 degrees, a normal lens, little distortion of the arm.
constexpr double kOutsideFov = 0.8726646259971648;

//! A pinhole camera of the given size and horizontal field of view (rad), principal point at the centre.
CameraModel pinholeCamera(unsigned int width, unsigned int height, double hfov);

/*!
  The outside view from its fixed viewpoint. Only the robot moves: the scene without it is rendered once (colour
  and depth), and each frame renders the robot alone, in the window its shapes project to, and lays it over that
  picture where it is nearer. While the robot does not move, the last picture is given again. Without
  anti-aliasing this is the picture one render of both would give (a tie in depth goes to the scene, as GL_LESS
  gives it to what was drawn first).
*/
class OutsideView
{
public:
  OutsideView(const Scene &scene, const CameraModel &camera, const vpHomogeneousMatrix &wMv);

  //! BGR picture from the fixed viewpoint with these extras (the robot), into `out` (the camera's size, CV_8UC3).
  void render(const std::vector<Primitive> &extras, cv::Mat &out);
  //! Where a world point lands in the picture (false when behind the viewpoint).
  bool project(const vpTranslationVector &wP, cv::Point2d &uv) const;

  const vpHomogeneousMatrix &wMv() const { return m_wMv; }
  const CameraModel &camera() const { return m_robot.camera(); }
  /*!
    The pixels the extras can cover: the box of their primitives' projected corners, with a margin; the whole picture
    when a corner is near or behind the viewpoint, empty when they are all outside it.
  */
  ImageWindow window(const std::vector<Primitive> &extras) const;
  //! How many render() calls gave the last picture again (the robot had not moved).
  unsigned int reused() const { return m_reused; }
  //! A corner's move (pixels, in u and in v) under which the robot counts as still.
  static constexpr double kStill = 0.05;

private:
  //! The corners of the extras' boxes in the picture; false when one is near or behind the viewpoint.
  bool projectCorners(const std::vector<Primitive> &extras, std::vector<cv::Point2d> &uv) const;
  ImageWindow windowOf(bool inFront, const std::vector<cv::Point2d> &uv) const;

  //! The scene without extras; nothing but the extras, their back faces culled (closed shapes seen from outside: the
  //! viewpoint is backed off from every one of them).
  OsmesaRenderer m_scene, m_robot;
  vpHomogeneousMatrix m_wMv;
  IdealFrame m_background, m_frame;
  cv::Mat m_backgroundBgr; //!< m_background's colour, as the video wants it
  cv::Mat m_last;          //!< the last picture, and the corners it was rendered for
  std::vector<cv::Point2d> m_lastCorners;
  ImageWindow m_lastWindow; //!< where m_last holds the robot's pixels; the scene's everywhere else
  bool m_lastInFront = false;
  unsigned int m_reused = 0;
};

} // namespace p2pvs
