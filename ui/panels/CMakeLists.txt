# Dock bodies: parameters (read from the laws), d_1(t) fields, the checks.
target_sources(formation_ui PRIVATE
  expressionfield.h expressionfield.cpp
  parameterpanel.h parameterpanel.cpp
  kappaadvice.h kappaadvice.cpp
  checkspanel.h checkspanel.cpp
  edgesuggestpanel.h edgesuggestpanel.cpp
  comparepanel.h comparepanel.cpp
)
