# SPDX-License-Identifier: MIT
# The chair HAL. Firmware includes only include/iwhal/hal.h and links exactly one backend:
# iwhal_sim (in-process, lockstep with an iwsim world). The serial backend comes with the bridge.
add_library(iwhal_sim STATIC src/sim_backend.cpp src/scenario.cpp)
target_include_directories(iwhal_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(iwhal_sim PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwhal_sim PUBLIC iwsim_static PRIVATE iwsim_internal iwboard)

# Example firmware: C, against the HAL header only.
add_library(iwfw_examples STATIC examples/joystick.c examples/avoid.c examples/door.c)
target_include_directories(iwfw_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/examples)
target_compile_options(iwfw_examples PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwfw_examples PUBLIC m)

# The examples by name, for scenarios: simulated side only.
add_library(iwfw_registry STATIC examples/registry.c)
target_link_libraries(iwfw_registry PUBLIC iwfw_examples iwhal_sim)

# The serial backend: the same HAL over the boards' protocol on a tty.
add_library(iwhal_serial STATIC src/serial_backend.c)
target_include_directories(iwhal_serial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(iwhal_serial PUBLIC iwproto m)

# The examples linked against the serial backend (exactly one backend per executable).
add_executable(iwfw_serial examples/serial_main.c)
set_target_properties(iwfw_serial PROPERTIES OUTPUT_NAME iwfw-serial)
target_compile_options(iwfw_serial PRIVATE ${IWSIM_FP_FLAGS})
target_compile_definitions(iwfw_serial PRIVATE IWSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(iwfw_serial PRIVATE iwfw_examples iwhal_serial)
install(TARGETS iwfw_serial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
