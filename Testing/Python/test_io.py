"""vtkbcc.io: every format round trips losslessly; errors are clear exceptions."""
import json
import os

import numpy as np
import pytest
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkbcc
from vtkbcc import io as bccio


def scalars_of(data):
    return vtk_to_numpy(data.GetPointData().GetScalars())


def positions_of(data):
    """Every sample position, in point-id order (BCC-correct via vtkBCCImageData)."""
    dataset = vtkbcc.as_bcc(data) if vtkbcc.is_bcc(data) else data
    return np.array([dataset.GetPoint(i) for i in range(dataset.GetNumberOfPoints())])


def make_volume(lattice="bcc", dims=(9, 8, 14), scalar_type=vtk.VTK_FLOAT, components=1):
    """A small volume with distinct, exactly representable values."""
    volume = vtkbcc.vtkBCCImageData() if lattice == "bcc" else vtk.vtkImageData()
    volume.SetDimensions(dims)
    volume.SetSpacing(0.3, 0.3, 0.15) if lattice == "bcc" else volume.SetSpacing(0.5, 0.25, 2.0)
    volume.SetOrigin(-1.5, 2.0, 0.25)
    volume.AllocateScalars(scalar_type, components)
    array = vtk_to_numpy(volume.GetPointData().GetScalars())
    n = array.shape[0]
    values = (np.arange(n * components).reshape(array.shape) * 7919) % 251
    array[...] = values.astype(array.dtype) - (0 if scalar_type in (vtk.VTK_UNSIGNED_CHAR,
                                                                   vtk.VTK_UNSIGNED_SHORT) else 100)
    volume.GetPointData().GetScalars().SetName("density")
    return volume


