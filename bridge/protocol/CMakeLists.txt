# SPDX-License-Identifier: MIT
# The boards' protocol and the merge rule: plain C, no dependencies, shared by the bridge, the
# HAL's serial backend and the tests (tools/iwproto.py is the Python twin).
add_library(iwproto STATIC src/protocol.c src/merge.c)
target_include_directories(iwproto PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(iwproto PROPERTIES POSITION_INDEPENDENT_CODE ON)

# World readings as board values: one conversion for the simulated HAL backend and iwbridge.
add_library(iwboard STATIC src/world_report.cpp)
target_link_libraries(iwboard PUBLIC iwproto iwsim_static)
