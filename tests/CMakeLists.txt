find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Shared test support: the mesh suite (generated fixtures + shipped models).
add_library(hatch_test_support STATIC support/mesh_suite.cpp)
target_link_libraries(hatch_test_support PUBLIC hatch::core GTest::gtest)
target_include_directories(hatch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hatch_test_support PUBLIC
  HATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HATCH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  HATCH_BINARY="$<TARGET_FILE:hatch>")

# hatch_test(<name> <sources...>): one GoogleTest executable, registered with ctest.
function(hatch_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hatch_test_support GTest::gtest_main hatch_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

foreach(m core mesh geometry draw view seed sph illustrate output render cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
