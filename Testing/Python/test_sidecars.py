"""Sidecars and error codes: one convention for Python, C++ and ParaView (docs/formats.md).

- Files written by the CLI or vtkbcc.io.write open with their own geometry in the
  C++ readers that ParaView uses (the reported bug: a CLI-written .sisl came back
  with the spacing sqrt(2) too large).
- The C++ writers (ParaView's) write the sidecar, or remove an old one: a stale
  sidecar is never applied silently; one that does not fit its file is ignored
  (sisl) or reported (raw) with a warning, in C++ and in Python alike.
- vtkbcc.io's exceptions follow the reader's vtkErrorCode.
"""
import json
import warnings

import numpy as np
import pytest
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkbcc
from vtkbcc import io as bccio


def read_cxx(reader_class, path, **settings):
    """The output of a C++ reader (as ParaView runs it) and the warnings it gave."""
    reader = reader_class()
    for name, value in settings.items():
        getattr(reader, "Set" + name)(value)
    reader.SetFileName(str(path))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        bccio.run_algorithm(reader, "cannot read %s" % path)
    return reader.GetOutput(), [str(w.message) for w in caught]


def make_bcc(spacing=(0.3, 0.3, 0.15), origin=(-1.0, 2.0, 0.5)):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetLatticeToBCC()
    source.SetDimensions(7, 6, 10)
    source.Update()
    volume = vtkbcc.vtkBCCImageData()
    volume.DeepCopy(source.GetOutput())
    volume.SetSpacing(spacing)
    volume.SetOrigin(origin)
    return volume


def test_cli_written_sisl_opens_with_its_geometry_in_cxx(tmp_path, run_module):
    path = tmp_path / "ml.sisl"
    result = run_module("make", path, "--field", "marschner-lobb", "--lattice", "bcc",
                        "--dims", "9", "9", "18")
    assert result.returncode == 0, result.stderr
    written = bccio.read(path)
    sidecar = json.loads((tmp_path / "ml.sisl.json").read_text())
    assert sidecar["format"] == "vtkbcc-sisl" and sidecar["file_size"] == path.stat().st_size
    output, messages = read_cxx(vtkbcc.vtkBCCSislReader, path)
    assert not messages
    np.testing.assert_allclose(output.GetSpacing(), written.GetSpacing(), rtol=1e-15)
    np.testing.assert_allclose(output.GetOrigin(), written.GetOrigin(), rtol=1e-15)
    assert output.GetPointData().GetScalars().GetDataType() == \
        written.GetPointData().GetScalars().GetDataType()
    # Without the sidecar, sisl's own convention: integer site coordinates.
    plain, _ = read_cxx(vtkbcc.vtkBCCSislReader, path, UseSidecar=False)
    assert plain.GetSpacing() == (2.0, 2.0, 1.0)


def test_written_raw_opens_with_no_setting_in_cxx(tmp_path):
    volume = make_bcc()
    path = tmp_path / "v.raw"
    bccio.write(volume, path, layout="cosets", byte_order="big")
    output, messages = read_cxx(vtkbcc.vtkBCCRawReader, path)
    assert not messages
    assert output.GetDimensions() == volume.GetDimensions()
    np.testing.assert_allclose(output.GetSpacing(), volume.GetSpacing())
    np.testing.assert_array_equal(vtk_to_numpy(output.GetPointData().GetScalars()),
                                  vtk_to_numpy(volume.GetPointData().GetScalars()))


@pytest.mark.parametrize("writer_class,name", [("vtkBCCSislWriter", "w.sisl"),
                                               ("vtkBCCRawWriter", "w.raw")])
def test_cxx_writer_writes_or_removes_the_sidecar(tmp_path, writer_class, name):
    path = tmp_path / name
    bccio.write(make_bcc(spacing=(5.0, 5.0, 2.5)), path)  # an old sidecar with other geometry
    writer = getattr(vtkbcc, writer_class)()
    volume = make_bcc()
    writer.SetInputData(volume)
    writer.SetFileName(str(path))
    bccio.run_algorithm(writer, "cannot write")
    sidecar = json.loads((tmp_path / (name + ".json")).read_text())
    assert sidecar["spacing"] == list(volume.GetSpacing())
    assert sidecar["file_size"] == path.stat().st_size
    read = bccio.read(path)
    np.testing.assert_allclose(read.GetSpacing(), volume.GetSpacing())
    # Written without a sidecar, the old one goes: nothing stale is left to apply.
    writer.WriteSidecarOff()
    writer.Modified()
    bccio.run_algorithm(writer, "cannot write")
    assert not (tmp_path / (name + ".json")).exists()


def test_stale_sisl_sidecar_is_an_error(tmp_path):
    """A sidecar that disagrees with its file is an error on every path (one parser)."""
    path = tmp_path / "s.sisl"
    bccio.write(make_bcc(), path)
    sidecar_path = tmp_path / "s.sisl.json"
    sidecar = json.loads(sidecar_path.read_text())
    sidecar.update(spacing=[9.0, 9.0, 4.5], file_size=sidecar["file_size"] + 8)
    sidecar_path.write_text(json.dumps(sidecar))
    for read in (lambda: bccio.read(path), lambda: read_cxx(vtkbcc.vtkBCCSislReader, path),
                 lambda: read_cxx(vtkbcc.vtkBCCImageFileReader, path)):
        with pytest.raises(bccio.VTKError, match="the sidecar is stale") as raised:
            read()
        assert str(raised.value).count("Cannot read") <= 1, raised.value
    # A sidecar whose element type does not fit the payload disagrees too.
    sidecar.update(file_size=path.stat().st_size, scalar_type="float64")
    sidecar_path.write_text(json.dumps(sidecar))
    for read in (lambda: bccio.read(path), lambda: read_cxx(vtkbcc.vtkBCCSislReader, path)):
        with pytest.raises(bccio.VTKError, match="disagrees with the file"):
            read()


