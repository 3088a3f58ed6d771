# Unit tests of the compiler's passes, on the blockc_core library.
foreach(t read widths sort body)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.c)
    add_executable(test_${t} test_${t}.c testutil.c)
    target_link_libraries(test_${t} PRIVATE blockc_core PkgConfig::CHECK m)
    add_test(NAME unit_${t} COMMAND test_${t}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endforeach()
