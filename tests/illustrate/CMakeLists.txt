set(illustrate_test_libs hatch_illustrate)
foreach(lib hatch_seed hatch_sph hatch_output)  # guard while those stages are being written
  if(TARGET ${lib})
    list(APPEND illustrate_test_libs ${lib})
  endif()
endforeach()
hatch_test(illustrate_test
  SOURCES scene.cpp quality.cpp field_test.cpp illustrate_test.cpp
  LIBS ${illustrate_test_libs})
