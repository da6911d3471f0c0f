# SPDX-License-Identifier: GPL-2.0-or-later
# A ViSP user's project that uses the installed p2pvs package: the README's snippet, built and run by a test.
cmake_minimum_required(VERSION 3.25)
project(p2pvs_visp_snippet LANGUAGES C CXX) # C: see p2pvsConfig.cmake (VTK needs MPI::MPI_C on Debian 12)
set(CMAKE_CXX_STANDARD 17)
find_package(p2pvs REQUIRED)
add_executable(visp_snippet main.cpp)
target_link_libraries(visp_snippet PRIVATE p2pvs::p2pvs)
