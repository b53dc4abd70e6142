# Undo commands of the designer: one small verb-named QUndoCommand per file pair.
target_sources(formation_ui PRIVATE
  command.h
  addrobot.h addrobot.cpp
  removerobots.h removerobots.cpp
  moverobots.h moverobots.cpp
  rotaterobot.h rotaterobot.cpp
  movetargets.h movetargets.cpp
  connectrobots.h connectrobots.cpp
  addedges.h addedges.cpp
  disconnectrobots.h disconnectrobots.cpp
  changeparameter.h changeparameter.cpp
  changeexpression.h changeexpression.cpp
  setvelocitybound.h setvelocitybound.cpp
  setlaw.h setlaw.cpp
  setavoidance.h setavoidance.cpp
  setleader.h setleader.cpp
  formationfrompositions.h formationfrompositions.cpp
  renamescenario.h renamescenario.cpp
)
