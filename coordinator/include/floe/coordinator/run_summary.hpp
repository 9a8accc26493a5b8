#pragma once
// Reads back the summary.json a run wrote (a sweep deciding whether a folder's run can stand, a
// run naming the earlier run it refuses to overwrite): parsed, not searched for substrings.
#include <filesystem>
#include <limits>
#include <string>

namespace floe::coordinator {

struct RunSummary {
  bool present = false;  // the folder has a summary.json that parses as a JSON object
  std::string status, case_name, case_hash;
  double max_plastic_strain = std::numeric_limits<double>::quiet_NaN();  // NaN: the summary lacks it
  double max_plastic_strain_away_from_ends = std::numeric_limits<double>::quiet_NaN();  // NaN: older summaries
};

// FOLDER/summary.json, or a RunSummary with present = false when it is missing or not JSON.
RunSummary read_run_summary(const std::filesystem::path& folder);

}  // namespace floe::coordinator
