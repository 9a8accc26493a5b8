# Fluid solver library (issue 3). The service main (main.cpp) is added by its own issue.
add_library(floe_fluid
  src/checkpoint.cpp
  src/config.cpp
  src/driver.cpp
  src/focused_wave.cpp
  src/continuity.cpp
  src/momentum.cpp
  src/neighbours.cpp
  src/particles.cpp
  src/probes.cpp
  src/regular_wave.cpp
  src/relaxation_zone.cpp
  src/setup.cpp
  src/size_estimate.cpp
  src/solitary_wave.cpp
  src/solver.cpp
  src/sponge.cpp
  src/target_wave.cpp
  src/time_step.cpp
  src/wall_boundary.cpp
  src/wave_theory.cpp
)
target_include_directories(floe_fluid PUBLIC include)
target_link_libraries(floe_fluid PUBLIC floe_sph floe_config floe_coupling OpenMP::OpenMP_CXX)
floe_target_defaults(floe_fluid)
