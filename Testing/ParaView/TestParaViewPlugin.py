"""The ParaView plugin against the command line, run with Debian's
/usr/bin/python3 (its vtk reads the command line's files):

1. every bundled map: the rocks the plugin's chain (Map Reader -> Rock
   Solids, in pvbatch) builds are the rocks of `geosketch build`, in the
   same order, with the same number of triangles, their volumes equal
   within 1e-6 of the model box's; and so are those of the same chain in
   Python with Debian's VTK (`import geosketch`: vtkStrokeSource ->
   vtkRockSolidsFilter);
2. every bundled map and section opened as a user opens it (ParaView's
   reader factory) gets its own reader, and each section's Layer Cake has
   the layer blocks of `geosketch section -o .vtm` (names, points, cells);
3. Documentation/examples/paraview_pipeline.py on Fig. 14 (the solids cut
   along the map's cut stroke and exploded, coloured by rock, with a colour
   legend): its rocks and volumes are those of (1) at its resolution, the
   legend shows every rock's own colour, the cut removed part of the model,
   and the picture matches its baseline.

Arguments: geosketch-pvbatch, geosketch, the maps' folder, the sections'
folder, the example, the baseline, the folder of the `geosketch` Python
package."""
import glob
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader
from vtkmodules.vtkTestingRendering import vtkTesting

pvbatch, geosketch, maps, sections, example, baseline, python_package = sys.argv[1:8]
sys.path.insert(0, python_package)
import geosketch as geosketch_vtk  # (Debian's VTK 9.1, the main build's wrapping)
here = os.path.dirname(os.path.abspath(__file__))
out = tempfile.mkdtemp(prefix="paraview-plugin-")
resolution = "40x40x16"


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, "%s failed (%d):\n%s" % (command, done.returncode, done.stderr[-4000:])
    return done.stdout


def cli_rocks(document, grid):
    """The rocks of `geosketch build`, or None when it builds nothing (exit 1)."""
    vtm = os.path.join(out, os.path.basename(document) + "." + grid + ".vtm")
    done = subprocess.run([geosketch, "build", document, "-o", vtm, "--resolution", grid], capture_output=True, text=True)
    if done.returncode == 1 and "no series of the map could be modelled" in done.stderr:
        return None
    assert done.returncode == 0, done.stderr[-4000:]
    reader = vtkXMLMultiBlockDataReader()
    reader.SetFileName(vtm)
    reader.Update()
    data = reader.GetOutput()
    return [(data.GetMetaData(b).Get(data.NAME()), data.GetBlock(b).GetFieldData().GetArray("Volume").GetValue(0),
             data.GetBlock(b).GetNumberOfCells()) for b in range(data.GetNumberOfBlocks())]


def python_rocks(document, grid):
    """The rocks of the chain in Python (Debian's VTK), or None when nothing is built."""
    strokes = geosketch_vtk.vtkStrokeSource()
    strokes.SetFileName(document)
    solids = geosketch_vtk.vtkRockSolidsFilter()
    solids.SetInputConnection(strokes.GetOutputPort())
    solids.SetResolution(*[int(n) for n in grid.split("x")])
    solids.Update()
    if solids.GetLastError():
        return None
    data = solids.GetOutput()
    return [(data.GetMetaData(b).Get(data.NAME()), data.GetBlock(b).GetFieldData().GetArray("Volume").GetValue(0),
             data.GetBlock(b).GetNumberOfCells()) for b in range(data.GetNumberOfBlocks())]


def box_volume(document):
    import json
    with open(document) as f:
        m = json.load(f)["map"]
    x0, y0, x1, y1 = m["bounds"]
    return (x1 - x0) * (y1 - y0) * (m["top"] - m["bottom"])


worst_difference = [0.0]


def same_rocks(document, plugin, cli, what="ParaView"):
    """Rocks as (name, volume[, triangles]): the same names in the same order,
    volumes within 1e-6 of the box, the same triangles where both have them."""
    assert [r[0] for r in plugin] == [r[0] for r in cli], (document, what, plugin, cli)
    box = box_volume(document)
    for p, c in zip(plugin, cli):
        name, a, b = p[0], p[1], c[1]
        assert abs(a - b) <= 1e-6 * box, "%s: %s %.9g in %s, %.9g from geosketch build" % (document, name, a, what, b)
        if len(p) > 2 and len(c) > 2:
            assert p[2] == c[2], "%s: %s has %d triangles in %s, %d from geosketch build" % (document, name, p[2], what, c[2])
        worst_difference[0] = max(worst_difference[0], abs(a - b) / box)
    total = sum(r[1] for r in plugin)
    assert abs(total - box) <= 1e-6 * box, (document, total, box)


# 1. Every bundled map.
documents = sorted(glob.glob(os.path.join(maps, "*.json")))
assert len(documents) >= 10, documents
plugin = {}
for line in run([pvbatch, "--force-offscreen-rendering", os.path.join(here, "RockVolumes.py"), resolution] + documents).splitlines():
    parts = line.split("\t")
    if len(parts) == 4:
        plugin.setdefault(parts[0], []).append((parts[1], float(parts[2]), int(parts[3])))
