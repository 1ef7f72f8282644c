# libFuzzer targets, one per parser (built only with -DCHASERIG_FUZZ=ON and clang; scripts/fuzz
# builds and runs them). Each crash found is fixed and its input kept in regressions/NAME/.
set(CHASERIG_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_custom_target(fuzz_all)
function(chaserig_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${CHASERIG_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE ${CHASERIG_FUZZ_FLAGS})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} chaserig_warnings)
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

chaserig_fuzzer(device_uri LIBS chaserig_acquisition)
chaserig_fuzzer(model_json LIBS chaserig_fitting)
chaserig_fuzzer(display_json LIBS chaserig_stimulus)
chaserig_fuzzer(fit_json LIBS chaserig_fitting)
chaserig_fuzzer(session_tsv LIBS chaserig_acquisition)
chaserig_fuzzer(csv_import LIBS chaserig_acquisition)
