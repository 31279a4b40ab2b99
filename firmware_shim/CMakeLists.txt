# SPDX-License-Identifier: MIT
# The chair HAL. Firmware includes only include/iwhal/hal.h and links exactly one backend:
# iwhal_sim (in-process, lockstep with an iwsim world; the test API) or iwhal_serial (the boards
# over a tty, with a main of its own). Both carry the firmware registry (iwhal/firmware.h).
add_library(iwhal_sim STATIC src/sim_backend.cpp src/scenario_run.cpp src/firmware_registry.c)
target_include_directories(iwhal_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(iwhal_sim PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwhal_sim PUBLIC iwsim_static PRIVATE iwboard ${CMAKE_DL_LIBS})
set_target_properties(iwhal_sim PROPERTIES EXPORT_NAME hal_sim POSITION_INDEPENDENT_CODE ON)
add_library(iwsim::hal_sim ALIAS iwhal_sim)

# The serial backend: the same HAL over the boards' protocol on a tty. Its main (serial_main.c,
# an archive member of its own) is linked only into programs that do not define one.
add_library(iwhal_serial STATIC src/serial_backend.c src/serial_main.c src/firmware_registry.c)
target_include_directories(iwhal_serial PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(iwhal_serial PRIVATE IWSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(iwhal_serial PUBLIC iwproto m ${CMAKE_DL_LIBS})
set_target_properties(iwhal_serial PROPERTIES EXPORT_NAME hal_serial)
add_library(iwsim::hal_serial ALIAS iwhal_serial)

# Example firmware: C99 against the HAL header only, as a microcontroller's compiler would take it.
add_library(iwfw_examples STATIC examples/joystick.c examples/avoid.c examples/avoid_map.c
  examples/avoid_plan.c examples/avoid_walls.c
  examples/avoid_nav.c examples/avoid_search.c examples/avoid_edges.c examples/door.c)
target_include_directories(iwfw_examples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/examples)
set_target_properties(iwfw_examples PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(iwfw_examples PRIVATE ${IWSIM_FP_FLAGS} -pedantic)
target_link_libraries(iwfw_examples PUBLIC m)

# The examples by name, registered as a user's firmware is (an object library: always linked).
add_library(iwfw_builtin OBJECT examples/builtin.c)
target_include_directories(iwfw_builtin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR}/examples)
target_link_libraries(iwfw_builtin PUBLIC iwfw_examples)

# iwfw-serial: the examples on the serial backend, whose main it uses.
add_executable(iwfw_serial $<TARGET_OBJECTS:iwfw_builtin>)
set_target_properties(iwfw_serial PROPERTIES OUTPUT_NAME iwfw-serial LINKER_LANGUAGE C)
target_link_libraries(iwfw_serial PRIVATE iwfw_examples iwhal_serial)

install(FILES include/iwhal/hal.h include/iwhal/firmware.h include/iwhal/sim_control.h
  include/iwhal/scenario.h include/iwhal/serial.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/iwhal)
install(TARGETS iwhal_sim iwhal_serial EXPORT iwsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS iwfw_serial RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
file(RELATIVE_PATH IWSIM_PC_UP /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
foreach(pc iwhal-sim iwhal-serial)
  configure_file(${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
