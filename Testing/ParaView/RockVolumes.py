"""Run by geosketch-pvbatch: the GeoSketch plugin's chain (Map Reader ->
Rock Solids) on each map given, at one resolution; prints one line per rock,
`MAP<TAB>ROCK<TAB>VOLUME<TAB>TRIANGLES`."""
import os
import sys

from paraview.simple import *

if "GeoSketchMapReader" not in globals():  # (loaded at start-up from PV_PLUGIN_PATH)
    LoadPlugin(os.environ["GEOSKETCH_PARAVIEW_PLUGIN"], ns=globals())
nx, ny, nz = (int(n) for n in sys.argv[1].split("x"))
for document in sys.argv[2:]:
    strokes = GeoSketchMapReader(FileName=document)
    solids = GeoSketchRockSolids(Input=strokes, Resolution=[nx, ny, nz])
    rocks = servermanager.Fetch(solids)
    for b in range(rocks.GetNumberOfBlocks()):
        block = rocks.GetBlock(b)
        name = rocks.GetMetaData(b).Get(rocks.NAME())
        volume = block.GetFieldData().GetArray("Volume").GetValue(0)
        print("%s\t%s\t%.17g\t%d" % (document, name, volume, block.GetNumberOfCells()))
    Delete(solids)
    Delete(strokes)
