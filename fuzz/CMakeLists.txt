# libFuzzer targets (configure preset `fuzz`, clang 14; run them with scripts/fuzz.sh).
#
# The library and the CLI parsers are instrumented for coverage (fuzzer-no-link) and built with
# AddressSanitizer + UBSan; only the targets link the libFuzzer driver. See docs/fuzzing.md.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPINDLE_FUZZ needs clang (libFuzzer); use `cmake --preset fuzz`")
endif()

set(SPINDLE_FUZZ_COMPILE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                         -fno-omit-frame-pointer)
set(SPINDLE_FUZZ_LINK -fsanitize=fuzzer,address,undefined)

# Instrument the code under test. Other executables that link it (the CLI tool) get the sanitizer
# runtimes through the interface link options.
foreach(lib spindle spindle_cli_util)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${SPINDLE_FUZZ_COMPILE})
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

function(spindle_fuzzer name source)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${SPINDLE_FUZZ_COMPILE})
  target_link_options(${name} PRIVATE ${SPINDLE_FUZZ_LINK})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE SPINDLE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz/bin)
  list(APPEND SPINDLE_FUZZERS ${name})
  set(SPINDLE_FUZZERS ${SPINDLE_FUZZERS} PARENT_SCOPE)
endfunction()

spindle_fuzzer(fuzz_urdf fuzz_urdf.cpp spindle)
spindle_fuzzer(fuzz_submechanism_yaml fuzz_submechanism_yaml.cpp spindle)
spindle_fuzzer(fuzz_smurf fuzz_smurf.cpp spindle)
if(TARGET spindle_cli_util)
  spindle_fuzzer(fuzz_vector_parse fuzz_vector_parse.cpp spindle_cli_util)
  spindle_fuzzer(fuzz_csv_table fuzz_csv_table.cpp spindle_cli_util)
else()
  message(WARNING "spindle_cli_util not available (CLI11 missing): no fuzzers for the CLI parsers")
endif()

add_custom_target(spindle_fuzzers DEPENDS ${SPINDLE_FUZZERS})
