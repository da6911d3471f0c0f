# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET p2pvs_posestream)
  return()
endif()
find_package(nlohmann_json REQUIRED)
add_executable(bench_pose_message bench_pose_message.cpp)
target_link_libraries(bench_pose_message PRIVATE p2pvs_posestream p2pvs_bench_support nlohmann_json::nlohmann_json)
