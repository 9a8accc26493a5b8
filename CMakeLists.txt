cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5 needs it.
project(floecoupler VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# All programs side by side, so floecoupler finds the services next to itself.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FLOE_WERROR "Treat warnings as errors" OFF)
option(FLOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLOE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLOE_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Floating-point results must not depend on how the compiler contracts a*b+c:
# the multi-process and in-process runs of one case give the same bits.
add_compile_options(-ffp-contract=off)

# The x86-64 level the programs are built for. v3 (AVX2) runs the fluid's pair loops 4 pairs
# per instruction instead of 2 (about 1.2x per step on 2 threads, docs/fluid-model.md); the
# loops give the same bits at either level (test fluid.same_bits_at_x86_levels), so a
# simulation's results do not depend on this choice, only its speed. auto: v3 where the build
# machine can run it, else v2. Set it by hand when the programs run on other hosts than the
# one that builds them (deploy/README.md); none leaves -march to CMAKE_CXX_FLAGS.
set(FLOE_X86_LEVEL "auto" CACHE STRING "x86-64 level for -march: auto, v2, v3 or none")
set_property(CACHE FLOE_X86_LEVEL PROPERTY STRINGS auto v2 v3 none)
# Can this machine run x86-64-v3 code? Built at that level and run: the features it needs one by
# one (GCC 12 and clang 14 both know these names), then an AVX2 instruction. Not when
# cross-compiling (nothing to run), and for other processors the answer is no.
set(FLOE_HOST_HAS_X86_64_V3 OFF)
if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs([=[
    #include <immintrin.h>
    int main() {
      __builtin_cpu_init();
      if (!(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
            __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("avx"))) return 1;
      volatile double a = 2.0;
      __m256d v = _mm256_sqrt_pd(_mm256_set1_pd(a));
      return _mm256_cvtsd_f64(v) > 1.0 ? 0 : 1;
    }]=] FLOE_HOST_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(FLOE_HOST_RUNS_X86_64_V3)
    set(FLOE_HOST_HAS_X86_64_V3 ON)
  endif()
endif()
if(FLOE_X86_LEVEL STREQUAL "auto")
  if(FLOE_HOST_HAS_X86_64_V3)
    set(floe_level v3)
  else()
    set(floe_level v2)
  endif()
elseif(FLOE_X86_LEVEL MATCHES "^(v2|v3|none)$")
  set(floe_level ${FLOE_X86_LEVEL})
else()
  message(FATAL_ERROR "FLOE_X86_LEVEL is '${FLOE_X86_LEVEL}': expected auto, v2, v3 or none")
endif()
if(NOT floe_level STREQUAL "none")
  add_compile_options(-march=x86-64-${floe_level})
endif()
message(STATUS "floecoupler: built for x86-64 level ${floe_level} (FLOE_X86_LEVEL=${FLOE_X86_LEVEL})")
set(FLOE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter)
if(FLOE_WERROR)
  list(APPEND FLOE_WARNINGS -Werror)
endif()
if(FLOE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Protobuf REQUIRED)
find_package(cppzmq REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Library targets, in dependency order:
#   floe_proto <- floe_bus <- floe_coordinator
#   floe_sph <- floe_coupling <- floe_fluid, floe_ice <- floe_case <- services, coordinator
function(floe_target_defaults tgt)
  target_compile_options(${tgt} PRIVATE ${FLOE_WARNINGS})
endfunction()

add_subdirectory(config)
add_subdirectory(proto)
add_subdirectory(bus)
add_subdirectory(sph)
add_subdirectory(coupling)
add_subdirectory(fluid_service)
add_subdirectory(ice_service)
add_subdirectory(service_kit)
add_subdirectory(fluid_service/service)
add_subdirectory(ice_service/service)
add_subdirectory(coordinator)
add_subdirectory(tools/python_ice_service)

if(FLOE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLOE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
