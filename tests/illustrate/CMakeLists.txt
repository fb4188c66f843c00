hatch_test(illustrate_test INTERNALS
  SOURCES scene.cpp quality.cpp field_test.cpp illustrate_test.cpp tone_map_test.cpp cast_shadow_test.cpp normal_bound_test.cpp
    tone_response_test.cpp
  LIBS hatch_illustrate hatch_seed hatch_sph hatch_output)
