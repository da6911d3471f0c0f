# SPDX-License-Identifier: GPL-2.0-or-later
# The hand-eye calibration (src/calib): the solver on simulated corner lists, ViSP's tutorial data, drawn images of
# each target kind; `p2pvs calibrate` on a drawn dataset.
if(NOT TARGET p2pvs_calib)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc aruco)

p2pvs_add_test(test_calib
  SOURCES test_handeye.cpp test_visp_tutorial.cpp test_drawn.cpp test_target_file.cpp
  LIBS p2pvs_calib opencv_aruco
  TEST_LABELS "fast:^(HandEye\\.(Exact|OneCorrupted|Rotations|Pure|Fewer|Small|AConstant|ANoisier)|ViewPose\\.|VispTutorial\\.|DrawnTarget\\.|TargetFile\\.)"
  TIMEOUT 300)
# This folder's support/ beside test/support/.
target_include_directories(test_calib PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

if(TARGET p2pvs)
  find_package(nlohmann_json REQUIRED)
  p2pvs_add_test(test_calibrate_cli
    SOURCES test_calibrate_cli.cpp
    LIBS p2pvs_calib opencv_aruco nlohmann_json::nlohmann_json
    TIMEOUT 300)
  target_include_directories(test_calibrate_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_calibrate_cli PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>")
  add_dependencies(test_calibrate_cli p2pvs)
endif()
