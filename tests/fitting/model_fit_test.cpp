// The model fit: each estimator on samples drawn from its own model, then recovery of every
// parameter from 10-minute generated sessions (several parameter sets, clean and perturbed),
// pooling sessions, the JSON it writes, and clear errors when there is too little to fit.
#include "fitting/model_fit.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "fitting/core/random.hpp"
#include "fitting/correction_threshold_fit.hpp"
#include "parameter_sets.hpp"
#include "synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(ReachLawFit, ExactLineAndUniformSpread) {
  std::vector<double> l, d;
  for (int i = 0; i < 20; ++i) {
    l.push_back(0.05 * i);
    d.push_back(0.4 * l.back() + 0.3);
  }
  ReachLawOptions ls;
  ls.method = ReachLawMethod::kLeastSquares;
  const auto exact = fit_reach_law(l, d, ls);
  EXPECT_NEAR(exact.a_s_per_m, 0.4, 1e-12);
  EXPECT_NEAR(exact.b_s, 0.3, 1e-12);
  EXPECT_NEAR(exact.r2, 1.0, 1e-12);
  EXPECT_NEAR(exact.eps_reach_s, 0.0, 1e-6);
  const auto likely = fit_reach_law(l, d);
  EXPECT_NEAR(likely.a_s_per_m, 0.4, 1e-4);
  EXPECT_NEAR(likely.b_s, 0.3, 1e-4);

  Rng rng(3);
  l.clear();
  d.clear();
  for (int i = 0; i < 5000; ++i) {
    l.push_back(rng.uniform(0, 0.8));
    const double jitter = 0.1 * rng.uniform(-1, 1), measured = rng.normal(0, 0.02);
    d.push_back(0.5 * l.back() + 0.25 + jitter + measured);
  }
  d[0] = 5.0;  // a merged pair or a missed primary: trimmed, not fitted
  ReachLawOptions o;
  o.duration_noise_s = 0.02;
  const auto fit = fit_reach_law(l, d, o);
  EXPECT_NEAR(fit.a_s_per_m, 0.5, 0.01);
  EXPECT_NEAR(fit.b_s, 0.25, 0.005);
  EXPECT_NEAR(fit.eps_reach_s, 0.1, 0.003);  // the noise is removed from the spread
  EXPECT_EQ(fit.n_outliers, 1);
  EXPECT_GT(fit_reach_law(l, d).eps_reach_s, 0.105);  // without removing it, the spread is wider
}

TEST(ReachLawFit, TooFewOrDegenerateReachesAreClearErrors) {
  EXPECT_THAT(
      [] {
        fit_reach_law({0.1, 0.2, 0.3, 0.4}, {0.4, 0.4, 0.5, 0.5});
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("only 4 primary reaches")));
  EXPECT_THAT(
      [] {
        fit_reach_law({0.1, 0.1, 0.1, 0.1, 0.1}, {0.4, 0.4, 0.5, 0.5, 0.4});
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("span less than 1 cm")));
}

TEST(TargetJitterFit, RecoversAJumpAndFallsBackWithFewNearReaches) {
  Rng rng(5);
  const auto u = [&] { return rng.uniform(-1, 1); };
  std::vector<EndpointSample> samples;
  for (int i = 0; i < 3000; ++i) {
    const double l = rng.uniform(0.01, 0.2);
    const double eps = l <= 0.06 ? 0.4 * l : 0.04;
    samples.push_back({l, {eps * u(), eps * u(), eps * u()}});
  }
  const auto fit = fit_target_jitter(samples);
  EXPECT_TRUE(fit.piecewise);
  EXPECT_NEAR(fit.h, 0.4, 0.02);
  EXPECT_NEAR(fit.c_m, 0.04, 0.001);
  EXPECT_NEAR(fit.d_m, 0.06, 0.002);

  auto with_outliers = samples;  // 5 % wrong matches: errors of 10-30 cm, scattered in distance
  for (std::size_t i = 0; i < with_outliers.size(); i += 20) {
    with_outliers[i].error_m = {0.1 + 0.2 * std::abs(u()), -0.15, 0.05};
  }
  const auto robust = fit_target_jitter(with_outliers);
  EXPECT_NEAR(robust.h, 0.4, 0.03);
  EXPECT_NEAR(robust.c_m, 0.04, 0.002);
  EXPECT_NEAR(robust.d_m, 0.06, 0.003);
  EXPECT_GE(robust.n_outliers, 140);

  std::vector<EndpointSample> few(samples.begin(), samples.begin() + 12);
  const auto constant = fit_target_jitter(few);
  EXPECT_FALSE(constant.piecewise);
  EXPECT_NEAR(constant.h * constant.d_m, constant.c_m, 1e-12);               // continuous at d
  std::vector<EndpointSample> one_distance(40, {0.1, {0.01, -0.01, 0.01}});  // nowhere to split
  const auto flat = fit_target_jitter(one_distance);
  EXPECT_FALSE(flat.piecewise);
  EXPECT_NEAR(flat.c_m, std::sqrt(3.0) * 0.01, 1e-12);
  EXPECT_THROW(fit_target_jitter({{0.001, {0, 0, 0}}}), std::runtime_error);
}

