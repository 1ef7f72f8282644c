// FIT_JSON submovements and stimuli: the fields the issue names, a round trip that fits to the
// same model, and errors naming the field.
#include "fitting/fit_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "synthetic_chasing.hpp"

namespace chaserig::fitting {
namespace {

TEST(FitFile, RoundTripFitsTheSameModel) {
  const auto session = synthetic::simulate_session(ModelParams{}, 3);
  auto subs = session.submovements;
  const auto matching = match_stimuli(subs, session.stimuli);
  const nlohmann::json fit = {{"submovements", submovements_to_json(subs)},
                              {"stimuli", stimuli_to_json(session.stimuli, matching)}};
  const auto& s0 = fit.at("submovements").at(0);
  EXPECT_DOUBLE_EQ(s0.at("end").get<double>(), subs[0].end_s());
  EXPECT_EQ(s0.at("stimulus").get<int>(), *subs[0].stimulus);
  EXPECT_EQ(s0.at("start").size(), 3u);
  bool saw_unreached = false;
  for (const auto& st : fit.at("stimuli")) {
    EXPECT_EQ(st.at("reaction_time").is_null(), !st.at("reached").get<bool>());
    saw_unreached = saw_unreached || !st.at("reached").get<bool>();
  }
  EXPECT_TRUE(saw_unreached);

  const SessionInput back = session_from_fit_json(fit, "fit.json");
  ASSERT_EQ(back.submovements.size(), subs.size());
  ASSERT_EQ(back.stimuli.size(), session.stimuli.size());
  const ModelFit direct = fit_model({{session.submovements, session.stimuli}});
  const ModelFit reread = fit_model({back});
  EXPECT_NEAR(reread.params.reach_a_s_per_m, direct.params.reach_a_s_per_m, 1e-6);
  EXPECT_NEAR(reread.params.eps_target_d_m, direct.params.eps_target_d_m, 1e-9);
  EXPECT_EQ(reread.n_submovements, direct.n_submovements);
}

TEST(FitFile, StandardErrorsRoundTripAndUnknownOnesAreNull) {
  auto subs = synthetic::simulate_session(ModelParams{}, 3, {.duration_s = 10.0}).submovements;
  ASSERT_GE(subs.size(), 2u);
  subs[0].se = StandardErrors{0.002, 0.004, 0.0005};
  subs[1].se = StandardErrors{0.002, std::numeric_limits<double>::infinity(), 0.0005};
  nlohmann::json fit = {{"submovements", submovements_to_json(subs)},
                        {"stimuli", nlohmann::json::array()}};
  const auto& se = fit.at("submovements").at(0).at("se");
  EXPECT_DOUBLE_EQ(se.at("onset").get<double>(), 0.002);
  EXPECT_DOUBLE_EQ(se.at("duration").get<double>(), 0.004);
  EXPECT_DOUBLE_EQ(se.at("amplitude").get<double>(), 0.0005);
  EXPECT_TRUE(fit.at("submovements").at(1).at("se").at("duration").is_null());
  EXPECT_FALSE(fit.at("submovements").at(2).contains("se"));
  const SessionInput back = session_from_fit_json(fit, "fit.json");
  ASSERT_TRUE(back.submovements[0].se && back.submovements[1].se);
  EXPECT_DOUBLE_EQ(back.submovements[0].se->duration_s, 0.004);
  EXPECT_TRUE(std::isinf(back.submovements[1].se->duration_s));
  EXPECT_FALSE(back.submovements[2].se);
  fit["submovements"][0]["se"]["amplitude"] = -1.0;
  EXPECT_THAT([&] { session_from_fit_json(fit, "fit.json"); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  ::testing::HasSubstr("submovements[0].se.amplitude")));
}

TEST(FitFile, MalformedFieldsNameTheirPath) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  nlohmann::json fit = {
      {"submovements",
       {{{"onset", 1.0}, {"end", 1.5}, {"start", {0, 0, 0}}, {"displacement", {0.1, 0}}}}},
      {"stimuli", nlohmann::json::array()}};
  EXPECT_THAT([&] { session_from_fit_json(fit, "f.json"); },
              ThrowsMessage<std::runtime_error>(
                  HasSubstr("f.json: submovements[0].displacement: expected an array of 3")));
  fit["submovements"][0]["displacement"] = {0.1, 0, 0};
  fit["submovements"][0]["end"] = 0.5;
  EXPECT_THAT(
      [&] { session_from_fit_json(fit, "f.json"); },
      ThrowsMessage<std::runtime_error>(HasSubstr("f.json: submovements[0].end: must be after")));
  fit["submovements"][0]["end"] = 1.5;
  fit["stimuli"] = {{{"index", 0}, {"position", {0, 0, 0}}}};
  EXPECT_THAT([&] { session_from_fit_json(fit, "f.json"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.json: stimuli[0].onset: missing")));
  EXPECT_THAT([&] { session_from_fit_json(nlohmann::json::object(), "f.json"); },
              ThrowsMessage<std::runtime_error>(HasSubstr("f.json: submovements: missing")));
}

}  // namespace
}  // namespace chaserig::fitting
