// After a study session: each of its task runs fitted (derivatives/chaserig-fit), a one-screen
// summary printed, and the subject's model refitted from all their sessions.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

namespace chaserig::experiments {

// The subject model from every finished, non-practice run of the subject, written to
// DATASET/derivatives/chaserig-fit/sub-ID/sub-ID_task-chase_model.json.
std::filesystem::path subject_model_path(const std::filesystem::path& dataset,
                                         const std::string& subject);

// Fits the session's runs (practice ones too, marked so; interrupted ones as far as they got),
// prints per run: samples, drops, tracking loss, submovements, median reaction time; then the
// session's and the subject's reach-duration fit (a, b) with its R². Fitting problems are
// reported in the summary, never thrown: the recording is complete whatever the fit says.
void summarize_session(const std::filesystem::path& dataset, const std::string& subject,
                       const std::string& session, std::ostream& out);

}  // namespace chaserig::experiments
