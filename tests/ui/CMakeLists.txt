# QTest tests of the designer (offscreen).
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
set(CMAKE_AUTOMOC ON)
foreach(name document_test canvas_test)
  add_executable(ui_${name} ${name}.cpp)
  target_link_libraries(ui_${name} PRIVATE formation_ui Qt6::Test)
  add_test(NAME ui_${name} COMMAND ui_${name})
  set_tests_properties(ui_${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endforeach()
