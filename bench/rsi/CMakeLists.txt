# SPDX-License-Identifier: GPL-2.0-or-later
if(NOT TARGET p2pvs_rsi)
  return()
endif()
add_executable(bench_rsi_parser bench_rsi_parser.cpp)
target_link_libraries(bench_rsi_parser PRIVATE p2pvs_rsi p2pvs_bench_support)
add_executable(bench_rsi_latency bench_rsi_latency.cpp)
target_link_libraries(bench_rsi_latency PRIVATE p2pvs_rsi p2pvs_bench_support)
# The servo's loop on the controller's clock (robot kuka_rsi), ideal and D435 cameras: needs the loop and config rooms.
if(TARGET p2pvs_config)
  add_executable(bench_rsi_servo bench_rsi_servo.cpp)
  target_link_libraries(bench_rsi_servo PRIVATE p2pvs_config p2pvs_loop p2pvs_bench_support)
endif()
