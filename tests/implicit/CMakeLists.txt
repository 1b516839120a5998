# Tests of the implicit integrator (plugin/implicit, docs/implicit.md).
#   unit (quick): the pure C++ parts, no LIGGGHTS, no MPI
#   integration: LIGGGHTS runs through the launcher (and LD_PRELOAD), quick or long
if(NOT SINTER_WITH_IMPLICIT)
  return()  # the plugin is built without the implicit integrator
endif()
include(GoogleTest)

add_executable(sinter_implicit_unit_tests
  test_pcg.cpp
  test_viscous_network.cpp
  test_step_control.cpp
  test_diagnostics.cpp
  test_two_sphere_scheme.cpp
  test_neck_impulse.cpp)
target_link_libraries(sinter_implicit_unit_tests PRIVATE sinter_implicit_core GTest::gtest_main)
target_compile_options(sinter_implicit_unit_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(sinter_implicit_unit_tests
  DISCOVERY_TIMEOUT 60
  TEST_PREFIX "implicit."
  PROPERTIES LABELS quick)  # one label only: gtest_discover_tests splits lists; select with -R "^implicit\\."

set(_implicit_env
  "SINTER_LAUNCHER=${SINTER_LAUNCHER}"
  "SINTER_PLUGIN=${SINTER_PLUGIN}"
  "SINTER_WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/work"
  "OMPI_ALLOW_RUN_AS_ROOT=1"
  "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# name, script, label, timeout [s], extra arguments
function(sinter_implicit_test name script label timeout)
  add_test(NAME implicit.${name}
           COMMAND ${SINTER_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(implicit.${name} PROPERTIES
    LABELS "${label};implicit"
    TIMEOUT ${timeout}
    ENVIRONMENT "${_implicit_env}")
endfunction()

sinter_implicit_test(closed_form         test_closed_form.py  quick 120)
sinter_implicit_test(closed_form_preload test_closed_form.py  quick 120 --preload)
sinter_implicit_test(options             test_options.py      quick 180)
sinter_implicit_test(mpi_and_restart     test_mpi_restart.py  quick 300)
sinter_implicit_test(mixed_packing       test_mixed_packing.py quick 300)
sinter_implicit_test(exact_impulse       test_exact_impulse.py quick 180)
sinter_implicit_test(capped_spring       test_position_implicit.py quick 60 capped_spring)
sinter_implicit_test(loaded_chain        test_position_implicit.py quick 60 loaded_chain)
sinter_implicit_test(sweep_ni_rich       test_sweep_ni_rich.py long 900)
sinter_implicit_test(explicit_vs_implicit test_explicit_vs_implicit.py long 2400)
sinter_python_environment()
