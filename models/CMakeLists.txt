# every model of the repository, regenerated at build time; generated/ holds reviewed copies
set(KANEGEN_MODELS)
macro(kanegen_repository_model name file)
  kanegen_add_model(${name} MODEL ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND KANEGEN_MODELS ${name})
endmacro()

# validation models (closed forms)
kanegen_repository_model(pendulum pendulum/pendulum.toml)
kanegen_repository_model(double_pendulum double_pendulum/double_pendulum.toml)
kanegen_repository_model(mass_spring_damper mass_spring_damper/mass_spring_damper.toml)
kanegen_repository_model(rigid_body_3d rigid_body_3d/rigid_body_3d.toml)
# the thesis drop-jump model and variants: pin joints everywhere, pin knee only
kanegen_repository_model(drop_jump_compliant drop_jump/compliant.toml)
kanegen_repository_model(drop_jump_pin drop_jump/pin.toml)
kanegen_repository_model(drop_jump_pin_knee drop_jump/pin_knee.toml)
# a second layout for scenarios: a four-segment single-leg hopper (examples/hopper)
kanegen_repository_model(hopper hopper/hopper.toml)
set(KANEGEN_MODELS ${KANEGEN_MODELS} PARENT_SCOPE)

# refresh the checked-in copies: cmake --build build --target kanegen_update_generated
set(copies)
foreach(m ${KANEGEN_MODELS})
  list(APPEND copies
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_SOURCE_DIR}/generated/${m}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/kanegen_models/${m}/${m}.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/kanegen_models/${m}/${m}.h ${PROJECT_SOURCE_DIR}/generated/${m}/)
endforeach()
add_custom_target(kanegen_update_generated ${copies} COMMENT "copying generated model sources into generated/")
foreach(m ${KANEGEN_MODELS})
  add_dependencies(kanegen_update_generated kanegen_model_${m})
endforeach()
