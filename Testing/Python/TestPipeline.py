"""The GeoSketch VTK classes from Python: strokes to the contacts graph, a series function contoured."""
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

# A series function of the geologic model drives vtkSampleFunction and a contour.
from vtkmodules.vtkImagingHybrid import vtkSampleFunction
from vtkmodules.vtkFiltersCore import vtkContourFilter

model = geosketch.vtkGeologicModelFilter()
model.SetInputConnection(graph.GetOutputPort(0))
model.SetResolution(20, 20, 8)
model.Update()
assert model.GetLastError() == "", model.GetLastError()
grid = model.GetOutput()
assert grid.GetDimensions() == (20, 20, 8)
assert grid.GetPointData().GetArray("rock") is not None and grid.GetPointData().GetArray("series0") is not None
field = geosketch.vtkGeologicFieldImplicit()
field.SetModelData(grid)
field.SetSeries(0)
assert field.Update(), field.GetLastError()
bounds = [0.0] * 6
field.GetModelBounds(bounds)
sample = vtkSampleFunction()
sample.SetImplicitFunction(field)
sample.SetModelBounds(bounds)
sample.SetSampleDimensions(30, 30, 12)
contour = vtkContourFilter()
contour.SetInputConnection(sample.GetOutputPort())
contour.SetValue(0, field.GetSurfaceValue(field.GetNumberOfRocks() - 1))
contour.Update()
assert contour.GetOutput().GetNumberOfPoints() > 0
# The layer-cake illustrator from a document given as text.
cake = geosketch.vtkLayerCakeSource()
cake.SetDocumentText("""{"format": "geosketch-section/1",
  "section": {"width": 100, "height": 40, "depth": 60},
  "layers": [{"pattern": "sandstone"}, {"pattern": "shale"}],
  "strokes": [{"op": "boundary", "points": [[0, 10], [100, 20]]},
              {"op": "fold", "points": [[20, 15], [50, 25], [80, 15]]}]}""")
cake.Update()
assert cake.GetLastError() == "", cake.GetLastError()
assert cake.GetNumberOfLayers() == 2 and cake.LayerAt(50, 30) == 1 and cake.LayerAt(50, 20) == 0
layers = cake.GetOutput().GetBlock(0)
assert layers.GetNumberOfBlocks() == 2
assert layers.GetBlock(0).GetPointData().GetTCoords() is not None
tile = geosketch.vtkLithologyPatternSource()
tile.SetPattern("shale")
tile.Update()
assert tile.GetOutput().GetDimensions() == (128, 128, 1)
print("geosketch from", geosketch.__file__, "OK")
