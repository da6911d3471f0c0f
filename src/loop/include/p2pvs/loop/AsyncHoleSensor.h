// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include <p2pvs/sim/HoleSensor.h>

namespace p2pvs
{

/*!
  A sensor measured on a vision thread of its own, so a control cycle never waits on a render or a detection (a
  loop on a robot controller's clock must answer within its cycle). measure() hands the camera's pose and the time
  to the vision thread when it is idle and returns at once the latest finished measurement, with the stamp and the
  camera pose of its own frame: the MeasurementTracker holds it and ages it as it does a camera's frames. Before
  the first measurement is finished it returns "no measurement yet".
*/
class AsyncHoleSensor : public HoleSensor
{
public:
  //! Takes the sensor whose measure() the vision thread calls, and starts that thread.
  explicit AsyncHoleSensor(std::unique_ptr<HoleSensor> inner);
  ~AsyncHoleSensor() override;
  AsyncHoleSensor(const AsyncHoleSensor &) = delete;
  AsyncHoleSensor &operator=(const AsyncHoleSensor &) = delete;

  //! Hands the camera pose to the vision thread when it is idle, and returns at once with the latest finished
  //! measurement.
  HoleMeasurement measure(const vpHomogeneousMatrix &wMc, double t) override;
  //! The inner sensor's name.
  std::string name() const override { return m_name; }
  //! Measurements the vision thread finished.
  long finished() const;

private:
  void work();

  std::unique_ptr<HoleSensor> m_inner;
  std::string m_name;
  mutable std::mutex m_mutex; // guards the members below
  std::condition_variable m_wake;
  bool m_quit = false;
  bool m_busy = false;
  bool m_hasRequest = false;
  vpHomogeneousMatrix m_requestWMc;
  double m_requestT = 0;
  HoleMeasurement m_latest;
  long m_finished = 0;
  std::thread m_thread; // last: started once the members above exist
};

} // namespace p2pvs
