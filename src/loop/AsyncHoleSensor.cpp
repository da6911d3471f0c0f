// SPDX-License-Identifier: GPL-2.0-or-later
#include <p2pvs/loop/AsyncHoleSensor.h>

namespace p2pvs
{

AsyncHoleSensor::AsyncHoleSensor(std::unique_ptr<HoleSensor> inner) : m_inner(std::move(inner)), m_name(m_inner->name())
{
  m_latest.found = false;
  m_latest.reason = "no measurement yet";
  m_latest.stamp = -1; // older than any frame: the tracker sees no new frame until one is finished
  m_thread = std::thread([this]() { work(); });
}

AsyncHoleSensor::~AsyncHoleSensor()
{
  {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_quit = true;
  }
  m_wake.notify_all();
  m_thread.join();
}

HoleMeasurement AsyncHoleSensor::measure(const vpHomogeneousMatrix &wMc, double t)
{
  std::lock_guard<std::mutex> lock(m_mutex);
  if (!m_busy) {
    m_requestWMc = wMc;
    m_requestT = t;
    m_hasRequest = true;
    m_wake.notify_one();
  }
  return m_latest;
}

long AsyncHoleSensor::finished() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  return m_finished;
}

void AsyncHoleSensor::work()
{
  std::unique_lock<std::mutex> lock(m_mutex);
  for (;;) {
    m_wake.wait(lock, [this]() { return m_quit || m_hasRequest; });
    if (m_quit)
      return;
    const vpHomogeneousMatrix wMc = m_requestWMc;
    const double t = m_requestT;
    m_hasRequest = false;
    m_busy = true;
    lock.unlock();
    HoleMeasurement m = m_inner->measure(wMc, t);
    lock.lock();
    m_latest = std::move(m);
    ++m_finished;
    m_busy = false;
  }
}

} // namespace p2pvs
