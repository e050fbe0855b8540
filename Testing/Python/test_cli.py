"""python3 -m vtkbcc: info / make / convert on real files, and every error path."""
import json
import os

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

from vtkbcc import io as bccio

FUEL = "fuel_64x64x64_uint8.nhdr"


def values(path):
    return vtk_to_numpy(bccio.read(path).GetPointData().GetScalars())


def info_json(cli, path, *options):
    status, out, err = cli("info", path, "--json", *options)
    assert status == 0, err
    return json.loads(out)


@pytest.fixture
def bcc_file(tmp_path, cli):
    """A Marschner-Lobb volume on a small true BCC lattice (.vti)."""
    path = tmp_path / "ml_bcc.vti"
    status, _, err = cli("make", path, "--field", "marschner-lobb", "--lattice", "bcc",
                         "--dims", "12", "12", "24", "-q")
    assert status == 0, err
    return path


# -- make / info --------------------------------------------------------------
def test_make_marschner_lobb_at_equal_budget(tmp_path, cli):
    budget = 262144
    for lattice in ("bcc", "cc"):
        status, out, err = cli("make", tmp_path / ("ml_%s.vti" % lattice), "--field",
                               "marschner-lobb", "--lattice", lattice, "--budget", budget)
        assert status == 0, err
        assert out == "" and "wrote" in err
    bcc = info_json(cli, tmp_path / "ml_bcc.vti")
    cc = info_json(cli, tmp_path / "ml_cc.vti")
    assert bcc["lattice"] == "bcc" and bcc["true_bcc"]
    assert bcc["dimensions"] == [51, 51, 102]  # 2 n^3 closest to 262144
    assert bcc["samples"] == 2 * 51 ** 3
    assert bcc["primary_samples"] == bcc["secondary_samples"] == 51 ** 3
    assert cc["lattice"] == "cc" and cc["dimensions"] == [64, 64, 64]
    assert abs(bcc["samples"] - cc["samples"]) / budget < 0.02
    for d in (bcc, cc):  # both fill the default box [-1, 1]^3
        np.testing.assert_allclose(d["bounds"], [-1, 1, -1, 1, -1, 1], atol=1e-9)
        low, high = d["value_range"][0]
        assert 0.0 <= low < 0.05 and 0.95 < high <= 1.0  # ML lies in [0, 1]
    assert bcc["scalar_type"] == "float"


def test_info_text(cli, bcc_file):
    status, out, err = cli("info", bcc_file)
    assert status == 0, err
    assert "BCC (true, T = " in out
    assert "12 x 12 x 24" in out
    assert "samples" in out and "(primary 1728, secondary 1728)" in out
    assert "tetrahedra" in out and "equivalent CC" in out


def test_make_options(tmp_path, cli):
    path = tmp_path / "sphere.vti"
    status, _, err = cli("make", path, "--field", "sphere", "--lattice", "cc", "--dims", "9", "9",
                         "9", "--bounds", "0", "2", "0", "2", "0", "2", "--radius", "0.5",
                         "--type", "double", "-q")
    assert status == 0 and err == ""
    d = info_json(cli, path)
    assert d["scalar_type"] == "double" and d["bounds"] == [0, 2, 0, 2, 0, 2]
    # signed distance |x| - 0.5: minimum at the corner (0,0,0), maximum at (2,2,2)
    low, high = d["value_range"][0]
    assert low == pytest.approx(-0.5) and high == pytest.approx(np.sqrt(12) - 0.5)


def test_make_other_formats(tmp_path, cli):
    for name, lattice in [("a.sisl", "bcc"), ("a.raw", "bcc"), ("a.mha", "cc")]:
        status, _, err = cli("make", tmp_path / name, "--field", "chirp", "--lattice", lattice,
                             "--dims", "6", "6", "12", "-q")
        assert status == 0, err
        assert info_json(cli, tmp_path / name)["lattice"] == lattice


# -- convert ------------------------------------------------------------------
def test_convert_fuel_to_bcc(tmp_path, cli, data_dir):
    out = tmp_path / "fuel_bcc.vti"
    status, _, err = cli("convert", data_dir / FUEL, out, "-q")
    assert status == 0, err
    status, text, _ = cli("info", out)
    assert "45 x 45 x 90" in text and "BCC (true" in text
    d = info_json(cli, out)
    assert d["dimensions"] == [45, 45, 90] and d["samples"] == 182250
    # info on the Cartesian input predicts exactly what convert made
    assert info_json(cli, data_dir / FUEL)["equivalent"]["dimensions"] == [45, 45, 90]


