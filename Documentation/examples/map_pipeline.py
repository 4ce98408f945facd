"""The map pipeline from Python, by ports: strokes -> contacts graph ->
geologic model -> rock solids -> cut -> picture; then the pen adds a stroke
to the strokes' polydata, and the same pipeline makes the new picture.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Documentation/examples/map_pipeline.py Data/maps/fig14-complex.json before.png after.png

The sketch starts without the document's last contact; the second picture
is taken after that contact is appended to the strokes. Each stage keeps
what its input did not change: the contacts graph inserts the new stroke
alone, the model solves again only the series it touches, and the solids
mesh again only the rocks whose functions changed (the counts are printed).
"""
import json
import sys

import geosketch
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkTrivialProducer
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer, vtkRenderWindow, vtkWindowToImageFilter
from vtkmodules.vtkRenderingOpenGL2 import vtkCompositePolyDataMapper2

document_path, before_png, after_png = sys.argv[1], sys.argv[2], sys.argv[3]

# The sketch without its last contact, as polydata the script can edit.
with open(document_path) as f:
    document = json.load(f)
last = max(k for k, s in enumerate(document["strokes"]) if s["pen"] == "contact")
held_back = document["strokes"].pop(last)
reader = geosketch.vtkStrokeSource()
reader.SetFileName(document_path)  # (names the document in messages)
reader.SetDocumentText(json.dumps(document))
reader.Update()
strokes = vtkPolyData()
strokes.DeepCopy(reader.GetOutput())
producer = vtkTrivialProducer()
producer.SetOutput(strokes)

# The pipeline, by ports.
contacts = geosketch.vtkContactGraphFilter()
contacts.SetInputConnection(producer.GetOutputPort())
model = geosketch.vtkGeologicModelFilter()
model.SetInputConnection(contacts.GetOutputPort(0))
model.SetResolution(60, 60, 24)
solids = geosketch.vtkSeriesCSG()
solids.SetInputConnection(model.GetOutputPort())
cut = geosketch.vtkClipRocksWithPlane()
cut.SetInputConnection(solids.GetOutputPort())
mapper = vtkCompositePolyDataMapper2()
mapper.SetInputConnection(cut.GetOutputPort())

# The cut: the western part taken away by a vertical plane through the
# box's centre, its section in the rocks' colours.
model.Update()
x0, x1, y0, y1, z0, z1 = model.GetOutput().GetBounds()
cut.SetOrigin(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1))
cut.SetNormal(-1.0, -0.6, 0.0)

# Every rock in its colour: the solids' cell data `color` (RGB), as it is.
mapper.SetScalarModeToUseCellFieldData()
mapper.SelectColorArray("color")
mapper.SetColorModeToDirectScalars()
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().BackfaceCullingOn()
actor.GetProperty().SetAmbient(0.3)
actor.GetProperty().SetDiffuse(0.8)
actor.SetScale(1, 1, 1.5)

renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.SetBackground(1, 1, 1)
window = vtkRenderWindow()
window.SetOffScreenRendering(1)
window.AddRenderer(renderer)
window.SetSize(640, 480)
camera = renderer.GetActiveCamera()
camera.SetPosition(-1.0, -1.4, 1.1)  # from the south-west, above
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 0, 1)


def picture(path):
    window.Render()
    renderer.ResetCamera()
    window.Render()
    shot = vtkWindowToImageFilter()
    shot.SetInput(window)
    shot.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(shot.GetOutputPort())
    writer.Write()
    print(f"{path}: {solids.GetOutput().GetNumberOfBlocks()} rocks; contacts inserted "
          f"{contacts.GetNumberOfContactsInserted()}, series solved {model.GetNumberOfSeriesSolved()}, "
          f"rocks meshed {solids.GetNumberOfRocksMeshed()}, kept {solids.GetNumberOfRocksKept()}")


picture(before_png)

# The pen draws the held-back contact: a polyline appended to the strokes
# with its cell data, then the polydata marked modified.
top = strokes.GetFieldData().GetArray("MapTop").GetValue(0)
ids = vtkIdList()
for x, y in held_back["points"]:
    ids.InsertNextId(strokes.GetPoints().InsertNextPoint(x, y, top))
    strokes.GetPointData().GetArray("Time").InsertNextValue(float("nan"))
strokes.GetLines().InsertNextCell(ids)
cells = strokes.GetCellData()
cells.GetAbstractArray("Pen").InsertNextValue("contact")
cells.GetAbstractArray("Rock").InsertNextValue(held_back.get("rock", ""))
cells.GetAbstractArray("Side").InsertNextValue(held_back.get("side", ""))
cells.GetArray("Zoom").InsertNextValue(held_back.get("zoom", float("nan")))
cells.GetArray("Group").InsertNextValue(float("nan"))
# Order puts the strokes in drawing order, equal values in the cells' order.
# `last` was the contact's index in the whole document; without it, the
# strokes after it moved up one. In Fig. 14 the cut alone follows the last
# contact, so the cut now has Order `last` too and, its cell being earlier,
# comes first: the new contact, the last cell, is drawn after every stroke
# there, as the pen draws it. (Were several strokes after it, it would go
# between them: the first of them, then it, then the rest.)
cells.GetArray("Order").InsertNextValue(last)
strokes.Modified()

picture(after_png)
