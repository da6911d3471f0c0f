# SPDX-License-Identifier: GPL-2.0-or-later
# Speed is measured here, never asserted in tests. Each program prints figures and ratios against a baseline
# measured in the same run. One folder per room, each with its own CMakeLists.txt.
find_package(benchmark REQUIRED)

file(GLOB rooms LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(room ${rooms})
  if(IS_DIRECTORY ${room} AND EXISTS ${room}/CMakeLists.txt)
    add_subdirectory(${room})
  endif()
endforeach()
