// Variable-projection Levenberg-Marquardt over pulse timings. Each pulse is sampled only where it
// changes; a finished position step is a constant tail handled by prefix sums, so every product
// below costs the length of a pulse, not of the window.
#include "fitting/pulse_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "fitting/min_jerk.hpp"

namespace chaserig::fitting {
namespace {

Eigen::Index ix(std::size_t i) { return static_cast<Eigen::Index>(i); }

// A product a . b summed in four partial sums: the additions of one sum wait on each other, so a
// single one leaves the fits' products bound by the adder's latency.
struct PartialSums {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  void add4(const double* a, const double* b, std::size_t i) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  void add1(const double* a, const double* b, std::size_t i) { s0 += a[i] * b[i]; }
  double total() const { return (s0 + s1) + (s2 + s3); }
};

// a . b over n values.
double dot_n(const double* a, const double* b, std::size_t n) {
  PartialSums s;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) s.add4(a, b, i);
  for (; i < n; ++i) s.add1(a, b, i);
  return s.total();
}

// a . b and a . c over n values at once (a read once), each summed as dot_n sums it.
std::pair<double, double> dot2_n(const double* a, const double* b, const double* c, std::size_t n) {
  PartialSums s, t;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s.add4(a, b, i);
    t.add4(a, c, i);
  }
  for (; i < n; ++i) {
    s.add1(a, b, i);
    t.add1(a, c, i);
  }
  return {s.total(), t.total()};
}

// Both columns' values over samples [from, to) (empty when to <= from).
double dot_over(const std::vector<double>& a, std::size_t a_lo, const std::vector<double>& b,
                std::size_t b_lo, std::size_t from, std::size_t to) {
  return to > from ? dot_n(a.data() + (from - a_lo), b.data() + (from - b_lo), to - from) : 0.0;
}

// In-place Cholesky A = L L' of the n x n column-major a (lower triangle read and written);
// false where a pivot is not positive (then a is spoilt). The fits' systems have tens of rows at
// most, where a plain loop beats a general library's blocking and pivoting several times over.
// Pulses overlap only their neighbours, so the velocity fits' systems are banded and L keeps
// their band: end[j] is one past the last row where column j of L is not zero, and the zeros
// outside the band are skipped here and in the solves below (exact zeros: the same factor).
bool cholesky(double* a, std::size_t n, std::size_t* end) {
  for (std::size_t j = 0; j < n; ++j) {
    double* col = a + j * n;
    for (std::size_t k = 0; k < j; ++k) {
      const double ljk = a[k * n + j];
      if (ljk == 0.0) continue;
      const double* lk = a + k * n;
      for (std::size_t i = j; i < end[k]; ++i) col[i] -= ljk * lk[i];
    }
    if (!(col[j] > 0.0)) return false;
    const double d = std::sqrt(col[j]);
    col[j] = d;
    const double inv = 1.0 / d;
    std::size_t e = j + 1;
    for (std::size_t i = j + 1; i < n; ++i) {
      col[i] *= inv;
      if (col[i] != 0.0) e = i + 1;
    }
    end[j] = e;
  }
  return true;
}

// x <- L^-1 x for the m right-hand sides in the columns of x (n x m, column-major).
// The right-hand sides interleave: each one's divisions wait on its previous updates, and
// another's fill that wait (every value sees the same operations in the same order).
void forward(const double* l, const std::size_t* end, std::size_t n, double* x, std::size_t m) {
  for (std::size_t j = 0; j < n; ++j) {
    const double* lj = l + j * n;
    for (std::size_t r = 0; r < m; ++r) {
      double* v = x + r * n;
      const double vj = v[j] /= lj[j];
      if (vj != 0.0) {
        for (std::size_t i = j + 1; i < end[j]; ++i) v[i] -= vj * lj[i];
      }
    }
  }
}

