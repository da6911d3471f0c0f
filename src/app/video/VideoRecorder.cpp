// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/VideoRecorder.h"

#include <cstdio>

#include "video/RobotDrawing.h"
#include <p2pvs/sim/PartMesh.h>
#include <p2pvs/sim/WallScene.h>

namespace p2pvs
{

namespace
{
std::string runTitle(const RunSpec &c)
{
  return std::string("robot ") + robotName(c.robot) + ", camera " + cameraName(c.camera);
}
} // namespace

Scene videoScene(const RunSpec &config, const Rig &rig)
{
  // A part is the config's own scene: the video shows it as the loop sees it.
  if (config.scene.part)
    return config.scene;
  WallSceneSpec spec;
  if (rig.arm) {
    // The floor is floorBelow metres down the wall's y (down) from the hole: there, the base's height.
    const vpTranslationVector d = rig.arm().params->wMb.getTranslationVector() - config.wMh.getTranslationVector();
    const vpRotationMatrix R = config.wMh.getRotationMatrix();
    const double below = d[0] * R[0][1] + d[1] * R[1][1] + d[2] * R[2][1];
    if (below > 0)
      spec.floorBelow = below;
  }
  return buildWallScene(spec, config.wMh);
}

vpHomogeneousMatrix videoViewpoint(const RunSpec &config, const Rig &rig, const Scene &scene, const CameraModel &camera)
{
  std::vector<vpTranslationVector> pts;
  const Wall &w = scene.wall;
  if (w.enabled)
    for (int i = 0; i < 8; ++i)
      pts.push_back(
          (w.wMs * vpHomogeneousMatrix(0.5 * w.width * ((i & 1) ? 1 : -1), 0.5 * w.height * ((i & 2) ? 1 : -1),
                                       (i & 4) ? w.thickness : 0.0, 0, 0, 0))
              .getTranslationVector());
  if (scene.part) {
    // The corners of the part's bounding box.
    const std::array<double, 6> b = meshBounds(*scene.part->mesh);
    for (int i = 0; i < 8; ++i)
      pts.push_back(scene.part->wMp * vpTranslationVector(b[(i & 1) ? 3 : 0], b[(i & 2) ? 4 : 1], b[(i & 4) ? 5 : 2]));
  }
  const std::vector<Primitive> now = robotPrimitives(rig, trueCMtOf(config));
  const std::vector<vpTranslationVector> c = corners(now);
  pts.insert(pts.end(), c.begin(), c.end());
  // The tool at the goal, so that the approach stays in the picture.
  const vpHomogeneousMatrix wMcGoal = config.wMh * config.desiredCMh.inverse();
  const vpHomogeneousMatrix wMtGoal = wMcGoal * config.cMt;
  vpTranslationVector from = rig.robot->wMt().getTranslationVector();
  std::vector<Primitive> goal;
  if (rig.arm) {
    const ArmDrawing arm = rig.arm();
    const vpHomogeneousMatrix wMfGoal = wMtGoal * arm.fMt.inverse();
    goal = toolPrimitives(wMcGoal, wMtGoal, &wMfGoal);
    from = arm.params->wMb.getTranslationVector();
  } else {
    goal = toolPrimitives(wMcGoal, wMtGoal);
  }
  const std::vector<vpTranslationVector> g = corners(goal);
  pts.insert(pts.end(), g.begin(), g.end());
  const vpColVector up({scene.floor.wMf[0][2], scene.floor.wMf[1][2], scene.floor.wMf[2][2]});
  const vpTranslationVector towards = config.wMh.getTranslationVector() - from;
  return fitOutsideView(pts, up, vpColVector(towards), camera);
}

VideoRecorder::VideoRecorder(const VideoSettings &settings, const RunSpec &config, const Rig &rig, const Scene &scene,
                             const CameraModel &depthCamera, const D435Settings *sensor)
    : m_settings(settings), m_config(config), m_rig(rig), m_schedule(settings.fps)
{
  const VideoLayout layout = makeVideoLayout(settings.size, cv::Size(int(depthCamera.width), int(depthCamera.height)));
  const CameraModel outside = pinholeCamera(static_cast<unsigned int>(layout.outside.width),
                                            static_cast<unsigned int>(layout.outside.height), kOutsideFov);
  const vpHomogeneousMatrix wMv = videoViewpoint(config, rig, scene, outside);
  m_composer =
      std::make_unique<FrameComposer>(settings.size, config, scene, wMv, depthCamera, runTitle(config), sensor);
  m_encoder = std::make_unique<VideoEncoder>(settings.path, settings.size, settings.fps);
}

void VideoRecorder::observe(const CycleRecord &r, const DepthImage *depth, const CameraModel *depthCamera,
                            const InsertionCycle *insertion, const HoleDetection *detection, const HolePriors *priors)
{
  const long due = m_schedule.lastDue(r.t);
  if (due >= m_nextSample) {
    VideoFrameInput in;
    in.record = &r;
    in.robot = robotPrimitives(m_rig, trueCMtOf(m_config)); // the camera drawn where it really is
    in.wMc = m_config.wMh * r.cMhTrue.inverse();            // the camera at the record's instant
    if (mountDiffers(m_config)) // cMhTrue is seen from the believed camera; the depth is the true camera's
      in.wMc = in.wMc * m_config.cMt * trueCMtOf(m_config).inverse();
    in.depth = depth;
    in.depthCamera = depthCamera;
    in.insertion = insertion;
    in.detection = detection;
    in.priors = priors;
    // Composed straight into the encoder's next buffer (recycled: no frame-sized allocation or copy per frame).
    cv::Mat frame = m_encoder->buffer();
    m_composer->compose(in, frame);
    m_pending.push_back(frame);
    // A cycle longer than a frame period stands for every frame it spans.
    for (++m_nextSample; m_nextSample <= due; ++m_nextSample) {
      cv::Mat copy = m_encoder->buffer();
      frame.copyTo(copy);
      m_pending.push_back(std::move(copy));
    }
  }
  for (const long writable = m_schedule.lastWritable(r.t); m_nextWrite <= writable && !m_pending.empty();
       ++m_nextWrite) {
    m_encoder->submit(std::move(m_pending.front()));
    m_pending.pop_front();
  }
}

VideoStats VideoRecorder::finish()
{
  m_pending.clear();
  m_encoder->close();
  VideoStats s;
  s.path = m_settings.path;
  s.codec = m_encoder->codec();
  s.frames = m_encoder->frames();
  s.duration = s.frames / m_settings.fps;
  const ComposeTimes &t = m_composer->times();
  const double n = t.frames > 0 ? t.frames : 1;
  s.outsideMs = t.outside / n;
  s.cameraMs = t.camera / n;
  s.composeMs = (t.outside + t.camera + t.drawing) / n;
  s.encodeMs = s.frames > 0 ? m_encoder->encodeMs() / s.frames : 0;
  s.encodeWaitMs = s.frames > 0 ? m_encoder->waitMs() / s.frames : 0;
  s.panelRenders = m_composer->panelRenders();
  s.panelReuses = m_composer->panelReuses();
  return s;
}

std::string describe(const VideoStats &s)
{
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "wrote %s: %u frames, %.3f s, %s; per frame: compose %.1f ms (outside view %.1f, depth panel %.1f), "
                "encode %.1f ms on its own thread (the run waited %.1f ms for it)",
                s.path.c_str(), s.frames, s.duration, s.codec.c_str(), s.composeMs, s.outsideMs, s.cameraMs, s.encodeMs,
                s.encodeWaitMs);
  return buf;
}

} // namespace p2pvs
