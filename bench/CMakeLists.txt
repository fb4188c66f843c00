# hatch_bench: Google Benchmark timings of seeding, the SPH solver and the stages before the camera
# (load, surface index, outline topology) (scripts/bench.sh).
find_package(benchmark CONFIG REQUIRED)
add_executable(hatch_bench sph_bench.cpp prepare_bench.cpp bench_fixtures.cpp)
target_include_directories(hatch_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)  # sph/sph_internal.h: neighbour search
target_link_libraries(hatch_bench PRIVATE hatch_sph hatch_geometry hatch_mesh hatch_view benchmark::benchmark OpenMP::OpenMP_CXX
  hatch_warnings)
if(TARGET hatch_seed)
  target_link_libraries(hatch_bench PRIVATE hatch_seed)
  target_compile_definitions(hatch_bench PRIVATE HATCH_BENCH_HAVE_SEED=1)
endif()
