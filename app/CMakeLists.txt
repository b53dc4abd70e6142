# One file per verb; cli_table.cpp lists them (cli_verbs.h).
add_executable(formation-cli cli_main.cpp cli_verbs.cpp cli_table.cpp cli_common.cpp cli_estimate.cpp cli_sweep.cpp
                             cli_suggest.cpp cli_commands.cpp cli_signals.cpp)
target_link_libraries(formation-cli PRIVATE formation_core)
install(TARGETS formation-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

# Generated from the verb table by the built formation-cli: the man page
# (help2man, from --help and --version) and the bash completion script.
set(fd_cli_bash ${CMAKE_CURRENT_BINARY_DIR}/formation-cli.bash)
add_custom_command(OUTPUT ${fd_cli_bash}
  COMMAND formation-cli --bash-completion > ${fd_cli_bash}
  DEPENDS formation-cli VERBATIM)
set(fd_cli_generated ${fd_cli_bash})
install(FILES ${fd_cli_bash} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME formation-cli
        COMPONENT cli)
find_program(FD_HELP2MAN help2man)
if(FD_HELP2MAN)
  set(fd_cli_man ${CMAKE_CURRENT_BINARY_DIR}/formation-cli.1)
  add_custom_command(OUTPUT ${fd_cli_man}
    COMMAND ${FD_HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "run and analyse Formation Designer scenarios headless"
            --include ${PROJECT_SOURCE_DIR}/resources/formation-cli.h2m
            --output ${fd_cli_man} $<TARGET_FILE:formation-cli>
    DEPENDS formation-cli ${PROJECT_SOURCE_DIR}/resources/formation-cli.h2m VERBATIM)
  list(APPEND fd_cli_generated ${fd_cli_man})
  install(FILES ${fd_cli_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT cli)
else()
  message(WARNING "help2man not found (scripts/setup.sh installs it): no man page for formation-cli")
endif()
add_custom_target(formation-cli-docs ALL DEPENDS ${fd_cli_generated})

if(FD_BUILD_GUI)
  add_executable(formation-designer designer_main.cpp)
  target_link_libraries(formation-designer PRIVATE formation_ui)
  install(TARGETS formation-designer RUNTIME DESTINATION bin)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/formation-designer.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/formation-designer.svg
          DESTINATION share/icons/hicolor/scalable/apps)
endif()
# Install components: cli (formation-cli, its man page and completion, the
# Slurm scripts), data (MIME type, Python examples), sdk (core/CMakeLists.txt).
# Scenario files have their own MIME type (the .desktop file opens that, not every JSON file).
install(FILES ${PROJECT_SOURCE_DIR}/resources/formation-designer-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME formation-designer.xml COMPONENT data)
