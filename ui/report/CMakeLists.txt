# File > Export > Report...: the PDF report of a design and its analysis.
target_sources(formation_ui PRIVATE
  reportwriter.h reportwriter.cpp
)
