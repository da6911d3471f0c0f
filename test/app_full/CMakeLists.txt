# SPDX-License-Identifier: GPL-2.0-or-later
# The whole chain (docs/targets.md#whole-chain): Simbody KR120, OSMesa-rendered D435, PCL detector, servo. Slow: a
# minute or two.
p2pvs_add_test(test_full_loop SOURCES test_full_loop.cpp test_scan.cpp test_bore_check.cpp test_sensor_window.cpp
               test_full_loop_starts.cpp test_rendered_nees.cpp test_rig_seed.cpp
               LIBS p2pvs_app TIMEOUT 1200 TEST_LABELS "threads:^Scan\\.")
target_include_directories(test_full_loop PRIVATE ${PROJECT_SOURCE_DIR}/test/vision)
# `p2pvs servo` with the safety envelope: exit code 4, the line naming the measure, the margins in the files.
p2pvs_add_test(test_safety_cli SOURCES test_safety_cli.cpp LIBS p2pvs_app TIMEOUT 120)
target_compile_definitions(test_safety_cli PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>")
target_include_directories(test_safety_cli PRIVATE ${PROJECT_SOURCE_DIR}/test)
add_dependencies(test_safety_cli p2pvs)
# The whole chain on a bolt hole of the shipped flange (docs/parts.md): the right hole by the simulator's truth.
p2pvs_add_test(test_part_chain SOURCES test_part_chain.cpp LIBS p2pvs_app TIMEOUT 300)
if(TARGET p2pvs_parts)
  add_dependencies(test_part_chain p2pvs_parts) # the shipped flange's mesh
endif()
# The detector's bias at the servo's goal view (docs/breakmap.md#the-whole-chain-on-machined-metal).
p2pvs_add_test(test_goal_view_bias SOURCES test_goal_view_bias.cpp LIBS p2pvs_app TIMEOUT 300)
add_executable(goal_view_bias goal_view_bias.cpp) # its measurement aid, not a test
target_link_libraries(goal_view_bias PRIVATE p2pvs_app)
