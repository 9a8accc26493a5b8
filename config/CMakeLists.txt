add_library(floe_config src/section.cpp src/memory_budget.cpp)
target_include_directories(floe_config PUBLIC include)
target_link_libraries(floe_config PUBLIC yaml-cpp floe_build_version)
floe_target_defaults(floe_config)

# floe_build_version: floe::build_version() (floe/build_version.hpp), refreshed at every build.
set(FLOE_BUILD_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/build_version.cpp)
add_custom_target(floe_build_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DOUT=${FLOE_BUILD_VERSION_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_version.cmake
  BYPRODUCTS ${FLOE_BUILD_VERSION_CPP}
  COMMENT "" VERBATIM)
add_library(floe_build_version STATIC ${FLOE_BUILD_VERSION_CPP})
add_dependencies(floe_build_version floe_build_version_file)
target_include_directories(floe_build_version PUBLIC include)
floe_target_defaults(floe_build_version)
