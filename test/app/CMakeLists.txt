# SPDX-License-Identifier: GPL-2.0-or-later
# The command line and the campaign's files (runs.csv, summary.json).
p2pvs_add_test(test_app_campaign SOURCES test_campaign.cpp LIBS p2pvs_app TIMEOUT 300 TEST_LABELS "threads:^Campaign\\.")
p2pvs_add_test(test_app_cli SOURCES test_cli.cpp LIBS p2pvs_app)
target_compile_definitions(test_app_cli PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>")
add_dependencies(test_app_cli p2pvs)
p2pvs_add_test(test_app_cli_config SOURCES test_cli_config.cpp LIBS p2pvs_app)
target_compile_definitions(test_app_cli_config PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>")
add_dependencies(test_app_cli_config p2pvs)
# Campaigns, insertion campaigns and scans stopped by a signal and resumed (child processes of the real program).
p2pvs_add_test(test_app_resume SOURCES test_resume.cpp TIMEOUT 900)
target_compile_definitions(test_app_resume PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>")
add_dependencies(test_app_resume p2pvs)
if(TARGET p2pvs_parts)
  add_dependencies(test_app_campaign p2pvs_parts) # the shipped flange's mesh
endif()
