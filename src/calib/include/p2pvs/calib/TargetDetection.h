// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpImagePoint.h>

#include <p2pvs/calib/CalibrationTarget.h>

namespace p2pvs
{

/*!
  The target found in one image: pairs of an image point (pixels, ViSP's and OpenCV's convention: the centre of the
  top-left pixel is (0, 0)) and the same point in the board frame o (m).
*/
struct TargetObservation {
  bool found = false;                             //!< enough of the target was seen to estimate its pose
  std::string reason;                             //!< why not, when not found
  std::vector<vpImagePoint> pixels;               //!< the image points (u, v) = (j, i)
  std::vector<std::array<double, 3>> boardPoints; //!< the same points in the board frame (m)
  std::vector<int> tagIds;                        //!< AprilTag board: the ids of the tags used (empty for a chessboard)
  bool symmetricChessboard = false;               //!< a chessboard whose 180° turn looks the same (cols + rows even)
};

/*!
  Finds the target in a grey image.

  - Chessboard: cv::findChessboardCornersSB (exhaustive flag), its corners refined by cv::cornerSubPix in a window
    of 40% of the corner spacing (at most 11 x 11 px): on the simulator's infrared images SB's own corners are
    0.02-0.2 px RMS off the truth with per-view biases up to 0.09 px, the refined ones are those of the classic
    detector refined alike (to 1e-3 px), 0.03-0.05 px RMS off (docs/calibration.md).
    OpenCV may number the corners from either end of the board; the colour of the square diagonally next to corner 0
  (which CalibrationTarget::originSquareBlack gives) decides, and the order is reversed when it does not match. That
    works when cols + rows is odd; otherwise the board looks the same turned by 180° and the order is OpenCV's.
  - AprilTag board: vpDetectorAprilTag on the whole image; the four corners of every detected tag of the board go
    into the observation (tags of other ids are ignored). The AprilTag library puts pixel centres at half-integers;
    its corners are moved by \f$-\tfrac{1}{2}\f$ px to ViSP's convention (`docs/calibration.md#detection`).
*/
TargetObservation detectTarget(const vpImage<unsigned char> &I, const CalibrationTarget &target);

} // namespace p2pvs
