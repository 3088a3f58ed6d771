# Golden-trace and cross-backend tests of the block library, one folder
# per family.  Each model's reference trace is data made by an
# independent implementation (NumPy/SciPy scripts beside the data, or an
# exact solution), never by blockc.
foreach(family discrete nonlinear lookup math sources logic continuous vector)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${family}/CMakeLists.txt)
    add_subdirectory(${family})
  endif()
endforeach()
add_subdirectory(env)
# docs/blocks.md has a row and a section for every block type, and says
# how many there are.
add_test(NAME blocks_docs
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs.sh ${PROJECT_SOURCE_DIR})
