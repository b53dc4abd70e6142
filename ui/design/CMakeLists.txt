# The Design dock: sweeps of scenario parameters with their plots.
target_sources(formation_ui PRIVATE
  sweeprunner.h sweeprunner.cpp
  sweepplot.h sweepplot.cpp
  designdock.h designdock.cpp
)
