// SPDX-License-Identifier: GPL-2.0-or-later
#include "video/FrameComposer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpThetaUVector.h>

#include "video/DepthPanel.h"
#include "video/HoleOverlay.h"
#include "video/ThreadCpuClock.h"
#include <p2pvs/loop/D435HoleSensor.h>

namespace p2pvs
{

namespace
{
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kText(30, 30, 30);
const cv::Scalar kRed(40, 40, 220);
const cv::Scalar kGreen(40, 150, 40);
const cv::Scalar kHoleMarker(0, 200, 255); // amber, distinct from the wall and the orange arm

// The stages are timed in the thread's CPU time: the encoder's thread shares the core, and a wall clock here would
// charge each stage with whatever encoding preempted it.
double msSince(double t0)
{
  return threadCpuMs() - t0;
}

double norm3(const vpColVector &v, unsigned int first)
{
  return v.size() >= first + 3 ? std::hypot(v[first], v[first + 1], v[first + 2]) : 0.0;
}

double maxAbs(const vpColVector &v)
{
  double m = 0;
  for (unsigned int i = 0; i < v.size(); ++i)
    m = std::max(m, std::abs(v[i]));
  return m;
}

// Whether the camera at b is where it was at a, to a micrometre and a microradian: a thousandth of a pixel of the
// panel and a hundredth of a millimetre of depth at most, against the D435's millimetre steps and its noise.
bool cameraStill(const vpHomogeneousMatrix &a, const vpHomogeneousMatrix &b)
{
  const vpHomogeneousMatrix d = a.inverse() * b;
  const vpThetaUVector tu(d.getRotationMatrix());
  return d.getTranslationVector().frobeniusNorm() < FrameComposer::kStillTranslation &&
         std::sqrt(tu.sumSquare()) < FrameComposer::kStillRotation;
}

// The same camera with its pixel grid scaled by s (pixel centres map to pixel centres).
CameraModel scaledCamera(const CameraModel &c, double s)
{
  CameraModel out;
  out.width = static_cast<unsigned int>(std::lround(c.width * s));
  out.height = static_cast<unsigned int>(std::lround(c.height * s));
  const vpCameraParameters &K = c.intrinsics;
  out.intrinsics.initPersProjWithoutDistortion(K.get_px() * s, K.get_py() * s, (K.get_u0() + 0.5) * s - 0.5,
                                               (K.get_v0() + 0.5) * s - 0.5);
  return out;
}

void text(cv::Mat &img, const std::string &s, cv::Point at, double scale, const cv::Scalar &c, int thick = 1)
{
  cv::putText(img, s, at, kFont, scale, c, thick, cv::LINE_AA);
}

// A caption on a dark band across the top of a panel, readable over any picture.
void caption(cv::Mat &panel, const std::string &s, double scale)
{
  int base = 0;
  const cv::Size ts = cv::getTextSize(s, kFont, scale, 1, &base);
  cv::Mat band = panel(cv::Rect(0, 0, panel.cols, std::min(panel.rows, ts.height + 8)));
  band *= 0.45;
  text(panel, s, {5, ts.height + 3}, scale, cv::Scalar(255, 255, 255));
}

// A note on a dark band across the bottom of a panel, drawn last: readable over any picture, under no shape.
void footnote(cv::Mat &panel, const std::string &s, double scale, const cv::Scalar &colour, int thick = 1)
{
  int base = 0;
  const cv::Size ts = cv::getTextSize(s, kFont, scale, thick, &base);
  const int h = std::min(panel.rows, ts.height + base + 8);
  cv::Mat band = panel(cv::Rect(0, panel.rows - h, panel.cols, h));
  band *= 0.35;
  text(panel, s, {8, panel.rows - base - 4}, scale, colour, thick);
}

// The plots' time axis: the servo's duration, and the insertion phase's timeout after it when there is one.
double plotSpan(const RunSpec &c)
{
  return c.duration + (c.insertion ? c.insertion->timeout : 0.0);
}

std::string fmt(const char *f, double a, double b = 0, double c = 0)
{
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
} // namespace

FrameComposer::FrameComposer(const cv::Size &frameSize, const RunSpec &config, const Scene &scene,
                             const vpHomogeneousMatrix &wMv, const CameraModel &depthCamera, std::string title,
                             const D435Settings *sensor)
    : m_config(config), m_title(std::move(title)), m_scene(scene),
      m_layout(makeVideoLayout(frameSize, cv::Size(int(depthCamera.width), int(depthCamera.height)))),
      m_frame(frameSize, CV_8UC3, cv::Scalar(255, 255, 255)), m_errors("distance errors e", "mm",
                                                                       {{"e11", {200, 90, 30}},
                                                                        {"e12", {40, 140, 250}},
                                                                        {"e21", {60, 170, 60}},
                                                                        {"e22", {40, 40, 210}},
                                                                        {"e13", {170, 80, 150}}},
                                                                       plotSpan(config), true),
      m_speed("tool speed |v|", "mm/s", {{"cmd", {200, 90, 30}}, {"meas", {40, 140, 250}}}, plotSpan(config), false),
      m_turn("tool turn rate |w|", "deg/s", {{"cmd", {200, 90, 30}}, {"meas", {40, 140, 250}}}, plotSpan(config),
             false),
      m_force("insertion forces", "N", {{"wrist |F|", {200, 90, 30}}, {"contact", {40, 40, 210}}}, plotSpan(config),
              false)
{
  const cv::Rect &o = m_layout.outside;
  m_outside = std::make_unique<OutsideView>(
      scene, pinholeCamera(static_cast<unsigned int>(o.width), static_cast<unsigned int>(o.height), kOutsideFov), wMv);
  m_panelCamera = scaledCamera(depthCamera, double(m_layout.camera.width) / depthCamera.width);
  m_panelCamera.width = static_cast<unsigned int>(m_layout.camera.width);
  m_panelCamera.height = static_cast<unsigned int>(m_layout.camera.height);
  {
    // Panel pixel x reads column floor(x / s) of the loop's frame, on average x / s - 1/2: that column's ray.
    const double s = double(m_layout.camera.width) / depthCamera.width;
    const vpCameraParameters &K = depthCamera.intrinsics;
    m_panelD435Camera.width = m_panelCamera.width;
    m_panelD435Camera.height = m_panelCamera.height;
    m_panelD435Camera.intrinsics.initPersProjWithoutDistortion(K.get_px() * s, K.get_py() * s, (K.get_u0() + 0.5) * s,
                                                               (K.get_v0() + 0.5) * s);
    if (sensor) {
      // sigma_z = z^2 subpixel / (fx B): with fx scaled by s, the subpixel error scaled by s keeps sigma_z in metres.
      m_sensor = *sensor;
      m_sensor->subpixel *= s;
    }
  }
  m_feature.setAxisLength(config.axisLength);
  m_feature.setPlanesFromDesiredPose(config.desiredCMh);
  // One colour scale for the whole video: from the sensor's near limit to past the farther of start and goal.
  const double zStart = config.initialCMh[2][3], zGoal = config.desiredCMh[2][3];
  m_depthNear = 0.3; // the D435's own minimum range
  m_depthFar = std::max(1.0, 1.6 * std::max(zStart, zGoal));
  m_depthPainter = std::make_unique<DepthPainter>(m_depthNear, m_depthFar);
  m_speed.addLimit(1000 * config.vMax, "v_max", kRed);
  m_turn.addLimit(vpMath::deg(config.wMax), "w_max", kRed);
  m_wPhole = config.wMh.getTranslationVector();
}

FrameComposer::~FrameComposer() = default;

const cv::Mat &FrameComposer::compose(const VideoFrameInput &in)
{
  compose(in, m_frame);
  return m_frame;
}

void FrameComposer::compose(const VideoFrameInput &in, cv::Mat &frame)
{
  CV_Assert(frame.size() == m_frame.size() && frame.type() == CV_8UC3);
  m_out = frame; // a header: the panels below are views into the caller's frame
  const CycleRecord &r = *in.record;
  double t0 = threadCpuMs();
  cv::Mat ov = m_out(m_layout.outside);
  const InsertionCycle *ic =
      in.insertion && in.insertion->stage != InsertionStage::servo && m_config.insertion ? in.insertion : nullptr;
  m_showedInsertion = ic != nullptr;
  if (ic)
    drawInsertion(in, ov);
  else
    m_outside->render(in.robot, ov);
  m_times.outside += msSince(t0);

  t0 = threadCpuMs();
  drawCamera(in);
  m_times.camera += msSince(t0);

  t0 = threadCpuMs();
  const double fs = std::clamp(m_layout.outside.height / 900.0, 0.35, 0.6);
  cv::Point2d hole;
  if (!ic && m_outside->project(m_wPhole, hole)) {
    const cv::Point c(cvRound(hole.x), cvRound(hole.y));
    cv::circle(ov, c, std::max(6, ov.rows / 45), kHoleMarker, 2, cv::LINE_AA);
    text(ov, "hole", c + cv::Point(std::max(8, ov.rows / 40), -6), fs, kHoleMarker, 1);
  }
  caption(ov,
          ic ? "close view at the mouth, cut along the bore axis (true tool on its wrist); inset: outside view"
             : "outside view: " + m_title,
          fs);

  m_errors.add(r.t, {1000 * r.e[0], 1000 * r.e[1], 1000 * r.e[2], 1000 * r.e[3], 1000 * r.e[4]});
  if (ic) {
    const auto &F = ic->wrench.force;
    m_force.add(r.t, {std::hypot(F[0], F[1], F[2]), ic->contact.normalForce});
  }
  m_speed.add(r.t, {1000 * norm3(r.toolTwist, 0), 1000 * norm3(r.measuredTwist, 0)});
  m_turn.add(r.t, {vpMath::deg(norm3(r.toolTwist, 3)), vpMath::deg(norm3(r.measuredTwist, 3))});
  cv::Mat e = m_out(m_layout.errors), v = m_out(m_layout.speed), w = m_out(m_layout.turn);
  if (ic)
    m_force.draw(e);
  else
    m_errors.draw(e);
  m_speed.draw(v);
  m_turn.draw(w);
  drawStatus(r, ic);
  // Thin separators between the panels.
  for (const cv::Rect &p : {m_layout.outside, m_layout.camera, m_layout.status, m_layout.errors, m_layout.speed})
    cv::rectangle(m_out, p, cv::Scalar(120, 120, 120), 1);
  m_times.drawing += msSince(t0);
  ++m_times.frames;
  m_out = cv::Mat();
}

void FrameComposer::drawInsertion(const VideoFrameInput &in, cv::Mat &panel)
{
  if (!m_close)
    m_close = std::make_unique<InsertionCloseView>(*m_config.insertion, static_cast<unsigned int>(panel.cols),
                                                   static_cast<unsigned int>(panel.rows));
  m_close->render(*in.insertion, panel);
  // The outside view, a third of the panel's size, under the caption at the top left.
  if (m_outsideFull.empty())
    m_outsideFull.create(panel.rows, panel.cols, CV_8UC3);
  m_outside->render(in.robot, m_outsideFull);
  const int iw = panel.cols / 3, ih = panel.rows / 3, top = std::max(18, panel.rows / 22);
  if (iw > 8 && ih > 8 && top + ih + 2 <= panel.rows) {
    cv::Mat inset = panel(cv::Rect(2, top, iw, ih));
    cv::resize(m_outsideFull, inset, inset.size(), 0, 0, cv::INTER_AREA);
    cv::rectangle(panel, cv::Rect(1, top - 1, iw + 2, ih + 2), cv::Scalar(90, 90, 90), 1);
  }
}

void FrameComposer::drawCamera(const VideoFrameInput &in)
{
  const CycleRecord &r = *in.record;
  cv::Mat panel = m_out(m_layout.camera);
  const CameraModel *cam = nullptr;
  if (in.depth && in.depthCamera && in.depth->window && m_sensor) {
    // The loop rendered its search window only: the rest from the composer's own D435 frame at the panel's size, at
    // the camera's pose of the frame (a fraction of the whole frame's pixels; the sensor's noise, a new draw).
    if (!m_panelD435)
      m_panelD435 = std::make_unique<SimulatedD435>(m_scene, m_panelD435Camera, *m_sensor);
    if (m_panelRenders > 0 && cameraStill(m_panelPose, in.wMc)) {
      // The camera has not moved since the kept render (the robot holding, converged): its ideal depth again, with
      // the next frame's noise.
      m_panelD435->model().apply(m_panelCapture.ideal, m_panelCapture.depth);
      ++m_panelReuses;
    } else {
      m_panelD435->capture(in.wMc, CaptureRequest{std::nullopt, NoiseFrame::Next, false}, m_panelCapture);
      m_panelPose = in.wMc;
      ++m_panelRenders;
    }
    m_depthPainter->paint(m_panelCapture.depth, *in.depth, panel);
    cam = in.depthCamera;
  } else if (in.depth && in.depthCamera) {
    m_depthPainter->paint(*in.depth, panel);
    cam = in.depthCamera;
  } else {
    // camera: ideal has no image: render what the camera would see, at the panel's size (no sensor effects).
    if (!m_cameraRenderer)
      m_cameraRenderer = std::make_unique<OsmesaRenderer>(m_scene, m_panelCamera);
    m_cameraRenderer->render(in.wMc, m_cameraFrame, false);
    m_depthPainter->paint(m_cameraFrame, panel);
    cam = &m_panelCamera;
  }
  m_lastScale = double(panel.cols) / cam->width;
  m_lastOverlay = {};
  // A part's holes as the detector saw them in the frame shown: under the measured hole's crosses, drawn next.
  const bool holes = in.detection && in.priors && in.depthCamera && cam == in.depthCamera;
  if (holes)
    drawHoleShapes(panel, *in.detection, *in.priors, intrinsicsOf(*cam), m_lastScale);
  if (r.detected) {
    m_feature.buildFrom(r.cMhMeasured);
    m_lastOverlay = m_feature.overlay(cam->intrinsics);
    drawFeatureOverlay(panel, m_lastOverlay, m_lastScale);
  }
  const double fs = std::clamp(panel.rows / 700.0, 0.32, 0.55);
  // The panel's width holds one short caption: the overlay's own legend goes to its footnote.
  caption(panel,
          fmt(holes ? "camera depth %.1f-%.1f m | white: hole, openings | magenta: desired, target"
                    : "camera depth %.1f-%.1f m | white: measured hole | magenta: desired axis",
              m_depthNear, m_depthFar),
          fs);
  const std::string lostNote = r.lost ? "HOLE LOST" : "no measurement";
  if (holes && r.detected)
    footnote(panel, holeOverlayCaption(*in.detection, *in.priors) + " | grey: other holes", fs,
             cv::Scalar(255, 255, 255));
  else if (holes && !m_showedInsertion)
    footnote(panel, lostNote + " | " + holeOverlayCaption(*in.detection, *in.priors), fs, cv::Scalar(80, 80, 255));
  else if (!r.detected && m_showedInsertion)
    footnote(panel, "camera not used: the insertion runs on the arm's kinematics", fs, cv::Scalar(255, 255, 255));
  else if (!r.detected)
    footnote(panel, lostNote, 1.6 * fs, cv::Scalar(80, 80, 255), 2);
}

void FrameComposer::drawStatus(const CycleRecord &r, const InsertionCycle *insertion)
{
  cv::Mat s = m_out(m_layout.status);
  s.setTo(cv::Scalar(255, 255, 255));
  const double fs = std::clamp(s.rows / 260.0, 0.3, 0.55);
  int base = 0;
  const int line = cv::getTextSize("Ag", kFont, fs, 1, &base).height + base + 3;
  int y = line;
  const double eMax = maxAbs(r.eTrue);
  std::string state;
  cv::Scalar stateColour = kText;
  if (insertion) {
    state = std::string("insertion: ") + toString(insertion->stage) +
            (insertion->simulated ? ", contact simulated" : ", tool rigid on the flange") +
            (r.servoActive ? ", servoing" : "");
    stateColour = kGreen;
  } else if (!r.servoActive) {
    state = fmt("waiting: the servo starts at %.1f s", m_config.startDelay);
  } else if (r.lost) {
    state = "hole lost: decelerating / at rest";
    stateColour = kRed;
  } else if (!r.detected) {
    state = "no measurement";
    stateColour = kRed;
  } else if (eMax < m_config.tolerance) {
    state = fmt("converged: max|e| < %.2f mm", 1000 * m_config.tolerance);
    stateColour = kGreen;
  } else {
    state = "servoing";
  }
  text(s, fmt("t = %6.2f s (simulated)", r.t), {6, y}, 1.3 * fs, kText, 2);
  y += static_cast<int>(line * 1.35);
  text(s, "status: " + state, {6, y}, fs, stateColour, 1);
  y += line;
  // A line is drawn only where it fits whole: a cut one reads as something else.
  auto say = [&](const std::string &what, const cv::Scalar &colour) {
    if (y + base > s.rows)
      return;
    text(s, what, {6, y}, fs, colour);
    y += line;
  };
  const std::string speed = fmt("|v| %.1f of %.0f mm/s, |w| %.2f deg/s", 1000 * norm3(r.toolTwist, 0),
                                1000 * m_config.vMax, vpMath::deg(norm3(r.toolTwist, 3)));
  if (insertion) {
    // The servo's error against the stand-off means nothing once the tool goes in: the insertion's own measures.
    const InsertionCycle &ic = *insertion;
    say(fmt("depth %.2f mm (true), %.2f mm (believed)", 1000 * ic.depth, 1000 * ic.depthEstimated), kText);
    say(fmt("off-axis %.3f mm, tilt %.3f deg (true)", 1000 * ic.lateral, vpMath::deg(ic.tilt)), kText);
    const double fz = ic.wrench.force[2];
    const double f = std::hypot(ic.wrench.force[0], ic.wrench.force[1], fz);
    const double t = std::hypot(ic.wrench.torque[0], ic.wrench.torque[1], ic.wrench.torque[2]);
    say(fmt("wrist |F| %.2f N (axial %.2f N), |T| %.3f N m", f, fz, t) + ", contacts " +
            std::to_string(ic.contact.contacts),
        kText);
    if (!r.robotMessage.empty())
      say("robot: " + r.robotMessage, kRed);
    say(speed, kText); // the speed's plot shows it too
    return;
  }
  say(fmt("max|e| %.2f mm (measured), %.2f mm (true)", 1000 * maxAbs(r.e), 1000 * eMax), kText);
  say(speed, kText);
  std::string meas = r.detected ? "hole measured" : "no hole measured";
  if (r.measurementAge >= 0)
    meas += fmt(", age %.0f ms", 1000 * r.measurementAge);
  if (r.outlier)
    meas += ", OUTLIER rejected";
  say(meas + "; robot " + robotName(m_config.robot) + ", camera " + cameraName(m_config.camera), kText);
  if (!r.robotMessage.empty())
    say("robot: " + r.robotMessage, kRed);
}

} // namespace p2pvs
