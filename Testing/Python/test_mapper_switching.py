"""Swapping the four BCC volume mappers on one vtkVolume (VTK Python).

One vtkVolume shows a BCC Marschner-Lobb volume; SetMapper swaps it among
vtkBCCGPURayCastMapper, vtkBCCTextureSlicingMapper,
vtkBCCProjectedTetrahedraMapper and vtkBCCRayCastMapper (one instance each,
kept for the whole walk, so a mapper comes back with the state of its last
frame). The walk goes A -> B -> A for every ordered pair A != B, rendering
after each switch, along each of the paths by which graphics resources go away
between frames:
- plain: SetMapper only;
- release: the outgoing mapper's ReleaseGraphicsResources(window);
- finalize: the render window is finalized (its context destroyed) and
  re-rendered, which releases every prop's resources;
- re-add: the volume is removed from the renderer and added again;
- new volume: the mapper moves to a new vtkVolume (a new shader property), as
  ParaView's vtkPVLODVolume does on every SetMapper.
Every frame must draw the volume (non-background pixels) and each mapper's
image must equal its first image (within one 8-bit level: no state of another
mapper or of a released context leaks into a frame). Needs a display (run
under xvfb-run).
"""
import itertools

import numpy as np
import pytest
import vtkbcc
from vtkmodules.vtkRenderingCore import vtkVolume

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           marschner_lobb, point_camera, transfer_function)

SIZE = 64
MAPPERS = {
    "gpu": vtkbcc.vtkBCCGPURayCastMapper,
    "slicing": vtkbcc.vtkBCCTextureSlicingMapper,
    "tetrahedra": vtkbcc.vtkBCCProjectedTetrahedraMapper,
    "cpu": vtkbcc.vtkBCCRayCastMapper,
}
PATHS = ["plain", "release", "finalize", "re-add", "new-volume"]
# Share of the image the volume covers at least (it covers about a third).
MIN_COVERAGE = 0.05
# Largest per-channel difference to a mapper's first image (RGB in [0, 1]).
TOLERANCE = 1.0 / 255.0 + 1e-9


class Switcher:
    """The scene, one instance of each mapper and the first image of each."""

    def __init__(self):
        self.data = marschner_lobb(dims=(16, 16, 32))
        self.prop = transfer_function(opacity=0.8, unit=0.1, ramp=(0.3, 0.6))
        self.mappers = {name: make() for name, make in MAPPERS.items()}
        for mapper in self.mappers.values():
            mapper.SetInputData(self.data)
        self.scene = VolumeScene(self.data, self.mappers["gpu"], self.prop, SIZE)
        point_camera(self.scene.renderer.GetActiveCamera())
        self.first = {}
        self.current = "gpu"

    def switch(self, name, path):
        """Shows the volume through mapper `name`, resources released along `path`."""
        outgoing = self.mappers[self.current]
        window = self.scene.window
        if path == "release":
            outgoing.ReleaseGraphicsResources(window)
        elif path == "finalize":
            window.Finalize()
        elif path == "re-add":
            self.scene.renderer.RemoveVolume(self.scene.volume)
        elif path == "new-volume":
            self.scene.renderer.RemoveVolume(self.scene.volume)
            self.scene.volume = vtkVolume()
            self.scene.volume.SetProperty(self.prop)
        self.scene.volume.SetMapper(self.mappers[name])
        if path in ("re-add", "new-volume"):
            self.scene.renderer.AddVolume(self.scene.volume)
        self.current = name

    def check_frame(self, label):
        rgb = self.scene.rgb()
        coverage = float(np.count_nonzero(np.any(rgb > 0, axis=2))) / (SIZE * SIZE)
        assert coverage > MIN_COVERAGE, "%s: %s drew %.1f%% non-background pixels" % (
            label, self.current, 100 * coverage)
        first = self.first.setdefault(self.current, rgb)
        difference = float(np.max(np.abs(rgb - first)))
        assert difference <= TOLERANCE, (
            "%s: %s's image differs from its first one by %.4f (max per channel)"
            % (label, self.current, difference))


@pytest.fixture(scope="module")
def switcher():
    return Switcher()


@pytest.mark.parametrize("path", PATHS)
def test_every_pair_and_back(switcher, path):
    """A -> B -> A for every ordered pair of the four mappers, a frame after each switch."""
    for a, b in itertools.permutations(MAPPERS, 2):
        for name in (a, b, a):
            switcher.switch(name, path)
            switcher.check_frame("%s, %s -> %s -> %s" % (path, a, b, a))
    assert sorted(switcher.first) == sorted(MAPPERS)


def test_every_order(switcher):
    """All 24 orders of the four mappers in a row, each path in turn between switches."""
    paths = itertools.cycle(PATHS)
    for order in itertools.permutations(MAPPERS):
        for name in order:
            switcher.switch(name, next(paths))
            switcher.check_frame("order %s" % " -> ".join(order))
