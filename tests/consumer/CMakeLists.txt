# SPDX-License-Identifier: MIT
# Built by tests/install_consumer.sh against an installed iwsim, through find_package.
cmake_minimum_required(VERSION 3.16)
project(iwsim_consumer C)
find_package(iwsim 0.1 REQUIRED CONFIG)
add_executable(consumer_cmake consumer.c)
target_link_libraries(consumer_cmake PRIVATE iwsim::iwsim)
