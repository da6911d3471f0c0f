// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <deque>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include <p2pvs/sim/D435.h>
#include <p2pvs/sim/Robot.h>
#include <p2pvs/sim/Scene.h>

#include "video/FrameComposer.h"
#include "video/FrameSchedule.h"
#include "video/VideoEncoder.h"
#include <p2pvs/loop/InsertionPhase.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/RunSpec.h>
#include <p2pvs/loop/ServoLoop.h>

namespace p2pvs
{

struct VideoSettings {
  std::string path;         //!< .mp4
  cv::Size size{1280, 720}; //!< frame size (even)
  double fps = 30;          //!< frames per second of simulated time
};

//! What a recording cost and gave.
struct VideoStats {
  std::string path, codec;
  unsigned int frames = 0;
  double duration = 0;     //!< s of video (frames / fps)
  double composeMs = 0;    //!< per frame: both renders and the drawing
  double outsideMs = 0;    //!< per frame: the outside view's render
  double cameraMs = 0;     //!< per frame: the depth panel (render when camera: ideal, colour map, overlay)
  double encodeMs = 0;     //!< per frame: VideoWriter::write (H.264 encoding) with the final flush, as CPU time of
                           //!< the encoder's thread (a wall clock there would count the loop's turns on a shared core;
                           //!< threads the codec starts of its own are not counted); on one core the loop loses it
  double encodeWaitMs = 0; //!< per frame, wall clock: how long the loop was blocked on the encoder (full queue, drain)
  //! Frames whose depth panel the recorder completed with its own D435 frame (the loop rendered its search window
  //! only): rendered, and taken again from the last render while the camera was still (FrameComposer::panelRenders).
  unsigned int panelRenders = 0, panelReuses = 0;
};

/*!
  The servo run's video, fed once per control cycle from ServoLoop's onCycle: samples a frame every 1/fps of
  simulated time (FrameSchedule), composes it (FrameComposer) from the cycle's record and the robot's current state,
  and encodes it (VideoEncoder, on its own thread).
*/
class VideoRecorder
{
public:
  /*!
    rig: its robot is read at every sampled cycle (its links and tool); it must outlive the recorder. depthCamera:
    the camera whose depth the panel shows (with camera: ideal, the D435 of docs/d435.md, rendered by the recorder).
    sensor: the loop's D435 model, when its frames are given to observe(): those rendered on the detector's search
    window only are completed by the recorder's own D435 frame at the panel's size (FrameComposer).
  */
  VideoRecorder(const VideoSettings &settings, const RunSpec &config, const Rig &rig, const Scene &scene,
                const CameraModel &depthCamera, const D435Settings *sensor = nullptr);

  /*!
    One control cycle; depth: the loop's own camera frame of this cycle, if it has one; insertion: the insertion
    phase's cycle, if the run is in it (the frame then shows the close view, FrameComposer); detection and priors:
    what the detector found in that frame and the part's holes it was told (with `fixture:`), drawn on the panel.
  */
  void observe(const CycleRecord &record, const DepthImage *depth = nullptr, const CameraModel *depthCamera = nullptr,
               const InsertionCycle *insertion = nullptr, const HoleDetection *detection = nullptr,
               const HolePriors *priors = nullptr);
  //! Closes the file (frames still waiting past the run's end are dropped, see FrameSchedule) and reports.
  VideoStats finish();

  const FrameComposer &composer() const { return *m_composer; }

private:
  VideoSettings m_settings;
  const RunSpec &m_config;
  const Rig &m_rig;
  std::unique_ptr<FrameComposer> m_composer;
  std::unique_ptr<VideoEncoder> m_encoder;
  FrameSchedule m_schedule;
  long m_nextSample = 0, m_nextWrite = 0;
  std::deque<cv::Mat> m_pending;
};

/*!
  The scene of the video when the config has none of its own: the default wall (WallSceneSpec's defaults) around
  wMh; with a KR120 the floor is moved to the robot's base, so the arm stands on it. A config with a part
  (scene.part) is its own scene, whatever the camera.
*/
Scene videoScene(const RunSpec &config, const Rig &rig);

//! The outside view's fixed viewpoint for this run: the wall, the robot at the start and the tool at the goal fit.
vpHomogeneousMatrix videoViewpoint(const RunSpec &config, const Rig &rig, const Scene &scene,
                                   const CameraModel &camera);

//! "wrote FILE: N frames, T s, h264; per frame: compose X ms (...), encode Y ms".
std::string describe(const VideoStats &s);

} // namespace p2pvs
