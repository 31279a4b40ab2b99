add_subdirectory(iwsim)