def test_convert_fuel_with_each_method(tmp_path, cli, data_dir):
    ranges = {}
    for method in ("trilinear", "bspline"):
        out = tmp_path / ("fuel_%s.vti" % method)
        status, _, err = cli("convert", data_dir / FUEL, out, "--method", method, "-q")
        assert status == 0, err
        ranges[method] = info_json(cli, out)["value_range"][0]
    # trilinear interpolation cannot leave the data's range [0, 255]
    assert 0 <= ranges["trilinear"][0] and ranges["trilinear"][1] <= 255


def test_convert_dims_and_factor(tmp_path, cli, data_dir):
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "a.vti", "--dims", "20", "20",
                         "40", "-q")
    assert status == 0, err
    assert info_json(cli, tmp_path / "a.vti")["dimensions"] == [20, 20, 40]
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "b.vti", "--factor", "2", "-q")
    assert status == 0, err
    spacing = info_json(cli, tmp_path / "b.vti")["spacing"]
    np.testing.assert_allclose(spacing, [2, 2, 1])


def test_bcc_sisl_vti_round_trip_is_lossless(tmp_path, cli, bcc_file):
    sisl = tmp_path / "ml.sisl"
    status, _, err = cli("convert", bcc_file, sisl, "-q")  # BCC to a BCC-only format: a copy
    assert status == 0, err
    back = tmp_path / "back.vti"
    status, _, err = cli("convert", sisl, back, "--to", "bcc", "-q")
    assert status == 0, err
    np.testing.assert_array_equal(values(back), values(bcc_file))
    original, copy = info_json(cli, bcc_file), info_json(cli, back)
    for key in ("lattice", "dimensions", "spacing", "origin", "bounds", "scalar_type"):
        assert copy[key] == original[key], key


def test_raw_sidecar_round_trip(tmp_path, cli, bcc_file):
    raw = tmp_path / "ml.raw"
    status, _, err = cli("convert", bcc_file, raw, "--layout", "cosets", "--byte-order", "big",
                         "-q")
    assert status == 0, err
    assert json.loads((tmp_path / "ml.raw.json").read_text())["layout"] == "cosets"
    assert info_json(cli, raw)["dimensions"] == [12, 12, 24]
    back = tmp_path / "back.vti"
    assert cli("convert", raw, back, "--to", "bcc", "-q")[0] == 0
    np.testing.assert_array_equal(values(back), values(bcc_file))
    # Without the sidecar the same file is read from the --raw-* options.
    spacing = info_json(cli, bcc_file)["spacing"]
    origin = info_json(cli, bcc_file)["origin"]
    os.remove(str(raw) + ".json")
    status, _, err = cli("info", raw)
    assert status == 1 and "needs dims and scalar_type" in err
    d = info_json(cli, raw, "--raw-dims", "12", "12", "24", "--raw-type", "float32",
                  "--raw-layout", "cosets", "--raw-byte-order", "big",
                  "--raw-spacing", *spacing, "--raw-origin", *origin)
    assert d["value_range"] == info_json(cli, bcc_file)["value_range"]


def test_convert_bcc_to_cartesian(tmp_path, cli, bcc_file):
    cc = tmp_path / "cc.vti"
    status, _, err = cli("convert", bcc_file, cc, "-q")
    assert status == 0, err
    d = info_json(cli, cc)
    assert d["lattice"] == "cc"
    predicted = info_json(cli, bcc_file)["equivalent"]
    assert d["dimensions"] == predicted["dimensions"]
    np.testing.assert_allclose(d["spacing"], predicted["spacing"])
    # barycentric interpolation stays within the samples' range; the linear
    # extrapolation in the jagged boundary layer (at most half a sample) barely
    # leaves it
    src = info_json(cli, bcc_file)["value_range"][0]
    margin = 0.05 * (src[1] - src[0])
    assert src[0] - margin <= d["value_range"][0][0] and d["value_range"][0][1] <= src[1] + margin
    # a Cartesian-only output format implies BCC -> CC, with the nearest method too
    status, _, err = cli("convert", bcc_file, tmp_path / "cc.mha", "--method", "nearest", "-q")
    assert status == 0, err
    assert info_json(cli, tmp_path / "cc.mha")["lattice"] == "cc"


