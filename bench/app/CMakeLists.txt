# SPDX-License-Identifier: GPL-2.0-or-later
add_executable(bench_full_loop bench_full_loop.cpp)
target_link_libraries(bench_full_loop PRIVATE p2pvs_app)
add_executable(bench_campaign bench_campaign.cpp)
target_link_libraries(bench_campaign PRIVATE p2pvs_app)
add_executable(bench_video_encode bench_video_encode.cpp)
target_link_libraries(bench_video_encode PRIVATE p2pvs_app)
