cmake_minimum_required(VERSION 3.20)
project(hatch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HATCH_BUILD_TESTS "Build the tests (default: when top-level)" ${PROJECT_IS_TOP_LEVEL})
option(HATCH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ${PROJECT_IS_TOP_LEVEL})
option(HATCH_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/test.sh --sanitize)" OFF)
if(HATCH_SANITIZE)
  # Any finding stops the process with a report: a test that trips one fails.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
option(HATCH_FUZZ "Build the libFuzzer targets in fuzz/ (clang++ only; scripts/fuzz.sh)" OFF)
if(HATCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HATCH_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # The project's code is instrumented for coverage; the executables link libFuzzer (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -g)
  add_link_options(-fsanitize=address,undefined)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Dependencies: Debian packages only (../shared/DEPENDENCIES.md for the pitfalls).
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nanoflann 1.4 REQUIRED CONFIG)
find_package(FastFloat REQUIRED CONFIG)       # the mesh scanners' number parsing
find_package(OpenSubdiv REQUIRED MODULE)      # our cmake/FindOpenSubdiv.cmake, never the broken config
find_package(OpenMP REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(pugixml REQUIRED)               # hatch compare's SVG reader
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-png)

add_library(hatch_warnings INTERFACE)
target_compile_options(hatch_warnings INTERFACE -Wall -Wextra -Wpedantic)

# hatch_module(<name> SOURCES ... DEPS ...): one static library per pipeline stage.
# include/hatch holds each stage's contract; headers under src/ are the library's own
# (included as "<stage>/<file>.h").
function(hatch_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(hatch_${name} STATIC ${M_SOURCES})
  target_include_directories(hatch_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hatch_${name} PUBLIC Eigen3::Eigen ${M_DEPS} PRIVATE hatch_warnings)
  set_target_properties(hatch_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

set(HATCH_MODULES core mesh geometry draw plot view seed sph illustrate output render batch compare)
foreach(m IN LISTS HATCH_MODULES)
  add_subdirectory(src/${m})
endforeach()

# The whole library, every stage (hatch_core is the core stage alone).
add_library(hatch_all INTERFACE)
target_link_libraries(hatch_all INTERFACE hatch_render hatch_batch)
add_library(hatch::hatch ALIAS hatch_all)

add_executable(hatch app/main.cpp app/options.cpp app/batch_options.cpp app/batch_cli.cpp app/progress.cpp
  app/config.cpp app/compare_cli.cpp)
target_link_libraries(hatch PRIVATE hatch::hatch hatch_compare CLI11::CLI11 hatch_warnings)
target_compile_definitions(hatch PRIVATE HATCH_VERSION="${PROJECT_VERSION}"
  HATCH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_subdirectory(fuzz)  # the fuzz targets' bodies; with HATCH_FUZZ, the libFuzzer executables

if(HATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HATCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Measurement tools (not installed): the field comparison of docs/method.md.
add_executable(compare_fields tools/compare_fields.cpp)
target_include_directories(compare_fields PRIVATE ${PROJECT_SOURCE_DIR}/src)  # geometry/point_cloud.h
target_link_libraries(compare_fields PRIVATE hatch::hatch nanoflann::nanoflann)

# cmake --install build --prefix P: P/bin/hatch, and the plotter profiles (--plotter NAME)
# and presets (--config NAME) in P/share/hatch/{plotters,presets}, found from P/bin/hatch
# (app/main.cpp: dataDirs), so the two paths stay literal.
install(TARGETS hatch RUNTIME DESTINATION bin)
install(DIRECTORY data/plotters data/presets data/tone-maps DESTINATION share/hatch FILES_MATCHING PATTERN "*.toml")
