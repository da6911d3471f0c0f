# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET p2pvs_vision)
  return()
endif()
find_package(PCL REQUIRED COMPONENTS common sample_consensus segmentation features filters search kdtree)
# The test scene is compiled in here too, so the benchmark does not depend on the tests being built.
add_executable(bench_hole_detector bench_hole_detector.cpp ${PROJECT_SOURCE_DIR}/test/vision/support/SyntheticDepth.cpp)
target_include_directories(bench_hole_detector PRIVATE ${PROJECT_SOURCE_DIR}/test/vision)
target_include_directories(bench_hole_detector SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_hole_detector PRIVATE p2pvs_vision ${PCL_LIBRARIES} p2pvs_bench_support)
