"""The plugin under MPI (mpiexec pvbatch --symmetric, run with
/usr/bin/python3): Rock Solids on 1, 2 and 4 ranks (4 on 2 cores as a check
that nothing breaks) give the same rocks, their volumes summed over the
ranks equal within 1e-6 of the model box's, and on several ranks every rank
meshes only its piece.

The documented example (cut and exploded Fig. 14) drawn on 2 ranks matches
the one-process baseline: the pieces fit together without a seam.

Arguments: mpiexec, geosketch-pvbatch, the script RockVolumesMPI.py, the
example, its map, its baseline, then MAP.json RESOLUTION pairs."""
import json
import os
import subprocess
import sys

mpiexec, pvbatch, script, example, example_map, baseline = sys.argv[1:7]
cases = list(zip(sys.argv[7::2], sys.argv[8::2]))
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           VTK_SMP_BACKEND_IN_USE="Sequential")


def run(document, resolution, ranks):
    done = subprocess.run([mpiexec, "--oversubscribe", "-n", str(ranks), pvbatch, "--symmetric",
                           "--force-offscreen-rendering", script, document, resolution],
                          capture_output=True, text=True, env=env, timeout=600)
    assert done.returncode == 0, "%d ranks on %s failed:\n%s" % (ranks, document, done.stderr[-4000:])
    lines = [l.split("\t") for l in done.stdout.splitlines()]
    assert ["ranks %d" % ranks] in lines, done.stdout
    rocks = [(l[0], float(l[1])) for l in lines if len(l) == 2]
    per_rank = [l for l in lines if len(l) == 5 and l[0].startswith("rank ")]
    assert len(per_rank) == ranks, done.stdout
    return rocks, [float(l[4]) for l in per_rank]


for document, resolution in cases:
    with open(document) as f:
        m = json.load(f)["map"]
    x0, y0, x1, y1 = m["bounds"]
    box = (x1 - x0) * (y1 - y0) * (m["top"] - m["bottom"])
    one, _ = run(document, resolution, 1)
    assert one and abs(sum(v for _, v in one) - box) <= 1e-6 * box, (document, one)
    for ranks in (2, 4):
        many, shares = run(document, resolution, ranks)
        # Each rank meshed a piece: none has the whole model's volume, and
        # every piece has some of it.
        assert all(0 < v < 0.9 * box for v in shares), (document, ranks, shares, box)
        assert [n for n, _ in many] == [n for n, _ in one], (document, ranks, many, one)
        worst = max(abs(a - b) for (_, a), (_, b) in zip(many, one)) / box
        assert worst <= 1e-6, "%s on %d ranks: a rock's volume differs by %.3g of the box" % (document, ranks, worst)
        print("%s at %s: %d rocks, %d ranks as 1 (largest difference %.2g of the box)"
              % (os.path.basename(document), resolution, len(one), ranks, worst))

# The picture on 2 ranks.
import tempfile
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

out = tempfile.mkdtemp(prefix="paraview-mpi-")
picture = os.path.join(out, "fig14-2-ranks.png")
done = subprocess.run([mpiexec, "--oversubscribe", "-n", "2", pvbatch, "--force-offscreen-rendering", example, example_map, picture],
                      capture_output=True, text=True, env=env, timeout=600)
assert done.returncode == 0 and os.path.exists(picture), done.stderr[-4000:]
testing = vtkTesting()
for argument in ("-V", baseline, "-T", out):
    testing.AddArgument(argument)
reader = vtkPNGReader()
reader.SetFileName(picture)
assert testing.RegressionTest(reader, 0.15) == vtkTesting.PASSED, "the 2-rank picture differs from " + baseline
print("paraview_pipeline.py on 2 ranks: the one-process picture")
