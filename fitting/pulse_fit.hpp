// The shared fitting machinery of both decomposition methods: a signal on a uniform grid fitted by
// a sum of minimum-jerk pulses, timings by bounded Levenberg-Marquardt, coefficients projected out.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <utility>
#include <vector>

namespace chaserig::fitting {

// What each pulse contributes to the fitted signal: its velocity bell (area 1, so a coefficient
// is a displacement or a speed-pulse area) or its position step 0 -> 1 (for fits to positions).
enum class PulseBasis { Velocity, Position };

struct Pulse {
  double onset_s = 0.0;
  double duration_s = 0.0;
  double onset_min_s = -1e300;  // box bounds of this pulse's onset
  double onset_max_s = 1e300;
  std::array<double, 3> coef{};  // per channel; solved, never an input
};

struct PulseFitConfig {
  PulseBasis basis = PulseBasis::Velocity;
  int channels = 3;            // 1..3 channels share the timings (x, y, z or speed alone)
  bool constant_term = false;  // a per-channel offset column (the start position)
  double min_duration_s = 0.1;
  double max_duration_s = 1.5;
  double min_spacing_s = 0.02;  // onsets of consecutive pulses differ by at least this
  int max_iterations = 40;
  // A refinement also stops when an accepted step lowers the sum of squares by no more than this
  // (absolute; 0: only the relative 1e-7 test): steps far below what a pulse must gain to be kept
  // decide nothing.
  double converged_gain = 0.0;
};

// Variable projection (Golub-Pereyra, with Kaufman's Jacobian): for given timings the
// coefficients are the linear least-squares solution, so the nonlinear search runs over onsets and
// durations only. All inner products run over the pulses' supports, so the cost grows with the
// number of overlapping pulses, not with the window length times the pulse count.
class PulseFit {
 public:
  // y holds n samples of `config.channels` values, sample-major; sample i is at t0_s + i * dt_s.
  PulseFit(double t0_s, double dt_s, std::vector<double> y, const PulseFitConfig& config);

  // Coefficients for the pulses' current timings; returns the sum of squared residuals.
  double solve(std::vector<Pulse>& pulses);
  // Refines timings within bounds (pulses are sorted by onset first); returns the final sum.
  // Only pulses overlapping [free_from_s, free_to_s] move (all coefficients are re-solved), so a
  // greedy step can refine the neighbourhood of a new pulse at a cost independent of the window.
  double refine(std::vector<Pulse>& pulses, double free_from_s = -1e300, double free_to_s = 1e300);

  // Of the last solve or refine: residual (sample-major), the constant term, and the path speed
  // the pulses travel beyond the signal's: sum over samples of (sum_k |v_k| - |sum_k v_k|)^2.
  std::vector<double> residual() const;
  std::array<double, 3> constant() const { return constant_; }
  double cancellation() const;

  std::size_t size() const { return n_; }
  double time_at(std::size_t i) const { return t0_s_ + static_cast<double>(i) * dt_s_; }
  double dt_s() const { return dt_s_; }
  const PulseFitConfig& config() const { return config_; }

 private:
  // One basis column on the grid: explicit values on [lo, lo + value.size()), then `tail` (0, or 1
  // for a finished position step) up to the end; derivatives only where the pulse moves.
  struct Column {
    std::size_t lo = 0;
    std::vector<double> value;
    std::vector<double> prefix;  // prefix[i] = value[0] + ... + value[i - 1]
    double tail = 0.0;
    std::size_t end() const { return lo + value.size(); }
    std::size_t dlo = 0;
    std::vector<double> d_onset, d_duration;  // filled on demand: a rejected trial needs none
    // Prefix sums of the two (position steps, or beside a constant column): a finished step's
    // or the constant's product with a derivative is the derivative's sum past the step's end.
    std::vector<double> d_onset_prefix, d_duration_prefix;
    bool has_derivatives = false;
    std::array<double, 3> y_dot{};            // value . y per channel (y never changes)
    double onset_s = 0.0, duration_s = -1.0;  // the timing sampled (to skip resampling)
  };
  // Columns are found again by timing, not by place: a pulse inserted or removed shifts the
  // others' places but not their samples.
  void sample(const std::vector<Pulse>& pulses);
  void sample_column(Column& col, double onset_s, double duration_s) const;
  void sample_derivatives(Column& col) const;
  double solve_sampled(std::vector<Pulse>& pulses);
  void project(std::vector<Pulse>& pulses) const;
  double dot(const Column& a, const Column& b) const;
  // a's products with both timing derivatives of g (sampled).
  std::pair<double, double> dot_derivatives(const Column& a, const Column& g) const;
  double dot_y(const Column& a, int channel) const;

  double t0_s_, dt_s_;
  std::size_t n_;
  int c_;
  std::vector<double> y_;
  std::vector<double> y_prefix_;  // per channel, sample-major: sums of y over [0, i)
  double y_energy_ = 0.0;
  PulseFitConfig config_;
  std::vector<Column> cols_;   // the pulses, then the constant column if any
  std::vector<Column> spare_;  // the last sample's columns, reused where a timing recurs
  Eigen::MatrixXd gram_;
  // The last solve's Gram matrix (its diagonal before the ridge apart) and, per column of this
  // one, its place there or kResampled: products of kept columns are taken from it.
  static constexpr std::size_t kResampled = static_cast<std::size_t>(-1);
  Eigen::MatrixXd gram_last_;
  std::vector<double> gram_diagonal_, gram_diagonal_last_;
  std::vector<std::size_t> last_place_;
  std::vector<std::size_t> unmatched_;  // sample()'s pulses to sample afresh (kept: no allocation)
  Eigen::MatrixXd rhs_;
  Eigen::MatrixXd coef_;  // one row per column, one column per channel
  Eigen::LDLT<Eigen::MatrixXd> gram_ldlt_;
  Eigen::MatrixXd gram_chol_;  // the last solve's Cholesky factor L of gram_ (lower), if any
  std::vector<std::size_t> gram_chol_end_;  // per column of L, one past its last non-zero row
  bool gram_is_cholesky_ = false;           // else gram_ldlt_ holds its factorisation
  std::array<double, 3> constant_{};
  // refine's working storage, kept so that its iterations and trial steps do not allocate.
  struct Workspace {
    std::vector<std::size_t> free;
    std::vector<std::size_t> aug_end;  // the damped system's band (see gram_chol_end_)
    Eigen::MatrixXd h, q, gy, w, jtj, ab, aug;
    Eigen::VectorXd jtr, delta, scale;
    Eigen::LDLT<Eigen::MatrixXd> aug_ldlt;
    std::vector<Pulse> current, trial;
  };
  Workspace lm_;
  mutable std::vector<double> scratch_abs_, scratch_vec_;  // cancellation()'s sums per sample
};

}  // namespace chaserig::fitting
