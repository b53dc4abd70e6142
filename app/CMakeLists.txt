# One file per verb; cli_table.cpp lists them (cli_verbs.h).
add_executable(formation-cli cli_main.cpp cli_verbs.cpp cli_table.cpp cli_common.cpp cli_estimate.cpp cli_sweep.cpp
                             cli_suggest.cpp cli_commands.cpp cli_signals.cpp)
target_link_libraries(formation-cli PRIVATE formation_core)
install(TARGETS formation-cli RUNTIME DESTINATION bin)

if(FD_BUILD_GUI)
  add_executable(formation-designer designer_main.cpp)
  target_link_libraries(formation-designer PRIVATE formation_ui)
  install(TARGETS formation-designer RUNTIME DESTINATION bin)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/formation-designer.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/formation-designer.svg
          DESTINATION share/icons/hicolor/scalable/apps)
endif()