TEST(CorrectionThresholdFit, SplitsCorrectedFromUncorrectedMisses) {
  std::vector<MissOutcome> o{{0.002, false}, {0.006, false}, {0.012, true},  // one disagrees
                             {0.03, true},   {0.008, false}, {0.004, true}};
  EXPECT_NEAR(*fit_correction_threshold(o), 0.01, 1e-12);
  EXPECT_FALSE(fit_correction_threshold({{0.01, true}, {0.02, true}}).has_value());
}

// Recovery from one 10-minute session per parameter set (see parameter_sets.hpp for why each
// parameter is identifiable in them): the floor is t_reaction within 10 ms, the rest 10 %.
class ModelRecovery : public ::testing::TestWithParam<synthetic::NamedParams> {
 protected:
  static void expect_recovered(const ModelParams& truth, const ModelFit& fit) {
    const ModelParams& p = fit.params;
    EXPECT_NEAR(p.t_reaction_s, truth.t_reaction_s, 0.010);
    EXPECT_NEAR(p.reach_a_s_per_m, truth.reach_a_s_per_m, 0.1 * truth.reach_a_s_per_m);
    EXPECT_NEAR(p.reach_b_s, truth.reach_b_s, 0.1 * truth.reach_b_s);
    EXPECT_NEAR(p.eps_reach_s, truth.eps_reach_s, 0.1 * truth.eps_reach_s);
    EXPECT_NEAR(p.eps_target_h, truth.eps_target_h, 0.1 * truth.eps_target_h);
    EXPECT_NEAR(p.eps_target_c_m, truth.eps_target_c_m, 0.1 * truth.eps_target_c_m);
    EXPECT_NEAR(p.eps_target_d_m, truth.eps_target_d_m, 0.1 * truth.eps_target_d_m);
    EXPECT_NEAR(p.correction_threshold_m, truth.correction_threshold_m,
                0.2 * truth.correction_threshold_m);
    EXPECT_TRUE(fit.eps_target_piecewise);
    EXPECT_TRUE(fit.warnings.empty()) << fit.warnings.front();
  }
};

TEST_P(ModelRecovery, FromGroundTruthSubmovements) {
  const auto& truth = GetParam().params;
  const auto session = synthetic::simulate_session(truth, 2024);
  const ModelFit fit = fit_model({{session.submovements, session.stimuli}});
  expect_recovered(truth, fit);
  EXPECT_EQ(fit.n_submovements, static_cast<int>(session.submovements.size()));
  EXPECT_EQ(fit.n_stimuli, static_cast<int>(session.stimuli.size()));
  EXPECT_GT(fit.n_corrective, 300);
}

TEST_P(ModelRecovery, FromPerturbedSubmovements) {
  const auto& truth = GetParam().params;
  const auto session = synthetic::simulate_session(truth, 2025);
  // Milder than the benchmark's worst case: 15 % of the small submovements missed.
  synthetic::Perturbation p;
  p.drop_probability = 0.15;
  FitOptions o;
  o.reach.duration_noise_s = p.duration_sd_s * std::sqrt(2.0);  // onset and end both err
  o.target.endpoint_noise_m = p.endpoint_sd_m;
  const auto perturbed = synthetic::perturb(session.submovements, 9, p);
  expect_recovered(truth, fit_model({{perturbed.submovements, session.stimuli}}, {}, o));
}

INSTANTIATE_TEST_SUITE_P(ParameterSets, ModelRecovery,
                         ::testing::ValuesIn(synthetic::recovery_parameter_sets()),
                         [](const auto& param_info) {
                           std::string name = param_info.param.name;
                           std::erase(name, '-');
                           return name;
                         });

