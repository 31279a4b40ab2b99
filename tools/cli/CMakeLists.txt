# SPDX-License-Identifier: MIT
# The command-line habits every iwsim program shares (getopt_long, --help, --version, strict
# numbers): one small library for iwsim, iwbridge and iwsimd.
add_library(iwcli_args STATIC options.cpp)
target_include_directories(iwcli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(iwcli_args PUBLIC iwsim_static)
