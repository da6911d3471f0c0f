# SPDX-License-Identifier: GPL-2.0-or-later
# The servo run's video: frame composition (pixels, no encoding), the depth painter against the formula it
# replaced, the threaded encoder, and `p2pvs servo --video` checked with ffprobe.
find_program(FFPROBE_EXECUTABLE ffprobe REQUIRED)
p2pvs_add_test(test_app_video SOURCES test_video_frame.cpp test_video_cli.cpp test_depth_panel.cpp test_video_encoder.cpp
  test_insertion_view.cpp
  LIBS p2pvs_app TIMEOUT 120)
target_compile_definitions(test_app_video PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>" FFPROBE_EXE="${FFPROBE_EXECUTABLE}")
add_dependencies(test_app_video p2pvs)
