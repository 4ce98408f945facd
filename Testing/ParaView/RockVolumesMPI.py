"""Run on every rank (`mpiexec -n N geosketch-pvbatch --symmetric
RockVolumesMPI.py MAP RESOLUTION`): the plugin's Rock Solids on one map,
each rank meshing its piece of the grid; the rocks' volumes summed over the
ranks. Rank 0 prints `ranks N`, one `ROCK<TAB>VOLUME` line per rock (the
model's order) and `rank K<TAB>SECONDS<TAB>MAX_RSS_MB<TAB>ROCKS<TAB>VOLUME` per rank (the
time of the pipeline's update, the rank's largest resident set, the rocks
its piece has and their volume there)."""
import os
import resource
import sys
import time

from paraview.simple import *
from paraview.modules.vtkRemotingCore import vtkProcessModule
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController
from vtkmodules.vtkCommonCore import vtkDoubleArray

if "GeoSketchMapReader" not in globals():  # (loaded at start-up from PV_PLUGIN_PATH)
    LoadPlugin(os.environ["GEOSKETCH_PARAVIEW_PLUGIN"], ns=globals())
document, resolution = sys.argv[1], [int(n) for n in sys.argv[2].split("x")]
controller = vtkMultiProcessController.GetGlobalController()
rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

strokes = GeoSketchMapReader(FileName=document)
solids = GeoSketchRockSolids(Input=strokes, Resolution=resolution)
controller.Barrier()
start = time.time()
solids.UpdatePipeline()
seconds = time.time() - start
local = solids.GetClientSideObject().GetOutputDataObject(0)

# The model's rocks, in its order: on several ranks every rank has one
# block per rock (empty where its piece has none of it).
names = [local.GetMetaData(b).Get(local.NAME()) for b in range(local.GetNumberOfBlocks())]
mine = vtkDoubleArray()
mine.SetNumberOfValues(len(names) + 1)
for r in range(len(names) + 1):
    mine.SetValue(r, 0.0)
rocks_here = 0
for b in range(local.GetNumberOfBlocks()):
    block = local.GetBlock(b)
    name = local.GetMetaData(b).Get(local.NAME())
    if block is None or block.GetNumberOfCells() == 0:
        continue
    rocks_here += 1
    r = names.index(name)
    mine.SetValue(r, mine.GetValue(r) + block.GetFieldData().GetArray("Volume").GetValue(0))
mine.SetValue(len(names), 1.0)
total = vtkDoubleArray()
controller.AllReduce(mine, total, vtkCommunicator.SUM_OP)

stats = vtkDoubleArray()
stats.SetNumberOfValues(4)
stats.SetValue(0, seconds)
stats.SetValue(1, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0)
stats.SetValue(2, rocks_here)
stats.SetValue(3, sum(mine.GetValue(r) for r in range(len(names))))
gathered = vtkDoubleArray()
controller.Gather(stats, gathered, 0)
if rank == 0:
    assert int(round(total.GetValue(len(names)))) == ranks
    print("ranks %d" % ranks)
    for r, name in enumerate(names):
        if total.GetValue(r) > 0:
            print("%s\t%.17g" % (name, total.GetValue(r)))
    for k in range(ranks):
        print("rank %d\t%.3f\t%.1f\t%d\t%.17g" % (k, gathered.GetValue(4 * k), gathered.GetValue(4 * k + 1),
                                               int(gathered.GetValue(4 * k + 2)), gathered.GetValue(4 * k + 3)))