// x <- L'^-1 x for one right-hand side (L and end from cholesky above).
void backward(const double* l, const std::size_t* end, std::size_t n, double* x) {
  for (std::size_t j = n; j-- > 0;) {
    const double* lj = l + j * n;
    double v = x[j];
    for (std::size_t i = j + 1; i < end[j]; ++i) v -= lj[i] * x[i];
    x[j] = v / lj[j];
  }
}

}  // namespace

PulseFit::PulseFit(double t0_s, double dt_s, std::vector<double> y, const PulseFitConfig& config)
    : t0_s_(t0_s), dt_s_(dt_s), c_(config.channels), y_(std::move(y)), config_(config) {
  if (c_ < 1 || c_ > 3 || y_.size() % static_cast<std::size_t>(c_) != 0 || !(dt_s > 0.0)) {
    throw std::invalid_argument("PulseFit: 1..3 channels, whole samples and dt > 0 required");
  }
  const auto c = static_cast<std::size_t>(c_);
  n_ = y_.size() / c;
  y_prefix_.assign((n_ + 1) * c, 0.0);
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t k = 0; k < c; ++k) {
      y_prefix_[(i + 1) * c + k] = y_prefix_[i * c + k] + y_[i * c + k];
      y_energy_ += y_[i * c + k] * y_[i * c + k];
    }
  }
}

double PulseFit::dot(const Column& a, const Column& b) const {
  const std::size_t ea = a.end(), eb = b.end();
  double s = dot_over(a.value, a.lo, b.value, b.lo, std::max(a.lo, b.lo), std::min(ea, eb));
  const auto part = [](const Column& x, std::size_t from, std::size_t to) {
    return from < to ? x.prefix[to - x.lo] - x.prefix[from - x.lo] : 0.0;
  };
  if (b.tail != 0.0) s += b.tail * part(a, std::max(a.lo, eb), ea);
  if (a.tail != 0.0) s += a.tail * part(b, std::max(b.lo, ea), eb);
  const std::size_t both = std::max(ea, eb);
  if (a.tail != 0.0 && b.tail != 0.0 && both < n_) {
    s += a.tail * b.tail * static_cast<double>(n_ - both);
  }
  return s;
}

std::pair<double, double> PulseFit::dot_derivatives(const Column& a, const Column& g) const {
  const std::size_t lo = g.dlo, eg = lo + g.d_onset.size(), ea = a.end();
  const std::size_t from = std::max(a.lo, lo), to = std::min(ea, eg);
  std::pair<double, double> s{0.0, 0.0};
  if (to > from) {
    s = dot2_n(a.value.data() + (from - a.lo), g.d_onset.data() + (from - lo),
               g.d_duration.data() + (from - lo), to - from);
  }
  if (a.tail != 0.0 && std::max(ea, lo) < eg) {
    const std::size_t past = std::max(ea, lo) - lo, m = g.d_onset.size();
    s.first += a.tail * (g.d_onset_prefix[m] - g.d_onset_prefix[past]);
    s.second += a.tail * (g.d_duration_prefix[m] - g.d_duration_prefix[past]);
  }
  return s;
}

double PulseFit::dot_y(const Column& a, int channel) const {
  const auto c = static_cast<std::size_t>(c_);
  const auto ch = static_cast<std::size_t>(channel);
  double s = 0.0;
  for (std::size_t i = 0; i < a.value.size(); ++i) s += a.value[i] * y_[(a.lo + i) * c + ch];
  if (a.tail != 0.0 && a.end() < n_) {
    s += a.tail * (y_prefix_[n_ * c + ch] - y_prefix_[a.end() * c + ch]);
  }
  return s;
}

