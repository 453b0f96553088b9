# Firmware components in dependency order. Each decides in its own CMakeLists whether it builds
# for the current target (comm/ needs Cyclone DDS and an OS; everything else builds bare-metal).
foreach(component core model estim wpg wbc fsm exec app comm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
