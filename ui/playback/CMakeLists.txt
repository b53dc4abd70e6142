# Views of a run: the overlay on the canvas (trails, ghosts, desired
# positions), the play/step/scrub controls, the export of frames and CSV.
target_sources(formation_ui PRIVATE
  simoverlayitems.h simoverlayitems.cpp
  simoverlay.h simoverlay.cpp
  designbackdrop.h designbackdrop.cpp
  compareoverlay.h compareoverlay.cpp
  simcontrols.h simcontrols.cpp
  simexport.h simexport.cpp
  videoexport.h videoexport.cpp
)
