# SPDX-License-Identifier: GPL-2.0-or-later
if(TARGET p2pvs_sim_insertion)
  add_executable(bench_insertion_contact bench_insertion_contact.cpp)
  target_link_libraries(bench_insertion_contact PRIVATE p2pvs_sim_insertion benchmark::benchmark)
  target_include_directories(bench_insertion_contact PRIVATE ${PROJECT_SOURCE_DIR}/test/sim_insertion)
endif()
# The whole insertion phase (loop room) on one core: its real-time factor, with and without contact.
if(TARGET p2pvs_sim_insertion AND TARGET p2pvs_config)
  add_executable(bench_insertion_phase bench_insertion_phase.cpp)
  target_link_libraries(bench_insertion_phase PRIVATE p2pvs_config benchmark::benchmark)
endif()
