# ctest install.consumer: a project outside the tree (tests/consumer/) configured against the
# installed prefix alone, built, and run; it gets the energy the installed `defvol minimize`
# computes for the same bent pipe, to compare with its own.
#   cmake -DPREFIX=dir -DSOURCE=tests/consumer -DCXX=c++ -P install_consumer.cmake
foreach(var PREFIX SOURCE CXX)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_consumer.cmake: pass -D${var}=...")
  endif()
endforeach()
set(build ${PREFIX}/consumer-build)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} exited ${rc}:\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${PREFIX}/bin/defvol minimize --lattice 21x3x3 --size 1,0.1,0.1 -E 2e6 --nu 0.3
    --constraint 0.65,0.6,0,90,0 --json ${PREFIX}/shape.json)
file(READ ${PREFIX}/shape.json shape)
string(JSON cli_energy GET "${shape}" energy)

file(REMOVE_RECURSE ${build})
# No package registry: find_package must find the prefix it is given, nothing else.
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${build} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
file(STRINGS ${build}/CMakeCache.txt found REGEX "^defvol_DIR:")
string(FIND "${found}" "=${PREFIX}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "find_package(defvol) found ${found}, not the prefix ${PREFIX}")
endif()
run(${CMAKE_COMMAND} --build ${build} -j2)
run(${build}/defvol_consumer ${cli_energy})
message(STATUS "defvol_consumer ${cli_energy}:\n${out}")
