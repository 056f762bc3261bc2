# examples against independent references
add_subdirectory(bicycle)
