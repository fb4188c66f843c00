find_package(GTest REQUIRED CONFIG)
include(GoogleTest)

# Shared test support: the mesh suite (generated fixtures + shipped models).
add_library(hatch_test_support STATIC support/mesh_suite.cpp)
target_link_libraries(hatch_test_support PUBLIC hatch_mesh GTest::gtest)
target_include_directories(hatch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(hatch_test_support PUBLIC
  HATCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  HATCH_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  HATCH_BINARY="$<TARGET_FILE:hatch>")

# hatch_test(<name> [INTERNALS] SOURCES <files...> LIBS <targets...>): one GoogleTest
# executable, registered with ctest, linked to the stage libraries it tests. INTERNALS:
# the test also reaches the library's own headers ("sph/sph_internal.h", from src/).
function(hatch_test name)
  cmake_parse_arguments(T "INTERNALS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_INTERNALS)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} hatch_test_support GTest::gtest_main hatch_warnings)
  # Passive OpenMP waits: spinning idle threads slow a loaded machine badly (8x measured).
  # Sanitized builds run several times slower: they get a longer timeout.
  if(HATCH_SANITIZE)
    set(timeout 3600)
  else()
    set(timeout 900)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${timeout} ENVIRONMENT OMP_WAIT_POLICY=passive)
endfunction()

foreach(m core mesh geometry draw plot view seed sph illustrate output batch compare cli golden fuzz)
  add_subdirectory(${m})
endforeach()
