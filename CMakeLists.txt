# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.16)
project(iwsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(IWSIM_BUILD_TESTS "Build the tests" ON)
option(IWSIM_BUILD_TOOLS "Build the iwsim command line" ON)
option(IWSIM_WERROR "Warnings are errors" OFF)

# Deterministic floating point is part of the build: no FMA contraction, no fast-math, no
# -march=native (the state hash must match across compilers and optimisation levels).
set(IWSIM_FP_FLAGS -ffp-contract=off -fno-fast-math)
add_compile_options(-Wall -Wextra)
if(IWSIM_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(pugixml REQUIRED CONFIG)

include(GNUInstallDirs)
add_subdirectory(libiwsim)
add_subdirectory(tools/cli)
add_subdirectory(bridge)
add_subdirectory(firmware_shim)
if(IWSIM_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
# One CMake package for everything installed: iwsim::iwsim, iwsim::iwsim_static, iwsim::hal_sim,
# iwsim::hal_serial, iwsim::proto (and iwsim::board, which hal_sim needs).
install(EXPORT iwsimTargets NAMESPACE iwsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/iwsim)
if(IWSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
