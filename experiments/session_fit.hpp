// Fitting recorded sessions: a motion file (and its events) to the FIT_JSON of `chaserig fit`,
// one session or every session of a dataset, and several FIT_JSONs to a subject model.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/dataset/session_reader.hpp"
#include "experiments/dataset_shard.hpp"
#include "experiments/progress.hpp"
#include "fitting/decompose.hpp"
#include "fitting/model_fit.hpp"

namespace chaserig::experiments {

struct FitRequest {
  std::filesystem::path motion_tsv;
  std::optional<std::filesystem::path> events_tsv;  // default: the session's _events.tsv
  fitting::DecomposeOptions options;
  // Fit positions in a device's capture frame anyway (loudly warned), instead of refusing.
  bool allow_capture_frame = false;
};

// {"method", "threshold", "e_normalized", "submovements", "targets", "stimuli", "position_frame",
// "warnings", ...}. Throws InputError for capture-frame positions unless allowed.
nlohmann::json fit_session(const FitRequest& request);

// What the session's stated frame means for matching its positions to screen targets: the
// FIT_JSON warnings it calls for (a capture frame allowed, an unknown frame, a session that does
// not say and is read as screen frame). Throws InputError naming `motion_tsv` for a capture frame
// unless `allow_capture_frame`.
std::vector<std::string> position_frame_warnings(const acquisition::MotionRecording& rec,
                                                 const std::filesystem::path& motion_tsv,
                                                 bool allow_capture_frame);

struct DatasetFitResult {
  std::size_t dataset_sessions = 0;  // in the whole dataset, whichever shard was fitted
  std::vector<std::filesystem::path> written;
  std::vector<std::string> failures;  // "MOTION_TSV: why"
  std::vector<std::string> warnings;  // "sub-ID/ses-ID: what", from each written FIT_JSON
};
// Every session's _motion.tsv in a dataset (derivatives and sourcedata left out), sorted.
std::vector<std::filesystem::path> dataset_motion_files(const std::filesystem::path& dataset);

// Every session of `dataset` (or of its `shard`), on all cores, into
// DATASET/derivatives/chaserig-fit/. Shards write disjoint files, and the same
// dataset_description.json (atomically), so N of them may run at once. `progress`, when given,
// is started with the number of sessions and advanced as each is fitted.
DatasetFitResult fit_dataset(const std::filesystem::path& dataset,
                             const fitting::DecomposeOptions& options,
                             bool allow_capture_frame = false, const DatasetShard& shard = {},
                             Progress* progress = nullptr);
// DATASET/derivatives/chaserig-fit/sub-ID/ses-ID/..._fit.json, derived from the session's path.
std::filesystem::path fit_json_path(const std::filesystem::path& motion_tsv);
// Writes a session's FIT_JSON to fit_json_path (the derivative folder described as BIDS wants).
std::filesystem::path write_fit_derivative(const std::filesystem::path& motion_tsv,
                                           const nlohmann::json& fit);

// Reads FIT_JSON files and fits the subject model over all of them. Throws InputError for a fit
// of capture-frame positions unless `allow_capture_frame` (then the model warns).
fitting::ModelFit fit_model_files(const std::vector<std::filesystem::path>& fit_files,
                                  bool allow_capture_frame = false);

}  // namespace chaserig::experiments
