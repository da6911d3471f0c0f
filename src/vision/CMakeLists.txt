# SPDX-License-Identifier: GPL-2.0-or-later
# Hole localisation from a depth image or an organized point cloud. Knows nothing of the simulator.
# PCL is a private dependency: the public headers only forward-declare pcl::PointCloud.
find_package(PCL REQUIRED COMPONENTS common sample_consensus segmentation features search kdtree)

add_library(p2pvs_vision
  DepthCloud.cpp
  WallPlane.cpp
  DepthRounding.cpp
  WallPull.cpp
  RimSectorCovariance.cpp
  FlyingRimCovariance.cpp
  RimExtraction.cpp
  RimCircle.cpp
  MouthAcrossBore.cpp
  BoreAxis.cpp
  ProfileAxis.cpp
  HolePose.cpp
  DetectionCovariance.cpp
  HoleDetection.cpp
  HoleDetector.cpp
  DetectionNees.cpp
  TargetChoice.cpp
  BlindBoreRim.cpp
)
target_include_directories(p2pvs_vision PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(p2pvs_vision SYSTEM PUBLIC ${VISP_INCLUDE_DIRS})
target_include_directories(p2pvs_vision SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# p2pvs_devices: the D435's figures, the defaults of CameraIntrinsics and DepthNoiseModel.
target_link_libraries(p2pvs_vision PUBLIC ${VISP_LIBRARIES} p2pvs_devices PRIVATE ${PCL_LIBRARIES})
# PCL's ABI (cmake/BuildFlags.cmake, P2PVS_PCL_ABI_DEFINITIONS), for the installed package's users too.
target_compile_definitions(p2pvs_vision INTERFACE ${P2PVS_PCL_ABI_DEFINITIONS})
