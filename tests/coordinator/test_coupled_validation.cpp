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
#include <vector>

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

// The light floe (Section 5.1.4) with a coupling exchange every ice step, on a coarse lattice
// (dx = 0.01, 4 particles through th): before Eq. 32 was solved together with the ice's momentum
// (docs/coupling.md), the force alternated in sign and grew ~1.7x per exchange, failing within
// 15 steps. Now the force settles on the weight.
TEST(LightFloe, NoAlternatingAddedMassInstabilityPerExchange) {
  double hmin, hmax, fmean;
  ASSERT_EQ(run_light_floe("floe_val_light_n1_",
                           "--set fluid.dx=0.01 --set run.t_end=0.05 --set run.max_substeps=1", 0.02, hmin, hmax,
                           fmean),
            0);
  const double dx = 0.01, weight = 100.0 * 0.04 * 0.3 * 9.81;
  EXPECT_LT(std::max(std::abs(hmin), std::abs(hmax)), dx);
  EXPECT_NEAR(fmean, weight, 0.15 * weight);
}

// The acceptance run: light_floe.yaml as it is (Eq. 32, the default schedule, th = 10 dx
// so that the draft 0.1 th is one particle spacing) to t = 1.5 s = 10.5 sqrt(D/g). After the
// settling damping (t > 0.5 s) the floe stays within half a spacing of its Archimedes draft and
// the fluid carries its weight. Measured: heave 0.09 to 1.09 mm (dx = 4 mm), mean force 11.78 N
// against a weight of 11.77 N.
TEST(LightFloe, StableForTenTimeUnitsAtItsDraft) {
  double hmin, hmax, fmean;
  ASSERT_EQ(run_light_floe("floe_val_light_", "--set run.t_end=1.5", 0.5, hmin, hmax, fmean), 0);
  const double dx = 0.004, weight = 100.0 * 0.04 * 0.3 * 9.81;
  EXPECT_LT(std::max(std::abs(hmin), std::abs(hmax)), 0.5 * dx) << "heave range [" << hmin << ", " << hmax << "] m";
  EXPECT_NEAR(fmean, weight, 0.02 * weight) << "mean vertical fluid force vs the floe's weight";
}

// Section 5.1.4's comparison: on the same light floe, Adami's Eq. 37 does not hold the floe. The
// paper's run collapsed at t = 0.134; here the floe is thrown out of the water (heave 41 mm, more
// than its thickness, by t = 0.3 s) and a splashed fluid particle ends the run at t ~ 0.33 s.
TEST(LightFloe, AdamiEq37ThrowsTheFloeOut) {
  double hmin, hmax, fmean;
  const int rc = run_light_floe("floe_val_light_eq37_",
                                "--set run.t_end=0.45 --set fluid.ice_interface.pressure_model=adami_eq37", 0.0,
                                hmin, hmax, fmean);
  const double dx = 0.004;
  EXPECT_TRUE(rc != 0 || hmax > 5 * dx) << "Eq. 37 kept the light floe at its draft: heave up to " << hmax << " m";
  fs::remove_all(fs::temp_directory_path() / ("floe_val_light_eq37_" + std::to_string(getpid())));
}

