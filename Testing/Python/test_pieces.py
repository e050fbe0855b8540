"""Pieces and ghosts of split BCC volumes (distributed work, ParaView with MPI).

What is checked, in one process (the MPI runs are Testing/Plugin/TestBCCMPI*.py):
- the readers produce sub-extents: a piece request reads exactly the extent of
  vtkExtentTranslator (ghost planes included), the samples and positions are the
  serial ones (a piece that starts on an odd plane keeps its parity), and the
  ghost samples are marked DUPLICATEPOINT;
- the ownership rule (bcc::PieceOwnership): the tetrahedra the pieces own
  (vtkBCCImageDataToUnstructuredGrid, cells not marked DUPLICATECELL) are the
  serial tetrahedra, each exactly once, for 2, 3 and 4 pieces split along k or i;
  without ghost levels the union has gaps (the rule needs one);
- the projected-tetrahedra mapper draws the owned tetrahedra of each piece: the
  visible counts of the pieces add up to the serial count;
- the gradient filter's pieces equal the serial gradients on the owned samples.
"""
import collections

import pytest

import vtkbcc
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes
from vtkmodules.vtkCommonExecutionModel import vtkExtentTranslator
from vtkmodules.util.numpy_support import vtk_to_numpy

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkVolumeProperty

from volume_scenes import close_windows, display_keeper  # noqa: F401 (fixtures)

GHOST = vtkDataSetAttributes.GhostArrayName()


def analytic(dims):
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetLatticeToBCC()
    src.SetDimensions(*dims)
    src.SetOutputScalarTypeToFloat()
    return src


def piece_extent(whole, piece, pieces, ghosts):
    out = [0] * 6
    vtkExtentTranslator().PieceToExtentThreadSafe(
        piece, pieces, ghosts, list(whole), out, vtkExtentTranslator.BLOCK_MODE, 0)
    return out


def update_piece(algorithm, piece, pieces, ghosts):
    algorithm.UpdatePiece(piece, pieces, ghosts)
    out = vtkbcc.vtkBCCImageData()
    out.ShallowCopy(algorithm.GetOutputDataObject(0))
    return out


