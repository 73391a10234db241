# The core's include order (core/layers.txt) checked over the tree, and the checker's self-test.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME core_layers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR})
# A checker that finds nothing would pass core_layers too: this one must find planted violations.
add_test(NAME core_layers_self_test
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)
set_tests_properties(core_layers core_layers_self_test PROPERTIES LABELS layers)
