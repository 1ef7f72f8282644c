// Fitting recorded sessions: a motion file (and its events) to the FIT_JSON of `chaserig fit`,
// one session or every session of a dataset, and several FIT_JSONs to a subject model.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fitting/decompose.hpp"
#include "fitting/model_fit.hpp"

namespace chaserig::experiments {

struct FitRequest {
  std::filesystem::path motion_tsv;
  std::optional<std::filesystem::path> events_tsv;  // default: the session's _events.tsv
  fitting::DecomposeOptions options;
};

// {"method", "threshold", "e_normalized", "submovements", "targets", "stimuli", "warnings", ...}.
nlohmann::json fit_session(const FitRequest& request);

struct DatasetFitResult {
  std::vector<std::filesystem::path> written;
  std::vector<std::string> failures;  // "MOTION_TSV: why"
};
// Every session of `dataset`, on all cores, into DATASET/derivatives/chaserig-fit/.
DatasetFitResult fit_dataset(const std::filesystem::path& dataset,
                             const fitting::DecomposeOptions& options);
std::filesystem::path fit_json_path(const std::filesystem::path& motion_tsv);

// Reads FIT_JSON files and fits the subject model over all of them.
fitting::ModelFit fit_model_files(const std::vector<std::filesystem::path>& fit_files);

}  // namespace chaserig::experiments
