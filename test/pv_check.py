#!/usr/bin/python3
"""Check that ParaView reads a csph XDMF time series.

usage: pvpython test/pv_check.py FILE.xmf NSNAP [EXTRA,ARRAYS [DIM]]

Opens FILE.xmf with the legacy XDMF reader (the one csph's layout targets),
checks NSNAP increasing time steps, the expected point arrays on the last
step (and the EXTRA ones, for example a solid's stress fields), a non-empty
point set and finite positive densities; with DIM = 3, that the points
spread over x, y and z and the velocity has three components.  Prints
'pv_check: OK ...' and exits 0, or prints the failure and exits 1.
"""
import os
import sys

EXPECTED = ["velocity", "density", "pressure", "internal_energy", "mass",
            "h", "material", "rank", "id", "density_error"]


def fail(msg):
    print("pv_check: FAIL " + msg)
    sys.exit(1)


def main():
    global EXPECTED
    if len(sys.argv) not in (3, 4, 5):
        fail("usage: pvpython pv_check.py FILE.xmf NSNAP [EXTRA,ARRAYS [DIM]]")
    fname, nsnap = sys.argv[1], int(sys.argv[2])
    if len(sys.argv) >= 4 and sys.argv[3]:
        EXPECTED = EXPECTED + sys.argv[3].split(",")
    dim = int(sys.argv[4]) if len(sys.argv) == 5 else 2
    if not os.path.isfile(fname):
        fail("no file %s" % fname)
    from paraview import servermanager
    from paraview.simple import XDMFReader
    from vtk.util.numpy_support import vtk_to_numpy
    import numpy as np

    reader = XDMFReader(FileNames=[fname])
    tv = reader.TimestepValues          # a VectorProperty; may hold a bare float
    times = [float(v) for v in (tv if hasattr(tv, "__len__") else [tv])]
    if len(times) != nsnap:
        fail("%d time steps, expected %d" % (len(times), nsnap))
    if any(b <= a for a, b in zip(times, times[1:])):
        fail("times not increasing: %s" % times)

    reader.UpdatePipeline(times[-1])
    data = servermanager.Fetch(reader)
    # the temporal collection yields the one grid of that step; unwrap any
    # composite (multiblock) container to reach the point set
    while data is not None and data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        data = None if it.IsDoneWithTraversal() else it.GetCurrentDataObject()
    if data is None:
        fail("no dataset at t=%g" % times[-1])
    npts = data.GetNumberOfPoints()
    if npts <= 0:
        fail("no points at t=%g" % times[-1])
    pd = data.GetPointData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    missing = [a for a in EXPECTED if a not in names]
    if missing:
        fail("missing point arrays %s (have %s)" % (missing, names))
    for a in EXPECTED:
        if pd.GetArray(a).GetNumberOfTuples() != npts:
            fail("array %s has %d tuples for %d points" % (a, pd.GetArray(a).GetNumberOfTuples(), npts))
    rho = vtk_to_numpy(pd.GetArray("density"))
    if not (np.all(np.isfinite(rho)) and np.all(rho > 0)):
        bad = np.count_nonzero(~(np.isfinite(rho) & (rho > 0)))
        fail("density: %d of %d values not finite and positive (min %g)" % (bad, npts, np.nanmin(rho)))
    if dim == 3:
        pts = vtk_to_numpy(data.GetPoints().GetData())
        if pts.shape[1] != 3 or not all(np.ptp(pts[:, d]) > 0 for d in range(3)):
            fail("points do not spread over x, y and z: extents %s" % np.ptp(pts, axis=0))
        if pd.GetArray("velocity").GetNumberOfComponents() != 3:
            fail("velocity has %d components in 3-D" % pd.GetArray("velocity").GetNumberOfComponents())
    desc = ["%s[%d x %s]" % (a, pd.GetArray(a).GetNumberOfComponents(),
                             pd.GetArray(a).GetDataTypeAsString()) for a in EXPECTED]
    print("pv_check: OK %d points, %d times, arrays: %s" % (npts, len(times), " ".join(desc)))
    sys.exit(0)


if __name__ == "__main__":
    main()
