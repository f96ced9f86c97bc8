cmake_minimum_required(VERSION 3.20)
project(defvol VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# The static libraries are linked into the Python module, a shared object, too.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(defvolInstallDirs)      # every install() destination, DEFVOL_INSTALL_*
include(defvolExportLibrary)    # defvol_export_library(): defvol::MODULE, installed

# ccache, when installed, for every build tree: a rebuild of unchanged sources (another tree of
# the same flags, a fresh clone on the same machine) compiles nothing.
find_program(DEFVOL_CCACHE_PROGRAM ccache)
option(DEFVOL_CCACHE "Compile through ccache when it is installed" ON)
if(DEFVOL_CCACHE AND DEFVOL_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${DEFVOL_CCACHE_PROGRAM})
endif()

option(DEFVOL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DEFVOL_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(DEFVOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DEFVOL_SANITIZE_THREAD "Build with ThreadSanitizer (the parallel edge checks)" OFF)
option(DEFVOL_FUZZ "Build the libFuzzer targets (clang; implies ASan and UBSan)" OFF)

# The Python module (python/): on by default when pybind11 and the Python headers are found.
# Debian's interpreter, whose python3-numpy and python3-pytest the tests use, not one earlier on
# PATH (a pyenv).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(DEFVOL_SANITIZE OR DEFVOL_SANITIZE_THREAD OR DEFVOL_FUZZ)
  # An instrumented extension loads only into an interpreter started with the sanitizer's runtime.
  set(_defvol_python_default OFF)
elseif(Python_FOUND AND pybind11_FOUND)
  set(_defvol_python_default ON)
else()
  set(_defvol_python_default OFF)
  message(STATUS "defvol: no Python headers or pybind11 (apt-get install python3-dev "
                 "pybind11-dev): the Python module is off")
endif()
option(DEFVOL_PYTHON "Build the Python module (python/, pybind11)" ${_defvol_python_default})
if(DEFVOL_PYTHON AND NOT (Python_FOUND AND pybind11_FOUND))
  message(FATAL_ERROR "DEFVOL_PYTHON needs the Python headers and pybind11: apt-get install "
                      "python3-dev pybind11-dev, or -DDEFVOL_PYTHON=OFF")
endif()

# Third-party packages, all from Debian 12 (tools/install-deps.sh). Imported targets carry their
# include directories as SYSTEM, so their warnings stay out of ours.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spectra REQUIRED CONFIG PATHS /usr/share/spectra/cmake)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)  # libtinygltf-dev: Debian builds it as a shared library

# Every project target links this: warnings on, and the sanitizers when asked.
add_library(defvol_options INTERFACE)
target_compile_options(defvol_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                -Wnon-virtual-dtor -Wcast-align)
# Position-independent code (the libraries) may otherwise not inline a function into its callers
# in the same file, in case another library interposes it; nothing does that to ours.
target_compile_options(defvol_options INTERFACE -fno-semantic-interposition)
if(DEFVOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DEFVOL_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ...")
  endif()
  set(DEFVOL_SANITIZE ON)  # coverage instrumentation for the readers: after the modules, below
endif()
if(DEFVOL_SANITIZE)
  target_compile_options(defvol_options INTERFACE -fsanitize=address,undefined
                                                  -fno-sanitize-recover=undefined
                                                  -fno-omit-frame-pointer)
  target_link_options(defvol_options INTERFACE -fsanitize=address,undefined)
  # Under ASan, Eigen stops trusting malloc's 16-byte alignment and over-allocates by hand; its
  # inline templates instantiated here then free memory that the prebuilt libompl allocated
  # (and vice versa) with the other scheme. glibc's and ASan's allocators both align to 16.
  target_compile_definitions(defvol_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(DEFVOL_SANITIZE_THREAD)
  if(DEFVOL_SANITIZE)
    message(FATAL_ERROR "ThreadSanitizer and AddressSanitizer cannot be combined: pick one")
  endif()
  target_compile_options(defvol_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(defvol_options INTERFACE -fsanitize=thread)
endif()

add_subdirectory(core)
add_subdirectory(body)
add_subdirectory(geometry)
add_subdirectory(solve)
add_subdirectory(planning)
add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(output)
add_subdirectory(experiments)
add_subdirectory(app)
include(defvolPackage)  # find_package(defvol)'s config, the scenarios and assets
if(DEFVOL_FUZZ)
  include(defvolFuzzCoverage)
endif()

if(DEFVOL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEFVOL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DEFVOL_PYTHON)
  add_subdirectory(python)  # after enable_testing(): it registers the pytest suite
endif()
