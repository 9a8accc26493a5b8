#pragma once
// The folder a run writes into, chosen, locked, checked and prepared before anything is computed
// (one run per folder: a folder holding an earlier run is refused unless --overwrite, and then
// cleared entirely), and what is done with it after the run (the plots).
#include <filesystem>
#include <optional>

#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/folder_lock.hpp"
#include "floe/coordinator/run_options.hpp"

namespace floe::coordinator {

struct RunFolder {
  Case c;                     // the case to run: the file's with --set, or the resumed folder's
  std::filesystem::path out;  // the prepared folder
};

// Chooses the folder (--out, --resume DIR, or the next free out/<name>.N), takes its lock into
// LOCK before it reads or clears anything, prepares it and writes its case.yaml for a fresh run.
// Throws config::CaseError (bad input: one line, nothing left behind).
RunFolder prepare_run_folder(const RunOptions& opt, std::optional<FolderLock>& lock);

// Socket files of runs whose coordinator is gone (killed outright, it could not remove its own).
void remove_stale_sockets();

// Plots into out/plots with tools/plot_run.py (Debian's python3 with h5py and matplotlib).
void make_plots(const std::filesystem::path& out);

}  // namespace floe::coordinator