// The shapes below are the min_jerk ones without their range tests: inside a pulse's samples tau
// is in [0, 1] (up to rounding, where they are zero), and loops without branches vectorise.
void PulseFit::sample_column(Column& col, double t, double d) const {
  const bool position = config_.basis == PulseBasis::Position;
  col.onset_s = t;
  col.duration_s = d;
  const double first = std::ceil((t - t0_s_) / dt_s_);
  const double last = std::floor((t + d - t0_s_) / dt_s_);
  const std::size_t lo = first <= 0.0 ? 0 : std::min(n_, static_cast<std::size_t>(first));
  const std::size_t end = last < 0.0 ? 0 : std::min(n_, static_cast<std::size_t>(last) + 1);
  const std::size_t hi = std::max(lo, end);
  col.lo = lo;
  col.dlo = lo;
  col.tail = position ? 1.0 : 0.0;
  col.value.resize(hi - lo);
  col.has_derivatives = false;
  const double inv_d = 1.0 / d, tau0 = (time_at(lo) - t) * inv_d, step = dt_s_ * inv_d;
  double* value = col.value.data();
  const std::size_t m = hi - lo;
  // An int counter: SSE2 converts int32 lanes to double, not 64-bit ones, so a size_t counter
  // keeps these loops scalar. A pulse spans far fewer than 2^31 samples.
  const int mi = static_cast<int>(m);
  if (position) {
    for (int j = 0; j < mi; ++j) {
      const double tau = std::clamp(tau0 + static_cast<double>(j) * step, 0.0, 1.0);
      value[j] = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
    }
  } else {
    for (int j = 0; j < mi; ++j) {
      const double tau = tau0 + static_cast<double>(j) * step;
      const double u = tau * (1.0 - tau);
      value[j] = 30.0 * u * u * inv_d;
    }
  }
  // Prefix sums serve only products with a constant tail (position steps, the constant term).
  col.prefix.clear();
  if (position || config_.constant_term) {
    col.prefix.resize(m + 1);
    for (std::size_t j = 0; j < m; ++j) col.prefix[j + 1] = col.prefix[j] + value[j];
  }
  col.y_dot = {};
  const auto c = static_cast<std::size_t>(c_);
  const double* y = y_.data() + lo * c;
  if (c == 3) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      s0 += value[j] * y[3 * j];
      s1 += value[j] * y[3 * j + 1];
      s2 += value[j] * y[3 * j + 2];
    }
    col.y_dot = {s0, s1, s2};
  } else {
    for (std::size_t ch = 0; ch < c; ++ch) {
      for (std::size_t j = 0; j < m; ++j) col.y_dot[ch] += value[j] * y[j * c + ch];
    }
  }
  if (col.tail != 0.0 && col.end() < n_) {
    for (std::size_t ch = 0; ch < c; ++ch) {
      col.y_dot[ch] += col.tail * (y_prefix_[n_ * c + ch] - y_prefix_[col.end() * c + ch]);
    }
  }
}

void PulseFit::sample_derivatives(Column& col) const {
  if (col.has_derivatives) return;
  const bool position = config_.basis == PulseBasis::Position;
  const std::size_t m = col.value.size();
  col.d_onset.resize(m);
  col.d_duration.resize(m);
  const double inv_d = 1.0 / col.duration_s, inv_d2 = inv_d * inv_d;
  const double tau0 = (time_at(col.lo) - col.onset_s) * inv_d, step = dt_s_ * inv_d;
  double* d_onset = col.d_onset.data();
  double* d_duration = col.d_duration.data();
  const int mi = static_cast<int>(m);  // an int counter vectorises (see sample_column)
  if (position) {
    for (int j = 0; j < mi; ++j) {
      const double tau = tau0 + static_cast<double>(j) * step;
      const double u = tau * (1.0 - tau);
      const double s = 30.0 * u * u;
      d_onset[j] = -s * inv_d;
      d_duration[j] = -tau * s * inv_d;
    }
  } else {
    for (int j = 0; j < mi; ++j) {
      const double tau = tau0 + static_cast<double>(j) * step;
      const double u = tau * (1.0 - tau);
      const double s = 30.0 * u * u;
      const double ds = tau * (60.0 + tau * (-180.0 + 120.0 * tau));
      d_onset[j] = -ds * inv_d2;
      d_duration[j] = -(s + tau * ds) * inv_d2;
    }
  }
  // Their prefix sums serve products with a constant tail, as the values' do (sample_column).
  if (position || config_.constant_term) {
    for (auto [g, prefix] : {std::pair{&col.d_onset, &col.d_onset_prefix},
                             std::pair{&col.d_duration, &col.d_duration_prefix}}) {
      prefix->resize(g->size() + 1);
      (*prefix)[0] = 0.0;
      for (std::size_t j = 0; j < g->size(); ++j) (*prefix)[j + 1] = (*prefix)[j] + (*g)[j];
    }
  }
  col.has_derivatives = true;
}

