# SPDX-License-Identifier: MIT
# The boards' protocol and the merge rule: plain C, no dependencies, shared by the bridge, the
# HAL's serial backend and the tests (tools/iwproto.py is the Python twin).
add_library(iwproto STATIC src/protocol.c src/merge.c)
target_include_directories(iwproto PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(iwproto PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME proto)
add_library(iwsim::proto ALIAS iwproto)

# World readings as board values: one conversion for the simulated HAL backend and iwbridge.
add_library(iwboard STATIC src/world_report.cpp)
target_link_libraries(iwboard PUBLIC iwproto iwsim_static)
target_compile_options(iwboard PRIVATE ${IWSIM_FP_FLAGS})
set_target_properties(iwboard PROPERTIES EXPORT_NAME board POSITION_INDEPENDENT_CODE ON)

install(DIRECTORY include/iwproto DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS iwproto iwboard EXPORT iwsimTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
