# cmake -DNM=<nm> -DIMAGE=<elf> -P check_image.cmake   (sizes and stack: image_report.py)
# Second line of defence after the link itself: the linked image must contain no allocator, no
# sbrk and no C++ exception runtime (a symbol defined under one of these names means some code
# path found a way around the --wrap heap trap).
execute_process(COMMAND ${NM} --defined-only ${IMAGE} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${IMAGE}")
endif()
set(bad "")
foreach(name malloc free calloc realloc _malloc_r _free_r _calloc_r _realloc_r _sbrk _sbrk_r
             __cxa_allocate_exception __cxa_throw _Znwj _Znaj)
  if(syms MATCHES "[ \t][A-Za-z][ \t]${name}\n")
    list(APPEND bad ${name})
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "cocarry heap trap: ${IMAGE} defines ${bad}: see its .map file for who pulled them in")
endif()
message(STATUS "cocarry heap trap: no allocator, sbrk or exception runtime in ${IMAGE}")