void PulseFit::sample(const std::vector<Pulse>& pulses) {
  const double tail = config_.basis == PulseBasis::Position ? 1.0 : 0.0;
  constexpr double kTaken = -3.0;  // a spare column moved out (never a timing)
  spare_.swap(cols_);
  cols_.resize(pulses.size() + (config_.constant_term ? 1 : 0));
  last_place_.assign(cols_.size(), kResampled);
  std::vector<std::size_t>& unmatched = unmatched_;
  unmatched.clear();
  for (std::size_t k = 0; k < pulses.size(); ++k) {
    const double t = pulses[k].onset_s, d = pulses[k].duration_s;
    const auto same = [&](const Column& col) {
      return col.onset_s == t && col.duration_s == d && col.tail == tail;
    };
    std::size_t j = k < spare_.size() && same(spare_[k]) ? k : spare_.size();
    for (std::size_t i = 0; j == spare_.size() && i < spare_.size(); ++i) {
      if (same(spare_[i])) j = i;
    }
    if (j == spare_.size()) {
      unmatched.push_back(k);
      continue;
    }
    std::swap(cols_[k], spare_[j]);
    spare_[j].duration_s = kTaken;
    last_place_[k] = j;
  }
  for (std::size_t k : unmatched) {
    // The storage of a column no longer needed (any one will do), so sampling rarely allocates.
    for (std::size_t i = 0; i < spare_.size(); ++i) {
      if (spare_[i].duration_s != kTaken) {
        std::swap(cols_[k], spare_[i]);
        spare_[i].duration_s = kTaken;
        break;
      }
    }
    sample_column(cols_[k], pulses[k].onset_s, pulses[k].duration_s);
  }
  if (config_.constant_term) {
    Column& col = cols_.back();  // emptied in place: its storage is kept
    col.y_dot = {};
    col.lo = col.dlo = 0;
    col.value.clear();
    col.prefix.assign(1, 0.0);
    col.d_onset.clear();
    col.d_duration.clear();
    col.d_onset_prefix.clear();
    col.d_duration_prefix.clear();
    col.has_derivatives = false;
    col.tail = 1.0;
    col.onset_s = 0.0;
    col.duration_s = -2.0;  // never a pulse's timing
    for (int ch = 0; ch < c_; ++ch) col.y_dot[static_cast<std::size_t>(ch)] = dot_y(col, ch);
  }
}