def test_convert_cartesian_copy(tmp_path, cli, data_dir):
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "fuel.mha", "--to", "cc", "-q")
    assert status == 0, err
    np.testing.assert_array_equal(values(tmp_path / "fuel.mha"), values(data_dir / FUEL))


# -- errors -------------------------------------------------------------------
def assert_error(result, status, *fragments):
    code, out, err = result
    assert code == status, err
    assert "Traceback" not in err and out == ""
    assert err.startswith("python3 -m vtkbcc") or err.startswith("usage:")
    for fragment in fragments:
        assert fragment in err


def test_missing_file(cli, tmp_path):
    assert_error(cli("info", tmp_path / "absent.vti"), 1, "no such file", "absent.vti")
    assert_error(cli("convert", tmp_path / "absent.nhdr", tmp_path / "o.vti"), 1, "no such file")


def test_unknown_extension(cli, tmp_path, bcc_file):
    assert_error(cli("info", tmp_path / "x.png"), 2, "unsupported file extension '.png'")
    assert_error(cli("convert", bcc_file, tmp_path / "x.png"), 2, "unsupported file extension")
    assert_error(cli("make", tmp_path / "x.dat", "--field", "sphere", "--lattice", "cc",
                     "--dims", "4", "4", "4"), 2, "unsupported file extension")


def test_bad_dims_and_options(cli, tmp_path):
    base = ("make", tmp_path / "x.vti", "--field", "sphere", "--lattice", "bcc")
    assert_error(cli(*base, "--dims", "0", "4", "4"), 2, "--dims", "not positive")
    assert_error(cli(*base, "--dims", "1", "4", "4"), 2, "at least 2")
    assert_error(cli(*base, "--dims", "4", "four", "4"), 2, "not an integer")
    assert_error(cli(*base, "--dims", "4", "4"), 2, "--dims")
    assert_error(cli(*base), 2, "one of the arguments --dims --budget is required")
    assert_error(cli(*base, "--budget", "10", "--dims", "4", "4", "4"), 2, "not allowed with")
    assert_error(cli(*base, "--budget", "1000", "--bounds", "1", "0", "0", "1", "0", "1"), 2,
                 "XMIN < XMAX")
    assert_error(cli(*base[:-2], "--lattice", "fcc", "--budget", "9"), 2, "invalid choice")
    assert_error(cli(*base, "--budget", "1000", "--layout", "cosets"), 2, ".raw output only")
    assert not (tmp_path / "x.vti").exists()


def test_reader_error(cli, tmp_path):
    bad = tmp_path / "bad.vti"
    bad.write_text("<VTKFile type='ImageData'> truncated")
    assert_error(cli("info", bad), 1, "cannot read", "bad.vti")
    short = tmp_path / "short.sisl"
    short.write_bytes(b"BBCC")
    assert_error(cli("convert", short, tmp_path / "o.vti"), 1, "cannot read")
    assert not (tmp_path / "o.vti").exists()


def test_lattice_mismatch(cli, tmp_path, data_dir, bcc_file):
    fuel = data_dir / FUEL
    assert_error(cli("convert", fuel, tmp_path / "o.vti", "--method", "barycentric"), 1,
                 "is Cartesian", "trilinear or bspline")
    assert_error(cli("convert", bcc_file, tmp_path / "o.vti", "--method", "bspline"), 1,
                 "is BCC", "nearest or barycentric")
    assert_error(cli("convert", fuel, tmp_path / "o.mha", "--to", "bcc"), 2,
                 "hold only Cartesian")
    assert_error(cli("convert", bcc_file, tmp_path / "o.sisl", "--to", "cc"), 2,
                 "hold only BCC")
    assert_error(cli("convert", fuel, tmp_path / "o.sisl", "--to", "cc"), 2, "hold only BCC")
    assert_error(cli("convert", bcc_file, tmp_path / "o.vti", "--to", "bcc", "--dims", "4", "4",
                     "8"), 2, "format copy")
    assert_error(cli("convert", fuel, tmp_path / "o.nhdr"), 2, "read-only")
    assert_error(cli("info", fuel, "--raw-dims", "1", "2", "3"), 2, ".raw input only")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ml_bcc.vti"]


