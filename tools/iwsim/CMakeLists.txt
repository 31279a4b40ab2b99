# SPDX-License-Identifier: MIT
# The named cases are shared with the tests.
add_library(iwsim_cases STATIC cases.cpp)
target_include_directories(iwsim_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(iwsim_cases PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwsim_cases PUBLIC iwsim_static)

add_executable(iwsim_cli main.cpp cmd_map.cpp cmd_scenario.cpp cmd_trace.cpp cmd_bench.cpp cmd_run.cpp
  cmd_feasible.cpp path_search.cpp clearance.cpp junit.cpp)
set_target_properties(iwsim_cli PROPERTIES OUTPUT_NAME iwsim)
target_compile_options(iwsim_cli PRIVATE ${IWSIM_FP_FLAGS})
target_compile_definitions(iwsim_cli PRIVATE
  IWSIM_DEFAULT_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(iwsim_cli PRIVATE iwsim_cases iwhal_sim iwfw_builtin iwsim_static pugixml::static iwcli_args)
install(TARGETS iwsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# A --firmware-lib shared object calls the HAL and the registry in this program: export them.
set_target_properties(iwsim_cli PROPERTIES ENABLE_EXPORTS ON)