double PulseFit::solve_sampled(std::vector<Pulse>& pulses) {
  const std::size_t b = cols_.size();
  // Two columns kept from the last solve, in the same order, have that solve's product (an LM
  // trial moves only the pulses near its span): the same sums, not recomputed.
  gram_last_.swap(gram_);
  gram_diagonal_last_.swap(gram_diagonal_);
  gram_.resize(ix(b), ix(b));
  gram_diagonal_.resize(b);
  rhs_.resize(ix(b), c_);
  for (std::size_t i = 0; i < b; ++i) {
    const std::size_t last_i = last_place_[i];
    for (std::size_t j = i; j < b; ++j) {
      const std::size_t last_j = last_place_[j];
      double g = 0.0;
      if (last_i == kResampled || last_j == kResampled || last_i > last_j) {
        // Velocity bells sorted by onset stop overlapping once one starts after the other ends.
        g = dot(cols_[i], cols_[j]);
      } else {
        g = i == j ? gram_diagonal_last_[last_i] : gram_last_(ix(last_i), ix(last_j));
      }
      gram_(ix(i), ix(j)) = g;
      gram_(ix(j), ix(i)) = g;
    }
    gram_diagonal_[i] = gram_(ix(i), ix(i));
    for (int c = 0; c < c_; ++c) rhs_(ix(i), c) = cols_[i].y_dot[static_cast<std::size_t>(c)];
  }
  // A pulse that left the window has an empty column; the ridge keeps its coefficient at zero.
  const double ridge = 1e-10 * (b > 0 ? gram_.diagonal().maxCoeff() : 0.0) + 1e-300;
  gram_.diagonal().array() += ridge;  // only its factorisation is kept
  // A plain Cholesky, kept for refine's step; the pivoting LDLT only where a pivot fails (columns
  // so nearly collinear that rounding outweighs the ridge).
  gram_chol_ = gram_;
  gram_chol_end_.resize(b);
  gram_is_cholesky_ = b > 0 && cholesky(gram_chol_.data(), b, gram_chol_end_.data());
  coef_ = rhs_;
  if (gram_is_cholesky_) {
    const std::size_t* end = gram_chol_end_.data();
    forward(gram_chol_.data(), end, b, coef_.data(), static_cast<std::size_t>(c_));
    for (int c = 0; c < c_; ++c) backward(gram_chol_.data(), end, b, coef_.col(c).data());
  } else if (b > 0) {
    gram_ldlt_.compute(gram_);
    coef_ = gram_ldlt_.solve(rhs_);
  }
  for (std::size_t i = 0; i < pulses.size(); ++i) {
    for (int c = 0; c < c_; ++c) pulses[i].coef[static_cast<std::size_t>(c)] = coef_(ix(i), c);
  }
  constant_ = {};
  if (config_.constant_term) {
    for (int c = 0; c < c_; ++c) constant_[static_cast<std::size_t>(c)] = coef_(ix(b - 1), c);
  }
  // At the least-squares solution |y - X a|^2 = |y|^2 - a . X'y.
  return std::max(0.0, y_energy_ - (coef_.array() * rhs_.array()).sum());
}

double PulseFit::solve(std::vector<Pulse>& pulses) {
  sample(pulses);
  return solve_sampled(pulses);
}

std::vector<double> PulseFit::residual() const {
  const auto c = static_cast<std::size_t>(c_);
  std::vector<double> r = y_;
  std::vector<double> tails((n_ + 1) * c, 0.0);  // difference array of the constant tails
  for (std::size_t k = 0; k < cols_.size(); ++k) {
    const Column& a = cols_[k];
    for (std::size_t i = 0; i < a.value.size(); ++i) {
      for (std::size_t ch = 0; ch < c; ++ch) {
        r[(a.lo + i) * c + ch] -= a.value[i] * coef_(ix(k), ix(ch));
      }
    }
    if (a.tail != 0.0) {
      for (std::size_t ch = 0; ch < c; ++ch)
        tails[a.end() * c + ch] += a.tail * coef_(ix(k), ix(ch));
    }
  }
  for (std::size_t ch = 0; ch < c; ++ch) {
    double run = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      run += tails[i * c + ch];
      r[i * c + ch] -= run;
    }
  }
  return r;
}

void PulseFit::project(std::vector<Pulse>& p) const {
  const double gap = config_.min_spacing_s;
  for (Pulse& q : p) {
    q.duration_s = std::clamp(q.duration_s, config_.min_duration_s, config_.max_duration_s);
    q.onset_s = std::clamp(q.onset_s, q.onset_min_s, q.onset_max_s);
  }
  // Pulses may pass each other (a fixed order traps the search in local minima); only their
  // onsets keep the minimum spacing, in the order they now have.
  std::sort(p.begin(), p.end(),
            [](const Pulse& a, const Pulse& b) { return a.onset_s < b.onset_s; });
  for (std::size_t k = 1; k < p.size(); ++k) {
    p[k].onset_s = std::max(p[k].onset_s, p[k - 1].onset_s + gap);
  }
  for (std::size_t k = p.size(); k-- > 1;) {
    p[k - 1].onset_s = std::min(p[k - 1].onset_s, p[k].onset_s - gap);
  }
  for (Pulse& q : p) q.onset_s = std::clamp(q.onset_s, q.onset_min_s, q.onset_max_s);
}

