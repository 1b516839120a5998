# The README's parameter table must be the one the code declares.
add_executable(print_parameter_table print_parameter_table.cpp)
target_link_libraries(print_parameter_table PRIVATE sinter_core)
add_test(NAME readme_parameter_table
         COMMAND ${CMAKE_COMMAND} -DPRINTER=$<TARGET_FILE:print_parameter_table>
                 -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_table.cmake)
set_tests_properties(readme_parameter_table PROPERTIES LABELS "quick;docs")
