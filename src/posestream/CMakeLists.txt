# SPDX-License-Identifier: GPL-2.0-or-later
# The pose stream: an external localiser's hole poses, one JSON object per UDP datagram (docs/pose_stream.md).
# Plain C++17 and POSIX like p2pvs_rsi, whose UdpSocket it reuses; it knows UDP and the message, nothing of the servo.
add_library(p2pvs_posestream
  PoseMessageParser.cpp
  PoseMessageWriter.cpp
  PoseStreamReceiver.cpp
  PoseStreamSender.cpp
)
target_include_directories(p2pvs_posestream PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(p2pvs_posestream PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
target_link_libraries(p2pvs_posestream PUBLIC p2pvs_rsi)