def test_help(cli):
    status, out, _ = cli("--help")
    assert status == 0
    for word in ("info", "make", "convert", "Exit status"):
        assert word in out
    for command in ("info", "make", "convert"):
        status, out, _ = cli(command, "--help")
        assert status == 0 and "usage:" in out
    assert cli()[0] == 2


def test_module_entry_point(run_module, tmp_path, data_dir):
    result = run_module("make", tmp_path / "m.vti", "--field", "blobs", "--lattice", "bcc",
                        "--dims", "6", "6", "12", "--seed", "3", "--quiet")
    assert result.returncode == 0 and result.stderr == "" and result.stdout == ""
    result = run_module("convert", data_dir / FUEL, tmp_path / "f.vti", "--progress")
    assert result.returncode == 0, result.stderr
    assert "resampling" in result.stderr and "100%" in result.stderr
    assert "wrote" in result.stderr
    result = run_module("info", tmp_path / "absent.vti")
    assert result.returncode == 1 and "no such file" in result.stderr
    assert "Traceback" not in result.stderr


# -- schemes: convert --scheme, gradient, probe --------------------------------
@pytest.fixture
def linear_bcc(tmp_path, cli):
    """f = x + y + z (the default linear field) on a small true BCC lattice."""
    path = tmp_path / "linear_bcc.vti"
    status, _, err = cli("make", path, "--field", "linear", "--lattice", "bcc",
                         "--dims", "12", "12", "24", "--type", "double", "-q")
    assert status == 0, err
    return path


def test_probe_reproduces_a_linear_field(cli, linear_bcc):
    # Every linear-precision scheme reproduces x + y + z and its gradient (1, 1, 1).
    for scheme in ("barycentric", "trilinear-6", "alternative-sheared-trilinear",
                   "quintic-box-spline", "quintic-box-spline-projection",
                   "quintic-box-spline-projection-fir"):
        status, out, err = cli("probe", linear_bcc, "--scheme", scheme, "--gradient", "--json",
                               "--at", "0.1", "0.2", "-0.35", "--at", "-0.5", "0.25", "0.6")
        assert status == 0, err
        result = json.loads(out)
        assert result["scheme"] == scheme
        for row in result["results"]:
            x, y, z = row["point"]
            assert row["value"] == pytest.approx(x + y + z, abs=1e-9), scheme
            np.testing.assert_allclose(row["gradient"], [1, 1, 1], atol=1e-8)


def test_probe_errors(cli, linear_bcc, tmp_path):
    status, _, err = cli("probe", linear_bcc, "--scheme", "cc-trilinear", "--at", "0", "0", "0")
    assert status == 1 and "reconstructs Cartesian volumes" in err
    status, _, err = cli("probe", linear_bcc, "--scheme", "no-such-scheme", "--at", "0", "0", "0")
    assert status == 2 and "unknown scheme" in err
    status, _, err = cli("probe", linear_bcc)
    assert status == 2 and "needs points" in err
    bad = tmp_path / "points.txt"
    bad.write_text("0 0 0\n1 2\n")
    status, _, err = cli("probe", linear_bcc, "--points-file", bad)
    assert status == 2 and "points.txt:2" in err


def test_prefilters_command(cli, tmp_path):
    # The projection-prefilter benchmark: its tables name every new scheme, the theory's
    # BCC/CC ratio with projection on both lattices is in the 0.74-0.79 of the literature, and
    # the FIR weights it records for the C++ code are those its fit produces (the core test
    # checks the C++ weights' symbol against the exact filter).
    out = tmp_path / "prefilters"
    status, stdout, err = cli("prefilters", "--quick", "--out", out, "-q")
    assert status == 0, err
    report = (out / "prefilters.md").read_text()
    for name in ("quintic-box-spline-projection", "quintic-box-spline-projection-fir",
                 "cc-cubic-bspline-projection"):
        assert name in report
    results = json.loads((out / "prefilters.json").read_text())
    for row in results["theory"]:
        assert 0.73 < row["bcc_over_cc_proj"] < 0.80
    for key in ("Centre", "Nearest", "Second", "Third"):
        assert results["fir_fit"][key] == pytest.approx(results["fir_cxx"][key], rel=1e-5)


