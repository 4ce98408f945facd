"""The GeoSketch VTK classes from Python: strokes to the contacts graph."""
import sys

import geosketch
from vtkmodules.vtkCommonCore import vtkStringArray  # noqa: F401

shared = sys.argv[1]
source = geosketch.vtkStrokeSource()
source.SetFileName(shared + "/examples/unconformity.json")
graph = geosketch.vtkContactGraphFilter()
graph.SetInputConnection(source.GetOutputPort())
graph.Update()
regions = graph.GetOutputDataObject(0)
contacts = graph.GetOutputDataObject(1)
rocks = regions.GetCellData().GetAbstractArray("rock")
names = {rocks.GetValue(i) for i in range(rocks.GetNumberOfValues())}
assert names == {"Shale", "Limestone", "Sandstone"}, names
flags = contacts.GetCellData().GetArray("unconformity")
assert any(flags.GetValue(i) == 1 for i in range(flags.GetNumberOfTuples()))
print("geosketch from", geosketch.__file__, "OK")