@pytest.mark.parametrize("change,reason", [
    ({"version": None}, "version must not be null"),
    ({"version": "x"}, "version must be the integer 1"),
    ({"version": 2 ** 64}, "version must be the integer 1"),
    ({"version": 2}, "version must be the integer 1"),
    ({"spacing": ["6", "5", "4"]}, "spacing must be a finite number"),
    ({"origin": None}, "origin must not be null"),
])
def test_sidecars_are_strict_on_every_path(tmp_path, run_module, change, reason):
    path = tmp_path / "s.sisl"
    bccio.write(make_bcc(), path)
    sidecar_path = tmp_path / "s.sisl.json"
    sidecar = json.loads(sidecar_path.read_text())
    sidecar.update(change)
    sidecar_path.write_text(json.dumps(sidecar))
    for read in (lambda: bccio.read(path), lambda: bccio.read(path, scalar_type="float32"),
                 lambda: read_cxx(vtkbcc.vtkBCCImageFileReader, path)):
        with pytest.raises((bccio.VTKError, ValueError), match=reason):
            read()
    result = run_module("info", path)
    assert result.returncode == 1 and reason in result.stderr, result.stderr


def test_sisl_type_inference_is_said_or_refused(tmp_path, run_module):
    """No sidecar: 4 or 8 bytes per sample are read as float32/float64 with a warning
    naming the type; 1 or 2 bytes need the type given."""
    image = make_bcc()
    path = tmp_path / "f.sisl"
    bccio.write(image, path)
    (tmp_path / "f.sisl.json").unlink()
    with pytest.warns(RuntimeWarning, match="element type float32 was inferred"):
        bccio.read(path)
    result = run_module("info", path)
    assert result.returncode == 0 and "float32 was inferred" in result.stderr, result.stderr
    assert result.stderr.count("was inferred") == 1, result.stderr
    from vtkmodules.util.numpy_support import numpy_to_vtk

    short = make_bcc()
    values = numpy_to_vtk(np.arange(short.GetNumberOfPoints(), dtype=np.int16), deep=1)
    values.SetName("f")
    short.GetPointData().SetScalars(values)
    path16 = tmp_path / "s16.sisl"
    bccio.write(short, path16)
    (tmp_path / "s16.sisl.json").unlink()
    with pytest.raises(bccio.VTKError, match="2-byte samples and no element type"):
        bccio.read(path16)
    assert bccio.read(path16, scalar_type="int16").GetScalarType() == vtk.VTK_SHORT


def test_invalid_sidecar_is_an_error_in_cxx(tmp_path):
    path = tmp_path / "bad.raw"
    bccio.write(make_bcc(), path)
    sidecar_path = tmp_path / "bad.raw.json"
    sidecar = json.loads(sidecar_path.read_text())
    sidecar["components"] = 1e308
    sidecar_path.write_text(json.dumps(sidecar))
    with pytest.raises(bccio.VTKError, match="components must be 1 to 256") as raised:
        read_cxx(vtkbcc.vtkBCCRawReader, path)
    assert raised.value.code_name == "FileFormatError"


def test_exceptions_follow_the_error_code(tmp_path):
    reader = vtkbcc.vtkBCCSislReader()
    reader.SetFileName(str(tmp_path / "missing.sisl"))
    with pytest.raises(FileNotFoundError) as raised:
        bccio.run_algorithm(reader, "cannot read")
    assert isinstance(raised.value, bccio.VTKError)
    assert raised.value.code == vtk.vtkErrorCode.FileNotFoundError
    path = tmp_path / "t.raw"
    bccio.write(make_bcc(), path)
    path.write_bytes(path.read_bytes()[:100])
    reader = vtkbcc.vtkBCCRawReader()
    reader.SetFileName(str(path))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the sidecar's file_size no longer fits
        with pytest.raises(bccio.VTKError) as raised:
            bccio.run_algorithm(reader, "cannot read")
    assert raised.value.code_name == "PrematureEndOfFileError"
    # The checked reader reads a raw file through its sidecar: the same code;
    # without the sidecar a .raw file lacks its description (a missing setting).
    checked = vtkbcc.vtkBCCImageFileReader()
    checked.SetFileName(str(path))
    with pytest.raises(bccio.VTKError, match="its sidecar describes") as raised:
        bccio.run_algorithm(checked, "cannot read")
    assert raised.value.code_name == "PrematureEndOfFileError"
    (tmp_path / "t.raw.json").unlink()
    checked.Modified()
    with pytest.raises(bccio.VTKError, match="needs dims and scalar_type") as raised:
        bccio.run_algorithm(checked, "cannot read")
    assert raised.value.code_name == "UserError"
