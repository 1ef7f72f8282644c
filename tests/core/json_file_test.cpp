// The JSON layer: read errors are InputErrors naming the file (and the field), writes are atomic
// and their failures OutputErrors naming the file.
#include "fitting/core/json_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

class JsonFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("chaserig_json_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(JsonFile, ReadErrorsAreInputErrorsNamingTheFile) {
  const auto missing = dir_ / "missing.json";
  EXPECT_THAT([&] { read_json_file(missing); },
              ThrowsMessage<InputError>(HasSubstr(missing.string() + ": cannot open")));
  const auto broken = write("broken.json", "{\"a\": ");
  EXPECT_THAT([&] { read_json_file(broken); },
              ThrowsMessage<InputError>(HasSubstr(broken.string() + ": not valid JSON")));
  const auto list = write("list.json", "[1, 2]");
  EXPECT_THAT([&] { read_json_file(list); },
              ThrowsMessage<InputError>(HasSubstr("expected a JSON object")));
}

TEST_F(JsonFile, WritesAtomicallyAndLeavesNoTemporary) {
  const auto path = dir_ / "out.json";
  write_json_atomically(path, {{"a", 1}});
  write_json_atomically(path, {{"a", 2}});
  EXPECT_EQ(read_json_file(path)["a"], 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
  const auto nowhere = dir_ / "no" / "such" / "folder.json";
  EXPECT_THAT(
      [&] {
        write_json_atomically(nowhere, {{"a", 1}});
      },
      ThrowsMessage<OutputError>(HasSubstr(nowhere.string() + ": cannot write")));
}

TEST(JsonFields, GettersNameTheFieldAndCheckRanges) {
  const auto j = nlohmann::json::parse(R"({"height_m": 0.5, "name": 3, "inner": {"k": "x"}})");
  EXPECT_EQ(json::required_number(j, "height_m", "d.json"), 0.5);
  EXPECT_THAT([&] { json::required_number(j, "width_m", "d.json"); },
              ThrowsMessage<InputError>(HasSubstr("d.json: width_m: missing")));
  EXPECT_THAT([&] { json::string(json::member(j, "name", "d.json"), "d.json: name"); },
              ThrowsMessage<InputError>(HasSubstr("d.json: name: expected a string")));
  EXPECT_THAT([&] { json::required_number(j.at("inner"), "k", "d.json: inner"); },
              ThrowsMessage<InputError>(HasSubstr("d.json: inner.k: expected a number")));
  EXPECT_EQ(json::optional_number(j, "width_m", "d.json"), std::nullopt);
  EXPECT_EQ(json::optional_number(j, "height_m", "d.json"), 0.5);
  EXPECT_EQ(json::in_range(0.5, 0.0, 1.0, "d.json: height_m"), 0.5);
  EXPECT_THAT([&] { json::in_range(2.0, 0.0, 1.0, "d.json: height_m"); },
              ThrowsMessage<InputError>(HasSubstr("d.json: height_m: must be in [0, 1], got 2")));
}

}  // namespace
}  // namespace chaserig
