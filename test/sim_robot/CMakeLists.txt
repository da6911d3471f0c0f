# SPDX-License-Identifier: GPL-2.0-or-later
# The robot's numbers come from config/kr120r2500pro.yaml through the app's checked loader.
if(TARGET p2pvs_app)
  p2pvs_add_test(test_kr120_kinematics SOURCES test_kr120_kinematics.cpp LIBS p2pvs_app TIMEOUT 60)
endif()
