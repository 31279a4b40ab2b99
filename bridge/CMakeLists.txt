add_subdirectory(protocol)

# iwbridge: the boards on a pty. Its in-process world runs any firmware the scenario gives other
# robots (doors) through the simulated backend.
add_executable(iwbridge src/iwbridge.cpp src/bridge_pty.cpp src/bridge_world.cpp src/bridge_boards.cpp src/pty.cpp src/tx_queue.cpp
  src/boards.cpp src/replay.cpp src/serial_port.cpp)
target_compile_options(iwbridge PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwbridge PRIVATE iwhal_sim iwfw_builtin iwboard iwproto iwcli_args util)
set_target_properties(iwbridge PROPERTIES ENABLE_EXPORTS ON)  # for --firmware-lib objects
install(TARGETS iwbridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- LCM: message types generated at build time (C for the bridge, Python for tools and tests) ----
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)  # needs libglib2.0-dev (tools/setup)
# Debian's lcm-gen, not a venv's newer one that may come first on PATH.
find_program(LCM_GEN lcm-gen HINTS /usr/bin NO_DEFAULT_PATH)
if(NOT LCM_GEN)
  find_program(LCM_GEN lcm-gen REQUIRED)
endif()
set(IWSIM_LCM_TYPES pose_t motor_cmd_t proximity_t status_t frame_t register_t registered_t
    drive_t world_report_t)
set(LCMGEN_DIR ${CMAKE_BINARY_DIR}/lcmgen)
set(LCM_C_SOURCES)
set(LCM_FILES)
foreach(t ${IWSIM_LCM_TYPES})
  list(APPEND LCM_C_SOURCES ${LCMGEN_DIR}/c/iwsim_${t}.c)
  list(APPEND LCM_FILES ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${t}.lcm)
endforeach()
add_custom_command(
  OUTPUT ${LCM_C_SOURCES} ${LCMGEN_DIR}/python/iwsim/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCMGEN_DIR}/c ${LCMGEN_DIR}/python
  COMMAND ${LCM_GEN} -c --c-cpath ${LCMGEN_DIR}/c --c-hpath ${LCMGEN_DIR}/c ${LCM_FILES}
  COMMAND ${LCM_GEN} -p --ppath ${LCMGEN_DIR}/python ${LCM_FILES}
  DEPENDS ${LCM_FILES}
  COMMENT "lcm-gen: iwsim message types")
# The type definitions, installed for programs of other languages (lcm-gen makes their code).
install(FILES ${LCM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/iwsim/lcm)
add_library(iwsim_lcmtypes STATIC ${LCM_C_SOURCES})
target_include_directories(iwsim_lcmtypes PUBLIC ${LCMGEN_DIR}/c)
target_link_libraries(iwsim_lcmtypes PUBLIC PkgConfig::LCM)
# Generated code. lcm-gen's decoders copy a zero-length array with memcpy(NULL, src, 0) (its
# lcm_malloc(0) returns NULL): undefined by the letter of C, harmless in fact, and reached by every
# well-formed message with a count of 0. Under UBSan that one check is off for this code only;
# every length is bounded before it gets here (link/lcm_checked.hpp).
target_compile_options(iwsim_lcmtypes PRIVATE -w -fno-sanitize=nonnull-attribute)
add_custom_target(iwsim_lcmtypes_python ALL DEPENDS ${LCMGEN_DIR}/python/iwsim/__init__.py)
set(IWSIM_LCM_PYTHONPATH ${LCMGEN_DIR}/python PARENT_SCOPE)
# The project's venv (tools/setup) finds the generated Python types of the latest build configured
# without PYTHONPATH (`import iwsim; iwsim.pose_t`): a .pth file naming this build's folder.
option(IWSIM_VENV_LCM_TYPES "Point the project venv's Python at this build's LCM types" ON)
if(IWSIM_VENV_LCM_TYPES)
  file(GLOB IWSIM_VENV_SITE ${PROJECT_SOURCE_DIR}/.venv/lib/python3*/site-packages)
  foreach(site ${IWSIM_VENV_SITE})
    file(WRITE ${site}/iwsim_lcmtypes.pth "${LCMGEN_DIR}/python\n")
  endforeach()
endif()

# link/: what the bridge and the server share. LCM out (publishing, captures), reading captures,
# messages checked before decoding, the world link (a robot in iwsimd's world over LCM), the wall
# clock and load figures. Its headers are its public face; bridge/src is iwbridge's alone.
add_library(iwlcm_link STATIC link/lcm_out.cpp link/world_link.cpp link/lcm_checked.cpp
  link/capture_reader.cpp)
target_compile_options(iwlcm_link PRIVATE ${IWSIM_FP_FLAGS})
target_include_directories(iwlcm_link PUBLIC link)
target_link_libraries(iwlcm_link PUBLIC iwsim_lcmtypes iwproto iwsim_static)
target_link_libraries(iwbridge PRIVATE iwlcm_link)

# The bridge's benchmark (not a test): latency against a raw pty echo, and a 1 kHz stream.
add_executable(iwbridge_bench bench/bench_bridge.cpp)
set_target_properties(iwbridge_bench PROPERTIES OUTPUT_NAME iwbridge-bench)
target_link_libraries(iwbridge_bench PRIVATE iwproto iwcli_args)

# iwsimd's benchmark baseline: the same sockets, wake-ups and datagram sizes without a world.
add_executable(iwsimd_floor bench/udp_floor.cpp)
set_target_properties(iwsimd_floor PROPERTIES OUTPUT_NAME iwsimd-floor)
target_link_libraries(iwsimd_floor PRIVATE iwlcm_link iwcli_args)  # wall_clock.hpp, load_figures.hpp

# iwsimd: the world server over the Ciber-Rato / Intellwheels XML-over-UDP protocol.
# Ciber-Rato's referee (states, score, the way back): a library of its own so its tests link it.
add_library(iwsimd_referee STATIC server/referee.cpp server/path_graph.cpp server/way_backs.cpp)
find_package(Threads REQUIRED)
target_compile_options(iwsimd_referee PRIVATE ${IWSIM_FP_FLAGS})
target_include_directories(iwsimd_referee PUBLIC server)
target_link_libraries(iwsimd_referee PUBLIC iwsim_static iwgeom Threads::Threads)  # the world's plane geometry

# Its messages (parsing what agents send, writing what the server sends): a library so tests link it.
add_library(iwsimd_messages STATIC server/messages.cpp server/text_out.cpp)
target_compile_options(iwsimd_messages PRIVATE ${IWSIM_FP_FLAGS})
target_include_directories(iwsimd_messages PUBLIC server)
target_link_libraries(iwsimd_messages PUBLIC iwsimd_referee iwxml)

add_executable(iwsimd server/iwsimd.cpp server/server_register.cpp server/server_lcm.cpp
  server/server_traffic.cpp server/server_cycle.cpp server/server_legacy.cpp)
target_compile_options(iwsimd PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwsimd PRIVATE iwcli_args iwsimd_messages iwsimd_referee iwlcm_link iwxml
  iwhal_sim iwfw_builtin iwboard)
set_target_properties(iwsimd PROPERTIES ENABLE_EXPORTS ON)  # for --firmware-lib objects
install(TARGETS iwsimd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
