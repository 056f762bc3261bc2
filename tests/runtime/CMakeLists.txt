add_subdirectory(signal)
add_subdirectory(biomech)
add_subdirectory(simulate)
add_subdirectory(data)
