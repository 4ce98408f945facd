# The plugin: the GeoSketch VTK modules, client-server wrapped for the
# proxies of GeoSketch.xml (../../../Modules/*/vtk.module, the same sources
# as the main build).
set(geosketch_module_files)
foreach (m Core Interpretation Implicit Meshing LayerCake Rendering)
  list(APPEND geosketch_module_files "${GEOSKETCH_SOURCE_DIR}/Modules/${m}/vtk.module")
endforeach ()
paraview_add_plugin(GeoSketchParaView
  VERSION "${PROJECT_VERSION}"
  MODULES GeoSketch::Core GeoSketch::Interpretation GeoSketch::Implicit GeoSketch::Meshing GeoSketch::LayerCake GeoSketch::Rendering
  MODULE_FILES ${geosketch_module_files}
  SERVER_MANAGER_XML GeoSketch.xml
  # (The help pages of ParaView's GUI need Qt's xmlpatterns, which Debian's
  # ParaView does not bring; the tooltips come from the XML itself.)
  XML_DOCUMENTATION OFF)
