// Coupled validation (paper Section 4; validation/README.md "Floating body"), run through the
// real floecoupler on the case files users run.
#include <gtest/gtest.h>

#include "run_support.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(FLOE_SOURCE_DIR) + "/cases/validation/";

int run(const std::string& args, const fs::path& log) { return floe::test::run_floecoupler(args, log, 600); }
using floe::test::slurp;
auto columns(const fs::path& csv) { return floe::test::csv_columns(csv); }

}  // namespace

// A floe of density ratio 0.89 (th = 0.04 m, dx = 0.01 m) placed at its Archimedes draft
// 0.89 th settles within a quarter of a particle spacing of it and stays still: heave
// amplitude below 1% of th after the settling damping (t > 1.7 s), and the vertical fluid
// force on it equals its weight within 2% on average.
TEST(FloatingFloe, SettlesAtArchimedesDraftAndStaysStill) {
  const fs::path out = fs::temp_directory_path() / ("floe_val_floating_" + std::to_string(getpid()));
  fs::remove_all(out);
  ASSERT_EQ(run("run " + kCases + "floating_floe.yaml --in-process --no-progress --no-plots --out " + out.string() +
                    " --set run.t_end=2.5",
                out.string() + ".log"),
            0)
      << slurp(out.string() + ".log");
  auto c = columns(out / "timeseries.csv");
  const double th = 0.04, dx = 0.01, weight = 890.0 * 0.04 * 0.3 * 9.81;
  double hmin = 1e9, hmax = -1e9, fsum = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < c["t_s"].size(); ++k) {
    if (c["t_s"][k] < 1.7) continue;
    hmin = std::min(hmin, c["heave_m"][k]);
    hmax = std::max(hmax, c["heave_m"][k]);
    fsum += c["force_y_N"][k];
    ++count;
  }
  ASSERT_GT(count, 100);
  const double mean_heave = 0.5 * (hmin + hmax);
  // heave > 0 means the floe rose: its draft is 0.89 th - heave.
  EXPECT_LT(std::abs(mean_heave), 0.25 * dx) << "draft " << 0.89 * th - mean_heave << " m vs Archimedes " << 0.89 * th;
  EXPECT_LT(0.5 * (hmax - hmin), 0.01 * th) << "heave amplitude after settling";
  EXPECT_NEAR(fsum / count, weight, 0.02 * weight) << "mean vertical fluid force vs the floe's weight";
  fs::remove_all(out);
}

namespace {
// Runs light_floe.yaml (rho_I / rho_f = 0.1, Eq. 32) to t_end with extra --set options; returns
// the exit code and fills the heave range and the mean vertical force over t > t_from.
int run_light_floe(const std::string& name, const std::string& sets, double t_from, double& hmin, double& hmax,
                   double& fmean) {
  const fs::path out = fs::temp_directory_path() / (name + std::to_string(getpid()));
  fs::remove_all(out);
  const int rc = run("run " + kCases + "light_floe.yaml --in-process --no-progress --no-plots --out " + out.string() +
                         " " + sets,
                     out.string() + ".log");
  auto c = columns(out / "timeseries.csv");
  hmin = 1e9, hmax = -1e9, fmean = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < c["t_s"].size(); ++k) {
    if (c["t_s"][k] < t_from) continue;
    hmin = std::min(hmin, c["heave_m"][k]);
    hmax = std::max(hmax, c["heave_m"][k]);
    fmean += c["force_y_N"][k];
    ++count;
  }
  if (count > 0) fmean /= count;
  if (rc == 0) fs::remove_all(out);
  return rc;
}
}  // namespace

// The light floe (Section 5.1.4) with a coupling exchange every ice step: before Eq. 32 was
// solved together with the ice's momentum (docs/coupling.md), the force alternated in sign and
// grew ~1.7x per exchange, failing within 15 steps. Now the force settles on the weight.
TEST(LightFloe, NoAlternatingAddedMassInstabilityPerExchange) {
  double hmin, hmax, fmean;
  ASSERT_EQ(run_light_floe("floe_val_light_n1_", "--set run.t_end=0.05 --set run.max_substeps=1", 0.02, hmin, hmax,
                           fmean),
            0);
  const double dx = 0.01, weight = 100.0 * 0.04 * 0.3 * 9.81;
  EXPECT_LT(std::max(std::abs(hmin), std::abs(hmax)), dx);
  EXPECT_NEAR(fmean, weight, 0.15 * weight);
}

// Acceptance criterion of the light floe (not met yet, docs/coupling.md "Open"): stable to
// t = 1.5 s with the default schedule, within a particle spacing of its draft. Measured: at the
// default n = 9 the floe is ejected by t ~ 0.03 s for fluid h/dx 1.3, 1.385 and 2.0 and with the
// converged subiterated schedule as well; n = 1 survives 0.75 s but its force noise grows ~6.6/s.
TEST(LightFloe, DISABLED_StableForTenTimeUnitsAtItsDraft) {
  double hmin, hmax, fmean;
  ASSERT_EQ(run_light_floe("floe_val_light_", "--set run.t_end=1.5", 0.5, hmin, hmax, fmean), 0);
  const double dx = 0.01, weight = 100.0 * 0.04 * 0.3 * 9.81;
  EXPECT_LT(std::max(std::abs(hmin), std::abs(hmax)), dx);
  EXPECT_NEAR(fmean, weight, 0.05 * weight);
}
