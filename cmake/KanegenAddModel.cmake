# kanegen_add_model(<name> MODEL <file.toml> [SOURCE_ROOT <dir>])
#
# Regenerates the model's C++ at build time whenever the model file or any file it includes
# changes (the generator writes a depfile), and defines the static library kanegen_model_<name>
# (alias kanegen::model_<name>) with the header <name>.h declaring
#   extern "C" const kanegen_model_abi* kanegen_model_<name>(void);
function(kanegen_add_model name)
  cmake_parse_arguments(KAM "" "MODEL;SOURCE_ROOT" "" ${ARGN})
  if(NOT KAM_MODEL)
    message(FATAL_ERROR "kanegen_add_model(${name}): MODEL <file> is required")
  endif()
  get_filename_component(model "${KAM_MODEL}" ABSOLUTE)
  if(NOT KAM_SOURCE_ROOT)
    set(KAM_SOURCE_ROOT "${PROJECT_SOURCE_DIR}")
  endif()
  if(TARGET kanegen)
    set(generator $<TARGET_FILE:kanegen>)
  elseif(KANEGEN_EXECUTABLE)
    set(generator ${KANEGEN_EXECUTABLE})   # find_package(kanegen): the installed generator
  else()
    find_program(KANEGEN_EXECUTABLE kanegen REQUIRED)
    set(generator ${KANEGEN_EXECUTABLE})
  endif()
  set(out "${CMAKE_CURRENT_BINARY_DIR}/kanegen_models/${name}")
  add_custom_command(
    OUTPUT "${out}/${name}.cpp" "${out}/${name}.h"
    COMMAND ${generator} generate "${model}" -o "${out}" --name ${name}
            --source-root "${KAM_SOURCE_ROOT}" --depfile "${out}/${name}.d"
    DEPENDS "${model}" ${generator}
    DEPFILE "${out}/${name}.d"
    COMMENT "kanegen: generating ${name} from ${KAM_MODEL}"
    VERBATIM)
  add_library(kanegen_model_${name} STATIC "${out}/${name}.cpp")
  add_library(kanegen::model_${name} ALIAS kanegen_model_${name})
  target_include_directories(kanegen_model_${name} PUBLIC "${out}")
  target_link_libraries(kanegen_model_${name} PUBLIC kanegen::runtime)
  target_compile_options(kanegen_model_${name} PRIVATE -fno-math-errno)
  set_target_properties(kanegen_model_${name} PROPERTIES
    KANEGEN_GENERATED_DIR "${out}" KANEGEN_MODEL_FILE "${model}")
endfunction()
