# SPDX-License-Identifier: MIT
# A firmware project outside iwsim's tree, as a firmware team would write it: its own firmware
# (C99, the HAL only), a Catch2 test that runs the slalom with it on the simulated backend, the
# same source on the serial backend (whose main it uses), and a shared object for
# `iwsim run --firmware-lib`. Built against an installed iwsim by tests/firmware_consumer.sh.
cmake_minimum_required(VERSION 3.16)
project(route_firmware C CXX)
find_package(iwsim 0.1 REQUIRED CONFIG)
find_package(Catch2 2 REQUIRED)

# The firmware, as for a microcontroller's compiler.
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_EXTENSIONS OFF)
add_compile_options($<$<COMPILE_LANGUAGE:C>:-Wall> $<$<COMPILE_LANGUAGE:C>:-Wextra>
                    $<$<COMPILE_LANGUAGE:C>:-pedantic> $<$<COMPILE_LANGUAGE:C>:-Werror>)

# An object library: its IWH_FIRMWARE registration is always linked.
add_library(route_fw OBJECT firmware/route.c)
target_link_libraries(route_fw PRIVATE iwsim::hal_sim)

add_executable(route_test test/route_test.cpp)
target_link_libraries(route_test PRIVATE route_fw iwsim::hal_sim Catch2::Catch2WithMain)
target_compile_definitions(route_test PRIVATE
  ROUTE_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/route_slalom.xml")

# The same source on the chair's boards: iwsim::hal_serial brings the main.
add_executable(route_serial firmware/route.c)
target_link_libraries(route_serial PRIVATE iwsim::hal_serial)

# And as a shared object: `iwsim run SCENARIO --firmware-lib libroute.so` finds route_main (or
# the name it registers). Its HAL calls are resolved in the program that loads it.
add_library(route SHARED firmware/route.c)
target_include_directories(route PRIVATE $<TARGET_PROPERTY:iwsim::hal_sim,INTERFACE_INCLUDE_DIRECTORIES>)

enable_testing()
add_test(NAME route_slalom COMMAND route_test)
