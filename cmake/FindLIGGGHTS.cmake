# FindLIGGGHTS: Debian's libliggghts-dev ships headers and libliggghts.so but
# no CMake or pkg-config file.
#
# Provides the imported target LIGGGHTS::LIGGGHTS and
#   LIGGGHTS_INCLUDE_DIR, LIGGGHTS_LIBRARY, LIGGGHTS_VERSION (from the
#   library's file name, e.g. 3.8.0), LIGGGHTS_EXECUTABLE (/usr/bin/liggghts)
find_path(LIGGGHTS_INCLUDE_DIR NAMES lammps.h contact_models.h PATH_SUFFIXES liggghts)
find_library(LIGGGHTS_LIBRARY NAMES liggghts)
find_program(LIGGGHTS_EXECUTABLE NAMES liggghts)

if(LIGGGHTS_LIBRARY)
  get_filename_component(_liggghts_real "${LIGGGHTS_LIBRARY}" REALPATH)
  if(_liggghts_real MATCHES "libliggghts\\.so\\.([0-9]+\\.[0-9]+\\.[0-9]+)$")
    set(LIGGGHTS_VERSION "${CMAKE_MATCH_1}")
  endif()
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LIGGGHTS
  REQUIRED_VARS LIGGGHTS_LIBRARY LIGGGHTS_INCLUDE_DIR
  VERSION_VAR LIGGGHTS_VERSION)

if(LIGGGHTS_FOUND AND NOT TARGET LIGGGHTS::LIGGGHTS)
  add_library(LIGGGHTS::LIGGGHTS SHARED IMPORTED)
  set_target_properties(LIGGGHTS::LIGGGHTS PROPERTIES
    IMPORTED_LOCATION "${LIGGGHTS_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LIGGGHTS_INCLUDE_DIR}"
    # the Debian build: JPEG and VTK dumps, 64-bit bigint (LAMMPS_SMALLBIG)
    INTERFACE_COMPILE_DEFINITIONS "LAMMPS_JPEG;LAMMPS_VTK")
endif()
mark_as_advanced(LIGGGHTS_INCLUDE_DIR LIGGGHTS_LIBRARY LIGGGHTS_EXECUTABLE)
