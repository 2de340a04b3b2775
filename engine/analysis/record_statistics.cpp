// Statistics of probe time series of regular waves: per-period ranges, phase averaging, the
// harmonic-series maximum of a phase-averaged record (below the water column's acoustic modes) and
// the height loss along the flume.
#include "engine/analysis/record_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flumelab {

namespace {

template <class Reduce>
double mean_over_periods(const std::vector<double>& time, const std::vector<double>& values, double period,
                         double start, double end, Reduce&& reduce) {
  const int periods = static_cast<int>(std::floor((end - start) / period + 1e-9));
  if (periods < 1) return std::numeric_limits<double>::quiet_NaN();
  double total = 0.0;
  for (int p = 0; p < periods; ++p) {
    const double a = start + p * period, b = a + period;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t k = 0; k < time.size(); ++k) {
      if (time[k] < a - 1e-9 || time[k] >= b - 1e-9 || !std::isfinite(values[k])) continue;
      lo = std::min(lo, values[k]);
      hi = std::max(hi, values[k]);
    }
    total += reduce(lo, hi);
  }
  return total / periods;
}

}  // namespace

std::vector<UpCrossing> up_crossings(const std::vector<double>& time, const std::vector<double>& values, double level) {
  std::vector<UpCrossing> crossings;
  const std::size_t n = std::min(time.size(), values.size());
  for (std::size_t k = 1; k < n; ++k)
    if (values[k - 1] < level && values[k] >= level)
      crossings.push_back({k, time[k - 1] + (level - values[k - 1]) / (values[k] - values[k - 1]) * (time[k] - time[k - 1])});
  return crossings;
}

double mean_period_range(const std::vector<double>& time, const std::vector<double>& values, double period,
                         double start, double end) {
  return mean_over_periods(time, values, period, start, end, [](double lo, double hi) { return hi - lo; });
}

std::vector<double> phase_averaged_record(const std::vector<double>& time, const std::vector<double>& values,
                                          double period, double start, double end) {
  const int periods = static_cast<int>(std::floor((end - start) / period + 1e-9));
  const std::size_t n = std::min(time.size(), values.size());
  if (periods < 1 || n < 2) return {};
  const double interval = (time[n - 1] - time[0]) / (n - 1);
  const int phases = std::max(2, static_cast<int>(std::lround(period / interval)));
  // Linear interpolation at t; NaN outside the record.
  auto value_at = [&](double t) {
    const auto upper = std::lower_bound(time.begin(), time.begin() + n, t - 1e-9);
    if (upper == time.begin() + n) return std::numeric_limits<double>::quiet_NaN();
    const std::size_t k = static_cast<std::size_t>(upper - time.begin());
    if (std::abs(time[k] - t) < 1e-9) return values[k];
    if (k == 0) return std::numeric_limits<double>::quiet_NaN();
    const double f = (t - time[k - 1]) / (time[k] - time[k - 1]);
    return (1.0 - f) * values[k - 1] + f * values[k];
  };
  std::vector<double> average(phases, 0.0);
  for (int j = 0; j < phases; ++j) {
    for (int p = 0; p < periods; ++p) average[j] += value_at(start + p * period + j * period / phases) / periods;
    if (!std::isfinite(average[j])) return {};
  }
  return average;
}

double phase_averaged_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                              double start, double end) {
  const std::vector<double> average = phase_averaged_record(time, values, period, start, end);
  if (average.empty()) return std::numeric_limits<double>::quiet_NaN();
  return *std::max_element(average.begin(), average.end());
}