namespace {
// Largest value of a time-series column.
double largest(const std::vector<double>& column) {
  double v = -1e300;
  for (double x : column) v = std::max(v, x);
  return v;
}

// Water left on a floe, run at its case's fluid-ice viscosity and at a lower one: the largest
// near-ice pressure and plastic strain of each ({calm, pumped}).
struct StrandedRuns {
  double calm_pressure, calm_strain, pumped_pressure, pumped_strain;
  double pumped_pressure_x;  // m: where the pumped run's largest near-ice pressure was
};
StrandedRuns run_stranded(const std::string& case_file, const std::string& lower_alpha) {
  const fs::path calm = fs::temp_directory_path() / ("floe_val_" + case_file + "_" + std::to_string(getpid()));
  const fs::path pumped = calm.string() + "_lower_alpha";
  for (const auto& [out, extra] : {std::pair{calm, std::string()},
                                   std::pair{pumped, " --set fluid.ice_interface.alpha=" + lower_alpha}}) {
    fs::remove_all(out);
    const int rc = run("run " + kCases + case_file + ".yaml --in-process --no-progress --no-plots --out " + out.string() + extra,
                       out.string() + ".log");
    EXPECT_EQ(rc, 0) << slurp(out.string() + ".log");
  }
  const char* p = "fluid_near_ice_fluid_pressure_max_Pa";
  auto c = columns(calm / "timeseries.csv");
  auto q = columns(pumped / "timeseries.csv");
  StrandedRuns r{largest(c[p]), largest(c["max_plastic_strain"]), largest(q[p]), largest(q["max_plastic_strain"]), NAN};
  const auto& pressure = q[p];
  const auto& x = q["fluid_near_ice_fluid_pressure_max_x_m"];
  if (!pressure.empty() && x.size() == pressure.size())
    r.pumped_pressure_x = x[std::max_element(pressure.begin(), pressure.end()) - pressure.begin()];
  fs::remove_all(calm);
  fs::remove_all(pumped);
  return r;
}

// The calm run: water at the floe (a near-ice pressure at all), near hydrostatic, an elastic floe.
void expect_calm(const StrandedRuns& r) {
  EXPECT_GT(r.calm_pressure, 100.0) << "no near-ice pressure column, or no water at the floe";
  EXPECT_LT(r.calm_pressure, 1000.0);
  EXPECT_EQ(r.calm_strain, 0.0);
}

}  // namespace

// A 2 x 3 particle column of water left on the floe's corner (cases/validation/stranded_water.yaml):
// with the case's fluid-ice viscosity (0.1) the water there stays near hydrostatic and the floe
// elastic; with the fluid's own 0.02 the column's pressure is pumped past 10 kPa and the floe
// yields, the event that broke the reduced case A floe away from its bending peak.
TEST(StrandedWater, AColumnOnTheFloeCornerStaysCalmWithTheInterfaceViscosity) {
  const auto r = run_stranded("stranded_water", "0.02");
  // Hydrostatic at the floe's bottom is rho g 0.0445 D = 175 Pa; the start adds a transient.
  expect_calm(r);
  EXPECT_GT(r.pumped_pressure, 10000.0);
  EXPECT_GT(r.pumped_strain, 0.1);
}

// Two fluid particles left on the floe's top (cases/validation/stranded_droplet.yaml), what an
// overwash leaves: with the overwash cases' fluid-ice viscosity (0.2) the droplet stays near
// hydrostatic and the floe elastic; with 0.1, which holds the 2 x 3 column above, its pressure
// grows past 5 kPa within t = 1.3 sqrt(D/g) (it goes on to a numerical failure).
TEST(StrandedWater, ADropletOnTheFloeStaysCalmWithTheOverwashCasesViscosity) {
  const auto r = run_stranded("stranded_droplet", "0.1");
  expect_calm(r);
  EXPECT_GT(r.pumped_pressure, 5000.0);
  // The pumped pressure is the droplet's (x = 1.3-1.325 D), not the water under the floe's ends.
  const double D = 0.4;
  EXPECT_NEAR(r.pumped_pressure_x, 1.3125 * D, 0.05 * D);
}