double PulseFit::refine(std::vector<Pulse>& pulses, double free_from_s, double free_to_s) {
  project(pulses);
  double sse = solve(pulses);
  double mu = 1e-3;
  double nu = 2.0;  // the damping's growth on the next rejected step (Nielsen's rule)
  bool state_is_current = true;
  for (int iter = 0; iter < config_.max_iterations; ++iter) {
    std::vector<std::size_t>& free = lm_.free;  // pulses whose timings move, in onset order
    free.clear();
    for (std::size_t j = 0; j < pulses.size(); ++j) {
      if (pulses[j].onset_s <= free_to_s &&
          pulses[j].onset_s + pulses[j].duration_s >= free_from_s) {
        free.push_back(j);
      }
    }
    const std::size_t k = free.size();
    if (k == 0) break;
    for (std::size_t j : free) sample_derivatives(cols_[j]);
    const std::size_t b = cols_.size();
    const auto np = ix(2 * k);
    // The step's matrices are kept between iterations: same sizes, no allocation.
    Eigen::MatrixXd& h = lm_.h;
    Eigen::MatrixXd& q = lm_.q;
    Eigen::MatrixXd& gy = lm_.gy;
    h.resize(ix(b), np);
    q.resize(np, np);
    gy.resize(np, c_);
    // Derivative products at the current timings (cols_ and coef_ belong to them).
    q.setZero();
    for (std::size_t j = 0; j < k; ++j) {
      const Column& g = cols_[free[j]];
      const std::vector<double>* gj[2] = {&g.d_onset, &g.d_duration};
      for (std::size_t i = 0; i < b; ++i) {
        const auto [on, dur] = dot_derivatives(cols_[i], g);
        h(ix(i), ix(2 * j)) = on;
        h(ix(i), ix(2 * j) + 1) = dur;
      }
      for (int u = 0; u < 2; ++u) {
        const Eigen::Index pj = ix(2 * j) + u;
        for (std::size_t i = j; i < k; ++i) {
          const Column& o = cols_[free[i]];
          if (o.dlo >= g.dlo + g.d_onset.size()) break;  // sorted: later pulses start later
          const std::vector<double>* gi[2] = {&o.d_onset, &o.d_duration};
          for (int w = 0; w < 2; ++w) {
            const std::size_t lo = std::max(g.dlo, o.dlo);
            const std::size_t hi = std::min(g.dlo + gj[u]->size(), o.dlo + gi[w]->size());
            const double v = dot_over(*gj[u], g.dlo, *gi[w], o.dlo, lo, hi);
            q(pj, ix(2 * i) + w) = v;
            q(ix(2 * i) + w, pj) = v;
          }
        }
      }
      const auto c = static_cast<std::size_t>(c_);
      const double* y = y_.data() + g.dlo * c;
      const double *d0 = g.d_onset.data(), *d1 = g.d_duration.data();
      const std::size_t m = g.d_onset.size();
      const Eigen::Index pj = ix(2 * j);
      if (c == 3) {  // both derivatives in one pass: six independent sums, in registers
        double v0 = 0.0, v1 = 0.0, v2 = 0.0, w0 = 0.0, w1 = 0.0, w2 = 0.0;
        for (std::size_t s = 0; s < m; ++s) {
          v0 += d0[s] * y[3 * s];
          v1 += d0[s] * y[3 * s + 1];
          v2 += d0[s] * y[3 * s + 2];
          w0 += d1[s] * y[3 * s];
          w1 += d1[s] * y[3 * s + 1];
          w2 += d1[s] * y[3 * s + 2];
        }
        gy(pj, 0) = v0;
        gy(pj, 1) = v1;
        gy(pj, 2) = v2;
        gy(pj + 1, 0) = w0;
        gy(pj + 1, 1) = w1;
        gy(pj + 1, 2) = w2;
      } else {
        for (std::size_t ch = 0; ch < c; ++ch) {
          double v = 0.0, w = 0.0;
          for (std::size_t s = 0; s < m; ++s) {
            v += d0[s] * y[s * c + ch];
            w += d1[s] * y[s * c + ch];
          }
          gy(pj, ix(ch)) = v;
          gy(pj + 1, ix(ch)) = w;
        }
      }
    }
    // Kaufman's Jacobian J_j = -P_perp g_j a_k': J'J = (Q - H' G^-1 H) .* (a_k . a_l), and since
    // the residual is orthogonal to the columns, J'r_j = -a_k . (g_j' y - H_j' coef).
    // The products below are plain loops over contiguous columns: at these sizes (tens of rows)
    // a general matrix product's packing and blocking cost more than the arithmetic.
    Eigen::MatrixXd& jtj = lm_.jtj;
    if (gram_is_cholesky_) {  // H' G^-1 H = W'W with W = L^-1 H
      Eigen::MatrixXd& w = lm_.w;
      w = h;
      forward(gram_chol_.data(), gram_chol_end_.data(), b, w.data(), static_cast<std::size_t>(np));
      jtj.resize(np, np);
      for (Eigen::Index i = 0; i < np; ++i) {
        for (Eigen::Index j = 0; j <= i; ++j) {
          jtj(i, j) = jtj(j, i) = q(i, j) - dot_n(w.col(i).data(), w.col(j).data(), b);
        }
      }
    } else {
      jtj = q - h.transpose() * gram_ldlt_.solve(h);
    }
    Eigen::VectorXd& jtr = lm_.jtr;
    jtr.resize(np);
    const auto row = [&](Eigen::Index i) {
      return coef_.row(ix(free[static_cast<std::size_t>(i / 2)]));
    };
    // g_j' r for each derivative and channel: g_j' y - H_j' coef.
    const auto gr = [&](Eigen::Index i, int c) {
      return gy(i, c) - dot_n(h.col(i).data(), coef_.col(c).data(), b);
    };
    Eigen::MatrixXd& ab = lm_.ab;  // a_k . a_l, once per pair of pulses
    ab.resize(ix(k), ix(k));
    for (Eigen::Index i = 0; i < ix(k); ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) ab(i, j) = ab(j, i) = row(2 * i).dot(row(2 * j));
    }
    for (Eigen::Index i = 0; i < np; ++i) {
      double r = 0.0;
      for (int c = 0; c < c_; ++c) r += row(i)(c) * gr(i, c);
      jtr(i) = -r;
      for (Eigen::Index j = 0; j < np; ++j) jtj(i, j) *= ab(i / 2, j / 2);
    }
    std::vector<Pulse>& current = lm_.current;
    current = pulses;
    bool accepted = false;
    double step = 0.0;
    // Marquardt's scaling D of the damping: J'J's diagonal, floored.
    const double floor = 1e-12 * (1.0 + jtj.diagonal().maxCoeff());
    Eigen::VectorXd& scale = lm_.scale;
    scale = jtj.diagonal().cwiseMax(floor);
    Eigen::MatrixXd& aug = lm_.aug;
    lm_.aug_end.resize(static_cast<std::size_t>(np));
    const auto damped = [&] {  // J'J + mu D into aug
      aug = jtj;
      aug.diagonal() += mu * scale;
    };
    while (mu < 1e10) {
      damped();
      Eigen::VectorXd& delta = lm_.delta;
      delta = -jtr;
      // The damped system is positive definite: a plain Cholesky, where the pivoting LDLT of a
      // general library costs several times as much on these few rows.
      std::size_t* end = lm_.aug_end.data();
      if (cholesky(aug.data(), static_cast<std::size_t>(np), end)) {
        forward(aug.data(), end, static_cast<std::size_t>(np), delta.data(), 1);
        backward(aug.data(), end, static_cast<std::size_t>(np), delta.data());
      } else {
        damped();  // the failed factorisation spoilt it
        lm_.aug_ldlt.compute(aug);
        delta = lm_.aug_ldlt.solve(-jtr);
      }
      std::vector<Pulse>& trial = lm_.trial;
      trial = current;
      for (std::size_t j = 0; j < k; ++j) {
        trial[free[j]].onset_s += delta(ix(2 * j));
        trial[free[j]].duration_s += delta(ix(2 * j + 1));
      }
      project(trial);
      step = delta.cwiseAbs().maxCoeff();
      // The reduction the step's linear model predicts, (J d)'(J d) + 2 mu d'D d > 0.
      double predicted = 0.0;
      for (Eigen::Index i = 0; i < np; ++i) {
        predicted -= delta(i) * jtr(i);
        predicted += mu * scale(i) * delta(i) * delta(i);
      }
      const double trial_sse = solve(trial);
      state_is_current = false;
      if (trial_sse < sse) {
        const double gain = sse - trial_sse;
        pulses = trial;
        sse = trial_sse;
        state_is_current = true;
        const double rho = predicted > 0.0 ? gain / predicted : 1.0;
        mu = std::max(mu * std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)), 1e-9);
        nu = 2.0;
        accepted = true;
        if (gain <= 1e-7 * sse || gain <= config_.converged_gain) step = 0.0;  // converged
        break;
      }
      mu *= nu;
      nu *= 2.0;
      if (step < 1e-7) break;
    }
    if (!accepted || step < 1e-7) break;
  }
  if (!state_is_current) sse = solve(pulses);
  return sse;
}

