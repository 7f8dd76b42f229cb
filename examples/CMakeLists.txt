# One subdirectory per example built in the libcoil tree.
foreach(example arena minimal-c minimal-cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}/CMakeLists.txt)
    add_subdirectory(${example})
  endif()
endforeach()
