# The model compiler: URDF front end (cocarry_urdf, reused by sim/ and cocarry-model), generator
# (cocarry-modelc) and the run-time model CLI (cocarry-model).
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
find_package(yaml-cpp REQUIRED)

cocarry_host_library(cocarry_urdf
  SOURCES robot_description.cpp urdf_prescan.cpp runtime_tables.cpp generate_header.cpp
  DEPS PkgConfig::URDFDOM PkgConfig::TINYXML yaml-cpp cocarry_hostio)

add_executable(cocarry-modelc modelc_main.cpp)
target_link_libraries(cocarry-modelc PRIVATE cocarry_urdf)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/model_cli.cpp)
  add_executable(cocarry-model model_cli.cpp)
  target_link_libraries(cocarry-model PRIVATE cocarry_urdf cocarry_hostio)
  target_compile_options(cocarry-model PRIVATE -Wall -Wextra)
endif()