double PulseFit::cancellation() const {
  if (config_.basis != PulseBasis::Velocity) return 0.0;
  const auto c = static_cast<std::size_t>(c_);
  std::vector<double>& sum_abs = scratch_abs_;  // kept between calls: no allocation per trial
  std::vector<double>& sum_vec = scratch_vec_;
  sum_abs.assign(n_, 0.0);
  sum_vec.assign(n_ * c, 0.0);
  for (std::size_t k = 0; k < cols_.size(); ++k) {
    const double mag = coef_.row(ix(k)).norm();
    const Column& a = cols_[k];
    const double* value = a.value.data();
    const std::size_t m = a.value.size();
    for (std::size_t s = 0; s < m; ++s) sum_abs[a.lo + s] += mag * value[s];
    if (c == 3) {
      const double c0 = coef_(ix(k), 0), c1 = coef_(ix(k), 1), c2 = coef_(ix(k), 2);
      double* v = sum_vec.data() + a.lo * 3;
      for (std::size_t s = 0; s < m; ++s) {
        v[3 * s] += c0 * value[s];
        v[3 * s + 1] += c1 * value[s];
        v[3 * s + 2] += c2 * value[s];
      }
      continue;
    }
    for (std::size_t s = 0; s < m; ++s) {
      for (std::size_t ch = 0; ch < c; ++ch) {
        sum_vec[(a.lo + s) * c + ch] += coef_(ix(k), ix(ch)) * value[s];
      }
    }
  }
  double total = 0.0;
  if (c == 3) {  // the channels unrolled: the square roots then vectorise
    const double* v = sum_vec.data();
    for (std::size_t i = 0; i < n_; ++i) {
      const double v2 =
          v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2];
      const double excess = sum_abs[i] - std::sqrt(v2);
      total += excess * excess;
    }
    return total;
  }
  for (std::size_t i = 0; i < n_; ++i) {
    double v2 = 0.0;
    for (std::size_t ch = 0; ch < c; ++ch) v2 += sum_vec[i * c + ch] * sum_vec[i * c + ch];
    const double excess = sum_abs[i] - std::sqrt(v2);
    total += excess * excess;
  }
  return total;
}

}  // namespace chaserig::fitting
