// A recorded session as the report reads it: the motion, its targets, its fit (the FIT_JSON
// `chaserig fit` wrote, or fitted now), the matched features and the subject model they give.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "acquisition/dataset/session_reader.hpp"
#include "fitting/model_fit.hpp"

namespace chaserig::experiments {

// The _motion.tsv files directly in `folder` or in its motion/ folder (a session's), sorted: a
// folder without any is a dataset to the report.
std::vector<std::filesystem::path> motion_files_of_folder(const std::filesystem::path& folder);

struct SessionAnalysis {
  std::filesystem::path motion_tsv;
  std::string subject, session;  // BIDS labels
  acquisition::MotionRecording recording;
  std::vector<acquisition::TargetEvent> events;
  nlohmann::json fit;              // FIT_JSON
  std::filesystem::path fit_json;  // where it was read from; empty when fitted now
  fitting::SessionInput input;     // submovements matched (stimulus set) and stimuli
  fitting::SubjectFeatures features;
  std::string label() const;  // "sub-ID ses-ID"
};

// Reads the session and its events, and its fit (fit_of_session: an up-to-date FIT_JSON, else
// fitted in memory, never written into the dataset). Throws InputError naming the file: a session
// without events (the report needs the targets), one too short to fit, an unreadable file.
SessionAnalysis analyse_session(const std::filesystem::path& motion_tsv);

// The subject model of one or more analysed sessions; InputError naming `where` when the
// sessions are too short for it (too few reached targets or reaches).
fitting::ModelFit model_of(const std::vector<const SessionAnalysis*>& sessions,
                           const std::string& where);

}  // namespace chaserig::experiments
