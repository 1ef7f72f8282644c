// Bootstrap intervals of the model fit: deterministic for a seed, ordered around the estimate,
// and holding the simulated subject's true parameters where the estimator is unbiased.
#include "fitting/model_bootstrap.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

TEST(ModelBootstrap, SeededIntervalsHoldTheTruth) {
  const ModelParams truth;
  const auto session = synthetic::simulate_session(truth, 4, {.duration_s = 300.0});
  const SubjectFeatures f = pooled_features({{session.submovements, session.stimuli}});
  const ModelBootstrap a = bootstrap_model(f, {}, 30, 9);
  const ModelBootstrap b = bootstrap_model(f, {}, 30, 9);
  EXPECT_EQ(model_bootstrap_to_json(a).dump(), model_bootstrap_to_json(b).dump());
  EXPECT_NE(model_bootstrap_to_json(a).dump(),
            model_bootstrap_to_json(bootstrap_model(f, {}, 30, 10)).dump());
  const std::map<std::string, double> expected = {
      {"t_reaction", truth.t_reaction_s},    {"reach.a", truth.reach_a_s_per_m},
      {"reach.b", truth.reach_b_s},          {"eps_reach", truth.eps_reach_s},
      {"eps_target.h", truth.eps_target_h},  {"eps_target.c", truth.eps_target_c_m},
      {"eps_target.d", truth.eps_target_d_m}};
  ASSERT_EQ(a.parameters.size(), 8u);
  int held = 0;
  for (const ParameterInterval& p : a.parameters) {
    EXPECT_LE(p.low, p.estimate) << p.name;
    EXPECT_GE(p.high, p.estimate) << p.name;
    EXPECT_GE(p.se, 0.0) << p.name;
    if (const auto t = expected.find(p.name); t != expected.end()) {
      // t_reaction is exact in the simulator (a constant): its interval may be a point.
      held += p.low - 1e-9 <= t->second && t->second <= p.high + 1e-9;
    }
  }
  // 95 % intervals: all 5 hold the truth with probability ~0.77 if independent; one may miss.
  EXPECT_GE(held, 4);
  EXPECT_THROW(bootstrap_model(f, {}, 1, 9), std::invalid_argument);
}

}  // namespace
}  // namespace chaserig::fitting