def point_index(extent, point_id):
    nx = extent[1] - extent[0] + 1
    ny = extent[3] - extent[2] + 1
    return (extent[0] + point_id % nx, extent[2] + (point_id // nx) % ny,
            extent[4] + point_id // (nx * ny))


def tetrahedra(image, owned_only):
    """The tetrahedra of a piece as sorted tuples of absolute storage indices."""
    convert = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    convert.SetInputData(image)
    convert.Update()
    grid = convert.GetOutput()
    extent = image.GetExtent()
    ghosts = grid.GetCellData().GetArray(GHOST)
    ghosts = vtk_to_numpy(ghosts) if ghosts is not None else np.zeros(grid.GetNumberOfCells(), np.uint8)
    conn = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
    result = []
    for cell, ids in enumerate(conn):
        if owned_only and ghosts[cell] & vtkDataSetAttributes.DUPLICATECELL:
            continue
        result.append(tuple(sorted(point_index(extent, int(i)) for i in ids)))
    return result


def write_volume(tmp_path, kind, dims):
    src = analytic(dims)
    src.Update()
    sisl = kind in ("sisl", "checked")
    name = str(tmp_path / ("volume." + ("sisl" if sisl else "raw")))
    writer = vtkbcc.vtkBCCSislWriter() if sisl else vtkbcc.vtkBCCRawWriter()
    writer.SetFileName(name)
    writer.SetInputConnection(src.GetOutputPort())
    assert writer.Write() == 1
    if kind == "checked":
        # The "BCC Checked Image Reader" (vtkBCCImageFileReader) in front of the sisl file.
        reader = vtkbcc.vtkBCCImageFileReader()
    elif kind == "sisl":
        reader = vtkbcc.vtkBCCSislReader()
    else:
        reader = vtkbcc.vtkBCCRawReader()
        reader.SetDataDimensions(*dims)
        reader.SetDataScalarTypeToFloat()
    reader.SetFileName(name)
    return reader


@pytest.mark.parametrize("kind", ["raw", "sisl", "checked"])
@pytest.mark.parametrize("pieces,ghosts,planes", [(2, 1, 19), (3, 2, 16), (4, 0, 19)])
def test_readers_read_the_requested_piece(tmp_path, kind, pieces, ghosts, planes):
    dims = (7, 6, planes) if kind == "raw" else (6, 6, planes)
    reader = write_volume(tmp_path, kind, dims)
    reader.Update()
    serial = vtkbcc.vtkBCCImageData()
    serial.DeepCopy(reader.GetOutput())
    whole = serial.GetExtent()
    values = vtk_to_numpy(serial.GetPointData().GetScalars()).reshape(dims[2], dims[1], dims[0])
    seen = np.zeros(values.shape, bool)
    odd_start = False
    for piece in range(pieces):
        image = update_piece(reader, piece, pieces, ghosts)
        extent = list(image.GetExtent())
        assert extent == piece_extent(whole, piece, pieces, ghosts)
        assert vtkbcc.vtkBCCImageData.HasLatticeDescription(image)
        i0, i1, j0, j1, k0, k1 = extent
        got = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(
            k1 - k0 + 1, j1 - j0 + 1, i1 - i0 + 1)
        assert np.array_equal(got, values[k0:k1 + 1, j0:j1 + 1, i0:i1 + 1])
        # Positions: the serial ones (parity on the absolute k).
        for point_id in (0, image.GetNumberOfPoints() - 1, image.GetNumberOfPoints() // 2):
            i, j, k = point_index(extent, point_id)
            assert image.GetPoint(point_id) == serial.GetPoint(serial.ComputePointId([i, j, k]))
        zero = piece_extent(whole, piece, pieces, 0)
        odd_start = odd_start or k0 % 2 == 1 or zero[4] % 2 == 1
        ghost_array = image.GetPointData().GetArray(GHOST)
        if ghosts == 0:
            assert ghost_array is None or not vtk_to_numpy(ghost_array).any()
        else:
            flags = vtk_to_numpy(ghost_array).reshape(got.shape)
            kk, jj, ii = np.meshgrid(np.arange(k0, k1 + 1), np.arange(j0, j1 + 1),
                                     np.arange(i0, i1 + 1), indexing="ij")
            inside = ((ii >= zero[0]) & (ii <= zero[1]) & (jj >= zero[2]) & (jj <= zero[3])
                      & (kk >= zero[4]) & (kk <= zero[5]))
            assert np.array_equal(flags & vtkDataSetAttributes.DUPLICATEPOINT != 0, ~inside)
        seen[zero[4]:zero[5] + 1, zero[2]:zero[3] + 1, zero[0]:zero[1] + 1] = True
    assert seen.all()
    assert odd_start, "the split must start a piece (or its zero extent) on an odd plane"


def test_checked_reader_reads_pieces_of_a_cartesian_file(tmp_path):
    """The checked reader cuts the requested piece (with its ghost planes) from a Cartesian
    MetaImage file as from a BCC one, so that MPI ranks do not each draw the whole volume."""
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
    from vtkmodules.vtkIOImage import vtkMetaImageWriter
    source = vtkRTAnalyticSource()
    source.SetWholeExtent(0, 9, 0, 7, 0, 12)
    source.Update()
    name = str(tmp_path / "wavelet.mha")
    writer = vtkMetaImageWriter()
    writer.SetFileName(name)
    writer.SetInputConnection(source.GetOutputPort())
    writer.Write()
    values = vtk_to_numpy(source.GetOutput().GetPointData().GetScalars()).reshape(13, 8, 10)
    reader = vtkbcc.vtkBCCImageFileReader()
    reader.SetFileName(name)
    whole = (0, 9, 0, 7, 0, 12)
    for piece in range(3):
        reader.UpdatePiece(piece, 3, 1)
        image = reader.GetOutput()
        extent = list(image.GetExtent())
        assert extent == piece_extent(whole, piece, 3, 1)
        i0, i1, j0, j1, k0, k1 = extent
        got = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(
            k1 - k0 + 1, j1 - j0 + 1, i1 - i0 + 1)
        assert np.array_equal(got, values[k0:k1 + 1, j0:j1 + 1, i0:i1 + 1])
        ghosts = vtk_to_numpy(image.GetPointData().GetArray(GHOST))
        assert ghosts.any() and not ghosts.all()


@pytest.mark.parametrize("dims", [(6, 5, 21), (14, 4, 5)])
@pytest.mark.parametrize("pieces", [2, 3, 4])
def test_owned_tetrahedra_are_the_serial_ones_once(dims, pieces):
    src = analytic(dims)
    src.Update()
    serial = tetrahedra(src.GetOutput(), owned_only=False)
    assert len(set(serial)) == len(serial)
    owned = []
    for piece in range(pieces):
        owned += tetrahedra(update_piece(src, piece, pieces, 1), owned_only=True)
    duplicates = [t for t, n in collections.Counter(owned).items() if n > 1]
    assert not duplicates
    assert set(owned) == set(serial)


def test_pieces_without_ghosts_leave_gaps():
    """The rule needs one ghost level: without it the tetrahedra across a shared plane
    are in no piece (the seam the ghost planes close)."""
    src = analytic((6, 5, 21))
    src.Update()
    serial = set(tetrahedra(src.GetOutput(), owned_only=False))
    union = set()
    for piece in range(2):
        union |= set(tetrahedra(update_piece(src, piece, 2, 0), owned_only=True))
    assert union < serial


@pytest.mark.parametrize("method", ["CentralDifferences1", "CentralDifferences3", "Sobel",
                                    "AdaptiveGreyLevel", "Reconstruction"])
def test_gradient_pieces_equal_serial(method):
    dims = (6, 5, 21)
    src = analytic(dims)
    gradient = vtkbcc.vtkBCCGradientFilter()
    getattr(gradient, "SetMethodTo" + method)()
    gradient.SetInputConnection(src.GetOutputPort())
    gradient.Update()
    whole = gradient.GetOutput().GetExtent()
    expected = vtk_to_numpy(gradient.GetOutput().GetPointData().GetArray("Gradient")).reshape(
        dims[2], dims[1], dims[0], 3)
    for piece in range(3):
        image = update_piece(gradient, piece, 3, 1)
        i0, i1, j0, j1, k0, k1 = image.GetExtent()
        assert list(image.GetExtent()) == piece_extent(whole, piece, 3, 1)
        got = vtk_to_numpy(image.GetPointData().GetArray("Gradient")).reshape(
            k1 - k0 + 1, j1 - j0 + 1, i1 - i0 + 1, 3)
        assert np.array_equal(got, expected[k0:k1 + 1, j0:j1 + 1, i0:i1 + 1])


def test_projected_tetrahedra_pieces_draw_the_serial_tetrahedra():
    from volume_scenes import VolumeScene

    dims = (6, 5, 21)
    src = analytic(dims)
    src.Update()
    lo, hi = src.GetOutput().GetScalarRange()
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(lo - 1.0, 0.2)
    opacity.AddPoint(hi + 1.0, 0.2)
    prop = vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)

    def visible(image):
        scene = VolumeScene(image, vtkbcc.vtkBCCProjectedTetrahedraMapper(), prop, 32)
        scene.renderer.ResetCamera()
        scene.rgb()
        return scene.mapper.GetNumberOfVisibleTetrahedra()

    serial = visible(src.GetOutput())
    assert serial == src.GetOutput().GetNumberOfCells()
    for pieces in (2, 3):
        total = sum(visible(update_piece(src, piece, pieces, 1)) for piece in range(pieces))
        assert total == serial


def _rgba(data, mapper, whole_extent=None):
    """Premultiplied RGBA (0-1) of `data` drawn alone by `mapper` on a transparent background,
    oblique perspective camera, translucent transfer function."""
    from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow,
                                             vtkRenderer, vtkVolume, vtkWindowToImageFilter)
    from volume_scenes import _WINDOWS

    mapper.SetInputData(data)
    if whole_extent is not None:
        mapper.SetWholeExtent(whole_extent)
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.0, 0.0, 1.0)
    colour.AddRGBPoint(1.0, 1.0, 0.5, 0.0)
    opacity = vtkPiecewiseFunction()
    for x, y in ((0.0, 0.02), (0.45, 0.05), (0.6, 0.35), (0.75, 0.05), (1.0, 0.02)):
        opacity.AddPoint(x, y)
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.SetScalarOpacityUnitDistance(0.1)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    renderer.SetBackground(0, 0, 0)
    renderer.SetBackgroundAlpha(0)
    window = vtkRenderWindow()
    _WINDOWS.append(window)
    window.SetOffScreenRendering(1)
    window.SetAlphaBitPlanes(1)
    window.SetSize(160, 160)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(3, -4, 2.5)
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera(-1, 1, -1, 1, -1, 1)
    renderer.ResetCameraClippingRange(-1, 1, -1, 1, -1, 1)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGBA()
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).astype(float) / 255.0


