# libFuzzer targets (clang only; -DDEFVOL_FUZZ=ON, see tools/fuzz.sh): every project library is
# built with coverage instrumentation and ASan/UBSan (the top CMakeLists.txt), and each target
# links libFuzzer's main.
foreach(target scenario mesh path_json png sweep_manifest ompl_log)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE defvol_options)
endforeach()
target_link_libraries(fuzz_scenario PRIVATE defvol_scenario)
target_compile_definitions(fuzz_scenario PRIVATE
  DEFVOL_FUZZ_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/tests/data/scenarios")
target_link_libraries(fuzz_mesh PRIVATE defvol_geometry)
target_link_libraries(fuzz_path_json PRIVATE defvol_output)
target_link_libraries(fuzz_png PRIVATE defvol_render)
target_link_libraries(fuzz_sweep_manifest PRIVATE defvol_experiments)
target_compile_definitions(fuzz_sweep_manifest PRIVATE
  DEFVOL_FUZZ_SWEEP_DIR="${PROJECT_SOURCE_DIR}/scenarios/sweeps")
target_link_libraries(fuzz_ompl_log PRIVATE defvol_experiments)