unbuilt = 0
for document in documents:
    cli = cli_rocks(document, resolution)
    if cli is None:
        # (A map whose order no symbol decides: no solid either way.)
        assert document not in plugin, "rocks from the plugin for %s, none from geosketch build" % document
        assert python_rocks(document, resolution) is None, "rocks from Python for %s, none from geosketch build" % document
        unbuilt += 1
        continue
    assert document in plugin, "no rocks from the plugin for " + document
    same_rocks(document, plugin[document], cli)
    same_rocks(document, python_rocks(document, resolution), cli, "Python")
assert unbuilt < len(documents) / 2, unbuilt
print("rock solids: %d maps (%d with nothing to build), %d rocks, the same from the plugin, Python and geosketch build "
      "(largest difference %.2g of the box)" % (len(documents), unbuilt, sum(len(r) for r in plugin.values()), worst_difference[0]))

# ... and through the contacts graph (Map Reader -> Contacts Graph -> Geologic
# Field, and -> Rock Solids): the field has every node and rock, the solids
# are those from the strokes.
fig14_document = os.path.join(maps, "fig14-complex.json")
through = [l.split("\t") for l in run([pvbatch, "--force-offscreen-rendering", os.path.join(here, "ContactsGraphChain.py"),
                                       fig14_document, resolution]).splitlines()]
field_line = [l for l in through if l[0] == "field"]
assert field_line and field_line[0][1:] == ["25600", "0", str(len(plugin[fig14_document]) - 1)], field_line
same_rocks(fig14_document, [(l[0], float(l[1])) for l in through if len(l) == 2], plugin[fig14_document], "the contacts graph's chain")
print("through the contacts graph: the field's 40 x 40 x 16 nodes, the same rocks")

# 2. The readers, and the layer cakes.
section_files = sorted(glob.glob(os.path.join(sections, "*.json")))
assert len(section_files) >= 5, section_files
readers, cakes = {}, {}
for line in run([pvbatch, "--force-offscreen-rendering", os.path.join(here, "SectionBlocks.py")] + documents + section_files).splitlines():
    parts = line.split("\t")
    if len(parts) == 3 and parts[1] == "reader":
        readers[parts[0]] = parts[2]
    elif len(parts) == 5 and parts[1] == "layer":
        cakes.setdefault(parts[0], []).append((parts[2], int(parts[3]), int(parts[4])))
for document in documents:
    assert readers.get(document) == "GeoSketch Map Reader", (document, readers.get(document))
for section in section_files:
    assert readers.get(section) == "GeoSketch Section Reader", (section, readers.get(section))
    vtm = os.path.join(out, os.path.basename(section) + ".vtm")
    run([geosketch, "section", section, "-o", vtm])
    reader = vtkXMLMultiBlockDataReader()
    reader.SetFileName(vtm)
    reader.Update()
    layers = reader.GetOutput().GetBlock(0)
    cli = [(layers.GetMetaData(b).Get(layers.NAME()), layers.GetBlock(b).GetNumberOfPoints(), layers.GetBlock(b).GetNumberOfCells())
           for b in range(layers.GetNumberOfBlocks())]
    assert cakes.get(section) == cli, (section, cakes.get(section), cli)
print("readers: %d maps and %d sections; layer cakes as geosketch section" % (len(documents), len(section_files)))

# 3. The documented example.
fig14 = os.path.join(maps, "fig14-complex.json")
picture = os.path.join(out, "fig14-paraview.png")
lines = run([pvbatch, "--force-offscreen-rendering", example, fig14, picture]).splitlines()
assert lines[-1] == picture, lines
rocks = [(l.split(" ")[0], float(l.split(" ")[1])) for l in lines[:-1] if len(l.split(" ")) == 2]
same_rocks(fig14, rocks, cli_rocks(fig14, "60x60x24"))

reader = vtkPNGReader()
reader.SetFileName(picture)
reader.Update()
image = reader.GetOutput()
width, height = image.GetDimensions()[:2]
pixels = image.GetPointData().GetScalars()
colours = {}
for i in range(pixels.GetNumberOfTuples()):
    c = tuple(int(v) for v in pixels.GetTuple(i)[:3])
    colours[c] = colours.get(c, 0) + 1
# The legend's swatches are drawn unlit: each rock's colour (the model's
# legend, as `geosketch build` writes it), exactly within a step of rounding,
# over a patch of pixels.
reader_cli = vtkXMLMultiBlockDataReader()
reader_cli.SetFileName(os.path.join(out, os.path.basename(fig14) + ".60x60x24.vtm"))
reader_cli.Update()
data = reader_cli.GetOutput()
legend = {}
for b in range(data.GetNumberOfBlocks()):
    colour = data.GetBlock(b).GetFieldData().GetArray("Color")
    legend[data.GetMetaData(b).Get(data.NAME())] = tuple(int(round(255 * colour.GetValue(k))) for k in range(3))
for name, _ in rocks:
    want = legend[name]
    near = sum(n for c, n in colours.items() if max(abs(c[k] - want[k]) for k in range(3)) <= 2)
    assert near >= 80, "%s's colour %s is not in the legend (%d pixels)" % (name, want, near)
# Not a blank or a one-colour picture: the white background and the rocks.
assert colours.get((255, 255, 255), 0) > 0.3 * width * height, "no white background"
assert len(colours) > 200, "too few colours: %d" % len(colours)

testing = vtkTesting()
for argument in ("-V", baseline, "-T", out):
    testing.AddArgument(argument)
assert testing.RegressionTest(reader, 0.15) == vtkTesting.PASSED, "the picture differs from " + baseline
print("paraview_pipeline.py OK: %d rocks, legend colours present" % len(rocks))
