# defvol_export_library(TARGET MODULE [PRIVATE_HEADERS file.h ...])
#
# Makes a module's library installable: the alias and export name defvol::MODULE (the same name
# in-tree and for find_package(defvol) consumers), the include root (the source tree when
# building, include/defvol when installed, so #include "body/lattice.h" reads the same in both),
# the library in the export set defvolTargets, and the module's headers under
# include/defvol/MODULE/. PRIVATE_HEADERS are left out: they include third-party headers that are
# not on the library's interface (Bullet's, OpenGL's), and only the module's own .cpp files use them.
function(defvol_export_library target module)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "PRIVATE_HEADERS")
  add_library(defvol::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${DEFVOL_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT defvolTargets
          ARCHIVE DESTINATION ${DEFVOL_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${DEFVOL_INSTALL_LIBDIR})
  set(excluded "")
  foreach(header IN LISTS arg_PRIVATE_HEADERS)
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${header})
      message(FATAL_ERROR "defvol_export_library(${target}): no private header ${header} in "
                          "${CMAKE_CURRENT_SOURCE_DIR}; fix the PRIVATE_HEADERS list")
    endif()
    list(APPEND excluded PATTERN ${header} EXCLUDE)
  endforeach()
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${DEFVOL_INSTALL_INCLUDEDIR}/${module}
          FILES_MATCHING PATTERN "*.h" ${excluded})
endfunction()
