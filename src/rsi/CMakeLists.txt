# SPDX-License-Identifier: GPL-2.0-or-later
# KUKA RSI: the telegrams, a UDP endpoint and a simulated controller. Knows UDP and KUKA, nothing of the servo.
# p2pvs_rsi is plain C++17 and POSIX (no ViSP); p2pvs_rsi_visp adds vpRobotKukaRsi on top of it.
add_library(p2pvs_rsi
  XmlScanner.cpp
  TelegramParser.cpp
  TelegramWriter.cpp
  UdpSocket.cpp
  DurationHistogram.cpp
  Realtime.cpp
  RsiEndpoint.cpp
  RigidTransform.cpp
  CorrectionLimiter.cpp
  SimulatedController.cpp
)
target_include_directories(p2pvs_rsi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(p2pvs_rsi PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
find_package(Threads REQUIRED)
target_link_libraries(p2pvs_rsi PUBLIC Threads::Threads)

# vpRobotKukaRsi: the ViSP robot on top of the endpoint.
add_library(p2pvs_rsi_visp vpRobotKukaRsi.cpp)
target_link_libraries(p2pvs_rsi_visp PUBLIC p2pvs_rsi ${VISP_LIBRARIES})
target_include_directories(p2pvs_rsi_visp SYSTEM PUBLIC ${VISP_INCLUDE_DIRS})
target_compile_options(p2pvs_rsi_visp PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
