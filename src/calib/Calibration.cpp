// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/calib/Calibration.h>

#include <cmath>

#include <visp3/core/vpException.h>
#include <visp3/core/vpImage.h>
#include <visp3/io/vpImageIo.h>

#include <p2pvs/calib/CalibrationError.h>
#include <p2pvs/calib/TargetDetection.h>

namespace p2pvs
{

namespace
{

vpImage<unsigned char> readImage(const std::string &file)
{
  vpImage<unsigned char> I;
  try {
    vpImageIo::read(I, file);
  } catch (const vpException &e) {
    throw CalibrationError("unreadable_image", file + ": cannot be read as an image (" + e.getStringMessage() + ")");
  }
  if (I.getWidth() == 0 || I.getHeight() == 0)
    throw CalibrationError("unreadable_image", file + ": an empty image");
  return I;
}

void checkIntrinsics(const CalibrationDataset &d, const std::string &image, unsigned w, unsigned h)
{
  if (d.width > 0 && d.height > 0) {
    if (d.width != w || d.height != h)
      throw CalibrationError("intrinsics_mismatch", d.cameraFile + ": the intrinsics are for " +
                                                        std::to_string(d.width) + "x" + std::to_string(d.height) +
                                                        " images, but " + image + " is " + std::to_string(w) + "x" +
                                                        std::to_string(h));
    return;
  }
  // Without a size in camera.xml: a principal point far off the image's centre means a camera of another size.
  const double u0 = d.camera.get_u0(), v0 = d.camera.get_v0();
  if (std::fabs(u0 - 0.5 * w) > 0.25 * w || std::fabs(v0 - 0.5 * h) > 0.25 * h)
    throw CalibrationError("intrinsics_mismatch", d.cameraFile + ": the principal point (" + std::to_string(u0) + ", " +
                                                      std::to_string(v0) + ") is outside the central half of " + image +
                                                      " (" + std::to_string(w) + "x" + std::to_string(h) +
                                                      "): intrinsics of another image size?");
}

} // namespace

CalibrationReport calibrateDataset(const CalibrationDataset &dataset, const CalibrationTarget &target,
                                   const CalibrationSettings &settings)
{
  CalibrationReport report;
  std::vector<vpHomogeneousMatrix> cMo, rMe;
  std::vector<int> indices;
  std::vector<PoseNoise> noise;
  bool symmetricWarned = false;
  for (const DatasetView &v : dataset.views) {
    const vpImage<unsigned char> I = readImage(v.imageFile);
    checkIntrinsics(dataset, v.imageFile, I.getWidth(), I.getHeight());
    ViewResult r;
    r.index = v.index;
    r.imageFile = v.imageFile;
    r.rMe = v.rMe;
    const TargetObservation obs = detectTarget(I, target);
    r.tagIds = obs.tagIds;
    if (!obs.found) {
      r.refusal = "target_not_found";
      r.message = obs.reason;
    } else {
      if (obs.symmetricChessboard && !symmetricWarned) {
        symmetricWarned = true;
        report.warnings.push_back({"symmetric_chessboard",
                                   target.source + ": cols + rows is even, so the board looks the same turned by 180° "
                                                   "and corner 0 cannot be told from the last; use an odd sum"});
      }
      r.pose = estimateViewPose(obs, dataset.camera, settings.ambiguityRatio);
      if (r.pose.ok) {
        r.used = true;
        cMo.push_back(r.pose.cMo);
        rMe.push_back(v.rMe);
        indices.push_back(v.index);
        noise.push_back({r.pose.translationSdMm, r.pose.rotationSdDeg});
      } else {
        r.refusal = r.pose.refusal;
        r.message = r.pose.message;
      }
    }
    if (!r.used)
      report.warnings.push_back({r.refusal, v.imageFile + ": " + r.message, v.index});
    report.views.push_back(r);
  }
  if (cMo.size() < kMinViews) {
    std::string why;
    for (const ViewResult &r : report.views)
      if (!r.used)
        why += "\n  " + r.imageFile + ": " + r.refusal + ": " + r.message;
    throw CalibrationError("too_few_views", dataset.folder + ": only " + std::to_string(cMo.size()) + " of " +
                                                std::to_string(report.views.size()) + " views are usable; at least " +
                                                std::to_string(kMinViews) + " are needed" + why);
  }
  try {
    report.handEye = solveHandEye(cMo, rMe, indices, settings.handEye, noise);
  } catch (const CalibrationError &e) { // the pose set's fault: name the dataset it came from
    throw CalibrationError(e.name(), dataset.folder + ": " + e.what());
  }
  report.warnings.insert(report.warnings.end(), report.handEye.warnings.begin(), report.handEye.warnings.end());
  return report;
}

} // namespace p2pvs