TEST(ModelFit, PoolsSessions) {
  const ModelParams truth = synthetic::recovery_parameter_sets()[1].params;
  synthetic::SessionSpec five_minutes;
  five_minutes.duration_s = 300;
  std::vector<SessionInput> sessions;
  int n_submovements = 0;
  for (std::uint64_t seed : {31, 32}) {
    const auto s = synthetic::simulate_session(truth, seed, five_minutes);
    sessions.push_back({s.submovements, s.stimuli});
    n_submovements += static_cast<int>(s.submovements.size());
  }
  const ModelFit pooled = fit_model(sessions);
  EXPECT_EQ(pooled.n_sessions, 2);
  EXPECT_EQ(pooled.n_submovements, n_submovements);
  EXPECT_NEAR(pooled.params.reach_a_s_per_m, truth.reach_a_s_per_m, 0.1 * truth.reach_a_s_per_m);
  EXPECT_NEAR(pooled.params.eps_target_d_m, truth.eps_target_d_m, 0.1 * truth.eps_target_d_m);
  const ModelFit first = fit_model({sessions[0]});
  EXPECT_GT(pooled.n_primary_reaches, first.n_primary_reaches + 200);
}

// eps_reach and eps_target are defined so that a subject simulated with the fitted values shows
// the spread the fit saw: compare the duration residuals and the far-reach endpoint errors.
TEST(ModelFit, SimulatingTheFittedSubjectReproducesTheSpread) {
  const ModelParams truth = synthetic::recovery_parameter_sets()[2].params;
  auto spread = [](const SubjectFeatures& f, const ModelParams& line) {
    double dur2 = 0, err2 = 0;
    int n_dur = 0, n_err = 0;
    for (const auto& r : f.reaches) {
      if (!r.corrective) {
        const double res = r.duration_s - line.reach_duration_s(r.distance_m);
        dur2 += res * res;
        ++n_dur;
      }
      if (r.distance_m > line.eps_target_d_m) {
        for (double e : r.error_m) err2 += e * e;
        n_err += 3;
      }
    }
    return std::pair{std::sqrt(dur2 / n_dur), std::sqrt(err2 / n_err)};
  };
  const auto recorded = synthetic::simulate_session(truth, 41);
  const SubjectFeatures seen = pooled_features({{recorded.submovements, recorded.stimuli}});
  const ModelFit fit = fit_model(seen);
  const auto replayed = synthetic::simulate_session(fit.params, 42);
  const SubjectFeatures simulated = pooled_features({{replayed.submovements, replayed.stimuli}});
  const auto [dur_seen, err_seen] = spread(seen, fit.params);
  const auto [dur_sim, err_sim] = spread(simulated, fit.params);
  EXPECT_NEAR(dur_sim / dur_seen, 1.0, 0.05);
  EXPECT_NEAR(err_sim / err_seen, 1.0, 0.05);
}

TEST(ModelFit, JsonIsTheModelFilePlusFitQuality) {
  const auto session = synthetic::simulate_session(ModelParams{}, 7);
  const ModelFit fit = fit_model({{session.submovements, session.stimuli}});
  const nlohmann::json j = model_fit_to_json(fit);
  EXPECT_DOUBLE_EQ(j.at("reach").at("r2").get<double>(), fit.reach_r2);
  EXPECT_EQ(j.at("n_submovements").get<int>(), fit.n_submovements);
  nlohmann::json expected = model_to_json(fit.params);
  expected["reach"]["r2"] = fit.reach_r2;
  expected["n_submovements"] = fit.n_submovements;
  EXPECT_EQ(j, expected);
  const ModelParams back = model_from_json(j, "fit");  // `sim:` reads it as a model
  EXPECT_DOUBLE_EQ(back.reach_a_s_per_m, fit.params.reach_a_s_per_m);
  EXPECT_DOUBLE_EQ(back.eps_target_d_m, fit.params.eps_target_d_m);
}

TEST(ModelFit, TooLittleDataIsAClearError) {
  EXPECT_THAT([] { fit_model(std::vector<SessionInput>{}); },
              ThrowsMessage<std::runtime_error>(HasSubstr("no stimulus was reached")));
  synthetic::SessionSpec short_session;
  short_session.duration_s = 3.0;  // three or four targets: too few primary reaches
  const auto s = synthetic::simulate_session(ModelParams{}, 1, short_session);
  EXPECT_THAT(
      [&] {
        fit_model({{s.submovements, s.stimuli}});
      },
      ThrowsMessage<std::runtime_error>(HasSubstr("primary reaches")));
}

}  // namespace
}  // namespace chaserig::fitting
