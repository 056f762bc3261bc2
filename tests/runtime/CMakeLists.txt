add_subdirectory(signal)
