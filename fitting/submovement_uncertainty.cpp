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
    // Parameters: per local pulse (onset, duration, ax, ay, az), then the offset (cx, cy, cz).
    const auto np = static_cast<Eigen::Index>(5 * local.size() + 3);
    Eigen::MatrixXd info = Eigen::MatrixXd::Zero(np, np);
    const auto n = static_cast<double>(hi - lo);
    const auto c0 = static_cast<Eigen::Index>(5 * local.size());
    for (std::size_t a = 0; a < local.size(); ++a) {
      const Vec3& da = subs[local[a]].displacement_m;
      const auto ia = static_cast<Eigen::Index>(5 * a);
      for (std::size_t b = a; b < local.size(); ++b) {
        const Vec3& db = subs[local[b]].displacement_m;
        const auto ib = static_cast<Eigen::Index>(5 * b);
        const double aa = dot(da, db);
        const auto [uu, uw, wu, ww, pp, up, wp, pu, pw] = products(sh[a], sh[b]);
        info(ia, ib) = aa * uu;
        info(ia, ib + 1) = aa * uw;
        info(ia + 1, ib) = aa * wu;
        info(ia + 1, ib + 1) = aa * ww;
        for (int c = 0; c < 3; ++c) {
          info(ia + 2 + c, ib + 2 + c) = pp;
          info(ia, ib + 2 + c) = -da[static_cast<std::size_t>(c)] * up;
          info(ia + 1, ib + 2 + c) = -da[static_cast<std::size_t>(c)] * wp;
          info(ia + 2 + c, ib) = -db[static_cast<std::size_t>(c)] * pu;
          info(ia + 2 + c, ib + 1) = -db[static_cast<std::size_t>(c)] * pw;
        }
      }
      const double su = sum(sh[a].u), sw = sum(sh[a].w), sp = sum(sh[a].p);
      for (int c = 0; c < 3; ++c) {
        info(ia, c0 + c) = -da[static_cast<std::size_t>(c)] * su;
        info(ia + 1, c0 + c) = -da[static_cast<std::size_t>(c)] * sw;
        info(ia + 2 + c, c0 + c) = sp;
      }
    }
    for (int c = 0; c < 3; ++c) info(c0 + c, c0 + c) = n;
    info = info.selfadjointView<Eigen::Upper>();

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
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(info);
    const auto self = static_cast<Eigen::Index>(
        5 * static_cast<std::size_t>(std::find(local.begin(), local.end(), k) - local.begin()));
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(np, 5);
    for (int q = 0; q < 5; ++q) unit(self + q, q) = 1.0;
    const Eigen::MatrixXd cov = ldlt.solve(unit).middleRows(self, 5);  // (J'J)^-1, this pulse
    const Vec3& a = subs[k].displacement_m;
    const double amp = norm(a);
    Eigen::Vector3d g(a[0], a[1], a[2]);
    if (amp > 0.0) g /= amp;
    const double var_amp = g.dot(cov.block(2, 2, 3, 3) * g);
    const bool ok = ldlt.info() == Eigen::Success && cov(0, 0) > 0.0 && cov(1, 1) > 0.0 &&
                    var_amp > 0.0 && std::isfinite(cov.sum());
    out[k] = ok ? StandardErrors{sigma * std::sqrt(cov(0, 0)), sigma * std::sqrt(cov(1, 1)),
                                 sigma * std::sqrt(var_amp)}
                : StandardErrors{kInf, kInf, kInf};
  }
  return out;
}

}  // namespace chaserig::fitting
