// The two programs: chaserig runs the commands on files without loading OpenCV, GLFW or the
// drivers' libraries, hands every other command (and help, and errors) to chaserig-full, which it
// finds beside itself or where `cmake --install` puts it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <fstream>

#include "experiments/full_program.hpp"
#include "experiments/program.hpp"
#include "test_support.hpp"

namespace chaserig {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing::Not;
using testing_support::run_command;

using testing_support::kExe;

TEST(Startup, FileCommandsLoadNoCameraWindowOrDriverLibrary) {
  const auto r = run_command("ldd " + kExe);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("libstdc++"));
  for (const char* heavy : {"opencv", "glfw", "libGL", "gstreamer", "avcodec", "gdal", "hidapi",
                            "pcap", "libusb", "apriltag", "libpng"}) {
    EXPECT_THAT(r.output, Not(HasSubstr(heavy))) << heavy;
  }
}

TEST(Startup, EveryFileCommandIsAlsoInTheFullProgram) {
  CLI::App files;
  for (const auto& add : experiments::file_commands()) add(files);
  const auto subcommands = files.get_subcommands({});
  ASSERT_FALSE(subcommands.empty());
  for (const auto* sub : subcommands) {
    EXPECT_TRUE(experiments::names_command(sub->get_name(), experiments::all_commands()))
        << sub->get_name();
  }
  EXPECT_FALSE(experiments::names_command("run", experiments::file_commands()));
  EXPECT_FALSE(experiments::names_command("calibrate", experiments::file_commands()));
}

TEST(Startup, OtherCommandsHelpAndErrorsReachTheFullProgram) {
  auto r = run_command(kExe + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* command : {"fit", "version", "run", "calibrate", "devices", "recover"}) {
    EXPECT_THAT(r.output, HasSubstr(command));
  }
  r = run_command(kExe + " nosuch");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("unknown command 'nosuch'"));
  EXPECT_THAT(r.output, HasSubstr("calibrate"));
  r = run_command(kExe + " version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("chaserig 0.1.0"));
  r = run_command(kExe + " --version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.output, HasSubstr("chaserig 0.1.0"));
}

TEST(Startup, FindsTheFullProgramBesideItselfOrInstalled) {
  testing_support::TempDir dir("startup_layout");
  const fs::path from_bin = "../libexec/chaserig/chaserig-full";
  const auto touch = [](const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "#!/bin/sh\n";
  };
  const fs::path exe = dir.path() / "bin" / "chaserig";
  touch(exe);
  EXPECT_FALSE(experiments::find_full_program(exe, from_bin));
  touch(dir.path() / "libexec" / "chaserig" / "chaserig-full");
  ASSERT_TRUE(experiments::find_full_program(exe, from_bin));
  EXPECT_TRUE(fs::equivalent(*experiments::find_full_program(exe, from_bin),
                             dir.path() / "libexec" / "chaserig" / "chaserig-full"));
  touch(dir.path() / "bin" / "chaserig-full");  // the build tree: beside it, first
  EXPECT_EQ(*experiments::find_full_program(exe, from_bin), dir.path() / "bin" / "chaserig-full");
}

}  // namespace
}  // namespace chaserig
