#pragma once
// The wave a relaxation zone drives its water towards (docs/fluid-model.md, "Relaxation zone"):
// elevation and velocity of the configured wave in the tank's frame, x from the wall's rest
// position, y from the bed, t since the wave's start_time, with the wavemaker's ramp.
#include <memory>

#include "floe/fluid/config.hpp"

namespace floe::fluid {

struct WaveVelocity {
  double u = 0.0, v = 0.0;
};

class TargetWave {
 public:
  virtual ~TargetWave() = default;
  // Elevation above the still water level.
  virtual double elevation(double x, double t) const = 0;
  // Velocity at height y_s above the bed of the still water column (0 <= y_s <= D): the
  // caller stretches the wet column onto it (Wheeler: y_s = y D / (D + eta)).
  virtual WaveVelocity velocity(double x, double y_s, double t) const = 0;
  // The uniform current that carries back the wave's mean mass flux (its Stokes drift), so
  // that the zone's water stays in a closed tank: -sum g a^2 / (2 c D), ramped (Altomare et
  // al. 2017's drift correction). 0 for a solitary wave, whose volume the wall supplies.
  virtual double return_current(double /*t*/) const { return 0.0; }
};

// Regular: linear, or second-order Stokes when wavemaker.second_order is set; solitary: first
// order (Boussinesq), as Goring's paddle; focused: the linear sum. nullptr for none.
std::unique_ptr<TargetWave> make_target_wave(const WavemakerConfig& c, double depth, double g);

// Weight of the target in the zone: (exp(s^3.5) - 1) / (e - 1), s = 1 - x / L from 1 at the
// wall to 0 at the zone's end (Jacobsen, Fuhrman & Fredsoe 2012, waves2Foam), 0 beyond.
double relaxation_weight(double x, double zone_length);

}  // namespace floe::fluid
