// The model JSON file: the paper's defaults, a round trip, and clear errors for bad fields.
#include "fitting/model_params.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace chaserig::fitting {
namespace {

TEST(ModelParams, DefaultsAreThePapers) {
  ModelParams m;
  EXPECT_DOUBLE_EQ(m.t_reaction_s, 0.155);
  EXPECT_DOUBLE_EQ(m.reach_a_s_per_m, 0.4008);
  EXPECT_DOUBLE_EQ(m.reach_b_s, 0.3637);
  EXPECT_DOUBLE_EQ(m.eps_reach_s, 0.13);
  EXPECT_DOUBLE_EQ(m.eps_target_h, 0.5);
  EXPECT_DOUBLE_EQ(m.eps_target_c_m, 0.05);
  EXPECT_DOUBLE_EQ(m.eps_target_d_m, 0.05);
  EXPECT_NEAR(m.reach_duration_s(0.3), 0.48, 0.005);
  EXPECT_DOUBLE_EQ(m.eps_target_m(0.02), 0.01);
  EXPECT_DOUBLE_EQ(m.eps_target_m(0.2), 0.05);
}

TEST(ModelParams, JsonRoundTrip) {
  ModelParams m;
  m.t_reaction_s = 0.2;
  m.reach_a_s_per_m = 0.7;
  m.eps_target_c_m = 0.01;
  const auto j = model_to_json(m);
  EXPECT_EQ(j.at("reach").at("a").get<double>(), 0.7);
  const ModelParams back = model_from_json(j, "x.json");
  EXPECT_DOUBLE_EQ(back.t_reaction_s, 0.2);
  EXPECT_DOUBLE_EQ(back.reach_a_s_per_m, 0.7);
  EXPECT_DOUBLE_EQ(back.eps_target_c_m, 0.01);
}

TEST(ModelParams, BadFieldsNameTheField) {
  auto expect_error = [](const char* text, const char* needle) {
    try {
      model_from_json(nlohmann::json::parse(text), "m.json");
      FAIL() << "accepted " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.json"), std::string::npos) << e.what();
    }
  };
  expect_error(R"({"t_reaction": "fast"})", "t_reaction");
  expect_error(R"({"reach": {"a": -1}})", "reach.a");
  expect_error(R"({"eps_target": 3})", "eps_target");
  expect_error(R"([1, 2])", "object");
  EXPECT_THROW(load_model("/nonexistent/model.json"), std::runtime_error);
}

}  // namespace
}  // namespace chaserig::fitting