// The README's first command runs cases/default.yaml: the wave must break the floe in bending
// into two real pieces (no particle crushed off on its own), about 0.44 m from its up-wave edge.
TEST(Demo, TheWaveBreaksTheFloeIntoTwoPieces) {
  const fs::path out = fs::temp_directory_path() / ("floe_val_demo_" + std::to_string(getpid()));
  fs::remove_all(out);
  ASSERT_EQ(run("run " + std::string(FLOE_SOURCE_DIR) + "/cases/default.yaml --in-process --no-progress --no-plots --out " +
                    out.string(),
                out.string() + ".log"),
            0)
      << slurp(out.string() + ".log");
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"pieces\": 2,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"fragments\": 2,"), std::string::npos) << summary;
  const auto at = summary.find("\"fracture_length_m\": ");
  ASSERT_NE(at, std::string::npos);
  const double length = std::stod(summary.substr(at + 21));
  EXPECT_GT(length, 0.35);
  EXPECT_LT(length, 0.55);
  // The event was written to fracture_events.csv when it was found: t_s,t_nd,x_m,along_m,...
  std::istringstream events(slurp(out / "fracture_events.csv"));
  std::string header, first;
  std::getline(events, header);
  std::getline(events, first);
  EXPECT_EQ(header, "t_s,t_nd,x_m,along_m,along_over_D");
  std::vector<double> cols;
  std::istringstream row(first);
  for (std::string c; std::getline(row, c, ',');) cols.push_back(std::stod(c));
  ASSERT_EQ(cols.size(), 5u) << first;
  EXPECT_NEAR(cols[3], length, 1e-9);
  EXPECT_NEAR(cols[4], length / 0.2, 1e-9);
  const auto lengths = summary.find("\"piece_lengths_m\": [");
  ASSERT_NE(lengths, std::string::npos);
  std::istringstream in(summary.substr(lengths + 20));
  double a = 0, b = 0;
  char comma = 0;
  in >> a >> comma >> b;
  EXPECT_GT(std::min(a, b), 0.3) << "a piece of " << std::min(a, b) << " m";
  // The pieces share the floe between them, the crack in the middle of its slant (a slanted
  // crack's overlap once counted twice).
  EXPECT_NEAR(a + b, 1.0, 1e-9);
  const auto floe_length = summary.find("\"floe_length_m\": ");
  ASSERT_NE(floe_length, std::string::npos) << summary;
  EXPECT_NEAR(std::stod(summary.substr(floe_length + 17)), 1.0, 1e-9);
  // By the paper's strain indicator the first crack through the thickness is the one that parted
  // the pieces; later cracks through it may not have parted yet, so there are at least as many.
  const auto crack = summary.find("\"crack_fracture_length_m\": ");
  ASSERT_NE(crack, std::string::npos) << summary;
  EXPECT_NEAR(std::stod(summary.substr(crack + 27)), length, 0.01);
  const auto by_cracks = summary.find("\"pieces_by_cracks\": ");
  ASSERT_NE(by_cracks, std::string::npos) << summary;
  EXPECT_GE(std::stoi(summary.substr(by_cracks + 20)), 2);
  fs::remove_all(out);
}

// floecoupler check gives a regular-wave case the thin-beam estimate of its floe's bending: case
// B's wave (H = 0.1 D, T = 7.43) bends its 2 D floe to 0.87 sigma_f at mid-length (the Python
// cross-check of docs/validation-notes.md, session 9, gives 10.85 kPa at 1.00 D), and the floe
// of 4 particle rows yields at 4/3 of sigma_f unless flexural_strength_at: surface.
TEST(BeamTheory, CheckGivesCaseBsFloeItsFibreStressAndWhereItYields) {
  const fs::path log = fs::temp_directory_path() / ("floe_val_beam_" + std::to_string(getpid()) + ".log");
  const std::string paper = std::string(FLOE_SOURCE_DIR) + "/cases/paper/case_b.yaml";
  ASSERT_EQ(run("check " + paper, log), 0) << slurp(log);
  std::string out = slurp(log);
  EXPECT_NE(out.find("beam theory   fibre stress 10.8 kPa = 0.87 sigma_f, 0.4 m (1.00 D) from the up-wave edge"),
            std::string::npos) << out;
  EXPECT_NE(out.find("yields at a fibre stress of 1.33 sigma_f"), std::string::npos) << out;
  // With its own waves (tools/hydroelastic_floe.py gives the same): 9.44 kPa at the middle, and
  // the floe is nearly transparent.
  EXPECT_NE(out.find("plate theory  fibre stress 9.44 kPa = 0.76 sigma_f, 0.4 m (1.00 D) from the up-wave edge"),
            std::string::npos) << out;
  EXPECT_NE(out.find("R = 0.007, T = 1.000"), std::string::npos) << out;
  EXPECT_EQ(out.find("floe lattice"), std::string::npos) << out;  // 0.05 D is 4 dx exactly
  ASSERT_EQ(run("check " + paper + " --set ice.material.flexural_strength_at=surface", log), 0) << slurp(log);
  out = slurp(log);
  EXPECT_NE(out.find("yields at a fibre stress of 1.00 sigma_f"), std::string::npos) << out;
  fs::remove(log);
}

