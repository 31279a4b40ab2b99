# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)
include(Catch)

set(IWSIM_TEST_DEFS
  IWSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  IWSIM_MAPS="${PROJECT_SOURCE_DIR}/maps"
  IWSIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")

add_executable(iwsim_tests
  motion_test.cpp body_test.cpp collision_test.cpp sensor_test.cpp map_test.cpp
  determinism_test.cpp message_test.cpp firmware_test.cpp scenario_test.cpp protocol_test.cpp
  build_test.cpp serial_port_test.cpp disc_test.cpp scan_test.cpp referee_test.cpp text_out_test.cpp measures_test.cpp actions_test.cpp limits_test.cpp lcm_checked_test.cpp avoid_map_test.cpp avoid_nav_test.cpp avoid_edges_test.cpp lane_pool_test.cpp ${PROJECT_SOURCE_DIR}/bridge/src/serial_port.cpp)
target_include_directories(iwsim_tests PRIVATE ${PROJECT_SOURCE_DIR}/bridge/src)
target_link_libraries(iwsim_tests PRIVATE iwsim_internal)  # scan_test reads the scan's width
target_compile_options(iwsim_tests PRIVATE ${IWSIM_FP_FLAGS})
target_compile_definitions(iwsim_tests PRIVATE ${IWSIM_TEST_DEFS})
target_link_libraries(iwsim_tests PRIVATE iwlcm_link iwsimd_messages iwsimd_referee iwsim_cases iwhal_sim iwfw_builtin iwhal_sim iwfw_examples iwproto iwsim_static
  util Catch2::Catch2WithMain)
catch_discover_tests(iwsim_tests)

# The world link over real LCM multicast, so only inside a private network namespace.
add_executable(iwsim_lcm_link_test lcm_link_test.cpp)
target_link_libraries(iwsim_lcm_link_test PRIVATE iwlcm_link Catch2::Catch2WithMain)
add_test(NAME lcm_link COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh $<TARGET_FILE:iwsim_lcm_link_test>)

# Its own executable: it replaces malloc for the whole process.
add_executable(iwsim_alloc_test alloc_test.cpp)
target_compile_definitions(iwsim_alloc_test PRIVATE ${IWSIM_TEST_DEFS})
target_link_libraries(iwsim_alloc_test PRIVATE iwsim_cases iwsim_static Catch2::Catch2WithMain)
catch_discover_tests(iwsim_alloc_test TEST_PREFIX "alloc.")

# Every public header from C11, strictly.
add_executable(iwsim_c_api_test c_api_test.c)
set_target_properties(iwsim_c_api_test PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF LINKER_LANGUAGE CXX)
target_compile_options(iwsim_c_api_test PRIVATE -pedantic -Werror)
target_link_libraries(iwsim_c_api_test PRIVATE iwsim_static m)
add_test(NAME c_api COMMAND iwsim_c_api_test)

# Install, then build a C consumer against the installed tree (find_package and pkg-config).
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_consumer)

# gcc -O0, gcc -O3 and clang builds must give the main build's state hashes.
add_test(NAME cross_build_determinism
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cross_build.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cross_build $<TARGET_FILE:iwsim_cli>)
set_tests_properties(cross_build_determinism PROPERTIES TIMEOUT 1500)

# A Ciber-Rato agent that behaves as the stock C client library does (the pytest.* tests drive it).
add_executable(iwsim_ciber_agent ciber_agent.c)
set_target_properties(iwsim_ciber_agent PROPERTIES C_STANDARD 11 C_EXTENSIONS OFF)
target_compile_definitions(iwsim_ciber_agent PRIVATE _POSIX_C_SOURCE=200809L)
target_compile_options(iwsim_ciber_agent PRIVATE -Wall -Wextra -pedantic -Werror)

# The command line, servers, bridge, campaigns and viewer, through pytest in the project venv
# (tools/setup makes it): one CTest test per file (pytest.<name>), so that ctest -j runs them side
# by side and a slow file names itself. Every test picks free ports of its own.
set(IWSIM_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python with pytest")
file(GLOB IWSIM_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(py ${IWSIM_PYTEST_FILES})
  get_filename_component(name ${py} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME pytest.${name}
    COMMAND ${IWSIM_PYTHON} -m pytest -q -p no:cacheprovider ${py}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(pytest.${name} PROPERTIES TIMEOUT 1800
    ENVIRONMENT "IWSIM=$<TARGET_FILE:iwsim_cli>;IWBRIDGE=$<TARGET_FILE:iwbridge>;IWSIMD=$<TARGET_FILE:iwsimd>;IWFW_SERIAL=$<TARGET_FILE:iwfw_serial>;IWSIM_CIBER_AGENT=$<TARGET_FILE:iwsim_ciber_agent>;IWSIM_LCM_PYTHON=${IWSIM_LCM_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;IWSIM_TEST_ARTEFACTS=${CMAKE_CURRENT_BINARY_DIR}/artefacts")
endforeach()

# The XML parsers under libFuzzer with ASan and UBSan: a bounded smoke run (tests/fuzz/run_fuzz.sh
# with a larger RUNS for a real campaign).
add_test(NAME fuzz_parsers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/fuzz 20000)
set_tests_properties(fuzz_parsers PROPERTIES TIMEOUT 1500)

# The viewer's Python decoders (server datagrams, page messages, STL, run logs) under atheris: a
# bounded smoke run from the seeds (a scratch copy: the corpus grows).
add_test(NAME fuzz_viewer
  COMMAND bash -c "rm -rf fuzz_viewer && mkdir -p fuzz_viewer && cp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/viewer/* fuzz_viewer/ && ${IWSIM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_viewer.py -runs=20000 fuzz_viewer"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fuzz_viewer PROPERTIES TIMEOUT 900)

# A firmware project outside the tree against the installed kit: find_package, C-only,
# pkg-config, --firmware-lib and JUnit, and the serial backend's main on iwbridge's pty.
add_test(NAME firmware_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/firmware_consumer.sh ${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/firmware_consumer)
set_tests_properties(firmware_consumer PROPERTIES TIMEOUT 600)

# The layout rule: every src/ private to its library (README, Layout).
add_test(NAME layout_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layout_check.sh ${PROJECT_SOURCE_DIR})