def assert_same_volume(actual, expected, check_name=True):
    assert vtkbcc.is_bcc(actual) == vtkbcc.is_bcc(expected)
    assert actual.GetDimensions() == expected.GetDimensions()
    np.testing.assert_allclose(actual.GetSpacing(), expected.GetSpacing(), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(positions_of(actual), positions_of(expected))
    a, e = actual.GetPointData().GetScalars(), expected.GetPointData().GetScalars()
    assert a.GetDataType() == e.GetDataType()
    np.testing.assert_array_equal(scalars_of(actual), scalars_of(expected))
    if check_name:
        assert a.GetName() == e.GetName()


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_vti_round_trip(tmp_path, lattice):
    volume = make_volume(lattice, components=2)
    path = tmp_path / "volume.vti"
    bccio.write(volume, path)
    back = bccio.read(path)
    assert isinstance(back, vtkbcc.vtkBCCImageData) == (lattice == "bcc")
    assert_same_volume(back, volume)


def test_vti_uncompressed(tmp_path):
    volume = make_volume()
    bccio.write(volume, tmp_path / "a.vti", compress=False)
    assert_same_volume(bccio.read(tmp_path / "a.vti"), volume)


@pytest.mark.parametrize("compression", ["none", "zlib", "lz4"])
def test_vti_appended_data_is_raw(tmp_path, compression):
    """write() stores a .vti's appended data as raw bytes, as ParaView does, not base64:
    uncompressed, the file is the payload plus a header of a few kB."""
    volume = make_volume(scalar_type=vtk.VTK_UNSIGNED_SHORT, dims=(40, 30, 20))
    path = tmp_path / "raw.vti"
    bccio.write(volume, path, compression=compression)
    blob = path.read_bytes()
    assert b'<AppendedData encoding="raw">' in blob and b'encoding="base64"' not in blob
    payload = volume.GetNumberOfPoints() * 2
    if compression == "none":
        assert payload < len(blob) < payload + 4096
    assert_same_volume(bccio.read(path), volume)


def test_plain_image_from_the_xml_reader_is_bcc(tmp_path):
    volume = make_volume()
    path = str(tmp_path / "volume.vti")
    bccio.write(volume, path)
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    plain = reader.GetOutput()
    # The reader makes a plain vtkImageData carrying the description; the
    # pipeline guard hands it on as a vtkBCCImageData.
    assert plain.IsA("vtkBCCImageData")
    assert vtkbcc.is_bcc(plain)
    view = vtkbcc.as_bcc(plain)
    np.testing.assert_array_equal(positions_of(view), positions_of(volume))
    assert view.GetNumberOfCells() == volume.GetNumberOfCells()


@pytest.mark.parametrize("scalar_type", [vtk.VTK_UNSIGNED_CHAR, vtk.VTK_SHORT, vtk.VTK_FLOAT,
                                         vtk.VTK_DOUBLE])
def test_sisl_round_trip(tmp_path, scalar_type):
    volume = make_volume(scalar_type=scalar_type)
    path = tmp_path / "volume.sisl"
    bccio.write(volume, path)
    assert (tmp_path / "volume.sisl.json").exists()
    assert_same_volume(bccio.read(path), volume)


def test_sisl_without_sidecar_uses_sisl_coordinates(tmp_path):
    volume = make_volume(scalar_type=vtk.VTK_FLOAT)
    path = tmp_path / "volume.sisl"
    bccio.write(volume, path)
    os.remove(str(path) + ".json")
    back = bccio.read(path, scalar_type="float32")
    assert vtkbcc.is_bcc(back)
    assert back.GetDimensions() == volume.GetDimensions()
    assert back.GetSpacing() == (2.0, 2.0, 1.0)
    np.testing.assert_array_equal(scalars_of(back), scalars_of(volume))


@pytest.mark.parametrize("layout", ["interleaved", "cosets"])
@pytest.mark.parametrize("byte_order", ["little", "big"])
def test_raw_round_trip_with_sidecar(tmp_path, layout, byte_order):
    volume = make_volume(scalar_type=vtk.VTK_SHORT, components=2)
    path = tmp_path / "volume.raw"
    bccio.write(volume, path, layout=layout, byte_order=byte_order)
    sidecar = json.loads((tmp_path / "volume.raw.json").read_text())
    assert sidecar["format"] == "vtkbcc-raw"
    assert sidecar["dims"] == [9, 8, 14]
    assert sidecar["scalar_type"] == "int16" and sidecar["components"] == 2
    assert sidecar["layout"] == layout and sidecar["byte_order"] == byte_order
    assert os.path.getsize(path) == 9 * 8 * 14 * 2 * 2
    assert_same_volume(bccio.read(path), volume)


def test_raw_file_layout_is_documented_order(tmp_path):
    """Interleaved = planes in k order; cosets = even planes, then odd planes."""
    volume = make_volume(scalar_type=vtk.VTK_FLOAT, dims=(3, 2, 5))
    values = scalars_of(volume).reshape(5, 2, 3)
    bccio.write(volume, tmp_path / "i.raw")
    bccio.write(volume, tmp_path / "c.raw", layout="cosets", byte_order="big")
    np.testing.assert_array_equal(np.fromfile(tmp_path / "i.raw", "<f4").reshape(5, 2, 3), values)
    cosets = np.fromfile(tmp_path / "c.raw", ">f4").reshape(5, 2, 3)
    np.testing.assert_array_equal(cosets, np.concatenate([values[0::2], values[1::2]]))


def test_raw_options_without_and_over_sidecar(tmp_path):
    volume = make_volume(scalar_type=vtk.VTK_UNSIGNED_SHORT)
    path = tmp_path / "volume.raw"
    bccio.write(volume, path)
    os.remove(str(path) + ".json")
    with pytest.raises(ValueError, match="needs dims and scalar_type"):
        bccio.read(path)
    back = bccio.read(path, dims=(9, 8, 14), scalar_type="uint16", spacing=(0.3, 0.3, 0.15),
                      origin=(-1.5, 2.0, 0.25), array_name="density")
    assert_same_volume(back, volume)
    # An explicit option overrides the sidecar.
    bccio.write(volume, path)
    assert bccio.read(path, spacing=(1, 1, 0.5)).GetSpacing() == (1.0, 1.0, 0.5)


def test_raw_header_size(tmp_path):
    volume = make_volume(scalar_type=vtk.VTK_UNSIGNED_CHAR)
    path = tmp_path / "with_header.raw"
    path.write_bytes(b"H" * 17 + scalars_of(volume).tobytes())
    back = bccio.read(path, dims=(9, 8, 14), scalar_type="uint8", header_size=17)
    np.testing.assert_array_equal(scalars_of(back), scalars_of(volume))


def test_cartesian_raw_round_trip(tmp_path):
    volume = make_volume("cc", scalar_type=vtk.VTK_DOUBLE)
    bccio.write(volume, tmp_path / "cc.raw", byte_order="big")
    assert json.loads((tmp_path / "cc.raw.json").read_text())["lattice"] == "cc"
    back = bccio.read(tmp_path / "cc.raw")
    assert type(back) is vtk.vtkImageData
    assert_same_volume(back, volume)


@pytest.mark.parametrize("extension", [".mha", ".mhd"])
def test_metaimage_round_trip(tmp_path, extension):
    volume = make_volume("cc", scalar_type=vtk.VTK_SHORT)
    bccio.write(volume, tmp_path / ("cc" + extension))
    back = bccio.read(tmp_path / ("cc" + extension))
    assert_same_volume(back, volume, check_name=False)  # MetaImage stores no array name


def test_nrrd_matches_the_raw_bytes(data_dir):
    volume = bccio.read(data_dir / "fuel_64x64x64_uint8.nhdr")
    assert type(volume) is vtk.vtkImageData
    assert volume.GetDimensions() == (64, 64, 64)
    assert volume.GetSpacing() == (1.0, 1.0, 1.0)
    expected = np.fromfile(data_dir / "fuel_64x64x64_uint8.raw", np.uint8)
    np.testing.assert_array_equal(scalars_of(volume), expected)


def test_cartesian_round_trips_of_real_data(tmp_path, data_dir):
    fuel = bccio.read(data_dir / "fuel_64x64x64_uint8.nhdr")
    for name in ["fuel.vti", "fuel.mha", "fuel.raw"]:
        bccio.write(fuel, tmp_path / name)
        back = bccio.read(tmp_path / name)
        assert back.GetDimensions() == fuel.GetDimensions()
        assert back.GetOrigin() == fuel.GetOrigin() and back.GetSpacing() == fuel.GetSpacing()
        np.testing.assert_array_equal(scalars_of(back), scalars_of(fuel))


def test_extent_not_starting_at_zero_keeps_positions(tmp_path):
    volume = make_volume()
    volume.SetExtent(2, 10, 4, 11, 6, 19)
    for name in ["piece.vti", "piece.raw", "piece.sisl"]:
        bccio.write(volume, tmp_path / name)
        back = bccio.read(tmp_path / name)
        np.testing.assert_allclose(positions_of(back), positions_of(volume), rtol=0, atol=1e-12)
        np.testing.assert_array_equal(scalars_of(back), scalars_of(volume))


# -- errors -------------------------------------------------------------------
def test_unknown_extension(tmp_path):
    with pytest.raises(bccio.FormatError, match=r"unsupported file extension '\.foo'"):
        bccio.read(tmp_path / "x.foo")
    with pytest.raises(bccio.FormatError, match="unsupported file extension"):
        bccio.write(make_volume(), tmp_path / "x")


def test_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        bccio.read(tmp_path / "absent.vti")
    with pytest.raises(FileNotFoundError, match="no such directory"):
        bccio.write(make_volume(), tmp_path / "absent" / "x.vti")


def test_reader_errors_are_exceptions_and_silent(tmp_path, capfd):
    bad = tmp_path / "bad.vti"
    bad.write_text("this is not XML")
    with pytest.raises(bccio.VTKError, match="cannot read .*bad.vti: its content is none of"):
        bccio.read(bad)
    assert capfd.readouterr().err == ""  # VTK's messages became the exception


def test_truncated_files(tmp_path):
    volume = make_volume()
    for name in ["t.raw", "t.sisl"]:
        path = tmp_path / name
        bccio.write(volume, path)
        data = path.read_bytes()
        path.write_bytes(data[: len(data) // 2])
        with pytest.raises(bccio.VTKError, match="cannot read"):
            bccio.read(path)
    bccio.write(make_volume("cc"), tmp_path / "c.raw")
    (tmp_path / "c.raw").write_bytes(b"\0" * 10)
    with pytest.raises(bccio.VTKError, match="has 10 bytes"):
        bccio.read(tmp_path / "c.raw")


def test_lattice_the_format_cannot_hold(tmp_path):
    with pytest.raises(bccio.FormatError, match="MetaImage files hold only Cartesian"):
        bccio.write(make_volume("bcc"), tmp_path / "b.mha")
    with pytest.raises(bccio.FormatError, match="hold only BCC"):
        bccio.write(make_volume("cc"), tmp_path / "c.sisl")
    with pytest.raises(bccio.FormatError, match="read-only"):
        bccio.write(make_volume("cc"), tmp_path / "c.nhdr")
    assert list(tmp_path.iterdir()) == []


def test_bad_options(tmp_path):
    volume = make_volume()
    bccio.write(volume, tmp_path / "a.raw")
    with pytest.raises(ValueError, match="unknown raw option"):
        bccio.read(tmp_path / "a.raw", dimensions=(1, 2, 3))
    with pytest.raises(ValueError, match="unknown scalar type"):
        bccio.read(tmp_path / "a.raw", scalar_type="complex")
    with pytest.raises(ValueError, match="layout"):
        bccio.write(volume, tmp_path / "b.raw", layout="diagonal")
    bccio.write(volume, tmp_path / "x.vti")
    with pytest.raises(ValueError, match="take no read options"):
        bccio.read(tmp_path / "x.vti", dims=(1, 1, 1))
    with pytest.raises(ValueError, match="unknown .vti write option"):
        bccio.write(volume, tmp_path / "y.vti", layout="cosets")


@pytest.mark.parametrize("file_name,lattice", [("volume.raw", "bcc"), ("volume.sisl", "bcc"),
                                               ("volume.mhd", "cc")])
def test_failed_final_move_puts_the_old_files_back(tmp_path, monkeypatch, file_name, lattice):
    """A write whose last move (the main file's) fails leaves the old main file and its
    old companions (sidecar, .raw of a .mhd) as they were, not a new sidecar beside the
    old data; the error says the old files are unchanged."""
    target = tmp_path / file_name
    bccio.write(make_volume(lattice, dims=(5, 4, 6)), target)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert len(before) == 2  # the main file and its companion
    original = os.replace

    def fail_on_main_file(source, destination):
        if os.path.basename(str(destination)) == file_name and ".previous" not in str(source):
            raise PermissionError(13, "Permission denied (simulated)")
        return original(source, destination)

    monkeypatch.setattr(os, "replace", fail_on_main_file)
    with pytest.raises(PermissionError, match="old files are unchanged"):
        bccio.write(make_volume(lattice, dims=(7, 6, 8)), target)
    monkeypatch.undo()
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before
    assert bccio.read(target).GetDimensions() == (5, 4, 6)


def test_write_is_atomic(tmp_path, monkeypatch):
    target = tmp_path / "volume.vti"
    target.write_text("previous content")
    original = bccio.run_algorithm

    def fail_after_writing(algorithm, failure, **kwargs):
        original(algorithm, failure, **kwargs)
        raise bccio.VTKError("%s: simulated failure" % failure)

    monkeypatch.setattr(bccio, "run_algorithm", fail_after_writing)
    with pytest.raises(bccio.VTKError, match="simulated failure"):
        bccio.write(make_volume(), target)
    assert target.read_text() == "previous content"
    assert [p.name for p in tmp_path.iterdir()] == ["volume.vti"]  # no temporary left