// Case F's floe (th_i / L = 0.0457, Table 3) is 7.31 particles thick at the paper's dx: check says
// it is built 7 rows thick, and bends that floe.
TEST(BeamTheory, CheckSaysCaseFsFloeIsBuiltOfWholeRows) {
  const fs::path log = fs::temp_directory_path() / ("floe_val_lattice_" + std::to_string(getpid()) + ".log");
  ASSERT_EQ(run("check " + std::string(FLOE_SOURCE_DIR) + "/cases/paper/case_f.yaml", log), 0) << slurp(log);
  const std::string out = slurp(log);
  EXPECT_NE(out.find("floe lattice  the floe is built of whole particles of dx = 0.005 m, 160 x 7: 0.035 m thick "
                     "(-4.3% of ice.floe.thickness 0.03656 m, bending stiffness -12.3%)"),
            std::string::npos) << out;
  EXPECT_NE(out.find("(7 particle rows, flexural_strength_at: particles)"), std::string::npos) << out;
  fs::remove(log);
}

// floecoupler check names the fluid-ice viscosity and warns when stranded water could be pumped.
TEST(StrandedWater, CheckWarnsBelowTheInterfaceViscosityThatHoldsIt) {
  const fs::path log = fs::temp_directory_path() / ("floe_val_check_" + std::to_string(getpid()) + ".log");
  ASSERT_EQ(run("check " + kCases + "stranded_water.yaml", log), 0) << slurp(log);
  std::string out = slurp(log);
  EXPECT_NE(out.find("Monaghan alpha 0.1 at the fluid-ice pairs"), std::string::npos) << out;
  EXPECT_EQ(out.find("warning"), std::string::npos) << out;
  ASSERT_EQ(run("check " + kCases + "stranded_water.yaml --set fluid.ice_interface.alpha=0.02", log), 0) << slurp(log);
  out = slurp(log);
  EXPECT_NE(out.find("warning       n > 4 with a fluid-ice alpha below 0.1"), std::string::npos) << out;
  EXPECT_NE(out.find("fluid.ice_interface.alpha: 0.1"), std::string::npos) << out;
  // A floe in still water strands nothing: no warning at the same alpha.
  ASSERT_EQ(run("check " + kCases + "floating_floe.yaml --set fluid.ice_interface.alpha=0.02", log), 0) << slurp(log);
  EXPECT_EQ(slurp(log).find("warning"), std::string::npos) << slurp(log);
  // A wave that washes over the floe leaves droplets: 0.2 (docs/coupling.md).
  const std::string solitary = std::string(FLOE_SOURCE_DIR) + "/cases/paper/solitary_h030.yaml";
  ASSERT_EQ(run("check " + solitary, log), 0) << slurp(log);
  EXPECT_EQ(slurp(log).find("warning"), std::string::npos) << slurp(log);
  ASSERT_EQ(run("check " + solitary + " --set fluid.ice_interface.alpha=0.1", log), 0) << slurp(log);
  out = slurp(log);
  EXPECT_NE(out.find("warning       a solitary or focused wave with a fluid-ice alpha below 0.2"), std::string::npos) << out;
  EXPECT_NE(out.find("fluid.ice_interface.alpha: 0.2"), std::string::npos) << out;
  fs::remove(log);
}
