include(GoogleTest)
set(KANEGEN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "reference material (thesis, recordings); tests skip without it")

add_subdirectory(generator)
add_subdirectory(runtime)
add_subdirectory(models)
