"""Test helper: numpy tuples as a named VTK data array, in the standard (array-of-structures)
layout or as a vtkSOADataArrayTemplate (structure of arrays), for tests that check a filter
reads both layouts alike."""

from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkSOADataArrayTemplate


def named_array(flat, soa=False, name="f"):
    """``flat`` (tuples x components, C-contiguous) as a VTK array called ``name``; with
    ``soa`` a structure-of-arrays copy (asserted not to have the standard memory layout)."""
    if soa:
        array = vtkSOADataArrayTemplate[flat.dtype.name]()
        array.SetNumberOfComponents(flat.shape[1])
        array.SetNumberOfTuples(flat.shape[0])
        for t in range(flat.shape[0]):
            array.SetTuple(t, flat[t].tolist())
        assert not array.HasStandardMemoryLayout()
    else:
        array = numpy_to_vtk(flat, deep=True)
    array.SetName(name)
    return array
