# Each area owns tests/<area>/CMakeLists.txt. Labels: unit, integration, validation, long.
include(GoogleTest)
set(FLOE_SOURCE_DIR ${PROJECT_SOURCE_DIR})
# Published data the tests compare against, with their sources (data/README.md).
set(FLOE_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
foreach(area repo sph bus service_kit coupling fluid ice coordinator cases faults fuzz replay tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
