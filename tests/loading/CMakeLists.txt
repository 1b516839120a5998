# Loading suite: LD_PRELOAD into the stock liggghts (serial, mpirun -np 2),
# the liggghts-sinter launcher's options, and the plugin's exported symbols.
# One ctest case per entry of CHECKS in check_loading.py; entries with a
# known bug are registered DISABLED with label known_bug.
set(_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_dir}/check_loading.py")
execute_process(
  COMMAND "${SINTER_PYTHON}" "${_dir}/check_loading.py" --list
  OUTPUT_VARIABLE _rows
  RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "tests/loading/check_loading.py --list failed (${_rc})")
endif()
string(REPLACE "\n" ";" _rows "${_rows}")
foreach(_row IN LISTS _rows)
  if(_row STREQUAL "")
    continue()
  endif()
  string(REPLACE " " ";" _f "${_row}")
  list(GET _f 0 _name)
  list(GET _f 1 _bug)
  add_test(NAME "loading.${_name}"
    COMMAND "${SINTER_PYTHON}" "${_dir}/check_loading.py" --check "${_name}"
            --launcher "${SINTER_LAUNCHER}" --plugin "${SINTER_PLUGIN}")
  if(_bug)
    set_tests_properties("loading.${_name}" PROPERTIES DISABLED TRUE LABELS "known_bug")
  else()
    set_tests_properties("loading.${_name}" PROPERTIES LABELS "quick")
  endif()
  # some checks run mpirun -np 2
  set_tests_properties("loading.${_name}" PROPERTIES TIMEOUT 300 PROCESSORS 2)
endforeach()
