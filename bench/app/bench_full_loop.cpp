// SPDX-License-Identifier: GPL-2.0-or-later
// The whole loop's real-time factor on the paper's experiment (config/paper_experiment_full.yaml: KR120, D435 at
// 30 fps, PCL detector), split by stage: render (OSMesa + D435 model), detect, control (feature, vpServo, policy,
// the loop's own work), dynamics (Simbody), video. Usage: bench_full_loop [CONFIG] [SECONDS] [--video]
// Prints wall-clock seconds per stage and simulated seconds per wall-clock second, with and without video, the same
// split in the process's CPU seconds (the figure to compare on a machine busy with other work), and
// how many frames the detector's search window served (camera option search_window; 0 in the config turns it off)
// and in how many the bore's cylinder was fitted (bore_check_every; 1 fits it at every frame).
//
// The targets (docs/targets.md#full-loop-speed) are 10x real time on one core without video and 3x with it: measure
// with
//   taskset -c 0 build/bench/app/bench_full_loop config/paper_experiment_full.yaml 10 [--video]
// on an otherwise idle machine (another process on core 0 shows as a slower render and detect). Threads: without
// taskset, OSMesa's llvmpipe starts a rasteriser thread per core (llvmpipe-0, llvmpipe-1 on 2 cores) and the process
// two more unnamed ones; under taskset -c 0 there are none of these (llvmpipe reads the affinity mask and renders in
// the calling thread, as LP_NUM_THREADS=0 would), only Mesa's shader-cache thread, idle after the first frame.
// With --video the recorder's split follows (compose: outside view, depth panel, plots and text; encode, on the
// encoder's own thread; how long the loop waited for that thread). On one core the encoder's thread takes its time
// from the loop's, so its encode time also shows as slower stages: the total is the figure to compare.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "video/ServoVideo.h"
#include "video/VideoRecorder.h"
#include <p2pvs/config/ServoConfig.h>
#include <p2pvs/loop/D435HoleSensor.h>
#include <p2pvs/loop/Rig.h>
#include <p2pvs/loop/ServoLoop.h>

