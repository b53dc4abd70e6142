# The plots dock: plot definitions (curves of a result), SimPlot, PlotPanel.
target_sources(formation_ui PRIVATE
  historyseries.h historyseries.cpp
  plotcontent.h plotcontent.cpp
  plotexport.h plotexport.cpp
  simplot.h simplot.cpp
  plotpanel.h plotpanel.cpp
)
