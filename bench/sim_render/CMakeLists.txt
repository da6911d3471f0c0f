# SPDX-License-Identifier: GPL-2.0-or-later
add_executable(bench_sim_render bench_d435_frame.cpp)
target_link_libraries(bench_sim_render PRIVATE p2pvs_sim_render p2pvs_bench_support)
