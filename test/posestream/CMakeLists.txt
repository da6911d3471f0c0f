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

# The same contract as a fuzz harness (fuzz_pose_message.cpp, label fuzz): coverage-guided by libFuzzer under
# P2PVS_LIBFUZZER (clang; scripts/sanitize.sh address runs it with the sanitizers for P2PVS_FUZZ_SECONDS), otherwise
# driven by the seeded mutations of test/fuzz/MutationDriver.cpp. Seeded with the real messages of fuzz_corpus/; a
# finding is written to this folder's build directory (crash-* or fuzz-finding-fuzz_pose_message.bin) and replayed
# by passing that file to the harness.
if(NOT DEFINED P2PVS_FUZZ_SECONDS)
  set(P2PVS_FUZZ_SECONDS 20)
endif()
add_executable(fuzz_pose_message fuzz_pose_message.cpp ${PROJECT_SOURCE_DIR}/src/posestream/PoseMessageParser.cpp
                                 ${PROJECT_SOURCE_DIR}/src/posestream/PoseMessageWriter.cpp)
target_include_directories(fuzz_pose_message PRIVATE ${PROJECT_SOURCE_DIR}/src/posestream/include)
if(NOT P2PVS_SANITIZE)
  target_compile_options(fuzz_pose_message PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_pose_message PRIVATE -fsanitize=address,undefined)
endif()
set(pose_message_dict ${CMAKE_CURRENT_SOURCE_DIR}/pose_message.dict)
if(P2PVS_LIBFUZZER)
  target_link_options(fuzz_pose_message PRIVATE -fsanitize=fuzzer)
  # libFuzzer adds what it finds to its first folder: one in the build tree, never the committed seeds.
  set(pose_message_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/fuzz_pose_message)
  file(MAKE_DIRECTORY ${pose_message_corpus})
  add_test(NAME fuzz_pose_message
           COMMAND fuzz_pose_message -seed=1 -max_total_time=${P2PVS_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -malloc_limit_mb=512 -max_len=2048 -dict=${pose_message_dict} -print_final_stats=1
                   ${pose_message_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)
else()
  find_package(Threads REQUIRED)
  target_sources(fuzz_pose_message PRIVATE ${PROJECT_SOURCE_DIR}/test/fuzz/MutationDriver.cpp)
  target_link_libraries(fuzz_pose_message PRIVATE Threads::Threads)
  add_test(NAME fuzz_pose_message
           COMMAND fuzz_pose_message --seed 1 --runs 50000 --max-seconds ${P2PVS_FUZZ_SECONDS} --timeout 10
                   --rss-limit-mb 2048 --max-len 2048 --dict ${pose_message_dict} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_corpus)
endif()
set_tests_properties(fuzz_pose_message PROPERTIES LABELS fuzz TIMEOUT 300
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
p2pvs_label_target(fuzz fuzz_pose_message)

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
