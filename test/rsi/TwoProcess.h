// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

// Two p2pvs processes on loopback: `servo` with robot kuka_rsi and `rsi-controller`, started and awaited by a test.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace p2pvs::test
{

namespace fs = std::filesystem;

//! A child process running `args` (args[0]: the program) with stdout and stderr into `log`.
class ChildProcess
{
public:
  ChildProcess(const std::vector<std::string> &args, const fs::path &log)
  {
    m_pid = fork();
    if (m_pid == 0) {
      const std::string path = log.string();
      FILE *f = std::fopen(path.c_str(), "w");
      if (f) {
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
      }
      std::vector<char *> argv;
      for (const std::string &a : args)
        argv.push_back(const_cast<char *>(a.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
  }
  ~ChildProcess()
  {
    if (m_pid > 0 && !m_done) {
      kill(m_pid, SIGKILL);
      waitpid(m_pid, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess &) = delete;
  ChildProcess &operator=(const ChildProcess &) = delete;

  bool started() const { return m_pid > 0; }
  bool running()
  {
    if (m_done)
      return false;
    int status = 0;
    if (waitpid(m_pid, &status, WNOHANG) == m_pid) {
      m_done = true;
      m_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    return !m_done;
  }
  //! The exit code, or -1 when it was killed after `timeout` seconds (or by a signal).
  int wait(double timeout)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    while (running() && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (running()) {
      kill(m_pid, SIGKILL);
      waitpid(m_pid, nullptr, 0);
      m_done = true;
      m_code = -1;
    }
    return m_code;
  }
  void signal(int sig)
  {
    if (running())
      kill(m_pid, sig);
  }

private:
  pid_t m_pid = -1;
  bool m_done = false;
  int m_code = -1;
};

//! Whether a UDP port of 127.0.0.1 is free now (binding it succeeds).
inline bool udpPortFree(std::uint16_t port)
{
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = bind(fd, reinterpret_cast<sockaddr *>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

//! A UDP port the system had free a moment ago.
inline std::uint16_t freeUdpPort()
{
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr *>(&a), sizeof a);
  socklen_t n = sizeof a;
  getsockname(fd, reinterpret_cast<sockaddr *>(&a), &n);
  close(fd);
  return ntohs(a.sin_port);
}

//! Waits until someone has bound `port` (the servo listens), at most `timeout` seconds.
inline bool waitUntilBound(std::uint16_t port, double timeout, ChildProcess &owner)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (std::chrono::steady_clock::now() < end) {
    if (!udpPortFree(port))
      return true;
    if (!owner.running())
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

inline nlohmann::json readJson(const fs::path &path)
{
  std::ifstream in(path);
  nlohmann::json j;
  if (in)
    in >> j;
  return j;
}

inline std::string readText(const fs::path &path)
{
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeYaml(const YAML::Node &node, const fs::path &path)
{
  YAML::Emitter e;
  e << node;
  std::ofstream(path) << e.c_str() << "\n";
}

} // namespace p2pvs::test
