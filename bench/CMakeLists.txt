# SPDX-License-Identifier: GPL-2.0-or-later
# Speed is measured here, never asserted in tests. Each program prints figures and ratios against a baseline
# measured in the same run. One folder per room, each with its own CMakeLists.txt.
find_package(benchmark REQUIRED)

p2pvs_add_room_subdirectories()