double phase_averaged_range(const std::vector<double>& time, const std::vector<double>& values, double period,
                            double start, double end) {
  const std::vector<double> average = phase_averaged_record(time, values, period, start, end);
  if (average.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto [lowest, highest] = std::minmax_element(average.begin(), average.end());
  return *highest - *lowest;
}

double harmonic_series_maximum(const std::vector<double>& time, const std::vector<double>& values, double period,
                               double start, double end, int harmonics) {
  const std::vector<double> average = phase_averaged_record(time, values, period, start, end);
  const int phases = static_cast<int>(average.size());
  if (phases == 0 || harmonics < 1) return std::numeric_limits<double>::quiet_NaN();
  const int kept = std::min(harmonics, (phases - 1) / 2);
  std::vector<double> cosine(kept + 1, 0.0), sine(kept + 1, 0.0);
  for (int n = 0; n <= kept; ++n)
    for (int j = 0; j < phases; ++j) {
      const double angle = 2.0 * M_PI * n * j / phases;
      cosine[n] += average[j] * std::cos(angle) * (n == 0 ? 1.0 : 2.0) / phases;
      sine[n] += average[j] * std::sin(angle) * 2.0 / phases;
    }
  auto series = [&](double phase) {  // phase in [0, 1) of the period
    double value = cosine[0];
    for (int n = 1; n <= kept; ++n)
      value += cosine[n] * std::cos(2.0 * M_PI * n * phase) + sine[n] * std::sin(2.0 * M_PI * n * phase);
    return value;
  };
  // The grid's largest point, then the vertex of the parabola through it and its neighbours.
  const int points = 16 * phases;
  int best = 0;
  for (int j = 1; j < points; ++j)
    if (series(static_cast<double>(j) / points) > series(static_cast<double>(best) / points)) best = j;
  const double step = 1.0 / points, centre = best * step;
  const double left = series(centre - step), middle = series(centre), right = series(centre + step);
  const double curvature = left - 2.0 * middle + right;
  const double offset = curvature < 0.0 ? 0.5 * (left - right) / curvature : 0.0;
  return std::max(middle, series(centre + offset * step));
}

int acoustic_free_harmonics(double sound_speed, double depth, double period) {
  const double lowest_acoustic = sound_speed / (4.0 * depth);  // Hz: quarter-wave mode, rigid bed, free surface
  return std::max(3, static_cast<int>(std::floor(0.5 * lowest_acoustic * period + 1e-9)));
}

double acoustic_period(double sound_speed, double depth) { return 4.0 * depth / sound_speed; }

std::vector<double> moving_average(const std::vector<double>& time, const std::vector<double>& values, double window) {
  const std::size_t n = std::min(time.size(), values.size());
  std::vector<double> average(n, std::numeric_limits<double>::quiet_NaN());
  if (n < 2 || !(window > 0.0)) return average;
  const auto end = time.begin() + static_cast<std::ptrdiff_t>(n);
  // The interpolant's value at t inside [time[k - 1], time[k]].
  auto value_at = [&](std::size_t k, double t) {
    const double f = (t - time[k - 1]) / (time[k] - time[k - 1]);
    return (1.0 - f) * values[k - 1] + f * values[k];
  };
  for (std::size_t k = 0; k < n; ++k) {
    const double a = time[k] - 0.5 * window, b = time[k] + 0.5 * window;
    if (a < time[0] - 1e-12 || b > time[n - 1] + 1e-12) continue;
    // Trapezoids over the pieces of [a, b] between samples (a NaN sample inside makes the mean NaN).
    std::size_t j = static_cast<std::size_t>(std::upper_bound(time.begin(), end, a) - time.begin());
    j = std::max<std::size_t>(j, 1);
    double t0 = std::max(a, time[0]), v0 = value_at(j, t0), sum = 0.0;
    for (; j < n && time[j - 1] < b; ++j) {
      const double t1 = std::min(b, time[j]), v1 = t1 == time[j] ? values[j] : value_at(j, t1);
      sum += 0.5 * (v0 + v1) * (t1 - t0);
      t0 = t1;
      v0 = v1;
    }
    average[k] = sum / (t0 - std::max(a, time[0]));
  }
  return average;
}

double height_decay_per_metre(const std::vector<double>& x, const std::vector<double>& height) {
  const std::size_t n = std::min(x.size(), height.size());
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double mx = 0.0, mh = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k] / n;
    mh += height[k] / n;
  }
  double sxx = 0.0, sxh = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxh += (x[k] - mx) * (height[k] - mh);
  }
  if (sxx <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double slope = sxh / sxx;
  const double first = *std::min_element(x.begin(), x.begin() + n);
  return -slope / (mh + slope * (first - mx));
}

}  // namespace flumelab
