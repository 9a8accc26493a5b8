# Ice solver library (issue 4). ice_service/main.cpp (the service) is wired elsewhere.
add_library(floe_ice
  src/material.cpp
  src/floating_beam.cpp
  src/hydroelastic_plate.cpp
  src/floe_lattice.cpp
  src/constitutive.cpp
  src/bonds.cpp
  src/separation.cpp
  src/crack_sites.cpp
  src/parse_ice_section.cpp
  src/ice_solver.cpp
  src/reference_configuration.cpp
  src/total_lagrangian.cpp
  src/ice_output.cpp
)
target_include_directories(floe_ice PUBLIC include)
target_link_libraries(floe_ice PUBLIC floe_sph floe_config OpenMP::OpenMP_CXX)
floe_target_defaults(floe_ice)
