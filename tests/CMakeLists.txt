# Each area owns tests/<area>/CMakeLists.txt. Labels: unit, integration, validation, long.
include(GoogleTest)
set(FLOE_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(FLOE_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
foreach(area sph bus coupling fluid ice coordinator cases faults fuzz replay tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
