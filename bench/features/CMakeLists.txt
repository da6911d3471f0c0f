# SPDX-License-Identifier: GPL-2.0-or-later
add_executable(bench_servo_cycle bench_servo_cycle.cpp)
target_link_libraries(bench_servo_cycle PRIVATE p2pvs_features p2pvs_bench_support)
