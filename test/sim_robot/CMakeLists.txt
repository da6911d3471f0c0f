# SPDX-License-Identifier: GPL-2.0-or-later
# The robot's numbers come from config/kr120r2500pro.yaml through the app's checked loader.
if(TARGET p2pvs_app)
  p2pvs_add_test(test_kr120_kinematics SOURCES test_kr120_kinematics.cpp LIBS p2pvs_app TIMEOUT 60)
endif()
if(TARGET p2pvs_app)
  p2pvs_add_test(test_kr120_diffik SOURCES test_kr120_diffik.cpp LIBS p2pvs_app TIMEOUT 60)
  p2pvs_add_test(test_kr120_ik SOURCES test_kr120_ik.cpp LIBS p2pvs_app TIMEOUT 120)
endif()
if(TARGET p2pvs_app)
  p2pvs_add_test(test_kr120_tracking SOURCES test_kr120_tracking.cpp LIBS p2pvs_app TIMEOUT 120)
endif()
