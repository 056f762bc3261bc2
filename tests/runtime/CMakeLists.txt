add_subdirectory(signal)
add_subdirectory(biomech)
