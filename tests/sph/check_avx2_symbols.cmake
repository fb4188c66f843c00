# An instruction-set copy of the pair loops (src/sph/pair_terms_<COPY>.cpp, COPY avx2 or
# avx512) must define exactly one global symbol, its table of function pointers, and no
# weak (inline, COMDAT) ones: the linker could otherwise keep that copy of a shared inline
# function for the whole program, which would crash on a processor without the instructions.
#   cmake -DNM=<nm> -DCOPY=<avx2|avx512> -DOBJECTS=<the objects of hatch_sph> -P check_avx2_symbols.cmake
if(NOT COPY)
  set(COPY avx2)
endif()
set(object "")
foreach(o IN LISTS OBJECTS)
  if(o MATCHES "pair_terms_${COPY}\\.")
    set(object "${o}")
  endif()
endforeach()
if(NOT object)
  message(FATAL_ERROR "no pair_terms_${COPY} object among: ${OBJECTS}")
endif()
execute_process(COMMAND "${NM}" -g --defined-only "${object}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${object}")
endif()
string(STRIP "${out}" out)
string(REPLACE "\n" ";" lines "${out}")
# A sanitized build (HATCH_SANITIZE) adds ASan's own registration symbols (__odr_asan.NAME, ...):
# data for its runtime, not code the linker could share, so they are not counted.
list(FILTER lines EXCLUDE REGEX " __(odr_asan|asan|ubsan|sancov)")
list(JOIN lines "\n" out)
list(LENGTH lines count)
string(LENGTH "${COPY}" length)
if(NOT count EQUAL 1 OR NOT out MATCHES " D _ZN5hatch6detail5pairs${length}${COPY}5loopsE$")
  message(FATAL_ERROR "${object} defines other global symbols than hatch::detail::pairs::${COPY}::loops:\n${out}")
endif()
message(STATUS "pair_terms_${COPY}: only hatch::detail::pairs::${COPY}::loops is defined")
