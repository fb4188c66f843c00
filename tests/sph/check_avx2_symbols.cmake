# The AVX2 copy of the pair loops (src/sph/pair_terms_avx2.cpp) must define exactly one
# global symbol, its table of function pointers, and no weak (inline, COMDAT) ones: the
# linker could otherwise keep an AVX2 copy of a shared inline function for the whole
# program, which would crash on a processor without AVX2.
#   cmake -DNM=<nm> -DOBJECTS=<the objects of hatch_sph> -P check_avx2_symbols.cmake
set(object "")
foreach(o IN LISTS OBJECTS)
  if(o MATCHES "pair_terms_avx2")
    set(object "${o}")
  endif()
endforeach()
if(NOT object)
  message(FATAL_ERROR "no pair_terms_avx2 object among: ${OBJECTS}")
endif()
execute_process(COMMAND "${NM}" -g --defined-only "${object}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${object}")
endif()
string(STRIP "${out}" out)
string(REPLACE "\n" ";" lines "${out}")
list(LENGTH lines count)
if(NOT count EQUAL 1 OR NOT out MATCHES " D _ZN5hatch5pairs4avx25loopsE$")
  message(FATAL_ERROR "${object} defines other global symbols than hatch::pairs::avx2::loops:\n${out}")
endif()
message(STATUS "pair_terms_avx2: only hatch::pairs::avx2::loops is defined")
