# No lost work: autosave to recovery files and the start-up prompt.
# Included by ui/CMakeLists.txt; adds its sources to formation_ui.
set(_fd_rec "${CMAKE_CURRENT_LIST_DIR}")
target_sources(formation_ui PRIVATE
  ${_fd_rec}/recoveryfile.h ${_fd_rec}/recoveryfile.cpp
  ${_fd_rec}/autosaver.h ${_fd_rec}/autosaver.cpp
  ${_fd_rec}/recoveryprompt.h ${_fd_rec}/recoveryprompt.cpp
  ${_fd_rec}/recoverysetup.h ${_fd_rec}/recoverysetup.cpp
)
