# The design canvas: scene and view, items that mirror the document, tools.
target_sources(formation_ui PRIVATE
  canvas.h
  robotitem.h robotitem.cpp
  targetitem.h targetitem.cpp
  edgeitem.h edgeitem.cpp
  proposededgeitem.h proposededgeitem.cpp
  proposededges.h proposededges.cpp
  formationscene.h formationscene.cpp
  canvasview.h canvasview.cpp
  canvasmenu.h canvasmenu.cpp
  tool.h selecttool.cpp addrobottool.cpp connecttool.cpp
)
