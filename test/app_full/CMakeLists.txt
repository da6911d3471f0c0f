# SPDX-License-Identifier: GPL-2.0-or-later
# The whole chain (docs/targets.md#whole-chain): Simbody KR120, OSMesa-rendered D435, PCL detector, servo. Slow: a
# minute or two.
p2pvs_add_test(test_full_loop SOURCES test_full_loop.cpp test_scan.cpp test_bore_check.cpp test_sensor_window.cpp
               test_full_loop_starts.cpp test_rendered_nees.cpp test_rig_seed.cpp
               LIBS p2pvs_app TIMEOUT 1200 TEST_LABELS "threads:^Scan\\.")
target_include_directories(test_full_loop PRIVATE ${PROJECT_SOURCE_DIR}/test/vision)
