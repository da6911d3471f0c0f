// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <optional>

#include <p2pvs/sim/Kr120Params.h>

#include "SceneConfig.h"
#include "Viewpoint.h"

namespace p2pvs
{

//! A grid axis: min, max, step (the unit of the config, converted inside: m and rad).
struct GridAxis {
  double min = 0, max = 0, step = 1;
  std::vector<double> values() const;
};

//! The viewpoint scan of Sec. III-B: the grid, the trials per viewpoint, and what counts as found.
struct ScanConfig {
  RenderConfig render; //!< seed, wMh, scene, camera
  GridAxis d{0.3, 1.2, 0.3}, l{0.0, 0.45, 0.15};
  GridAxis theta{-0.17453292519943295, 0.17453292519943295, 0.17453292519943295};
  GridAxis phi{-0.17453292519943295, 0.17453292519943295, 0.17453292519943295};
  int trials = 20;
  double maxPositionError = 0.005; //!< m: a detection further off than this is not "found"
  double maxAxisError = 0.0349;    //!< rad (2 deg)
  int threads = 0;
  //! Optional `reach:` section: whether the KR120 can put the camera at each viewpoint (IK inside joint limits).
  struct Reach {
    Kr120Params robot;
    vpHomogeneousMatrix cMt; //!< the tool in the camera frame, as poses.cMt of a servo config
  };
  std::optional<Reach> reach;
};

ScanConfig loadScanConfig(const ConfigNode &root);
ScanConfig loadScanConfigFile(const std::string &path);

//! One row of scan.csv. Errors in m and rad; percentiles over the trials that returned a pose.
struct ScanRow {
  Viewpoint v;
  bool inView = false; //!< the whole mouth of the hole projects inside the image, in front of the camera
  int trials = 0;
  int returned = 0; //!< trials where the detector returned a pose
  int found = 0;    //!< ... and that pose was right (errors under the bounds)
  double posErrMean = 0, posErrP95 = 0, axisErrMean = 0, axisErrP95 = 0;
  double msMean = 0;
  std::optional<bool> reachable; //!< with a `reach:` section: the KR120 can put the camera here
  std::string reachNote;         //!< why not
};

//! The grid in the order of scan.csv: d, then l, then theta, then phi.
std::vector<Viewpoint> scanGrid(const ScanConfig &c);
//! Runs every viewpoint (each worker thread has its own renderer and detector); progress(done, total).
std::vector<ScanRow> runScan(const ScanConfig &c, const std::function<void(int, int)> &progress = {});
void writeScanCsv(const std::string &path, const std::vector<ScanRow> &rows);

//! True when the hole's mouth circle, seen from cMh, lies wholly inside the camera's image.
bool mouthInView(const vpHomogeneousMatrix &cMh, double diameter, const CameraModel &camera);

} // namespace p2pvs
