# The core's include order (core/layers.txt): the whole tree checked, and the checker's own test
# that it finds a planted violation of each kind (so a checker that finds nothing cannot pass).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME core_layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME core_layers_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(core_layers core_layers_self_test PROPERTIES LABELS layers)
