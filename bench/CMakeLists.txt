# SPDX-License-Identifier: GPL-2.0-or-later
# Speed is measured here, never asserted in tests. Each program prints figures and ratios against a baseline
# measured in the same run. One folder per room, each with its own CMakeLists.txt.
find_package(benchmark REQUIRED)

# What the programs share: #include "support/BenchReport.h" (the reporter that keeps each benchmark's times, the load).
add_library(p2pvs_bench_support INTERFACE)
target_include_directories(p2pvs_bench_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(p2pvs_bench_support INTERFACE benchmark::benchmark)

p2pvs_add_room_subdirectories()
