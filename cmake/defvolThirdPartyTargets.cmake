# Imported targets for the two dependencies that Debian 12 ships without one: OMPL 1.5.2, whose
# CMake config sets variables only (and whose ompl.pc is broken), and OSMesa, which has no CMake
# package. The build (planning/, render/) and the installed defvolConfig.cmake both include this
# file, so the exported libraries name the same targets wherever they are used.
# Expects find_package(ompl) to have run. Leaves DEFVOL_THIRD_PARTY_MISSING empty, or saying what
# is missing and how to get it.
set(DEFVOL_THIRD_PARTY_MISSING "")

if(NOT TARGET defvol::ompl)
  if(NOT OMPL_LIBRARIES OR NOT OMPL_INCLUDE_DIRS)
    string(APPEND DEFVOL_THIRD_PARTY_MISSING "OMPL (apt-get install libompl-dev); ")
  else()
    add_library(defvol::ompl INTERFACE IMPORTED)
    # An imported target's include directories are SYSTEM: OMPL's warnings stay out of ours.
    set_target_properties(defvol::ompl PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
  endif()
endif()

if(NOT TARGET defvol::osmesa)
  # OSMesa alone: with libGL linked as well, GL calls go to the wrong dispatch and stop working.
  find_library(OSMESA_LIBRARY NAMES OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  if(NOT OSMESA_LIBRARY OR NOT OSMESA_INCLUDE_DIR)
    string(APPEND DEFVOL_THIRD_PARTY_MISSING "OSMesa (apt-get install libosmesa6-dev); ")
  else()
    add_library(defvol::osmesa UNKNOWN IMPORTED)
    set_target_properties(defvol::osmesa PROPERTIES
      IMPORTED_LOCATION "${OSMESA_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${OSMESA_INCLUDE_DIR}")
  endif()
endif()
