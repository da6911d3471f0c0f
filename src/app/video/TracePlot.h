// SPDX-License-Identifier: GPL-2.0-or-later
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace p2pvs
{

/*!
  A live plot for the video: a few series against time, growing from the left over a fixed time span (the run's
  duration), drawn with cv::polylines. The y range grows to hold every value seen so far, so early large values
  are not clipped; horizontal limit lines (a speed cap, a tolerance) are drawn dashed with their label.
*/
class TracePlot
{
public:
  struct Series {
    std::string name;
    cv::Scalar colour; //!< BGR
  };
  struct Limit {
    double value;
    std::string label;
    cv::Scalar colour;
  };

  TracePlot(std::string title, std::string unit, std::vector<Series> series, double tSpan, bool symmetric);
  void addLimit(double value, const std::string &label, const cv::Scalar &colour);
  //! One sample of every series at time t (s); values in the plot's unit.
  void add(double t, const std::vector<double> &values);
  //! Draws into the region (a view into the frame): background, axes, ticks, labels, limits, traces, legend.
  void draw(cv::Mat &region) const;

private:
  std::string m_title, m_unit;
  std::vector<Series> m_series;
  std::vector<Limit> m_limits;
  double m_tSpan;
  bool m_symmetric;
  std::vector<double> m_t;
  std::vector<std::vector<double>> m_values; //!< per series
  double m_yMax = 0;
};

//! A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over span.
double niceStep(double span, int count);

} // namespace p2pvs
