#pragma once
// Cracks by the paper's breakup indicator (Section 5.1.2, Fig. 13): where the accumulated
// plastic strain reaches about 0.1 the ice is broken, whether or not the bonds across the crack
// have yet stretched far enough for the separation test (Eq. 40) to part the pieces. A plastic
// hinge in a floe a few particles thick mostly rotates, so the stretch test can lag the crack by
// many wave periods (docs/notes/validation-notebook.md, session 10).
#include <span>
#include <vector>

namespace floe::ice {

inline constexpr double kBreakingPlasticStrain = 0.1;  // Section 5.1.2

// A face crushed within this many particle spacings of the floe's ends cuts off a chip, not a
// piece: the breakup diagnostics and the sweep's breaking test look only farther in. The
// coordinator judges a crack site by its strain-weighted centre, the sweep each particle by its
// column's, so the two can differ by a column at the margin. Damage from overwash can reach
// farther in (docs/notes/validation-notebook.md, sessions 13-14); that is breakage, and it counts.
inline constexpr double kChipMarginSpacings = 4.0;

struct CrackSite {
  // Strain-weighted centre of its cracked particles, measured from the floe's up-wave edge in
  // the floe as it lay at t = 0 [m].
  double along = 0.0;
  // Share of the floe's rows that hold a cracked particle in the site's columns; 1 when the
  // crack runs through the thickness.
  double depth_fraction = 0.0;
  double max_plastic_strain = 0.0;
  double begin = 0.0, end = 0.0;  // the span of its columns, from the up-wave edge [m]
  bool through() const { return depth_fraction >= 1.0; }
};

// The floe's initial lattice: nx columns by ny rows of spacing dx, particle k = row * nx + column
// (the solver's order). A site is a run of columns holding particles with eps_p >= threshold;
// runs one clean column apart are one site, so an inclined or zig-zag crack stays one. In order
// along the floe.
std::vector<CrackSite> find_crack_sites(std::span<const double> eps_p, long nx, long ny, double dx,
                                        double threshold = kBreakingPlasticStrain);

}  // namespace floe::ice
