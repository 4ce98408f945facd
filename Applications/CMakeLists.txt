add_subdirectory(geosketch)
if (GEOSKETCH_STUDIO)
  add_subdirectory(GeoSketchStudio)
endif ()
