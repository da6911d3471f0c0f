# SPDX-License-Identifier: GPL-2.0-or-later
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
p2pvs_add_test(test_sim_calibration
  SOURCES test_target_render.cpp
  LIBS p2pvs_sim_calibration p2pvs_calib visp_detection opencv_calib3d
  TIMEOUT 180)