def test_gradient_command(cli, linear_bcc, tmp_path):
    out_path = tmp_path / "gradient.vti"
    for method in ("cd1", "cd2", "cd3", "sobel", "adaptive"):
        status, _, err = cli("gradient", linear_bcc, out_path, "--method", method, "-q")
        assert status == 0, err
        volume = bccio.read(out_path)
        gradient = vtk_to_numpy(volume.GetPointData().GetArray("Gradient"))
        np.testing.assert_allclose(gradient, 1.0, atol=1e-9)  # exact on linear fields
        magnitude = vtk_to_numpy(volume.GetPointData().GetArray("GradientMagnitude"))
        np.testing.assert_allclose(magnitude, np.sqrt(3.0), atol=1e-9)
    status, _, err = cli("gradient", linear_bcc, out_path, "--method", "cd1", "--scheme",
                         "barycentric")
    assert status == 2 and "--method reconstruction" in err


def test_convert_with_a_scheme(cli, linear_bcc, tmp_path):
    out_path = tmp_path / "linear_cc.vti"
    status, _, err = cli("convert", linear_bcc, out_path, "--scheme", "quintic-box-spline",
                         "--type", "double", "-q")
    assert status == 0, err
    cc = bccio.read(out_path)
    assert not bccio.lattice_of(cc) == "bcc"
    values = vtk_to_numpy(cc.GetPointData().GetScalars())
    xyz = np.array([cc.GetPoint(n) for n in range(cc.GetNumberOfPoints())])
    inner = np.all(np.abs(xyz) < 0.6, axis=1)  # away from the clamped boundary
    np.testing.assert_allclose(values[inner], xyz[inner].sum(axis=1), atol=1e-8)
    status, _, err = cli("convert", linear_bcc, out_path, "--scheme", "barycentric",
                         "--method", "nearest")
    assert status == 2 and "give one" in err


# -- convert: compression and quantisation -----------------------------------------
def vti_compressor(path):
    with open(path, "rb") as stream:
        head = stream.read(400).decode("latin-1")
    return head.split('compressor="')[1].split('"')[0] if 'compressor="' in head else None


def test_convert_compression_methods_round_trip(tmp_path, cli, data_dir):
    outputs = {}
    for method in ("none", "zlib", "lz4"):
        out = tmp_path / ("fuel_%s.vti" % method)
        status, _, err = cli("convert", data_dir / FUEL, out, "--compression", method, "-q")
        assert status == 0, err
        outputs[method] = out
    assert vti_compressor(outputs["none"]) is None
    assert vti_compressor(outputs["zlib"]) == "vtkZLibDataCompressor"
    assert vti_compressor(outputs["lz4"]) == "vtkLZ4DataCompressor"
    # the checked reader reads every method back to the same samples
    reference = values(outputs["none"])
    for method in ("zlib", "lz4"):
        np.testing.assert_array_equal(values(outputs[method]), reference)
    # auto: zlib for a small volume
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "auto.vti", "-q")
    assert status == 0, err
    assert vti_compressor(tmp_path / "auto.vti") == "vtkZLibDataCompressor"


def test_auto_compression_turns_to_lz4_for_large_volumes():
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.vtkConstants import VTK_UNSIGNED_CHAR

    image = vtkImageData()
    image.SetDimensions(256, 256, 256)  # 16 MiB of uint8: the threshold
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    assert bccio.compression_of(".vti", image, {}) == "lz4"
    image.SetDimensions(256, 256, 255)
    image.AllocateScalars(VTK_UNSIGNED_CHAR, 1)
    assert bccio.compression_of(".vti", image, {}) == "zlib"
    assert bccio.compression_of(".mha", image, {}) == "none"
    assert bccio.compression_of(".vti", image, {"compress": False}) == "none"
    assert bccio.compression_of(".mha", image, {"compress": True}) == "zlib"


