// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

namespace p2pvs
{

//! What is printed on the calibration target.
enum class TargetKind {
  Chessboard,   //!< a chessboard, found by cv::findChessboardCornersSB, its corners refined by cv::cornerSubPix
  AprilTagBoard //!< one or more AprilTags (vpDetectorAprilTag), all their corners in one vpPose
};

//! The AprilTag families Debian's ViSP 3.5 detects (the "big" families are compiled out there).
enum class TagFamily { Tag36h11, Tag25h9, Tag16h5, TagCircle21h7 };

//! One tag of an AprilTag board: its id and its four corners in the board frame o (m), in the detector's order.
struct BoardTag {
  int id = 0; //!< the tag's id in its family
  /*!
    The corners p0..p3 in the order vpDetectorAprilTag::getTagsCorners() gives them. For a tag drawn upright (as
    cv::aruco::drawMarker(DICT_APRILTAG_36h11) draws it, its rows along +y of the board) with centre (cx, cy) and side
    s, they are the image's top-right, top-left, bottom-left and bottom-right corners:
    \f[ p_0 = (c_x + s/2,\; c_y - s/2),\; p_1 = (c_x - s/2,\; c_y - s/2),\; p_2 = (c_x - s/2,\; c_y + s/2),\;
        p_3 = (c_x + s/2,\; c_y + s/2), \f] all with z = 0.
  */
  std::array<std::array<double, 3>, 4> corners{};
};

/*!
  A calibration target and its frame o (`docs/calibration.md#the-target-file`). The board frame has x along the rows
  of the pattern, y along its columns and z into the board, away from a camera that sees it: a camera looking
  straight at an upright board has cRo = I.
*/
struct CalibrationTarget {
  TargetKind kind = TargetKind::Chessboard; //!< chessboard or AprilTag board

  int cols = 0;      //!< chessboard: inner corners per row (along x)
  int rows = 0;      //!< chessboard: inner corners per column (along y)
  double square = 0; //!< chessboard: side of a square (m)
  bool originSquareBlack =
      true; //!< chessboard: the square diagonally outside corner 0, at (-square/2, -square/2), is black

  TagFamily family = TagFamily::Tag36h11; //!< AprilTag board: the tag family
  double tagSize = 0;                     //!< AprilTag board: side of a tag's black square (m), as ViSP takes it
  /*!
    AprilTag board: the tags and where they are. Empty: a single tag (any id, exactly one must be seen), whose own
    frame is the target frame (the corners of BoardTag for a centre at the origin).
  */
  std::vector<BoardTag> tags;

  std::string source; //!< the file it was read from, or a description of the command line's options
};

/*!
  Reads a target description (YAML, `docs/calibration.md#the-target-file`) with OpenCV's cv::FileStorage.
  Throws CalibrationError ("bad_target_file") naming the file and the key when it is not a valid target.
*/
CalibrationTarget loadTargetFile(const std::string &file);

//! A chessboard of cols x rows inner corners and the given square (m); throws CalibrationError when not positive.
CalibrationTarget chessboardTarget(int cols, int rows, double square);

//! A single AprilTag of the given family name (e.g. "tag36h11") and size (m); throws CalibrationError when invalid.
CalibrationTarget singleTagTarget(const std::string &family, double tagSize);

//! The family named as in the target file ("tag36h11", "tag25h9", "tag16h5", "tagCircle21h7"); false when unknown.
bool tagFamilyFromName(const std::string &name, TagFamily &family);

//! The corners of an upright tag of side `size` centred at (cx, cy) in the board plane, in the detector's order.
std::array<std::array<double, 3>, 4> uprightTagCorners(double cx, double cy, double size);

} // namespace p2pvs
