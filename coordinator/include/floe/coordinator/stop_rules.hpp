#pragma once
// The run.stop_* keys that end a run before t_end. A breakup study needs the run only until
// shortly after the floe broke (Section 5.1.1), a sweep only until it yielded (Fig. 13).
#include <string>

#include "floe/coordinator/case_file.hpp"

namespace floe::coordinator {

struct BreakupSoFar {
  double first_fracture_t_s;     // first piece boundary (separation, Eq. 40); NaN: none yet
  double first_through_crack_t_s;  // first crack through the thickness (eps_p >= 0.1); NaN: none
  double max_plastic_strain;     // away from the floe's ends (a chip does not count)
};

// What ended the run at t_s ("run.stop_after_fracture after the first fracture", ...), or an
// empty string to go on.
std::string stop_rule_met(const RunSettings& run, double t_s, const BreakupSoFar& b);

}  // namespace floe::coordinator
