add_executable(iwsim_cli main.cpp)
