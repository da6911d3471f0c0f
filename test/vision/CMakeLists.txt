# SPDX-License-Identifier: GPL-2.0-or-later
# The vision room is built with the app (top-level P2PVS_BUILD_APP); without it there is nothing to test.
if(NOT TARGET p2pvs_vision)
  return()
endif()
find_package(PCL REQUIRED COMPONENTS common)

add_library(p2pvs_vision_test_support STATIC support/SyntheticDepth.cpp)
target_include_directories(p2pvs_vision_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p2pvs_vision_test_support PUBLIC p2pvs_vision)

p2pvs_add_test(test_vision
  SOURCES test_synthetic_depth.cpp test_frontal.cpp test_scan.cpp test_tilted.cpp test_negatives.cpp
          test_bad_input.cpp test_rim_circle.cpp test_pixel_footprint.cpp test_covariance.cpp
          test_rim_clusters.cpp test_priors.cpp test_wall_dropouts.cpp test_profile_axis.cpp test_depth_rounding.cpp
          test_pcl_abi.cpp
  LIBS p2pvs_vision_test_support
  TEST_LABELS "fast:^(SyntheticDepth|HoleDetectorBadInput|HoleDetectorCloud|HoleDetectorTilted|HoleDetectorNegatives\\.HoleOfAnotherSize|HolePriorsGates|WallDropouts\\.TheClosing|ProfileAxis|DepthRounding|HolePriorsTilt|PclAbi)"
  TIMEOUT 300)
# Only the tests that hand the detector a pcl::PointCloud need PCL's headers.
target_include_directories(test_vision SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# The stages' own tests (test_rim_circle, test_pixel_footprint) include the room's private headers.
target_include_directories(test_vision PRIVATE ${PROJECT_SOURCE_DIR}/src/vision)
target_link_libraries(test_vision PRIVATE ${PCL_COMMON_LIBRARIES})

# On frames of the project's renderer (src/sim/render), when it is built.
if(TARGET p2pvs_sim_render)
  p2pvs_add_test(test_vision_rendered
    SOURCES test_rendered.cpp test_tilted_rendered.cpp test_rim_rendered.cpp test_chamfer_rendered.cpp
            test_fattening_rendered.cpp
    LIBS p2pvs_vision_test_support p2pvs_sim_render
    TIMEOUT 300)
  # test_rim_rendered checks the rim stage itself: the room's private headers, and PCL's.
  target_include_directories(test_vision_rendered PRIVATE ${PROJECT_SOURCE_DIR}/src/vision)
  target_include_directories(test_vision_rendered SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(test_vision_rendered PRIVATE ${PCL_COMMON_LIBRARIES})
  # The search window against the full frame on the same frames.
  p2pvs_add_test(test_vision_window
    SOURCES test_window.cpp
    LIBS p2pvs_vision_test_support p2pvs_sim_render
    TIMEOUT 300)
  target_include_directories(test_vision_window SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(test_vision_window PRIVATE ${PCL_COMMON_LIBRARIES})
  # The boss's tilted bore on rendered frames of its mesh (config/parts, the meshes written by p2pvs_parts).
  if(TARGET p2pvs_config)
    p2pvs_add_test(test_vision_boss
      SOURCES test_boss_rendered.cpp test_tilt_decision_rendered.cpp
      LIBS p2pvs_vision_test_support p2pvs_sim_render p2pvs_config
      TIMEOUT 300)
    if(TARGET p2pvs_parts)
      add_dependencies(test_vision_boss p2pvs_parts)
    endif()
  endif()
endif()

# `p2pvs detect`, when the app is built.
if(TARGET p2pvs_app)
  p2pvs_add_test(test_detect_command
    SOURCES test_detect_command.cpp
    LIBS p2pvs_app
    TIMEOUT 300)
endif()

# rimSectorCovariance() on drawn rims (the room's private headers).
p2pvs_add_test(test_vision_rim_sectors SOURCES test_rim_sectors.cpp LIBS p2pvs_vision_test_support
  TEST_LABELS "fast:^RimSectorCovariance" TIMEOUT 60)
target_include_directories(test_vision_rim_sectors PRIVATE ${PROJECT_SOURCE_DIR}/src/vision)
target_include_directories(test_vision_rim_sectors SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# inlierPull() on drawn walls with one-sided wrong depths (the room's private headers).
p2pvs_add_test(test_vision_wall_pull SOURCES test_wall_pull.cpp LIBS p2pvs_vision
  TEST_LABELS "fast:^WallPull" TIMEOUT 60)
target_include_directories(test_vision_wall_pull PRIVATE ${PROJECT_SOURCE_DIR}/src/vision)

# edgeOnlyRimTerm() against a Monte Carlo of its model (the room's private headers).
p2pvs_add_test(test_vision_flying_rim SOURCES test_flying_rim.cpp LIBS p2pvs_vision_test_support
  TEST_LABELS "fast:^FlyingRimCovariance" TIMEOUT 60)
target_include_directories(test_vision_flying_rim PRIVATE ${PROJECT_SOURCE_DIR}/src/vision)
target_include_directories(test_vision_flying_rim SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
