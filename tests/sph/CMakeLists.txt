hatch_test(sph_test INTERNALS
  SOURCES kernel_test.cpp interpolation_test.cpp solver_test.cpp baseline_test.cpp seeded_test.cpp neighbours_test.cpp
  LIBS hatch_sph hatch_seed OpenMP::OpenMP_CXX)

# The AVX2 and AVX-512 pair loops share no code with the rest of the program (check_avx2_symbols.cmake).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_test(NAME PairLoops.Avx2ObjectDefinesOnlyItsTable
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DCOPY=avx2 "-DOBJECTS=$<TARGET_OBJECTS:hatch_sph>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_avx2_symbols.cmake)
  add_test(NAME PairLoops.Avx512ObjectDefinesOnlyItsTable
           COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DCOPY=avx512 "-DOBJECTS=$<TARGET_OBJECTS:hatch_sph>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_avx2_symbols.cmake)
endif()
