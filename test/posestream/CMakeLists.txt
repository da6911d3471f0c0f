# SPDX-License-Identifier: GPL-2.0-or-later
# The pose stream room (built with the app, like rsi).
if(NOT TARGET p2pvs_posestream)
  return()
endif()
p2pvs_add_test(test_posestream
  SOURCES test_pose_message.cpp test_pose_stream_link.cpp
  LIBS p2pvs_posestream LABELS fast)

# The parser's seeded fuzz, compiled from its sources with the sanitizers (GCC and Clang have both).
p2pvs_add_test(test_posestream_fuzz
  SOURCES test_pose_message_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/posestream/PoseMessageParser.cpp
          ${PROJECT_SOURCE_DIR}/src/posestream/PoseMessageWriter.cpp
  LABELS fuzz)
target_include_directories(test_posestream_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src/posestream/include)
target_compile_options(test_posestream_fuzz PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
target_link_options(test_posestream_fuzz PRIVATE -fsanitize=address,undefined)

# The servo on the pose stream, in real time (about 16 s of wall time) with the kinematic robot.
p2pvs_add_test(test_posestream_servo SOURCES test_pose_stream_servo.cpp LIBS p2pvs_config TIMEOUT 300)
p2pvs_add_test(test_posestream_config SOURCES test_pose_stream_config.cpp LIBS p2pvs_config LABELS fast)

# `p2pvs detect --send`, when the app is built.
if(TARGET p2pvs_app)
  p2pvs_add_test(test_posestream_detect SOURCES test_detect_send.cpp test_servo_command_stream.cpp LIBS p2pvs_app
                 TIMEOUT 300)
endif()

# A localiser for the two-process tests: the true pose heard from the controller, noisy, as a pose stream.
if(TARGET p2pvs_app)
  add_executable(posestream_truth_sender truth_sender.cpp)
  target_link_libraries(posestream_truth_sender PRIVATE p2pvs_app) # the config room and CLI11
  target_compile_options(posestream_truth_sender PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endif()

# The servo over RSI fed by a pose stream: three processes, once the rsi-controller and the kuka_rsi robot exist.
if(TARGET p2pvs AND TARGET posestream_truth_sender AND EXISTS ${PROJECT_SOURCE_DIR}/test/rsi/TwoProcess.h)
  p2pvs_add_test(test_posestream_rsi SOURCES test_pose_stream_rsi.cpp LIBS p2pvs_app TIMEOUT 600)
  target_compile_definitions(test_posestream_rsi PRIVATE P2PVS_EXE="$<TARGET_FILE:p2pvs>"
                             TRUTH_SENDER_EXE="$<TARGET_FILE:posestream_truth_sender>")
  add_dependencies(test_posestream_rsi p2pvs posestream_truth_sender)
endif()