namespace
{

// Wall-clock seconds: the detector's own figure is wall-clock, and PCL may use OpenMP threads that a thread's CPU
// clock would miss. Run it on an idle machine (or under taskset -c 0 for one core).
double cpuNow()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

//! The process's CPU seconds (all its threads): on a machine shared with other work, wall-clock stages grow with the
//! load while these do not, so the CPU split is the one to compare between builds measured on a busy machine.
double processCpu()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

//! Times the robot's steps: the dynamics stage.
class TimedRobot : public p2pvs::Robot
{
public:
  explicit TimedRobot(p2pvs::Robot &inner) : m_inner(inner) {}
  p2pvs::RobotStepReport step(const vpColVector &twist, double tau) override
  {
    const double t0 = cpuNow(), c0 = processCpu();
    p2pvs::RobotStepReport r = m_inner.step(twist, tau);
    seconds += cpuNow() - t0;
    cpuSeconds += processCpu() - c0;
    ++steps;
    return r;
  }
  vpHomogeneousMatrix wMt() const override { return m_inner.wMt(); }
  vpColVector measuredToolTwist() const override { return m_inner.measuredToolTwist(); }
  std::string name() const override { return m_inner.name(); }
  double seconds = 0, cpuSeconds = 0;
  int steps = 0;

private:
  p2pvs::Robot &m_inner;
};

//! Times the sensor: render plus detect, the detector's share from its own clock.
class TimedSensor : public p2pvs::HoleSensor
{
public:
  explicit TimedSensor(p2pvs::D435HoleSensor &inner) : m_inner(inner) {}
  p2pvs::HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override
  {
    const int before = m_inner.frames();
    const double t0 = cpuNow(), c0 = processCpu();
    p2pvs::HoleMeasurement m = m_inner.measure(wMc, t);
    const double dt = cpuNow() - t0, dc = processCpu() - c0;
    if (m_inner.frames() != before) {
      const double detect = 1e-3 * m_inner.lastDetection().ms;
      detectSeconds += detect;
      renderSeconds += dt - detect;
      // The detector clocks itself in wall-clock time only: the frame's CPU time is shared in that ratio.
      const double share = dt > 0 ? std::clamp(detect / dt, 0.0, 1.0) : 0.0;
      detectCpu += share * dc;
      renderCpu += (1 - share) * dc;
      ++frames;
      const p2pvs::HoleDetection &d = m_inner.lastDetection();
      windowed += d.fromWindow;
      fallbacks += !d.window.empty() && !d.fromWindow;
    } else {
      holdSeconds += dt;
      holdCpu += dc;
    }
    return m;
  }
  std::string name() const override { return m_inner.name(); }
  double renderSeconds = 0, detectSeconds = 0, holdSeconds = 0;
  double renderCpu = 0, detectCpu = 0, holdCpu = 0; //!< the same, in the process's CPU seconds
  int frames = 0, windowed = 0, fallbacks = 0; // detections, those the window served, those it sent to the full frame

private:
  p2pvs::D435HoleSensor &m_inner;
};

struct Stages {
  double total = 0, render = 0, detect = 0, dynamics = 0, video = 0, simulated = 0;
  double cpuTotal = 0, cpuRender = 0, cpuDetect = 0, cpuDynamics = 0, cpuVideo = 0; //!< process CPU seconds
  int frames = 0, windowed = 0, fallbacks = 0, boreFits = 0, steps = 0;
  p2pvs::VideoStats recorder; //!< the recorder's own split, with video
};

Stages runOnce(p2pvs::RunSpec c, bool withVideo)
{
  const p2pvs::D435CameraSpec *camera = p2pvs::d435Of(c);
  if (!camera)
    throw std::runtime_error("the benchmark needs camera: d435");
  p2pvs::Rig rig = p2pvs::makeRig(c);
  auto d435 = std::make_unique<p2pvs::D435HoleSensor>(c.scene, camera->d435, camera->fps,
                                                      p2pvs::servoDetectorParams(c, *camera), camera->boreCheckEvery);
  TimedRobot timedRobot(*rig.robot);
  TimedSensor timedSensor(*d435);
  std::unique_ptr<p2pvs::VideoRecorder> video;
  const std::string videoPath = (std::filesystem::temp_directory_path() / "p2pvs_bench_full_loop.mp4").string();
  if (withVideo) {
    // As p2pvs servo --video: the sensor renders its search window, the recorder the rest of the depth panel.
    video = p2pvs::makeServoVideo({videoPath, "1280x720"}, "", c, rig);
  }
  p2pvs::ServoLoop loop(c, timedRobot, timedSensor);
  Stages s;
  const double t0 = cpuNow(), c0 = processCpu();
  loop.run([&](const p2pvs::CycleRecord &r) {
    if (video) {
      const double v0 = cpuNow(), w0 = processCpu();
      video->observe(r, &d435->lastCapture().depth, &d435->camera());
      s.video += cpuNow() - v0;
      s.cpuVideo += processCpu() - w0;
    }
  });
  if (video) {
    const double v0 = cpuNow(), w0 = processCpu();
    s.recorder = video->finish();
    s.video += cpuNow() - v0;
    s.cpuVideo += processCpu() - w0;
    std::filesystem::remove(videoPath);
  }
  s.total = cpuNow() - t0;
  s.cpuTotal = processCpu() - c0;
  s.cpuRender = timedSensor.renderCpu;
  s.cpuDetect = timedSensor.detectCpu;
  s.cpuDynamics = timedRobot.cpuSeconds;
  s.steps = timedRobot.steps;
  s.render = timedSensor.renderSeconds;
  s.detect = timedSensor.detectSeconds;
  s.dynamics = timedRobot.seconds;
  s.frames = timedSensor.frames;
  s.windowed = timedSensor.windowed;
  s.fallbacks = timedSensor.fallbacks;
  s.boreFits = d435->boreChecks();
  s.simulated = c.duration;
  return s;
}

void print(const char *what, const Stages &s)
{
  const double control = s.total - s.render - s.detect - s.dynamics - s.video;
  std::cout << std::fixed << std::setprecision(3) << what << ": " << s.simulated << " s simulated in " << s.total
            << " s wall-clock = " << std::setprecision(2) << s.simulated / s.total << "x real time\n"
            << std::setprecision(3) << "  render " << s.render << " s (" << 100 * s.render / s.total << "%), detect "
            << s.detect << " s (" << 100 * s.detect / s.total << "%), dynamics " << s.dynamics << " s ("
            << 100 * s.dynamics / s.total << "%), control and loop " << control << " s (" << 100 * control / s.total
            << "%), video " << s.video << " s (" << 100 * s.video / s.total << "%)\n"
            << "  per frame: render " << 1000 * s.render / std::max(1, s.frames) << " ms, detect "
            << 1000 * s.detect / std::max(1, s.frames) << " ms over " << s.frames
            << " frames; search window: " << s.windowed << " found in it, " << s.fallbacks
            << " sent to the full frame; bore's cylinder fitted in " << s.boreFits
            << " (camera option bore_check_every)\n";
  const double cpuControl = s.cpuTotal - s.cpuRender - s.cpuDetect - s.cpuDynamics - s.cpuVideo;
  std::cout << std::setprecision(3) << "  CPU time (process, all threads): " << s.cpuTotal
            << " s = " << std::setprecision(2) << s.simulated / s.cpuTotal << "x real time per CPU second ("
            << std::setprecision(0) << 100 * s.cpuTotal / s.total << "% of the wall-clock time)\n"
            << std::setprecision(3) << "    render " << s.cpuRender << " s, detect " << s.cpuDetect << " s, dynamics "
            << s.cpuDynamics << " s, control and loop " << cpuControl << " s, video " << s.cpuVideo
            << " s; per frame: render " << 1000 * s.cpuRender / std::max(1, s.frames) << " ms, detect "
            << 1000 * s.cpuDetect / std::max(1, s.frames) << " ms; per control cycle: dynamics "
            << 1000 * s.cpuDynamics / std::max(1, s.steps) << " ms over " << s.steps << " cycles\n";
  if (s.recorder.frames > 0) {
    // The encoder's thread shares the core under taskset -c 0: its time then shows in every stage, not in "video".
    const p2pvs::VideoStats &v = s.recorder;
    const double drawing = v.composeMs - v.outsideMs - v.cameraMs;
    std::cout << std::setprecision(2) << "  recorder per video frame (" << v.frames << " frames): compose "
              << v.composeMs << " ms (outside view " << v.outsideMs << ", depth panel " << v.cameraMs
              << ", plots and text " << drawing << "), encode " << v.encodeMs
              << " ms on the encoder's thread, the loop waited " << v.encodeWaitMs
              << " ms for the encoder; video stage per frame " << 1000 * s.video / v.frames
              << " ms; depth panel's own D435 "
              << "frame rendered " << v.panelRenders << " times, taken again " << v.panelReuses
              << " times (camera still)\n";
  }
}

} // namespace

int main(int argc, char **argv)
{
  const std::string config = argc > 1 ? argv[1] : "config/paper_experiment_full.yaml";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 10.0;
  // --video-only skips the run without video (for a profiler).
  const bool videoOnly = argc > 3 && std::strcmp(argv[3], "--video-only") == 0;
  const bool alsoVideo = videoOnly || (argc > 3 && std::strcmp(argv[3], "--video") == 0);
  p2pvs::RunSpec c = p2pvs::loadRunSpecFile(config);
  c.duration = seconds;
  if (c.startDelay >= c.duration)
    c.startDelay = 0.1 * c.duration;
  if (!videoOnly)
    print("without video", runOnce(c, false));
  if (alsoVideo)
    print("with video (1280x720)", runOnce(c, true));
  return 0;
}
