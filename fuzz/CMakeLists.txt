# The fuzz targets' bodies (entries.cpp) are built in every configuration: the normal
# suite replays tests/fuzz_corpus/ through them (tests/fuzz). With HATCH_FUZZ=ON (clang;
# scripts/fuzz.sh) each also becomes a libFuzzer executable fuzz_TARGET.
add_library(hatch_fuzz_entries STATIC entries.cpp ${PROJECT_SOURCE_DIR}/app/options.cpp
  ${PROJECT_SOURCE_DIR}/app/batch_options.cpp ${PROJECT_SOURCE_DIR}/app/config.cpp)
target_include_directories(hatch_fuzz_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(hatch_fuzz_entries PRIVATE HATCH_VERSION="${PROJECT_VERSION}"
  HATCH_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(hatch_fuzz_entries PUBLIC hatch::hatch hatch_compare CLI11::CLI11 PRIVATE hatch_warnings)

if(HATCH_FUZZ)
  foreach(target obj off ply stl svg options config plotter)
    add_executable(fuzz_${target} fuzzer.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE HATCH_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE hatch_fuzz_entries)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
