# SPDX-License-Identifier: GPL-2.0-or-later
find_package(yaml-cpp REQUIRED)
add_library(p2pvs_test_kr120_config STATIC Kr120TestConfig.cpp)
target_link_libraries(p2pvs_test_kr120_config PUBLIC p2pvs_sim_robot yaml-cpp)

p2pvs_add_test(test_kr120_kinematics SOURCES test_kr120_kinematics.cpp LIBS p2pvs_test_kr120_config TIMEOUT 60)
