# core/: the floor every module stands on — Result/Error, the atomic file writer, the stopwatch,
# unit constants. Depends on the standard library alone.
add_library(defvol_core STATIC atomic_file.cpp child_process.cpp external_program.cpp input_file.cpp parse_number.cpp
                               subprocess.cpp
                               write_all.cpp)
defvol_export_library(defvol_core core)
target_link_libraries(defvol_core PRIVATE $<BUILD_INTERFACE:defvol_options>)
