"""Run by geosketch-pvbatch: the chain through the contacts graph, Map
Reader -> Contacts Graph -> Geologic Field and -> Rock Solids, on one map
(ParaView does not hand a data object's information on, so the field and
the solids take the graph's interpretation from the graph itself). Prints
`field<TAB>NODES<TAB>ROCK_MIN<TAB>ROCK_MAX` and `ROCK<TAB>VOLUME` per rock."""
import os
import sys

from paraview.simple import *

if "GeoSketchMapReader" not in globals():  # (loaded at start-up from PV_PLUGIN_PATH)
    LoadPlugin(os.environ["GEOSKETCH_PARAVIEW_PLUGIN"], ns=globals())
document, resolution = sys.argv[1], [int(n) for n in sys.argv[2].split("x")]
strokes = GeoSketchMapReader(FileName=document)
graph = GeoSketchContactsGraph(Input=strokes)
field = GeoSketchGeologicField(Input=graph, Resolution=resolution)
field.UpdatePipeline()
low, high = field.PointData["rock"].GetRange()
print("field\t%d\t%d\t%d" % (field.GetDataInformation().GetNumberOfPoints(), low, high))
solids = GeoSketchRockSolids(Input=graph, Resolution=resolution)
rocks = servermanager.Fetch(solids)
for b in range(rocks.GetNumberOfBlocks()):
    print("%s\t%.17g" % (rocks.GetMetaData(b).Get(rocks.NAME()), rocks.GetBlock(b).GetFieldData().GetArray("Volume").GetValue(0)))