def test_compression_refused_where_a_format_cannot_store_it(tmp_path, cli, data_dir, bcc_file):
    assert_error(cli("convert", data_dir / FUEL, tmp_path / "a.mha", "--compression", "lz4"),
                 2, "--compression lz4", ".mha", "none or zlib")
    assert_error(cli("convert", bcc_file, tmp_path / "a.sisl", "--compression", "zlib"),
                 2, "--compression zlib", ".sisl", "none only")
    assert_error(cli("convert", bcc_file, tmp_path / "a.raw", "--compression", "lz4"),
                 2, ".raw", "none only")
    assert not any((tmp_path / name).exists() for name in ("a.mha", "a.sisl", "a.raw"))
    with pytest.raises(ValueError, match="not both"):
        bccio.write(bccio.read(bcc_file), tmp_path / "b.vti", compress=True, compression="lz4")
    # .mha honours zlib
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "z.mha", "--to", "cc",
                         "--compression", "zlib", "-q")
    assert status == 0, err
    assert "CompressedData = True" in (tmp_path / "z.mha").read_bytes()[:600].decode("latin-1")
    np.testing.assert_array_equal(values(tmp_path / "z.mha"), values(data_dir / FUEL))


def test_convert_reports_quantisation_below_resampling_error(tmp_path, cli, data_dir):
    from vtkbcc.vtkBCCFilters import vtkBCCResampleToCartesian

    out = tmp_path / "fuel.vti"
    status, _, err = cli("convert", data_dir / FUEL, out)
    assert status == 0, err
    line = [l for l in err.splitlines() if l.startswith("quantisation to unsigned char")]
    assert len(line) == 1, err
    rms = float(line[0].split("RMS ")[1].split(",")[0])
    largest = float(line[0].split("max ")[1].split(" ")[0])
    assert "; 0 samples clamped" in line[0]
    # rounding to nearest: |error| <= 1/2, RMS <= 1/sqrt(12) (uniform rounding error; trilinear
    # output stays inside [0, 255], so nothing is clamped)
    assert 0 < largest <= 0.5 + 1e-9
    assert 0 < rms <= 1 / np.sqrt(12) + 1e-6
    # the resampling error (BCC -> the recorded Cartesian grid, against the samples) is larger
    float_out = tmp_path / "fuel_float.vti"
    status, _, err = cli("convert", data_dir / FUEL, float_out, "--type", "double", "-q")
    assert status == 0, err
    assert not any(l.startswith("quantisation") for l in err.splitlines())
    back = vtkBCCResampleToCartesian()
    back.SetInputData(bccio.read(float_out))
    back.Update()
    restored = vtk_to_numpy(back.GetOutput().GetPointData().GetScalars())
    original = values(data_dir / FUEL).astype(np.float64)
    resampling_rms = np.sqrt(np.mean((restored - original) ** 2))
    assert rms < resampling_rms
    print("fuel: quantisation RMS %.4f max %.4f, resampling round-trip RMS %.4f"
          % (rms, largest, resampling_rms))


def test_convert_counts_clamped_samples(tmp_path, cli, data_dir):
    # the cubic B-spline overshoots at Fuel's sharp edges: those samples are clamped to
    # [0, 255], an error above the 1/2 of rounding
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "b.vti", "--method", "bspline")
    assert status == 0, err
    line = [l for l in err.splitlines() if l.startswith("quantisation")][0]
    clamped = int(line.split("; ")[1].split(" ")[0])
    largest = float(line.split("max ")[1].split(" ")[0])
    assert clamped > 0 and largest > 0.5
    status, _, err = cli("convert", data_dir / FUEL, tmp_path / "f.vti", "--method", "bspline",
                         "--type", "float", "-q")
    assert status == 0, err
    floats = values(tmp_path / "f.vti")
    assert np.count_nonzero((floats < -0.5) | (floats > 255.5)) == clamped


def test_corrupt_lz4_block_is_refused(tmp_path, cli, data_dir):
    out = tmp_path / "fuel_lz4.vti"
    status, _, err = cli("convert", data_dir / FUEL, out, "--compression", "lz4", "-q")
    assert status == 0, err
    blob = out.read_bytes()
    first = blob.index(b"_", blob.index(b"<AppendedData")) + 1
    middle = first + (len(blob) - first) // 2
    # rotate 2000 base64 characters: still valid base64, no longer the lz4 blocks' bytes
    alphabet = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"
    garbled = bytes(alphabet[(alphabet.index(c) + 7) % 64] if c in alphabet else c
                    for c in blob[middle:middle + 2000])
    bad = tmp_path / "bad.vti"
    bad.write_bytes(blob[:middle] + garbled + blob[middle + 2000:])
    assert_error(cli("info", bad), 1, "cannot read", "uncompressing")
