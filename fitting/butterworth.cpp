// Butterworth sections from the analog prototype's poles (bilinear transform with prewarping)
// and a forward-backward filter whose padding makes the edges behave like the middle.
#include "fitting/butterworth.hpp"

#include <algorithm>
#include <array>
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

// The cascade's state per section (direct form II transposed; T a double or a Vec3, whose
// operators act on each channel as the double's do), each section started in the steady state of
// its first input (unit DC gain, so every section sees that input at rest).
template <typename T>
class Cascade {
 public:
  explicit Cascade(const std::vector<Biquad>& sections) : sections_(sections) {
    if (sections.size() > kMaxSections) {
      throw std::invalid_argument("filtfilt: more than " + std::to_string(kMaxSections) +
                                  " sections");
    }
  }

  // The output for a pass's first sample, which sets every section's state.
  T start(T v) {
    for (std::size_t s = 0; s < sections_.size(); ++s) {
      const Biquad& q = sections_[s];
      z2_[s] = (q.b2 - q.a2) * v;
      z1_[s] = (q.b1 - q.a1) * v + z2_[s];
      v = step(s, v);
    }
    return v;
  }

  // All sections on one sample: each section's recursion waits only on its own previous sample,
  // so the sections and channels of neighbouring samples overlap in the core.
  T next(T v) {
    for (std::size_t s = 0; s < sections_.size(); ++s) v = step(s, v);
    return v;
  }

 private:
  static constexpr std::size_t kMaxSections = 8;  // order 16

  T step(std::size_t s, const T& in) {
    const Biquad& q = sections_[s];
    const T out = q.b0 * in + z1_[s];
    z1_[s] = q.b1 * in - q.a1 * out + z2_[s];
    z2_[s] = q.b2 * in - q.a2 * out;
    return out;
  }

  const std::vector<Biquad>& sections_;
  std::array<T, kMaxSections> z1_{}, z2_{};
};

// Forward then backward over x padded at both ends by odd reflection, without a padded copy: the
// forward pass writes the signal's span into `out` and its trailing pad into a small buffer, and
// the backward pass, which starts at that buffer's end, stops at the signal's first sample (the
// leading pad's outputs are never read). Every value sees the operations it would in a padded
// copy filtered section by section.
template <typename T>
void filtfilt_into(const std::vector<Biquad>& sections, std::span<const T> x, std::span<T> out) {
  const std::size_t n = x.size();
  if (out.size() != n) throw std::invalid_argument("filtfilt: output and input sizes differ");
  if (n < 2) {
    std::copy(x.begin(), x.end(), out.begin());
    return;
  }
  // Long enough for the slowest pole to decay to 1e-4 (ln 1e-4 ~ -9.2); never longer than the
  // signal can reflect.
  double slowest = 0.0;
  for (const Biquad& s : sections) {
    slowest = std::max(slowest, s.a2 != 0.0 ? std::sqrt(std::abs(s.a2)) : std::abs(s.a1));
  }
  const double settle = 9.2 / std::max(1e-6, -std::log(std::min(slowest, 1.0 - 1e-9)));
  const std::size_t pad = std::min<std::size_t>(n - 1, static_cast<std::size_t>(settle) + 8);
  const auto reflect = [](const T& edge, const T& v) { return 2.0 * edge - v; };
  Cascade<T> cascade(sections);
  cascade.start(reflect(x[0], x[pad]));
  for (std::size_t i = pad - 1; i >= 1; --i) cascade.next(reflect(x[0], x[i]));
  for (std::size_t i = 0; i < n; ++i) out[i] = cascade.next(x[i]);
  std::vector<T> tail(pad);
  for (std::size_t i = 1; i <= pad; ++i) {
    tail[i - 1] = cascade.next(reflect(x[n - 1], x[n - 1 - i]));
  }
  cascade.start(tail[pad - 1]);
  for (std::size_t i = pad - 1; i-- > 0;) cascade.next(tail[i]);
  for (std::size_t i = n; i-- > 0;) out[i] = cascade.next(out[i]);
}

}  // namespace

std::vector<double> filtfilt(const std::vector<Biquad>& sections, const std::vector<double>& x) {
  std::vector<double> out(x.size());
  filtfilt_into(sections, std::span<const double>(x), std::span<double>(out));
  return out;
}

void filtfilt(const std::vector<Biquad>& sections, std::span<const Vec3> x, std::span<Vec3> out) {
  filtfilt_into(sections, x, out);
}

}  // namespace chaserig::fitting
