# The installed package beyond the libraries and headers (defvol_export_library installs those):
# the CMake config that find_package(defvol) reads, its version file, and the scenarios and
# assets the binary finds at ../share/defvol. Included from the root once every target exists.
include(CMakePackageConfigHelpers)

install(EXPORT defvolTargets NAMESPACE defvol:: DESTINATION ${DEFVOL_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/defvolConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/defvolConfig.cmake
                              INSTALL_DESTINATION ${DEFVOL_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/defvolConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/defvolConfig.cmake
              ${PROJECT_BINARY_DIR}/defvolConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/defvolThirdPartyTargets.cmake
        DESTINATION ${DEFVOL_INSTALL_CMAKEDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${DEFVOL_INSTALL_DATADIR}/scenarios)
# Not the OMPL.app meshes (*.dae) a user copied in: their licence forbids redistribution
# (assets/ompl_app/README.md). Not the script that made the assets.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${DEFVOL_INSTALL_DATADIR}/assets
        PATTERN "*.dae" EXCLUDE PATTERN "make_assets.py" EXCLUDE)
