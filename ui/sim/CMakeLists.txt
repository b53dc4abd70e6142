# The simulation model of the designer (no widgets): SimModel, its SimWorker
# thread, computeSimulation() (the pipeline's stages), SimResult, the checks,
# the other law's run of "Compare laws" (CompareModel) with its rows, and the
# low-priority oneTBB arena the computations run in (lowpriority.*).
target_sources(formation_ui PRIVATE
  simresult.h
  simcompute.h simcompute.cpp
  simworker.h simworker.cpp
  lowpriority.h lowpriority.cpp
  simmodel.h simmodel.cpp
  checks.h checks.cpp
  comparemodel.h comparemodel.cpp
  comparechecks.h comparechecks.cpp
)
