import sys
from paraview.simple import *
r = XDMFReader(FileNames=[sys.argv[1]])
r.UpdatePipelineInformation()
times = r.TimestepValues
print("timesteps", len(times), times[0], times[-1])
r.UpdatePipeline(times[12])
d = servermanager.Fetch(r)
print("class", d.GetClassName())
import vtk
it = d.NewIterator() if hasattr(d, 'NewIterator') else None
block = d
if it:
    it.InitTraversal(); block = it.GetCurrentDataObject()
print("points", block.GetNumberOfPoints(), "cells", block.GetNumberOfCells())
pd = block.GetPointData()
print("arrays", [pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())])
p = pd.GetArray("pressure"); print("pressure[0..2]", p.GetValue(0), p.GetValue(1), p.GetValue(2))
pt = block.GetPoint(0); print("point0", pt)
print("pressure[2000..2002]", p.GetValue(2000), p.GetValue(2001), p.GetValue(2002))
