// Butterworth sections from the analog prototype's poles (bilinear transform with prewarping)
// and a forward-backward filter whose padding makes the edges behave like the middle.
#include "fitting/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace chaserig::fitting {

std::vector<Biquad> butterworth_lowpass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 1 || order > 16) {
    throw std::invalid_argument("butterworth_lowpass: order must be 1..16, got " +
                                std::to_string(order));
  }
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz)) {
    throw std::invalid_argument("butterworth_lowpass: cutoff " + std::to_string(cutoff_hz) +
                                " Hz must lie in (0, " + std::to_string(0.5 * sample_rate_hz) +
                                ") Hz for a sample rate of " + std::to_string(sample_rate_hz) +
                                " Hz");
  }
  const double k = std::tan(std::numbers::pi * cutoff_hz / sample_rate_hz);
  std::vector<Biquad> sections;
  // Conjugate pole pairs of the prototype: s = exp(i pi (2m + order + 1) / (2 order)).
  for (int m = 0; m < order / 2; ++m) {
    const double angle = std::numbers::pi * (2.0 * m + order + 1.0) / (2.0 * order);
    const double damping = -2.0 * std::cos(angle);  // 1/Q of this pair
    const double norm = 1.0 / (1.0 + damping * k + k * k);
    Biquad s;
    s.b0 = k * k * norm;
    s.b1 = 2.0 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2.0 * (k * k - 1.0) * norm;
    s.a2 = (1.0 - damping * k + k * k) * norm;
    sections.push_back(s);
  }
  if (order % 2 == 1) {  // the real pole at s = -1
    Biquad s;
    s.b0 = k / (1.0 + k);
    s.b1 = s.b0;
    s.a1 = (k - 1.0) / (k + 1.0);
    sections.push_back(s);
  }
  return sections;
}

namespace {

// One pass through all sections, each starting in its steady state for the input x[0] (unit DC
// gain, so every section sees x[0] at rest).
void filter_in_place(const std::vector<Biquad>& sections, std::vector<double>& x) {
  if (x.empty()) return;
  for (const Biquad& s : sections) {
    double z2 = (s.b2 - s.a2) * x[0];
    double z1 = (s.b1 - s.a1) * x[0] + z2;
    for (double& v : x) {
      const double in = v;
      const double out = s.b0 * in + z1;
      z1 = s.b1 * in - s.a1 * out + z2;
      z2 = s.b2 * in - s.a2 * out;
      v = out;
    }
  }
}

}  // namespace

std::vector<double> filtfilt(const std::vector<Biquad>& sections, const std::vector<double>& x) {
  const std::size_t n = x.size();
  if (n < 2) return x;
  // Long enough for the slowest pole to decay to 1e-4 (ln 1e-4 ~ -9.2); never longer than the
  // signal can reflect.
  double slowest = 0.0;
  for (const Biquad& s : sections) {
    slowest = std::max(slowest, s.a2 != 0.0 ? std::sqrt(std::abs(s.a2)) : std::abs(s.a1));
  }
  const double settle = 9.2 / std::max(1e-6, -std::log(std::min(slowest, 1.0 - 1e-9)));
  const std::size_t pad = std::min<std::size_t>(n - 1, static_cast<std::size_t>(settle) + 8);
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
  filter_in_place(sections, y);
  std::reverse(y.begin(), y.end());
  filter_in_place(sections, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad),
          y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

}  // namespace chaserig::fitting
