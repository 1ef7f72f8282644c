// The Fisher information of the position model, per submovement over its neighbourhood, built
// from scalar products of each pulse's step, velocity and duration-derivative shapes.
#include "fitting/submovement_uncertainty.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fitting/min_jerk.hpp"

namespace chaserig::fitting {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// On samples lo..hi: P (the step), U = dP/dt and W = tau U; d x / d onset = -a U and
// d x / d duration = -a W.
struct Shapes {
  std::vector<double> p, u, w;
};

Shapes shapes(const Segment& seg, std::size_t lo, std::size_t hi, const Submovement& m) {
  Shapes s;
  s.p.reserve(hi - lo);
  s.u.reserve(hi - lo);
  s.w.reserve(hi - lo);
  for (std::size_t i = lo; i < hi; ++i) {
    const double tau = (seg.time_at(i) - m.onset_s) / m.duration_s;
    const double u = min_jerk_velocity_shape(tau) / m.duration_s;
    s.p.push_back(min_jerk_position_shape(tau));
    s.u.push_back(u);
    s.w.push_back(tau > 0.0 && tau < 1.0 ? tau * u : 0.0);
  }
  return s;
}

// The nine products of two pulses' shapes in one pass: nine independent sums, where one at a
// time waits on each addition (each sum still runs in sample order).
struct ShapeProducts {
  double uu = 0.0, uw = 0.0, wu = 0.0, ww = 0.0, pp = 0.0, up = 0.0, wp = 0.0, pu = 0.0, pw = 0.0;
};

ShapeProducts products(const Shapes& a, const Shapes& b) {
  ShapeProducts r;
  for (std::size_t i = 0; i < a.p.size(); ++i) {
    r.uu += a.u[i] * b.u[i];
    r.uw += a.u[i] * b.w[i];
    r.wu += a.w[i] * b.u[i];
    r.ww += a.w[i] * b.w[i];
    r.pp += a.p[i] * b.p[i];
    r.up += a.u[i] * b.p[i];
    r.wp += a.w[i] * b.p[i];
    r.pu += a.p[i] * b.u[i];
    r.pw += a.p[i] * b.w[i];
  }
  return r;
}

double sum(const std::vector<double>& a) {
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

}  // namespace

std::vector<StandardErrors> standard_errors(const Segment& seg,
                                            const std::vector<Submovement>& subs, double sigma_m,
                                            bool from_residual, double pad_s) {
  std::vector<StandardErrors> out(subs.size());
  const auto first_at = [&](double t) {  // the first sample at or after t
    const double x = std::ceil((t - seg.t0_s) / seg.dt_s);
    return static_cast<std::size_t>(std::clamp(x, 0.0, static_cast<double>(seg.size())));
  };
  // By onset, so each submovement's neighbours are found in the few whose onsets lie within the
  // longest duration of its span (a scan of all of them made an hour's session quadratic).
  std::vector<std::size_t> by_onset(subs.size());
  double longest = 0.0;
  for (std::size_t j = 0; j < subs.size(); ++j) {
    by_onset[j] = j;
    longest = std::max(longest, subs[j].duration_s);
  }
  std::stable_sort(by_onset.begin(), by_onset.end(),
                   [&](std::size_t a, std::size_t b) { return subs[a].onset_s < subs[b].onset_s; });
  std::vector<std::size_t> local;  // the submovements moving inside [from, to], in input order
  for (std::size_t k = 0; k < subs.size(); ++k) {
    const double from = subs[k].onset_s - pad_s, to = subs[k].end_s() + pad_s;
    const std::size_t lo = first_at(from), hi = first_at(to);
    local.clear();
    auto near = std::lower_bound(by_onset.begin(), by_onset.end(), from - 2.0 * longest,
                                 [&](std::size_t i, double t) { return subs[i].onset_s < t; });
    for (; near != by_onset.end() && subs[*near].onset_s < to; ++near) {
      if (subs[*near].end_s() > from) local.push_back(*near);
    }
    std::sort(local.begin(), local.end());
    if (hi <= lo + 8) {
      out[k] = {kInf, kInf, kInf};
      continue;
    }
    std::vector<Shapes> sh;
    for (std::size_t j : local) sh.push_back(shapes(seg, lo, hi, subs[j]));
    // The displacements and the offset enter the positions linearly, each axis alike: their
    // information is I3 (x) P, P over the L local steps and the constant. They are projected out
    // (the Schur complement S of that block), so the factorisations are of L + 1 and 2 L rows
    // instead of 5 L + 3: S = T - (M P^-1 M') .* (d_a . d_b), T the timings' information, M the
    // products of the timing derivatives' shapes with the steps.
    const std::size_t L = local.size();
    const auto ix = [](std::size_t i) { return static_cast<Eigen::Index>(i); };
    Eigen::MatrixXd p(ix(L + 1), ix(L + 1)), m(ix(2 * L), ix(L + 1)), t(ix(2 * L), ix(2 * L));
    for (std::size_t a = 0; a < L; ++a) {
      const Vec3& da = subs[local[a]].displacement_m;
      for (std::size_t b = a; b < L; ++b) {
        const double d = dot(da, subs[local[b]].displacement_m);
        const auto [uu, uw, wu, ww, pp, up, wp, pu, pw] = products(sh[a], sh[b]);
        p(ix(a), ix(b)) = p(ix(b), ix(a)) = pp;
        m(ix(2 * a), ix(b)) = up;
        m(ix(2 * a + 1), ix(b)) = wp;
        m(ix(2 * b), ix(a)) = pu;
        m(ix(2 * b + 1), ix(a)) = pw;
        const double g[2][2] = {{uu, uw}, {wu, ww}};
        for (std::size_t x = 0; x < 2; ++x) {
          for (std::size_t y = 0; y < 2; ++y) {
            t(ix(2 * a + x), ix(2 * b + y)) = t(ix(2 * b + y), ix(2 * a + x)) = d * g[x][y];
          }
        }
      }
      p(ix(a), ix(L)) = p(ix(L), ix(a)) = sum(sh[a].p);
      m(ix(2 * a), ix(L)) = sum(sh[a].u);
      m(ix(2 * a + 1), ix(L)) = sum(sh[a].w);
    }
    p(ix(L), ix(L)) = static_cast<double>(hi - lo);
    const auto n = static_cast<double>(hi - lo);
    const auto np = static_cast<Eigen::Index>(5 * L + 3);
    double sigma = sigma_m;
    if (from_residual) {  // the positions' misfit over the span, per axis
      double rss = 0.0;
      Vec3 mean{};
      std::vector<Vec3> r(hi - lo);
      for (std::size_t i = lo; i < hi; ++i) {
        Vec3 x = seg.position_m[i];
        for (std::size_t j = 0; j < local.size(); ++j) {
          x = x - sh[j].p[i - lo] * subs[local[j]].displacement_m;
        }
        r[i - lo] = x;
        mean = mean + (1.0 / n) * x;
      }
      for (const Vec3& x : r) rss += std::pow(norm(x - mean), 2);
      const double dof = 3.0 * n - static_cast<double>(np);
      if (dof > 0.0) sigma = std::max(sigma, std::sqrt(rss / dof));
    }
    const Eigen::LDLT<Eigen::MatrixXd> p_ldlt(p);
    const Eigen::MatrixXd p_inv_mt = p_ldlt.solve(m.transpose());  // P^-1 M'
    const Eigen::MatrixXd projected = m * p_inv_mt;                // M P^-1 M'
    Eigen::MatrixXd schur = t;
    for (std::size_t i = 0; i < 2 * L; ++i) {
      for (std::size_t j = 0; j < 2 * L; ++j) {
        schur(ix(i), ix(j)) -= projected(ix(i), ix(j)) * dot(subs[local[i / 2]].displacement_m,
                                                             subs[local[j / 2]].displacement_m);
      }
    }
    const Eigen::LDLT<Eigen::MatrixXd> s_ldlt(schur);
    const auto self =
        static_cast<std::size_t>(std::find(local.begin(), local.end(), k) - local.begin());
    // The timings' covariance is S^-1; the displacements' is P^-1 + P^-1 C' S^-1 C P^-1, C the
    // cross information, so along the unit direction g of this step's displacement the
    // amplitude's variance is P^-1(self, self) |g|^2 + v' S^-1 v, v = (M P^-1 e_self) .* (d . g).
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(ix(2 * L), 2);
    unit(ix(2 * self), 0) = 1.0;
    unit(ix(2 * self + 1), 1) = 1.0;
    const Eigen::MatrixXd timing = s_ldlt.solve(unit);
    const Vec3& a = subs[k].displacement_m;
    const double amp = norm(a);
    const Vec3 g = amp > 0.0 ? a / amp : Vec3{};
    Eigen::VectorXd v = p_inv_mt.row(ix(self)).transpose();
    for (std::size_t q = 0; q < 2 * L; ++q) v(ix(q)) *= dot(subs[local[q / 2]].displacement_m, g);
    const double var_onset = timing(ix(2 * self), 0), var_duration = timing(ix(2 * self + 1), 1);
    const double var_amp =
        p_ldlt.solve(Eigen::VectorXd::Unit(ix(L + 1), ix(self)))(ix(self)) * dot(g, g) +
        v.dot(s_ldlt.solve(v));
    const bool ok = p_ldlt.info() == Eigen::Success && s_ldlt.info() == Eigen::Success &&
                    var_onset > 0.0 && var_duration > 0.0 && var_amp > 0.0 &&
                    std::isfinite(var_onset + var_duration + var_amp);
    out[k] = ok ? StandardErrors{sigma * std::sqrt(var_onset), sigma * std::sqrt(var_duration),
                                 sigma * std::sqrt(var_amp)}
                : StandardErrors{kInf, kInf, kInf};
  }
  return out;
}

}  // namespace chaserig::fitting
