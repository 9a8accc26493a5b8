# Fluid solver tests. Labels: unit (fast), validation (each < 2 min on 2 cores, Release),
# long (the same validations at finer resolution, FLOE_FLUID_FINE=1).
add_executable(fluid_unit_tests test_fluid_unit.cpp)
target_link_libraries(fluid_unit_tests PRIVATE floe_fluid GTest::gtest_main)
floe_target_defaults(fluid_unit_tests)
gtest_discover_tests(fluid_unit_tests PROPERTIES LABELS unit)

add_executable(fluid_validation_tests test_fluid_validation.cpp)
target_link_libraries(fluid_validation_tests PRIVATE floe_fluid GTest::gtest_main)
target_compile_definitions(fluid_validation_tests PRIVATE
  FLOE_SOURCE_DIR="${FLOE_SOURCE_DIR}" FLOE_SHARED_DIR="${FLOE_SHARED_DIR}")
floe_target_defaults(fluid_validation_tests)
foreach(name StillTank StillTankSmallKernel StillTankHexagonal DamBreak SolitaryWave RegularWave)
  add_test(NAME fluid_validation.${name}
           COMMAND fluid_validation_tests --gtest_filter=FluidValidation.${name})
  set_tests_properties(fluid_validation.${name} PROPERTIES LABELS validation TIMEOUT 600)
  add_test(NAME fluid_long.${name}
           COMMAND fluid_validation_tests --gtest_filter=FluidValidation.${name})
  set_tests_properties(fluid_long.${name} PROPERTIES LABELS long TIMEOUT 7200
                       ENVIRONMENT FLOE_FLUID_FINE=1)
endforeach()
# The brief's strict dam-break tolerances (5% for T <= 3, 10% overall): a known failure.
add_test(NAME fluid_long.DamBreakStrict
         COMMAND fluid_validation_tests --gtest_filter=FluidValidation.DamBreakStrict)
set_tests_properties(fluid_long.DamBreakStrict PROPERTIES LABELS long TIMEOUT 7200
                     ENVIRONMENT FLOE_FLUID_FINE=1)
