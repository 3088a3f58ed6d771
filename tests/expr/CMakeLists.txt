# Unit tests of blockc/front/expr.c, the parameter-expression evaluator.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CHECK REQUIRED IMPORTED_TARGET check)

add_executable(test_expr test_expr.c)
target_include_directories(test_expr PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../blockc)
target_link_libraries(test_expr PRIVATE blockc_core PkgConfig::CHECK m)
add_test(NAME expr COMMAND test_expr)
