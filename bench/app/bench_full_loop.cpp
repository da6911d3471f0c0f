// SPDX-License-Identifier: GPL-2.0-or-later
// The whole loop's real-time factor on the paper's experiment (config/paper_experiment_full.yaml: KR120, D435 at
// 30 fps, PCL detector), split by stage: render (OSMesa + D435 model), detect, control (feature, vpServo, policy,
// the loop's own work), dynamics (Simbody), video. Usage: bench_full_loop [CONFIG] [SECONDS] [--video]
// Prints wall-clock seconds per stage and simulated seconds per wall-clock second, with and without video, and
// how many frames the detector's search window served (camera option search_window; 0 in the config turns it off)
// and in how many the bore's cylinder was fitted (bore_check_every; 1 fits it at every frame).
//
// The target (docs/targets.md#full-loop-speed) is 2x real time on one core: measure with
//   taskset -c 0 build/bench/app/bench_full_loop config/paper_experiment_full.yaml 10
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

double processCpuSeconds()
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
    const double t0 = cpuNow();
    p2pvs::RobotStepReport r = m_inner.step(twist, tau);
    seconds += cpuNow() - t0;
    return r;
  }
  vpHomogeneousMatrix wMt() const override { return m_inner.wMt(); }
  vpColVector measuredToolTwist() const override { return m_inner.measuredToolTwist(); }
  std::string name() const override { return m_inner.name(); }
  double seconds = 0;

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
    const double t0 = cpuNow();
    p2pvs::HoleMeasurement m = m_inner.measure(wMc, t);
    const double dt = cpuNow() - t0;
    if (m_inner.frames() != before) {
      const double detect = 1e-3 * m_inner.lastDetection().ms;
      detectSeconds += detect;
      renderSeconds += dt - detect;
      ++frames;
      const p2pvs::HoleDetection &d = m_inner.lastDetection();
      windowed += d.fromWindow;
      fallbacks += !d.window.empty() && !d.fromWindow;
    } else {
      holdSeconds += dt;
    }
    return m;
  }
  std::string name() const override { return m_inner.name(); }
  double renderSeconds = 0, detectSeconds = 0, holdSeconds = 0;
  int frames = 0, windowed = 0, fallbacks = 0; // detections, those the window served, those it sent to the full frame

private:
  p2pvs::D435HoleSensor &m_inner;
};

struct Stages {
  double cpu = 0; //!< CPU seconds of every thread of the process over the run: on a loaded core, the steadier figure
  double total = 0, render = 0, detect = 0, dynamics = 0, video = 0, simulated = 0;
  int frames = 0, windowed = 0, fallbacks = 0, boreFits = 0;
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
    video = p2pvs::makeServoVideo({videoPath, "1280x720"}, "", c, rig);
    d435->setCoverage(p2pvs::D435Coverage::WholeImage); // the video shows the whole depth frame
  }
  p2pvs::ServoLoop loop(c, timedRobot, timedSensor);
  Stages s;
  const double t0 = cpuNow(), p0 = processCpuSeconds();
  loop.run([&](const p2pvs::CycleRecord &r) {
    if (video) {
      const double v0 = cpuNow();
      video->observe(r, &d435->lastCapture().depth, &d435->camera());
      s.video += cpuNow() - v0;
    }
  });
  if (video) {
    const double v0 = cpuNow();
    s.recorder = video->finish();
    s.video += cpuNow() - v0;
    std::filesystem::remove(videoPath);
  }
  s.total = cpuNow() - t0;
  s.cpu = processCpuSeconds() - p0;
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
            << std::setprecision(3) << "  CPU time of all threads " << s.cpu << " s = " << std::setprecision(2)
            << s.simulated / s.cpu << "x real time per CPU second\n"
            << std::setprecision(3) << "  render " << s.render << " s (" << 100 * s.render / s.total << "%), detect "
            << s.detect << " s (" << 100 * s.detect / s.total << "%), dynamics " << s.dynamics << " s ("
            << 100 * s.dynamics / s.total << "%), control and loop " << control << " s (" << 100 * control / s.total
            << "%), video " << s.video << " s (" << 100 * s.video / s.total << "%)\n"
            << "  per frame: render " << 1000 * s.render / std::max(1, s.frames) << " ms, detect "
            << 1000 * s.detect / std::max(1, s.frames) << " ms over " << s.frames
            << " frames; search window: " << s.windowed << " found in it, " << s.fallbacks
            << " sent to the full frame; bore's cylinder fitted in " << s.boreFits
            << " (camera option bore_check_every)\n";
  if (s.recorder.frames > 0) {
    // The encoder's thread shares the core under taskset -c 0: its time then shows in every stage, not in "video".
    const p2pvs::VideoStats &v = s.recorder;
    const double drawing = v.composeMs - v.outsideMs - v.cameraMs;
    std::cout << std::setprecision(2) << "  recorder per video frame (" << v.frames << " frames): compose "
              << v.composeMs << " ms (outside view " << v.outsideMs << ", depth panel " << v.cameraMs
              << ", plots and text " << drawing << "), encode " << v.encodeMs
              << " ms on the encoder's thread, the loop waited " << v.encodeWaitMs
              << " ms for the encoder; video stage per frame " << 1000 * s.video / v.frames << " ms\n";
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
