# SPDX-License-Identifier: GPL-2.0-or-later
# `cmake --install` installs the ViSP extension as the CMake package p2pvs: find_package(p2pvs) gives p2pvs::p2pvs.
include(CMakePackageConfigHelpers)

install(TARGETS p2pvs_features EXPORT p2pvsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/features/include/p2pvs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(P2PVS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/p2pvs)
install(EXPORT p2pvsTargets NAMESPACE p2pvs:: DESTINATION ${P2PVS_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/p2pvsConfig.cmake.in
  ${PROJECT_BINARY_DIR}/p2pvsConfig.cmake INSTALL_DESTINATION ${P2PVS_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/p2pvsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/p2pvsConfig.cmake ${PROJECT_BINARY_DIR}/p2pvsConfigVersion.cmake
  DESTINATION ${P2PVS_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
