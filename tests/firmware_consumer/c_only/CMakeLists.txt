# SPDX-License-Identifier: MIT
# A C-only project (no C++ enabled) linking iwsim's static libraries through find_package.
cmake_minimum_required(VERSION 3.16)
project(route_c_only C)
find_package(iwsim 0.1 REQUIRED CONFIG)
add_executable(run_route run_route.c ../firmware/route.c)
set_target_properties(run_route PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(run_route PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(run_route PRIVATE iwsim::hal_sim iwsim::iwsim_static)
