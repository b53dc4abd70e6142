# No lost work: autosave to recovery files and the start-up prompt.
target_sources(formation_ui PRIVATE
  recoveryfile.h recoveryfile.cpp
  autosaver.h autosaver.cpp
  recoveryprompt.h recoveryprompt.cpp
  recoverysetup.h recoverysetup.cpp
)
