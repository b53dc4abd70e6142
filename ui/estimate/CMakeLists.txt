# Analysis > Estimate E...: the dialog that runs formation::estimate off the UI thread.
target_sources(formation_ui PRIVATE
  estimatedialog.h estimatedialog.cpp
)
