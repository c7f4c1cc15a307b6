cmake_minimum_required(VERSION 3.22)
project(speech_to_trajectory VERSION 0.1.0 LANGUAGES CXX)

# Speech-to-Trajectory: a language-conditioned motion prior (the DLM) inside a
# real planner. Each top-level folder is one module with its own library target;
# see ../shared/DESIGN.md for what each module may know.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(S2T_BUILD_TESTS "Build the GoogleTest suite" ON)
option(S2T_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(S2T_BUILD_EXAMPLES "Build the command-line programs" ON)
option(S2T_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh)" OFF)
set(S2T_SANITIZE "" CACHE STRING
  "Sanitizers every project target is built with, e.g. address,undefined (scripts/sanitize.sh); empty: none")

# Sanitizers instrument our code only: LibTorch, OpenBLAS, Ipopt and the rest come
# prebuilt from Debian. UBSan findings abort (no recovery), so a report fails its
# test instead of scrolling by. The fuzzers need the same build with coverage
# instrumentation, so one sanitized clang build serves both (scripts/sanitize.sh).
if(S2T_SANITIZE)
  add_compile_options(-fsanitize=${S2T_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${S2T_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  endif()
endif()
if(S2T_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "S2T_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (python/) is built by default where pybind11 and Python's headers are.
# Debian's own interpreter is preferred over whatever python3 comes first on PATH (a pyenv or
# a virtual environment): python3-numpy and python3-pytest, which scripts/setup.sh installs,
# are its packages. -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the s2t module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(S2T_PYTHON_DEFAULT ON)
else()
  set(S2T_PYTHON_DEFAULT OFF)
endif()
option(S2T_BUILD_PYTHON "Build the Python module s2t (pybind11)" ${S2T_PYTHON_DEFAULT})

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Torch REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Every module's headers are included by module path ("geometry/pose.h"), from the
# source root while building and from include/s2t once installed.
set(S2T_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/s2t)

# s2t_module(name [folder]): target s2t_<name> becomes s2t::<name>, with the
# public headers of <folder> (default: <name>) installed under include/s2t.
function(s2t_module name)
  set(folder ${name})
  if(ARGC GREATER 1)
    set(folder ${ARGV1})
  endif()
  target_include_directories(s2t_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${S2T_INSTALL_INCLUDEDIR}>)
  target_compile_options(s2t_${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(s2t_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  add_library(s2t::${name} ALIAS s2t_${name})
  install(TARGETS s2t_${name} EXPORT s2tTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(GLOB headers ${PROJECT_SOURCE_DIR}/${folder}/*.h)
  install(FILES ${headers} DESTINATION ${S2T_INSTALL_INCLUDEDIR}/${folder})
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(maps)
add_subdirectory(constraints)
add_subdirectory(render)
add_subdirectory(dlm)
add_subdirectory(speech)
add_subdirectory(planning)
add_subdirectory(guidance)
if(S2T_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

if(S2T_BUILD_EXAMPLES)
  find_package(CLI11 REQUIRED)
  add_subdirectory(examples)
endif()
if(S2T_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
if(S2T_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(S2T_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

install(EXPORT s2tTargets NAMESPACE s2t:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/s2t)
configure_package_config_file(cmake/s2tConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/s2tConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/s2t)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/s2tConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/s2tConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/s2tConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/s2t)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/s2t/scenarios)
# The shipped model beside them, so an installed program or script can plan without the source tree.
install(FILES models/dlm.model DESTINATION ${CMAKE_INSTALL_DATADIR}/s2t/models)