@pytest.mark.parametrize("mapper", ["gpu", "projected"])
def test_pieces_composite_to_the_serial_image(mapper):
    """The pieces of a volume split along k (2 pieces, 3 ghost levels as the ParaView
    representation asks), each drawn alone and composited back to front with the over
    operator (what ParaView's ordered compositing does), give the serial image: each ray
    sample (GPU ray caster) and each tetrahedron (projected tetrahedra) is drawn by exactly
    one piece, reconstructed from the ghost planes. Without ghosts (the seam of issue 11)
    the same composite of the GPU ray caster differs by up to 17/255 (374 pixels above
    2/255); with them by at most 1.5/255."""
    def new_mapper():
        return (vtkbcc.vtkBCCGPURayCastMapper() if mapper == "gpu"
                else vtkbcc.vtkBCCProjectedTetrahedraMapper())

    src = analytic((24, 24, 40))
    src.Update()
    whole = src.GetOutput().GetExtent()
    serial = _rgba(src.GetOutput(), new_mapper())
    assert (serial[:, 3] > 0.05).mean() > 0.2, "the volume is not drawn"
    composite = np.zeros_like(serial)
    for piece in range(2):  # the camera looks down: the upper piece (1) is in front
        image = update_piece(src, piece, 2, 3)
        rgba = _rgba(image, new_mapper(), whole if mapper == "gpu" else None)
        composite = rgba + (1.0 - rgba[:, 3:4]) * composite
    difference = np.abs(composite[:, :3] - serial[:, :3]).max(axis=1) * 255.0
    # (8-bit images: each piece's and the composite's rounding, up to 1.5/255.) The projected
    # tetrahedra sort per piece, so a few pixels where both pieces' tetrahedra interleave
    # in depth differ more.
    assert (difference > 2.0).mean() <= (0.0 if mapper == "gpu" else 0.001), difference.max()
