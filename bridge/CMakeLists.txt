add_subdirectory(protocol)

# iwbridge: the boards on a pty. Its in-process world runs any firmware the scenario gives other
# robots (doors) through the simulated backend.
add_executable(iwbridge src/iwbridge.cpp src/pty.cpp)
target_compile_options(iwbridge PRIVATE ${IWSIM_FP_FLAGS})
target_link_libraries(iwbridge PRIVATE iwfw_registry iwboard iwproto util)
install(TARGETS iwbridge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
