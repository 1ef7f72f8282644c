// `chaserig retrack SESSION_DIR`: run a session's raw capture (a camera's video) through its
// driver again with other options (another detector, threshold, plane), into a new session
// beside it, with the session's own targets and calibration.
#include <CLI/CLI.hpp>
#include <iostream>

#include "acquisition/dataset/bids_paths.hpp"
#include "acquisition/registry.hpp"
#include "calibration/calibration_file.hpp"
#include "experiments/commands.hpp"
#include "experiments/session_runner.hpp"
#include "fitting/core/errors.hpp"
#include "fitting/core/json_file.hpp"

namespace chaserig::experiments {
namespace {
namespace fs = std::filesystem;
namespace acq = chaserig::acquisition;

acq::SessionPaths session_of(const fs::path& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir / "motion", ec)) {
    if (acq::is_motion_tsv(e.path())) return acq::paths_from_motion_tsv(e.path());
  }
  throw InputError(dir.string() + ": not a session folder (no motion/..._motion.tsv in it)");
}

// The raw capture under sourcedata/ that a driver can re-run, and that driver.
std::pair<fs::path, const acq::DeviceScheme*> raw_capture_of(const acq::SessionPaths& paths) {
  const fs::path dir = paths.raw_capture("x").parent_path();
  std::error_code ec;
  std::string others;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    for (const auto& s : acq::builtin_schemes()) {
      if (!s.reads_raw || !s.reads_raw(e.path())) continue;
      if (s.reopens_raw) return {e.path(), &s};
      others += " " + e.path().filename().string();
    }
  }
  if (!others.empty()) {
    throw InputError(paths.session_dir().string() + ": its raw capture (" + others.substr(1) +
                     ") has no options to re-run it with; `chaserig run --device replay:FILE` "
                     "replays it");
  }
  throw InputError(paths.session_dir().string() + ": no raw capture to re-track under " +
                   dir.string());
}

// The calibration the session was recorded through, from its _events.json, as a CALIB_JSON.
std::optional<nlohmann::json> recorded_calibration(const acq::SessionPaths& paths) {
  const auto sidecar = read_json_file(paths.events_json());
  const std::string where = paths.events_json().string() + ": ChaseRig.Calibration";
  if (!sidecar.contains("ChaseRig") || !sidecar["ChaseRig"].contains("Calibration")) {
    return std::nullopt;
  }
  const auto& c = sidecar["ChaseRig"]["Calibration"];
  if (!c.is_object()) return std::nullopt;  // "none"
  nlohmann::json file = {
      {"version", 1},
      {"kind", c.value("Kind", "")},
      {"T_screen_from_capture", c.value("T_screen_from_capture", nlohmann::json())},
      {"rms_mm", c.value("Rms_mm", 0.0)},
      {"residuals_mm", nlohmann::json::array()},
      {"created", c.value("Created", "")},
      {"device", c.value("Device", "")}};
  calibration::calibration_from_json(file, where);  // names what is wrong with it, here
  return file;
}

std::string free_session_label(const acq::SessionPaths& paths, const fs::path& dataset) {
  for (int n = 1;; ++n) {
    const std::string label = paths.session + "retrack" + std::to_string(n);
    if (!fs::exists(dataset / ("sub-" + paths.subject) / ("ses-" + label))) return label;
  }
}

}  // namespace

void add_retrack_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "retrack", "Run a session's raw capture (a camera's video) again with other options");
  auto dir = std::make_shared<std::string>();
  auto detector = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto session = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto calibration = std::make_shared<std::string>();
  cmd->add_option("SESSION_DIR", *dir, "The sub-ID/ses-ID folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--detector", *detector, "The fingertip detector (blob, apriltag)");
  cmd->add_option("--set", *sets, "KEY=VALUE: any other option of the driver (repeatable)");
  cmd->add_option("--session", *session,
                  "New session label (default: SESretrackN, the first free)");
  cmd->add_option("--out", *out, "Dataset for the new session (default: the session's own)");
  cmd->add_option("--calibration", *calibration,
                  "CALIB_JSON (default: the calibration the session was recorded through)")
      ->check(CLI::ExistingFile);
  cmd->callback([=] {
    const acq::SessionPaths paths = session_of(*dir);
    const auto [raw, scheme] = raw_capture_of(paths);
    std::string options;
    if (!detector->empty()) options += "&detector=" + *detector;
    for (const auto& kv : *sets) {
      if (kv.find('=') == std::string::npos) {
        throw CommandFailed("--set " + kv + ": expected KEY=VALUE", kExitUsage);
      }
      options += "&" + kv;
    }
    RunRequest req;
    req.device_uri =
        scheme->scheme + ":" + raw.string() + (options.empty() ? "" : "?" + options.substr(1));
    req.dataset = out->empty() ? paths.dataset : fs::path(*out);
    req.subject = paths.subject;
    req.session = session->empty() ? free_session_label(paths, req.dataset) : *session;
    if (!calibration->empty()) {
      req.calibration_file = *calibration;
    } else {
      req.calibration_json = recorded_calibration(paths);
      req.calibration_origin = "as recorded by " + paths.events_json().string();
    }
    const RunResult result = run_session(req);
    print_run_summary(result, std::cout);
    if (result.exit_code != kExitOk) throw CommandFailed(result.stop_reason, result.exit_code);
  });
}

}  // namespace chaserig::experiments
