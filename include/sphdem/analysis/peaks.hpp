#pragma once
/// \file
/// \brief Peaks of a sampled history (t, value).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace sphdem::analysis {

/// \brief Times and values of the largest peaks of a history.
struct Peaks {
  std::vector<double> t, value;
};

/// The `count` largest local maxima of `history` (sample >= its left and > its right
/// neighbour), each at least `min_separation` in t from the first one taken, largest first.
inline Peaks largest_maxima(const std::vector<std::pair<double, double>>& history, std::size_t count,
                            double min_separation) {
  std::vector<std::pair<double, double>> maxima;
  for (std::size_t i = 1; i + 1 < history.size(); ++i)
    if (history[i].second >= history[i - 1].second && history[i].second > history[i + 1].second)
      maxima.push_back(history[i]);
  std::sort(maxima.begin(), maxima.end(), [](auto& a, auto& b) { return a.second > b.second; });
  Peaks p;
  for (const auto& m : maxima) {
    if (p.t.size() == count) break;
    if (p.t.empty() || std::abs(m.first - p.t[0]) >= min_separation) p.t.push_back(m.first), p.value.push_back(m.second);
  }
  return p;
}

/// The k-th largest (k from 1) of `values`, or the smallest where there are fewer; 0 when empty.
inline double kth_largest(std::vector<double> values, std::size_t k) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end(), std::greater<double>());
  return values.size() >= k ? values[k - 1] : values.back();
}

}  // namespace sphdem::analysis
