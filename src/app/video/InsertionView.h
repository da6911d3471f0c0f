// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpHomogeneousMatrix.h>

#include <p2pvs/sim/InsertionParams.h>
#include <p2pvs/sim/OsmesaRenderer.h>
#include <p2pvs/sim/Scene.h>

#include <p2pvs/loop/InsertionPhase.h>
#include <p2pvs/loop/InsertionSpec.h>

namespace p2pvs
{

/*!
  The wall around the bore cut along the plane y_h = 0, as boxes in the hole frame H: only the half y_h >= 0 is
  solid, so a camera on the side y_h < 0 sees the section and the far half of the bore, the chamfer and the mouth.
  The bore's wall is an envelope of plates tangent to it (36 over the half turn: 0.1 % of the radius off the
  circle); no box enters the cavity or the half y_h < 0. The cut reaches `shownDepth` (the bottom is drawn when the
  bore ends before it) and `halfWidth` across the axis.
*/
std::vector<Primitive> boreCutaway(const BoreGeometry &bore, double shownDepth, double halfWidth);

/*!
  The tool at hMt (H): its body and its rounded front rim in four steps of the rounding's profile. The cylinders'
  first vertex lies along x_h projected on the tool's cross-section, so seen along y_h the silhouette is the exact
  diameter (the 0.25 mm gap of a c = 0.01 peg stays a gap).
*/
std::vector<Primitive> toolCutawayShapes(const ToolGeometry &tool, const vpHomogeneousMatrix &hMt);

/*!
  The insertion's close view: a camera 2 m out along -y_h (nearly parallel rays, so a clearance of a quarter of a
  millimetre shows), 12 degrees from the section's normal towards the wall's face, its picture 1.3 bore diameters
  wide, centred on the mouth until the tip is in and on the tip from there. Draws the cutaway wall, the tool on its
  wrist as the contact simulation has it, the contact's resultant force on the tool, a scale bar and the phase's
  numbers. Renders offscreen with its own OsmesaRenderer.
*/
class InsertionCloseView
{
public:
  //! A picture of width x height pixels, for the spec's tool and bore.
  InsertionCloseView(const InsertionSpec &spec, unsigned int width, unsigned int height);

  //! The picture of this cycle into out (width x height, CV_8UC3, BGR).
  void render(const InsertionCycle &cycle, cv::Mat &out);

  //! The camera pose in H for a tip at this true depth (m).
  vpHomogeneousMatrix hMv(double tipDepth) const;
  //! Where a point of H lands in the last picture (false when behind the camera).
  bool project(const vpTranslationVector &hP, cv::Point2d &uv) const;
  const CameraModel &camera() const { return m_camera; }
  //! The last render: its metric depth (z along the view's axis) and colour, before the drawing over it.
  const IdealFrame &lastFrame() const { return m_frame; }
  //! The cutaway's boxes (H), as drawn.
  const std::vector<Primitive> &wall() const { return m_wall; }

  //! Width of the picture in H (m) across the bore's axis.
  double span() const { return m_span; }
  //! Distance of the camera from the point it looks at (m).
  static constexpr double kDistance = 2.0;
  //! Angle of the view from the section's normal towards the wall's face (rad): 12 degrees.
  static constexpr double kElevation = 0.20943951023931953;

private:
  InsertionSpec m_spec;
  CameraModel m_camera;
  double m_span;
  std::vector<Primitive> m_wall;
  OsmesaRenderer m_renderer;
  IdealFrame m_frame;
  vpHomogeneousMatrix m_hMv;
};

} // namespace p2pvs
