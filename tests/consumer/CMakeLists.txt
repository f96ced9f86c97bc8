# A project outside defvol's tree that uses an installed defvol the way a user's would:
# find_package(defvol) and the exported targets, nothing from the source or build tree.
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B && B/defvol_consumer
cmake_minimum_required(VERSION 3.20)
project(defvol_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(defvol 0.1 REQUIRED COMPONENTS solve planning render)

add_executable(defvol_consumer main.cpp)
target_compile_options(defvol_consumer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(defvol_consumer PRIVATE defvol::solve defvol::planning defvol::render)

# Every installed header, included in one translation unit against the installed include path
# alone: a header that includes one left out of the install, or a third-party header whose package
# the config does not find, fails here. (One unit, not one per header, to stay within seconds.)
get_target_property(include_root defvol::core INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB_RECURSE headers RELATIVE ${include_root} ${include_root}/*.h)
if(NOT headers)
  message(FATAL_ERROR "no headers under ${include_root}: the install is incomplete")
endif()
set(source "")
foreach(header IN LISTS headers)
  string(APPEND source "#include \"${header}\"\n")
endforeach()
string(APPEND source "int main() { return 0; }\n")
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/all_headers.cpp CONTENT "${source}")
add_executable(defvol_all_headers ${CMAKE_BINARY_DIR}/all_headers.cpp)
target_link_libraries(defvol_all_headers PRIVATE defvol::output defvol::render defvol::scenario
                                                 defvol::planning)

# The installed libraries are position-independent: a shared object takes them whole.
# (By hand: CMake's WHOLE_ARCHIVE feature refuses a library that also comes in transitively.)
set(archives "")
foreach(module IN ITEMS core geometry body solve planning render scenario output experiments)
  list(APPEND archives $<TARGET_FILE:defvol::${module}>)
endforeach()
add_library(defvol_shared_module SHARED shared_module.cpp)
target_link_libraries(defvol_shared_module PRIVATE -Wl,--whole-archive ${archives}
                                                   -Wl,--no-whole-archive defvol::output)
