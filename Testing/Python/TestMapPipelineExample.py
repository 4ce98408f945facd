"""Documentation/examples/map_pipeline.py as a user runs it: the map pipeline
connected by ports in Python, a picture before and after a stroke is
appended to the strokes' polydata. The second picture shows the new rock
(Fig. 14's Chalk, in its legend colour) that the first does not, each stage
did only what the stroke touched, and the picture matches its baseline."""
import os
import subprocess
import sys
import tempfile

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

example, data, baseline = sys.argv[1], sys.argv[2], sys.argv[3]
out = tempfile.mkdtemp(prefix="map-pipeline-")
before, after = os.path.join(out, "before.png"), os.path.join(out, "after.png")
run = subprocess.run([sys.executable, example, os.path.join(data, "maps", "fig14-complex.json"), before, after],
                     capture_output=True, text=True)
assert run.returncode == 0, run.stderr
lines = run.stdout.splitlines()
assert len(lines) == 2, run.stdout
assert "7 rocks; contacts inserted 9" in lines[0], lines[0]
# The stroke appended: inserted alone, one series solved again.
assert "8 rocks; contacts inserted 1, series solved 1" in lines[1], lines[1]


def chalk_pixels(path):
    """Pixels of Chalk's cream (#f2efe2) as the scene lights it: light, red a
    little above blue, red and green alike (the white background has no
    tint, the other rocks are darker or more coloured)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = reader.GetOutput().GetPointData().GetScalars()
    count = 0
    for i in range(pixels.GetNumberOfTuples()):
        r, g, b = pixels.GetTuple(i)[:3]
        count += min(r, g, b) > 150 and 4 <= r - b <= 40 and abs(r - g) < 15
    return count


with_chalk, without = chalk_pixels(after), chalk_pixels(before)
assert with_chalk > 2000 and with_chalk > 10 * without, (with_chalk, without)

testing = vtkTesting()
for argument in ("-V", baseline, "-T", out):
    testing.AddArgument(argument)
reader = vtkPNGReader()
reader.SetFileName(after)
assert testing.RegressionTest(reader, 0.15) == vtkTesting.PASSED, "the picture differs from " + baseline
print("map_pipeline.py OK:", with_chalk, "Chalk pixels after the stroke,", without, "before")
