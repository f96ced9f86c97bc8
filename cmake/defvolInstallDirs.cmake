# Where `cmake --install` puts each part of defvol, relative to CMAKE_INSTALL_PREFIX; the one
# place every install() rule takes its destination from (the Python module's rule too).
include(GNUInstallDirs)

# The binary finds its scenarios and assets at <its folder>/../share/defvol
# (app/render_options.cpp, shippedScenarioDir), so these two are fixed, not GNUInstallDirs'.
set(DEFVOL_INSTALL_BINDIR "bin")
set(DEFVOL_INSTALL_DATADIR "share/defvol")

# The module folders (core/, body/, ...) go under include/defvol/, and include/defvol is on the
# exported targets' include path: a consumer writes #include "body/lattice.h" as the code does,
# and our generic folder names (core/, output/) do not land in include/ beside other projects'.
set(DEFVOL_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/defvol")
set(DEFVOL_INSTALL_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(DEFVOL_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/defvol")

# The Python module (python/). Debian's python3 searches <prefix>/lib/python3/dist-packages for
# the prefix /usr; for /usr/local it searches lib/python3.11/dist-packages instead, so set this
# (or PYTHONPATH) to match the interpreter and prefix you install for.
set(DEFVOL_INSTALL_PYTHONDIR "lib/python3/dist-packages"
    CACHE PATH "Where cmake --install puts the Python module, relative to the prefix")
