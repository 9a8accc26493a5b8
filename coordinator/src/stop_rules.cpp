#include "floe/coordinator/stop_rules.hpp"

#include <cmath>

namespace floe::coordinator {

std::string stop_rule_met(const RunSettings& run, double t_s, const BreakupSoFar& b) {
  if (run.stop_after_fracture_s > 0 && !std::isnan(b.first_fracture_t_s) &&
      t_s >= b.first_fracture_t_s + run.stop_after_fracture_s)
    return "run.stop_after_fracture after the first fracture";
  if (run.stop_after_crack_s > 0 && !std::isnan(b.first_through_crack_t_s) &&
      t_s >= b.first_through_crack_t_s + run.stop_after_crack_s)
    return "run.stop_after_crack after the first crack through the thickness";
  if (run.stop_at_plastic_strain > 0 && b.max_plastic_strain >= run.stop_at_plastic_strain)
    return "run.stop_at_plastic_strain when the largest plastic strain away from the floe's ends reached it";
  return "";
}

}  // namespace floe::coordinator
