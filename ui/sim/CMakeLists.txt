# The simulation model of the designer (no widgets): SimModel, its SimWorker
# thread, computeSimulation() (the pipeline's stages), SimResult, the checks.
target_sources(formation_ui PRIVATE
  simresult.h
  simcompute.h simcompute.cpp
  simworker.h simworker.cpp
  simmodel.h simmodel.cpp
  checks.h checks.cpp
)
