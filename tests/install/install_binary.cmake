# ctest install.binary: the installed defvol works from its own tree. `check` validates an
# installed scenario whose mesh is an installed asset, and `run` with no scenario takes the shipped
# default from PREFIX/share/defvol (beside the binary, not the source tree) and renders it.
#   cmake -DPREFIX=dir -P install_binary.cmake   (after install_tree.cmake)
if(NOT DEFINED PREFIX)
  message(FATAL_ERROR "install_binary.cmake: pass -DPREFIX=...")
endif()
set(defvol ${PREFIX}/bin/defvol)
set(scenarios ${PREFIX}/share/defvol/scenarios)

function(run_defvol)
  execute_process(COMMAND ${defvol} ${ARGN} WORKING_DIRECTORY ${PREFIX}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "defvol ${ARGN} exited ${rc}:\n${out}${err}")
  endif()
  message(STATUS "defvol ${ARGN}:\n${out}")
endfunction()

run_defvol(check ${scenarios}/cable_frame.yaml)

set(out ${PREFIX}/run)
file(REMOVE_RECURSE ${out})
run_defvol(run --out ${out} --frames 3 --snapshots 2 --width 160 --height 120 --samples 1
           --no-shadows --no-video)
foreach(file IN ITEMS path.json report.json snapshots.png frames/frame_0000.png frames/frame_0002.png)
  if(NOT EXISTS ${out}/${file})
    message(FATAL_ERROR "defvol run wrote no ${file} in ${out}")
  endif()
endforeach()
file(READ ${out}/path.json path_json)
string(JSON scenario_file GET "${path_json}" scenario_file)
file(REAL_PATH ${scenarios}/cable_frame.yaml installed)
if(NOT scenario_file STREQUAL installed)
  message(FATAL_ERROR "defvol run planned ${scenario_file}, not the installed ${installed}")
endif()
