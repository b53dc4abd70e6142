# The simulation model of the designer (no widgets): SimModel, its SimWorker
# thread, computeSimulation() (the pipeline's stages), SimResult, the checks,
# and the other law's run of "Compare laws" (CompareModel) with its rows.
target_sources(formation_ui PRIVATE
  simresult.h
  simcompute.h simcompute.cpp
  simworker.h simworker.cpp
  simmodel.h simmodel.cpp
  checks.h checks.cpp
  comparemodel.h comparemodel.cpp
  comparechecks.h comparechecks.cpp
)
