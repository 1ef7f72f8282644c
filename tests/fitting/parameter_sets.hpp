// Parameter sets of the generative model the recovery tests and benchmark use: the paper's and
// three others, each chosen so every parameter is identifiable from a 10-minute session.
#pragma once

#include <string>
#include <vector>

#include "fitting/model_params.hpp"

namespace chaserig::fitting::synthetic {

// A subject given as the paper's table gives one: t_reaction, a, b, eps_reach (s, s/m, s, s) and
// eps_target's h, c, d (-, m, m).
inline ModelParams model_params(double t_reaction, double a, double b, double eps_reach, double h,
                                double c, double d) {
  ModelParams m;
  m.t_reaction_s = t_reaction;
  m.reach_a_s_per_m = a;
  m.reach_b_s = b;
  m.eps_reach_s = eps_reach;
  m.eps_target_h = h;
  m.eps_target_c_m = c;
  m.eps_target_d_m = d;
  return m;
}

struct NamedParams {
  std::string name;
  ModelParams params;
};

// d lies inside the distances that occur, on both sides of it there are reaches (the corrections
// give the near ones), and b - eps_reach stays above the minimum reach duration.
inline std::vector<NamedParams> recovery_parameter_sets() {
  std::vector<NamedParams> sets;
  sets.push_back({"paper", ModelParams{}});
  ModelParams fast;  // quick, precise: a small jump at d
  fast.t_reaction_s = 0.20;
  fast.reach_a_s_per_m = 0.6;
  fast.reach_b_s = 0.25;
  fast.eps_reach_s = 0.08;
  fast.eps_target_h = 0.3;
  fast.eps_target_c_m = 0.03;
  fast.eps_target_d_m = 0.04;
  sets.push_back({"fast-precise", fast});
  ModelParams slow;  // slow, sloppy: big misses, many corrections, d beyond c
  slow.t_reaction_s = 0.25;
  slow.reach_a_s_per_m = 0.3;
  slow.reach_b_s = 0.45;
  slow.eps_reach_s = 0.2;
  slow.eps_target_h = 0.6;
  slow.eps_target_c_m = 0.07;
  slow.eps_target_d_m = 0.08;
  sets.push_back({"slow-sloppy", slow});
  ModelParams drop;  // eps_target falls at d (h d > c)
  drop.t_reaction_s = 0.12;
  drop.reach_a_s_per_m = 0.5;
  drop.reach_b_s = 0.3;
  drop.eps_reach_s = 0.1;
  drop.eps_target_h = 1.0;
  drop.eps_target_c_m = 0.03;
  drop.eps_target_d_m = 0.05;
  sets.push_back({"falling-jitter", drop});
  return sets;
}

}  // namespace chaserig::fitting::synthetic
