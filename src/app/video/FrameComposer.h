// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <p2pvs/features/vpFeaturePointToPlane.h>
#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/OsmesaRenderer.h>
#include <p2pvs/sim/SimulatedD435.h>
#include <p2pvs/vision/HoleDetection.h>
#include <p2pvs/vision/HolePriors.h>

#include "video/DepthPanel.h"
#include "video/InsertionView.h"
#include "video/OutsideView.h"
#include "video/TracePlot.h"
#include "video/VideoLayout.h"
#include <p2pvs/loop/InsertionPhase.h>
#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/ServoLoop.h>

namespace p2pvs
{

//! What one video frame shows, taken at one control cycle.
struct VideoFrameInput {
  const CycleRecord *record = nullptr;
  std::vector<Primitive> robot;              //!< the arm and its payload, world poses
  vpHomogeneousMatrix wMc;                   //!< true camera pose, for rendering the depth when the loop has no frame
  const DepthImage *depth = nullptr;         //!< the loop's own D435 frame, if it has one (then it is shown as is)
  const CameraModel *depthCamera = nullptr;  //!< the camera of that frame
  const InsertionCycle *insertion = nullptr; //!< the insertion phase's cycle, when the run is in it
  const HoleDetection *detection = nullptr;  //!< what the detector found in `depth` (with the part's priors only)
  const HolePriors *priors = nullptr;        //!< the part's holes it was told then: drawn with it (drawHoleShapes)
};

//! Milliseconds of the composing thread's CPU time spent per stage, summed over the frames composed.
struct ComposeTimes {
  double outside = 0, camera = 0, drawing = 0;
  unsigned int frames = 0;
};

/*!
  Composes the video frames (VideoLayout): the outside view of robot, wall and hole; the camera's depth,
  colour-mapped, with vpFeaturePointToPlane::overlay() of the measured pose drawn on it; the five distance errors
  and the speed norms as live plots; the time and the run's status. Renders offscreen with its own renderers, so it
  never disturbs the loop's camera.

  During an insertion phase (an input with `insertion` past the servo) the outside view's panel shows the
  InsertionCloseView of the tool and the mouth, with the outside view as an inset in its top left corner, and the
  errors' plot gives way to the wrist's and the contact's forces. Without an insertion section nothing changes.
*/
class FrameComposer
{
public:
  /*!
    scene: what the outside view shows; wMv: its fixed viewpoint; depthCamera: the camera whose depth is shown (the
    ideal mode renders it at the panel's size). sensor: the D435 model of the loop's frames, if it has one: a frame
    the loop rendered on its search window only is completed with the composer's own D435 frame of the scene at
    the panel's resolution (panelD435Camera(), the same noise in metres), the loop's pixels kept in the window.
  */
  FrameComposer(const cv::Size &frameSize, const RunSpec &config, const Scene &scene, const vpHomogeneousMatrix &wMv,
                const CameraModel &depthCamera, std::string title, const D435Settings *sensor = nullptr);
  ~FrameComposer();

  //! The frame for this input (BGR, frameSize); the reference stays valid until the next call.
  const cv::Mat &compose(const VideoFrameInput &in);
  //! The same frame drawn into `frame` (BGR, frameSize, e.g. the encoder's next buffer): every pixel is drawn, none
  //! of what it held is read.
  void compose(const VideoFrameInput &in, cv::Mat &frame);

  const VideoLayout &layout() const { return m_layout; }
  //! The camera of the depth panel when the composer renders it itself (panel-sized intrinsics).
  const CameraModel &panelCamera() const { return m_panelCamera; }
  /*!
    The camera of the composer's own D435 frames: the panel's size, and its pixel x (y) on the ray of the depth
    camera's column (row) x (y) times the scale less half a pixel, where on average the panel's nearest resize reads
    the loop's frame, so that the loop's window sits in the picture without a seam.
  */
  const CameraModel &panelD435Camera() const { return m_panelD435Camera; }
  //! The composer's own D435 frame (panelD435Camera()) of the last windowed frame it completed.
  const DepthImage &panelDepth() const { return m_panelCapture.depth; }
  //! How many of those frames were rendered, and how many took the last render's ideal depth again (with new noise)
  //! because the camera had moved less than kStillTranslation and kStillRotation since.
  unsigned int panelRenders() const { return m_panelRenders; }
  unsigned int panelReuses() const { return m_panelReuses; } //!< see panelRenders()
  static constexpr double kStillTranslation = 1e-6;          //!< m
  static constexpr double kStillRotation = 1e-6;             //!< rad
  //! True when the last frame showed the insertion's close view.
  bool lastShowedInsertion() const { return m_showedInsertion; }
  //! The close view, once the insertion phase has started (nullptr before).
  const InsertionCloseView *closeView() const { return m_close.get(); }
  //! What the last frame's overlay was, in the depth image's own pixels, and the scale to the panel's.
  const vpFeaturePointToPlane::Overlay &lastOverlay() const { return m_lastOverlay; }
  double lastOverlayScale() const { return m_lastScale; }
  const ComposeTimes &times() const { return m_times; }

private:
  void drawCamera(const VideoFrameInput &in);
  void drawStatus(const CycleRecord &r, const InsertionCycle *insertion);
  //! The close view with the outside view inset, into the outside view's panel.
  void drawInsertion(const VideoFrameInput &in, cv::Mat &panel);

  const RunSpec &m_config;
  std::string m_title;
  Scene m_scene;
  VideoLayout m_layout;
  cv::Mat m_frame; //!< compose(in)'s frame
  cv::Mat m_out;   //!< the frame being composed
  std::unique_ptr<OutsideView> m_outside;
  CameraModel m_panelCamera;
  std::unique_ptr<OsmesaRenderer> m_cameraRenderer; //!< made on first use: not needed when the loop has frames
  IdealFrame m_cameraFrame;
  CameraModel m_panelD435Camera;
  std::optional<D435Settings> m_sensor;       //!< the panel's D435 model (noise scaled to the panel's pixels)
  std::unique_ptr<SimulatedD435> m_panelD435; //!< made on first use: only for windowed frames
  D435Capture m_panelCapture;
  vpHomogeneousMatrix m_panelPose; //!< the camera's pose of the kept render
  unsigned int m_panelRenders = 0, m_panelReuses = 0;
  std::unique_ptr<DepthPainter> m_depthPainter;
  vpFeaturePointToPlane m_feature;
  vpFeaturePointToPlane::Overlay m_lastOverlay;
  double m_lastScale = 1;
  double m_depthNear, m_depthFar;
  TracePlot m_errors, m_speed, m_turn, m_force;
  std::unique_ptr<InsertionCloseView> m_close; //!< made on the insertion phase's first frame
  cv::Mat m_outsideFull;                       //!< the outside view at full size, for the inset
  vpTranslationVector m_wPhole;
  ComposeTimes m_times;
  bool m_showedInsertion = false;
};

} // namespace p2pvs
