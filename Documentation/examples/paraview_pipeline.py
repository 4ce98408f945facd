"""GeoSketch in ParaView's Python (paraview.simple), as a pvbatch script:
a bundled map read, its rock solids built, cut along the map's cut stroke,
exploded, and drawn to a PNG in the rocks' own colours, with a colour legend
of the rocks' names.

    build/bin/geosketch-pvbatch --force-offscreen-rendering \\
        Documentation/examples/paraview_pipeline.py Data/maps/fig14-complex.json /tmp/fig14-paraview.png

(under xvfb-run where there is no display). It prints each rock's name and
volume, then the picture's path."""
import os
import sys

from paraview.simple import *
from geosketch_paraview import ShowRocks

document, picture = sys.argv[1], sys.argv[2]
resolution = [int(n) for n in sys.argv[3:6]] if len(sys.argv) >= 6 else [60, 60, 24]

# The plugin: ParaView loads it at start-up from PV_PLUGIN_PATH (as
# geosketch-pvbatch sets it); otherwise by its path, or by its name.
if "GeoSketchMapReader" not in globals():
    if os.environ.get("GEOSKETCH_PARAVIEW_PLUGIN"):
        LoadPlugin(os.environ["GEOSKETCH_PARAVIEW_PLUGIN"], ns=globals())
    else:
        LoadDistributedPlugin("GeoSketchParaView", ns=globals())

# The chain: strokes -> rock solids -> cut -> exploded view.
strokes = GeoSketchMapReader(FileName=document)
solids = GeoSketchRockSolids(Input=strokes, Resolution=resolution)
cut = GeoSketchPolylineCut(Input=solids)  # no points: the map's own cut stroke
exploded = GeoSketchExplodeRocks(Input=cut, Gap=60.0, ZScale=1.0)

# Each rock's volume (field data of its block). (Under mpiexec every rank
# meshes a piece of the grid and a block's Volume is its share: the volumes
# are printed on one process only.)
if servermanager.ActiveConnection.GetNumberOfDataPartitions() == 1:
    rocks = servermanager.Fetch(solids)
    for b in range(rocks.GetNumberOfBlocks()):
        volume = rocks.GetBlock(b).GetFieldData().GetArray("Volume").GetValue(0)
        print("%s %.6f" % (rocks.GetMetaData(b).Get(rocks.NAME()), volume))

view = CreateView("RenderView")
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
# The rocks in their colours, their names in the colour legend (a
# categorical colour map of the cell array `rock`: geosketch_paraview.py,
# beside the plugin).
display = ShowRocks(exploded, view)
bar = GetScalarBar(GetColorTransferFunction("rock"), view)
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]

# From the south-west, above.
exploded.UpdatePipeline()
bounds = exploded.GetDataInformation().GetBounds()
centre = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] - 1.4 * size, centre[1] - 1.9 * size, centre[2] + 1.3 * size]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.ResetCamera(False)
Render(view)
SaveScreenshot(picture, view, ImageResolution=[800, 600])
print(picture)
