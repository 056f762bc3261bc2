# every model of the repository, regenerated at build time; generated/ holds reviewed copies
set(KANEGEN_MODELS pendulum double_pendulum mass_spring_damper rigid_body_3d)
foreach(m ${KANEGEN_MODELS})
  kanegen_add_model(${m} MODEL ${CMAKE_CURRENT_SOURCE_DIR}/${m}/${m}.toml)
endforeach()
set(KANEGEN_MODELS ${KANEGEN_MODELS} PARENT_SCOPE)

# refresh the checked-in copies: cmake --build build --target kanegen_update_generated
set(copies)
foreach(m ${KANEGEN_MODELS})
  list(APPEND copies
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_SOURCE_DIR}/generated/${m}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/kanegen_models/${m}/${m}.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/kanegen_models/${m}/${m}.h ${PROJECT_SOURCE_DIR}/generated/${m}/)
endforeach()
add_custom_target(kanegen_update_generated ${copies}
  COMMENT "copying generated model sources into generated/")
foreach(m ${KANEGEN_MODELS})
  add_dependencies(kanegen_update_generated kanegen_model_${m})
endforeach()
