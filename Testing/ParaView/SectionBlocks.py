"""Run by geosketch-pvbatch: each file given opened as a user opens it
(OpenDataFile: ParaView's reader factory chooses the reader), and for a
section the plugin's chain Section Reader -> Layer Cake. Prints
`FILE<TAB>reader<TAB>LABEL` for every file and, for a section,
`FILE<TAB>layer<TAB>NAME<TAB>POINTS<TAB>CELLS` per layer block."""
import os
import sys

from paraview.simple import *

if "GeoSketchMapReader" not in globals():  # (loaded at start-up from PV_PLUGIN_PATH)
    LoadPlugin(os.environ["GEOSKETCH_PARAVIEW_PLUGIN"], ns=globals())
for document in sys.argv[1:]:
    reader = OpenDataFile(document)
    print("%s\treader\t%s" % (document, reader.GetXMLLabel() if reader else "none"))
    if reader and reader.GetXMLLabel() == "GeoSketch Section Reader":
        cake = GeoSketchLayerCake(Input=reader)
        data = servermanager.Fetch(cake)
        layers = data.GetBlock(0)
        for b in range(layers.GetNumberOfBlocks()):
            block = layers.GetBlock(b)
            print("%s\tlayer\t%s\t%d\t%d" % (document, layers.GetMetaData(b).Get(layers.NAME()), block.GetNumberOfPoints(),
                                              block.GetNumberOfCells()))
        Delete(cake)
    if reader:
        Delete(reader)
