# Tests of the sweep's explicit scheme in process (plugin/explicit,
# docs/sweep.md "The explicit scheme in process").
#   ported_functions (quick): its pure C++ parts against the sweep driver's Python
#   bad_input (quick): the fix's errors name the bad keyword
#   stability_guard (quick): no mass floor, the guard raises masses within a step
#   inprocess_vs_driver (long): a small compact sintered both ways
add_executable(sinter_explicit_probe explicit_probe.cpp)
target_link_libraries(sinter_explicit_probe PRIVATE sinter_explicit_core)
target_compile_options(sinter_explicit_probe PRIVATE -Wall -Wextra)

set(_explicit_env
  "SINTER_LAUNCHER=${SINTER_LAUNCHER}"
  "SINTER_PLUGIN=${SINTER_PLUGIN}"
  "SINTER_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "SINTER_WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work"
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

add_test(NAME explicit.ported_functions
         COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_ported_functions.py
                 $<TARGET_FILE:sinter_explicit_probe>)
set_tests_properties(explicit.ported_functions PROPERTIES LABELS "quick;explicit" TIMEOUT 120)

function(sinter_explicit_test name script label timeout)
  add_test(NAME explicit.${name} COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(explicit.${name} PROPERTIES
    LABELS "${label};explicit" TIMEOUT ${timeout} ENVIRONMENT "${_explicit_env}")
endfunction()
sinter_explicit_test(bad_input test_bad_input.py quick 180)
sinter_explicit_test(stability_guard test_stability_guard.py quick 600)
sinter_explicit_test(inprocess_vs_driver test_inprocess_vs_driver.py long 2400)
sinter_python_environment()
