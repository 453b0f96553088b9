# cocarry_model: rigid-body algorithms + the firmware robot generated at build time by
# cocarry-modelc from toolchain/robots/<robot>.yaml into generated/cocarry/model/<robot>_model.hpp.
set(COCARRY_ROBOT "jvrc1" CACHE STRING "Firmware robot (toolchain/robots/<name>.yaml)")

# The generator is a host program: a cross build runs the host build's copy.
if(TARGET cocarry-modelc)
  set(_modelc $<TARGET_FILE:cocarry-modelc>)
  set(_modelc_dep cocarry-modelc)
else()
  set(COCARRY_HOST_BUILD_DIR "" CACHE PATH "Host build directory that provides toolchain/modelc/cocarry-modelc")
  set(_modelc ${COCARRY_HOST_BUILD_DIR}/toolchain/modelc/cocarry-modelc)
  if(NOT COCARRY_HOST_BUILD_DIR OR NOT EXISTS ${_modelc})
    message(FATAL_ERROR "fw/model needs the model compiler cocarry-modelc from a host build: build the host preset "
                        "first (cmake --preset host && cmake --build --preset host --target cocarry-modelc) and set "
                        "COCARRY_HOST_BUILD_DIR (the aarch64/cortex-r5 presets set it to build/host). Looked for: ${_modelc}")
  endif()
  set(_modelc_dep ${_modelc})
endif()

set(_robots_dir ${PROJECT_SOURCE_DIR}/toolchain/robots)
set(_gen_dir ${PROJECT_BINARY_DIR}/generated/cocarry/model)

# cocarry_generate_robot(<name> [extra modelc flags...]) -> ${_gen_dir}/<name>_model.hpp
function(cocarry_generate_robot name)
  set(out ${_gen_dir}/${name}_model.hpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${_modelc} --robot ${_robots_dir}/${name}.yaml --out ${out} --depfile ${out}.d ${ARGN}
    DEPENDS ${_modelc_dep} ${_robots_dir}/${name}.yaml
    DEPFILE ${out}.d
    COMMENT "cocarry-modelc: ${name}"
    VERBATIM)
  set(COCARRY_GENERATED_${name} ${out} PARENT_SCOPE)
endfunction()

# The URDF and rsdf files the YAML names are inputs too: cocarry-modelc writes a depfile.
cocarry_generate_robot(jvrc1)
# HRP-4C's inertia data is invalid: it compiles only with the explicit, documented repair.
cocarry_generate_robot(hrp4c --repair-inertia)

add_custom_target(cocarry_model_generated DEPENDS ${COCARRY_GENERATED_jvrc1} ${COCARRY_GENERATED_hrp4c})

cocarry_firmware_library(cocarry_model SOURCES robot_instances.cpp)
add_dependencies(cocarry_model cocarry_model_generated)
target_compile_definitions(cocarry_model PUBLIC
  COCARRY_MODEL_ROBOT_HEADER="cocarry/model/${COCARRY_ROBOT}_model.hpp" COCARRY_MODEL_ROBOT_NS=${COCARRY_ROBOT})
add_library(cocarry::model ALIAS cocarry_model)
