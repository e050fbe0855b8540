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


def test_stale_sisl_sidecar_is_ignored_with_a_warning(tmp_path):
    path = tmp_path / "s.sisl"
    bccio.write(make_bcc(), path)
    sidecar_path = tmp_path / "s.sisl.json"
    sidecar = json.loads(sidecar_path.read_text())
    sidecar.update(spacing=[9.0, 9.0, 4.5], file_size=sidecar["file_size"] + 8)
    sidecar_path.write_text(json.dumps(sidecar))
    with pytest.warns(RuntimeWarning, match="stale and is ignored"):
        python_read = bccio.read(path)
    assert python_read.GetSpacing() == (2.0, 2.0, 1.0)
    output, messages = read_cxx(vtkbcc.vtkBCCSislReader, path)
    assert output.GetSpacing() == (2.0, 2.0, 1.0)
    assert any("stale and is ignored" in m for m in messages), messages
    # A sidecar whose element type does not fit the payload disagrees too.
    sidecar.update(file_size=path.stat().st_size, scalar_type="float64")
    sidecar_path.write_text(json.dumps(sidecar))
    with pytest.warns(RuntimeWarning, match="disagrees with the file and is ignored"):
        bccio.read(path)
    _, messages = read_cxx(vtkbcc.vtkBCCSislReader, path)
    assert any("disagrees with the file and is ignored" in m for m in messages), messages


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
    # without the sidecar the file names no format.
    checked = vtkbcc.vtkBCCImageFileReader()
    checked.SetFileName(str(path))
    with pytest.raises(bccio.VTKError, match="its sidecar describes") as raised:
        bccio.run_algorithm(checked, "cannot read")
    assert raised.value.code_name == "PrematureEndOfFileError"
    (tmp_path / "t.raw.json").unlink()
    checked.Modified()
    with pytest.raises(bccio.VTKError) as raised:
        bccio.run_algorithm(checked, "cannot read")
    assert raised.value.code_name == "UnrecognizedFileTypeError"
