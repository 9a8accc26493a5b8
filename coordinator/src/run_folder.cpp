#include "floe/coordinator/run_folder.hpp"

#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "floe/config/section.hpp"
#include "floe/coordinator/checkpoint_state.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/run_summary.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw config::CaseError(p.string() + ": cannot read; expected the case.yaml of a run folder");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The case_name of the folder's summary.json, else the folder's own name.
std::string earlier_run_name(const fs::path& out) {
  if (const RunSummary s = read_run_summary(out); !s.case_name.empty()) return s.case_name;
  fs::path folder = fs::absolute(out).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();  // "DIR/"
  return folder.filename().string();
}

// A folder holds a run when an earlier floecoupler run wrote into it.
bool holds_run(const fs::path& out) {
  std::error_code ec;
  for (const char* f : {"case.yaml", "summary.json", "timeseries.csv", "checkpoint", "snapshots"})
    if (fs::exists(out / f, ec)) return true;
  return false;
}

// Files in the folder other than this run's lock.
bool holds_other_files(const fs::path& out) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (e.path().filename() != kFolderLockName) return true;
  return false;
}

// Makes the output folder or says why it cannot (bad input: exit 2, nothing left behind). A
// fresh run takes a new or empty folder; one that holds an earlier run is refused unless
// overwrite, and then cleared entirely (one run per folder: no plot of the old run is left
// beside the new one's files). A folder with other files is never cleared.
void prepare_out_dir(const fs::path& out, bool resume, bool plots, bool overwrite) {
  std::error_code ec;
  const bool existed = fs::exists(out, ec);
  if (existed && !resume) {
    if (!fs::is_directory(out, ec))
      throw config::CaseError(out.string() + ": is a file, not a folder; expected a new or empty folder for --out");
    if (holds_run(out)) {
      if (!overwrite)
        throw config::CaseError(out.string() + ": holds an earlier run (" + earlier_run_name(out) +
                                "); expected a new or empty folder for --out, --resume " + out.string() +
                                " to continue that run, or --overwrite to replace it");
      for (const auto& e : fs::directory_iterator(out, ec))
        if (e.path().filename() != kFolderLockName) fs::remove_all(e.path(), ec);
    } else if (holds_other_files(out)) {
      throw config::CaseError(out.string() + ": is not empty and holds no floecoupler run; expected a new or empty "
                              "folder for --out");
    }
  }
  fs::create_directories(out / "snapshots", ec);
  if (ec) throw config::CaseError(out.string() + ": the output folder cannot be created (" + ec.message() +
                                  "); expected a writable path for --out");
  const fs::path probe = out / ".write-test";
  {
    std::ofstream t(probe);
    if (!t) {
      if (!existed) fs::remove_all(out, ec);
      throw config::CaseError(out.string() + ": the output folder cannot be written; expected a writable path for --out");
    }
  }
  fs::remove(probe, ec);
  fs::create_directories(out / "checkpoint", ec);
  if (plots) fs::create_directories(out / "plots", ec);
}

}  // namespace

void remove_stale_sockets() {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/tmp", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("floecoupler-", 0) != 0 || e.path().extension() != ".sock") continue;
    const long pid = std::atol(name.c_str() + 12);
    if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

RunFolder prepare_run_folder(const RunOptions& opt, std::optional<FolderLock>& lock) {
  Case c;
  fs::path out;
  if (!opt.resume_dir.empty()) {
    if (!opt.case_file.empty())
      throw config::CaseError("run: give either CASE.yaml or --resume DIR, not both");
    out = opt.resume_dir;
    if (!fs::exists(out / "case.yaml"))
      throw config::CaseError(out.string() + ": not a run folder (no case.yaml); expected the --out folder of an earlier run");
    lock.emplace(out);  // before the folder is read: one run per folder at a time
    if (latest_checkpoint(out).empty())
      throw config::CaseError(out.string() + ": no checkpoint/latest in this folder; expected a run folder with a "
                              "checkpoint (run.checkpoint_every, --stop-after, or a run stopped by Ctrl-C)");
    c = load_case_text(read_text(out / "case.yaml"), (out / "case.yaml").string(), opt.overrides);
    // Its file is the folder's case.yaml now: a case without run.name keeps the name its run
    // had (the summary's), else takes the folder's.
    if (!YAML::Load(c.text)["run"]["name"].IsDefined()) c.run.name = earlier_run_name(out);
  } else {
    c = load_case(opt.case_file, opt.overrides);
    out = opt.out_dir.empty() ? fs::path("out") / c.run.name : opt.out_dir;
    // Without --out a repeated run gets the next free out/<name>.N, so that the earlier one
    // is neither refused nor lost.
    if (opt.out_dir.empty() && !opt.overwrite && holds_run(out)) {
      fs::path next;
      for (int k = 2; next.empty() || holds_run(next); ++k) next = fs::path("out") / (c.run.name + "." + std::to_string(k));
      std::cout << "floecoupler: " << out.string() << " holds an earlier run; this one goes to " << next.string() << "\n";
      out = next;
    }
  }
  if (!lock) lock.emplace(out);  // before anything is cleared or written
  prepare_out_dir(out, !opt.resume_dir.empty(), opt.plots, opt.overwrite);
  if (opt.resume_dir.empty()) write_file_atomically(out / "case.yaml", c.text);  // a resume's, once restored
  return {std::move(c), out};
}

void make_plots(const fs::path& out) {
  const fs::path script = fs::path(FLOE_TOOLS_DIR) / "plot_run.py";
  if (!fs::exists(script) || !fs::exists("/usr/bin/python3")) {
    std::cerr << "floecoupler: no plots (" << script.string() << " or /usr/bin/python3 missing)\n";
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + fs::absolute(out).string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0)
    std::cerr << "floecoupler: plotting failed; run /usr/bin/python3 " << script.string() << " " << out.string()
              << " to see why\n";
}

}  // namespace floe::coordinator
