// A SESSION argument of compare, export and report: a _motion.tsv or a folder holding exactly
// one, and the session's fit (its FIT_JSON when one is up to date, else fitted in memory).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace chaserig::experiments {

// The _motion.tsv itself, or the one _motion.tsv under a folder (derivatives/ excluded). Throws
// InputError naming the path when there is none, more than one, or the name is not a session's.
std::filesystem::path resolve_motion_tsv(const std::filesystem::path& session);

// The session's _events.tsv; InputError naming the motion file and the missing events file
// when the session has none (comparing and reporting need the targets shown).
std::filesystem::path required_events_tsv(const std::filesystem::path& motion_tsv);

// The FIT_JSON at fit_json_path(motion_tsv) when it exists and is not older than the motion
// file; else fit_session with the default options, in memory (nothing is written). Throws
// InputError naming the file when the session has no events, or the fit has no submovements
// or no stimuli (a session too short to fit).
nlohmann::json fit_of_session(const std::filesystem::path& motion_tsv);

}  // namespace chaserig::experiments
