#include "floe/coordinator/sweep.hpp"
#include "floe/coordinator/run_summary.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "floe/config/section.hpp"
#include "floe/coordinator/case_file.hpp"
#include "floe/coordinator/outputs.hpp"
#include "floe/coordinator/run.hpp"
#include "floe/fluid_service/handler.hpp"
#include "floe/ice_service/handler.hpp"

namespace floe::coordinator {

namespace fs = std::filesystem;

namespace {

int sweep_usage(const std::string& what) {
  std::cerr << "floecoupler: sweep: " << what
            << "\nusage: floecoupler sweep CASE.yaml [--from R] [--to R] [--step 0.0025] [--strain 0.1]\n"
               "                        [--out DIR] [--set KEY=VALUE]... [--in-process]\n"
               "  R = rho g H / sigma_f; the case needs fluid.wavemaker.height and ice.material.flexural_strength\n";
  return exit_bad_input;
}

std::string slurp_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

int sweep_command(const std::vector<std::string>& args) {
  std::string file;
  double from = 0.0025, to = 0.05, step = 0.0025, strain = 0.1;
  RunOptions base;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&](double& out) {
      if (k + 1 >= args.size()) return false;
      try {
        out = std::stod(args[++k]);
      } catch (...) {
        return false;
      }
      return out > 0.0;
    };
    if (a == "--from" || a == "--to" || a == "--step" || a == "--strain") {
      double& target = a == "--from" ? from : a == "--to" ? to : a == "--step" ? step : strain;
      if (!value(target)) return sweep_usage(a + " needs a positive number");
    } else if (a == "--out") {
      if (k + 1 >= args.size()) return sweep_usage("--out needs a folder");
      base.out_dir = args[++k];
    } else if (a == "--set") {
      if (k + 1 >= args.size()) return sweep_usage("--set needs KEY=VALUE");
      base.overrides.push_back(args[++k]);
    } else if (a == "--in-process") {
      base.in_process = true;
    } else if (a.rfind("--", 0) == 0) {
      return sweep_usage("unknown option " + a);
    } else if (file.empty()) {
      file = a;
    } else {
      return sweep_usage("more than one case file given");
    }
  }
  if (file.empty()) return sweep_usage("expected CASE.yaml");
  if (to < from) return sweep_usage("--to must not be below --from");
  double sigma_f = 0.0, rho = 0.0, g = 0.0;
  std::string name;
  try {
    const Case c = load_case(file, base.overrides);
    if (!c.has_fluid || !c.has_ice) return sweep_usage(file + ": a sweep needs a coupled case (fluid: and ice:)");
    const config::Section root = config::Section::parse_text(c.text, file);
    sigma_f = ice_service::config_from_case(root).material.flexural_strength;
    const fluid::FluidConfig fc = fluid_service::config_from_case(root);
    rho = fc.rho0;
    g = fc.gravity;
    name = c.run.name;
  } catch (const config::CaseError& e) {
    std::cerr << "floecoupler: " << e.what() << "\n";
    return exit_bad_input;
  }
  const fs::path out = base.out_dir.empty() ? fs::path("out") / (name + "_sweep") : base.out_dir;
  std::printf("sweep %s: rho g H / sigma_f from %g to %g by %g, broken at plastic strain >= %g away from the floe's ends\n", file.c_str(), from,
              to, step, strain);
  Json results = Json::array();
  double found = NAN;
  // sweep.json is rewritten after every height, so an interrupted or failed sweep keeps its
  // results; the same command continues it (finished heights are read back, an interrupted
  // one is resumed from its checkpoint).
  auto write_results = [&](const std::string& status) {
    fs::create_directories(out);
    write_file_atomically(out / "sweep.json", Json::object()
                                                  .set("case", Json::string(file))
                                                  .set("status", Json::string(status))
                                                  .set("strain_criterion", Json::number(strain))
                                                  .set("min_breaking_ratio", Json::number(found))
                                                  .set("runs", results)
                                                  .dump());
  };
  const int count = static_cast<int>(std::floor((to - from) / step + 1e-9)) + 1;
  for (int k = 0; k < count; ++k) {
    const double ratio = from + k * step;
    const double height = ratio * sigma_f / (rho * g);
    char tag[64];
    std::snprintf(tag, sizeof tag, "ratio_%.5f", ratio);
    const fs::path folder = out / tag;
    RunOptions o = base;
    o.case_file = file;
    o.out_dir = folder;
    char value[64];
    std::snprintf(value, sizeof value, "%.10g", height);
    o.overrides.push_back("fluid.wavemaker.height=" + std::string(value));
    // The rest of a run after the floe yields tells the sweep nothing.
    std::snprintf(value, sizeof value, "%.10g", strain);
    o.overrides.push_back("run.stop_at_plastic_strain=" + std::string(value));
    // A run left in the folder by an earlier sweep counts only if it ran this very case.
    const RunSummary before = read_run_summary(folder);
    const std::string& status = before.status;
    std::string hash;
    try {
      hash = load_case(file, o.overrides).hash;
    } catch (const config::CaseError& e) {  // e.g. a height past the breaking limit of the wave
      std::fprintf(stderr, "floecoupler: %s\n", e.what());
      write_results("stopped at rho g H / sigma_f = " + std::string(tag + 6) + ": " + e.what());
      std::printf("  rho g H / sigma_f = %.4f (H = %.5g m): not run, the case refuses this height\n", ratio, height);
      return exit_bad_input;
    }
    const bool same_case = before.present ? before.case_hash == hash : case_hash(slurp_file(folder / "case.yaml")) == hash;
    // A run judged before the test away from the floe's ends may have stopped at a chip.
    const bool judged_away_from_ends = !std::isnan(before.max_plastic_strain_away_from_ends);
    int rc = 0;
    const char* how = "completed";
    if (same_case && status == "completed" && judged_away_from_ends) {
      how = "completed earlier";
    } else {
      if (same_case && status == "completed") {
        how = "run again (its summary predates the test away from the floe's ends), completed";
      } else if (same_case && (status == "interrupted" || status == "stopped" ||
                               (status.empty() && fs::exists(folder / "checkpoint" / "latest")))) {
        // A run killed outright has no summary, but may have a checkpoint.
        o.case_file.clear();
        o.overrides.clear();  // the folder's case.yaml has them
        o.resume_dir = folder;
        how = "resumed, completed";
      }
      o.progress = false;
      o.overwrite = true;  // this folder's earlier run was not this case's, or is run again
      o.quiet_summary = true;
      o.plots = false;
      rc = run_case(o);
    }
    // Chips at the floe's ends do not break it.
    const RunSummary summary = read_run_summary(folder);
    const double eps = summary.max_plastic_strain_away_from_ends;
    std::printf("  rho g H / sigma_f = %.4f (H = %.5g m): %s, max plastic strain away from the ends %.4g\n", ratio, height,
                rc == 0 ? how : "FAILED", eps);
    results.push(Json::object()
                     .set("ratio", Json::number(ratio))
                     .set("height_m", Json::number(height))
                     .set("exit_code", Json::integer(rc))
                     .set("max_plastic_strain", Json::number(summary.max_plastic_strain))
                     .set("max_plastic_strain_away_from_ends", Json::number(eps))
                     .set("folder", Json::string(folder.string())));
    if (rc != 0) {
      write_results("stopped at rho g H / sigma_f = " + std::string(tag + 6) + " (exit " + std::to_string(rc) + ")");
      std::fprintf(stderr,
                   "floecoupler: sweep stopped at rho g H / sigma_f = %.4f (exit %d, see %s); results so far in %s; "
                   "the same command continues the sweep\n",
                   ratio, rc, (folder / "summary.json").string().c_str(), (out / "sweep.json").string().c_str());
      return rc;
    }
    if (eps >= strain) {
      found = ratio;
      break;
    }
    write_results("in progress");
  }
  write_results("done");
  if (std::isnan(found)) std::printf("no height up to rho g H / sigma_f = %g broke the floe\n", to);
  else std::printf("minimum breaking height: rho g H_min / sigma_f = %.4f (H = %.5g m); %s\n", found,
                   found * sigma_f / (rho * g), (out / "sweep.json").string().c_str());
  return exit_done;
}

}  // namespace floe::coordinator
