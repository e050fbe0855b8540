"""vtkBCCImageFileReader (the C++ checked reader ParaView uses) against vtkbcc.io.read.

Two independent decoders of the same files must agree exactly: NRRD (attached
and detached, raw and gzip, both byte orders, a component axis declared by
`kinds`, a first axis of 3 that is spatial), MetaImage (plain and compressed,
channels) and VTI written by VTK; the format is named by content, not by the
extension; a BCC .vti comes back as a vtkBCCImageData.
"""
import gzip
import zlib

import numpy as np
import pytest
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkbcc
from vtkbcc import io as bccio


def read_checked(path):
    reader = vtkbcc.vtkBCCImageFileReader()
    reader.SetFileName(str(path))
    bccio.run_algorithm(reader, "cannot read %s" % path)
    return reader.GetOutput(), reader.GetFileFormat()


def assert_same(checked, python):
    assert checked.GetDimensions() == python.GetDimensions()
    np.testing.assert_array_equal(checked.GetSpacing(), python.GetSpacing())
    np.testing.assert_array_equal(checked.GetOrigin(), python.GetOrigin())
    a = checked.GetPointData().GetScalars()
    b = python.GetPointData().GetScalars()
    assert a.GetDataType() == b.GetDataType()
    assert a.GetNumberOfComponents() == b.GetNumberOfComponents()
    np.testing.assert_array_equal(vtk_to_numpy(a), vtk_to_numpy(b))


def nrrd_header(fields):
    return ("NRRD0004\n" + "".join("%s\n" % f for f in fields) + "\n").encode()


PAYLOAD16 = np.arange(2 * 3 * 4 * 5, dtype=np.uint16) * 257 + 3


@pytest.mark.parametrize("encoding", ["raw", "gzip"])
@pytest.mark.parametrize("endian", ["little", "big"])
@pytest.mark.parametrize("components", [False, True])
def test_nrrd_decoders_agree(tmp_path, encoding, endian, components):
    data = PAYLOAD16.astype(PAYLOAD16.dtype.newbyteorder("<" if endian == "little" else ">"))
    payload = data.tobytes()
    if encoding == "gzip":
        payload = gzip.compress(payload)
    if components:  # 2 components on a declared vector axis
        fields = ["type: ushort", "dimension: 4", "sizes: 2 3 4 5", "kinds: vector domain domain domain",
                  "space dimension: 3", "space directions: none (0.5,0,0) (0,0.25,0) (0,0,2)",
                  "space origin: (1,-2,3)"]
    else:  # a first axis of 2: spatial, not components
        fields = ["type: ushort", "dimension: 3", "sizes: 6 4 5", "spacings: 0.5 0.25 2"]
    fields += ["endian: %s" % endian, "encoding: %s" % encoding]
    path = tmp_path / "volume.nrrd"
    path.write_bytes(nrrd_header(fields) + payload)
    checked, kind = read_checked(path)
    assert kind == "nrrd"
    assert_same(checked, bccio.read(path))
    assert checked.GetPointData().GetScalars().GetNumberOfComponents() == (2 if components else 1)
    np.testing.assert_array_equal(vtk_to_numpy(checked.GetPointData().GetScalars()).ravel(),
                                  PAYLOAD16)
    # detached header, and a name that says nothing: the content decides
    (tmp_path / "volume.data").write_bytes(payload)
    detached = tmp_path / "volume.header"
    detached.write_bytes(nrrd_header(fields + ["data file: volume.data"]))
    checked, kind = read_checked(detached)
    assert kind == "nrrd"
    assert_same(checked, bccio.read(path))


@pytest.mark.parametrize("compress", [False, True])
def test_metaimage_decoders_agree(tmp_path, compress):
    volume = vtk.vtkImageData()
    volume.SetDimensions(4, 3, 5)
    volume.SetSpacing(0.5, 1.5, 0.25)
    volume.SetOrigin(-1, 0, 2)
    volume.AllocateScalars(vtk.VTK_SHORT, 3)
    vtk_to_numpy(volume.GetPointData().GetScalars())[...] = \
        (np.arange(60 * 3).reshape(60, 3) * 37 % 1000) - 500
    path = tmp_path / "volume.mha"
    bccio.write(volume, path, compress=compress)
    checked, kind = read_checked(path)
    assert kind == "metaimage"
    assert_same(checked, bccio.read(path))
    # a compressed payload that inflates to fewer samples is refused
    if compress:
        head, _, _ = path.read_bytes().partition(b"ElementDataFile = LOCAL\n")
        short = zlib.compress(b"\0" * 100)
        head = b"\n".join(line if not line.startswith(b"CompressedDataSize") else
                          b"CompressedDataSize = %d" % len(short) for line in head.split(b"\n"))
        path.write_bytes(head + b"ElementDataFile = LOCAL\n" + short)
        with pytest.raises(bccio.VTKError, match="decompresses to 100 bytes") as raised:
            read_checked(path)
        assert raised.value.code_name == "PrematureEndOfFileError"


def test_bcc_vti_comes_back_bcc(tmp_path):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetLatticeToBCC()
    source.SetDimensions(5, 5, 8)
    source.Update()
    path = tmp_path / "bcc.data"  # not named .vti
    bccio.write(source.GetOutput(), tmp_path / "bcc.vti")
    (tmp_path / "bcc.vti").rename(path)
    checked, kind = read_checked(path)
    assert kind == "vti"
    assert isinstance(checked, vtkbcc.vtkBCCImageData)
    np.testing.assert_array_equal(vtk_to_numpy(checked.GetPointData().GetScalars()),
                                  vtk_to_numpy(source.GetOutput().GetPointData().GetScalars()))
