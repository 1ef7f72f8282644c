// The one mapping from an exception's kind to chaserig's exit code (failure_for): every kind a
// command can end with, out of memory and unknown exceptions included.
#include "experiments/exit_codes.hpp"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <system_error>

#include "fitting/core/errors.hpp"

namespace chaserig::experiments {
namespace {

template <typename E>
Failure failure_of(const E& e) {
  return failure_for(std::make_exception_ptr(e));
}

TEST(ExitCodes, CommandFailedKeepsItsCodeAndMessage) {
  const auto f = failure_of(CommandFailed("calibration refused", kExitFailure));
  EXPECT_EQ(f.exit_code, kExitFailure);
  EXPECT_EQ(f.message, "calibration refused");
  EXPECT_EQ(failure_of(CommandFailed("x", kExitDevice)).exit_code, kExitDevice);
}

TEST(ExitCodes, UsageErrorsAreTwo) {
  EXPECT_EQ(failure_of(CLI::ExtrasError({"--bogus"})).exit_code, kExitUsage);
}

TEST(ExitCodes, EachErrorKindHasItsCode) {
  EXPECT_EQ(failure_of(InputError("a.json: bad")).exit_code, kExitInput);
  EXPECT_EQ(failure_of(std::invalid_argument("bad")).exit_code, kExitInput);
  EXPECT_EQ(failure_of(std::out_of_range("bad")).exit_code, kExitInput);
  EXPECT_EQ(failure_of(OutputError("full")).exit_code, kExitOutput);
  EXPECT_EQ(failure_of(std::filesystem::filesystem_error(
                           "cannot create", std::make_error_code(std::errc::read_only_file_system)))
                .exit_code,
            kExitOutput);
  EXPECT_EQ(failure_of(DeviceError("gone")).exit_code, kExitDevice);
  EXPECT_EQ(failure_of(InputError("a.json: bad")).message, "a.json: bad");
}

TEST(ExitCodes, OutOfMemoryIsInternalAndNotTheInput) {
  const auto f = failure_of(std::bad_alloc());
  EXPECT_EQ(f.exit_code, kExitInternal);
  EXPECT_NE(f.message.find("out of memory"), std::string::npos) << f.message;
  EXPECT_NE(f.message.find("not a problem with the input"), std::string::npos) << f.message;
}

TEST(ExitCodes, AnythingElseIsAnInternalError) {
  const auto f = failure_of(std::logic_error("index past the end"));
  EXPECT_EQ(f.exit_code, kExitInternal);
  EXPECT_EQ(f.message, "internal error: index past the end");
  EXPECT_EQ(failure_for(std::make_exception_ptr(42)).exit_code, kExitInternal);
}

}  // namespace
}  // namespace chaserig::experiments
