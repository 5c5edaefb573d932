"""Opens a run's XDMF series with each of ParaView's XDMF readers and checks what they read
against the HDF5 snapshots: every time step, every set's points and every attribute, value for
value. Run with ParaView's Python (Debian: `apt-get install paraview python3-paraview
python3-h5py`):

    pvbatch scripts/check_xdmf_readers.py OUT/CASE.xdmf

The series is opened by its full path: the Xdmf3 readers of ParaView 5.11 join the HDF5 file
names to a bare XDMF file name given without its folder (`tgv2d.xdmftgv2d_0.hdf5`), which
ParaView's file dialog never does.
"""

import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview import simple
from vtkmodules.util.numpy_support import vtk_to_numpy

READERS = {
    "XDMFReader": lambda path: simple.XDMFReader(FileNames=[path]),
    "Xdmf3ReaderS": lambda path: simple.Xdmf3ReaderS(FileName=[path]),
    "Xdmf3ReaderT": lambda path: simple.Xdmf3ReaderT(FileName=[path]),
}


def blocks(data):
    """The leaf data sets of a composite data set, in order."""
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        yield it.GetCurrentDataObject()
        it.GoToNextItem()


def snapshot_files(series):
    """The HDF5 file of each time step, from the series' DataItems, in order."""
    files = []
    for line in open(series):
        if "Format=\"HDF\"" in line and "/xdmf/x<" in line:
            name = line.split(">")[1].split(":")[0]
            if not files or files[-1] != name:
                files.append(name)
    return files


def expected(h5, set_name, array):
    """The values of `array` of a set as the HDF5 file holds them, one row per particle."""
    group = h5["particles"][set_name]
    if array in group.get("xdmf", {}):
        return group["xdmf"][array][()]
    values = group["arrays"][array][()]
    return values.reshape(len(group["arrays"]["tag"]), -1)


def main(series):
    series = os.path.abspath(series)
    folder = os.path.dirname(series)
    files = snapshot_files(series)
    failures = 0
    for name, make in READERS.items():
        reader = make(series)
        reader.UpdatePipelineInformation()
        times = list(reader.TimestepValues)
        if len(times) != len(files):
            print(f"{name}: {len(times)} time steps, the series has {len(files)}")
            failures += 1
            continue
        checked = 0
        for t, file in zip(times, files):
            reader.UpdatePipeline(t)
            with h5py.File(os.path.join(folder, file), "r") as h5:
                sets = [s for s in h5["particles"].attrs["set_names"] if len(h5["particles"][s]["arrays"]["tag"])]
                for set_name, block in zip(sets, blocks(sm.Fetch(reader))):
                    points = vtk_to_numpy(block.GetPoints().GetData())
                    x = expected(h5, set_name, "x")
                    ok = np.array_equal(points[:, : x.shape[1]], x)
                    data = block.GetPointData()
                    for i in range(data.GetNumberOfArrays()):
                        array = data.GetArrayName(i)
                        got = vtk_to_numpy(data.GetArray(i)).reshape(block.GetNumberOfPoints(), -1)
                        want = expected(h5, set_name, array).reshape(block.GetNumberOfPoints(), -1)
                        ok &= np.array_equal(got[:, : want.shape[1]], want)
                        checked += 1
                    if not ok:
                        print(f"{name}: {file}, set {set_name}: values differ from the HDF5")
                        failures += 1
        print(f"{name}: {len(times)} time steps, {checked} arrays equal to the HDF5")
    sys.exit(1 if failures else 0)


main(sys.argv[1])
