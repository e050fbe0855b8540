"""The GPU barycentric reconstruction (Shaders/vtkBCCReconstructionThesis.glsl, the Delaunay
tetrahedron in closed form) reads back the CPU kernel's values.

MIP of a small random volume (every site's value independent, so a wrong vertex or weight
shows) along oblique rays, and along rays parallel to the lattice axes (where the point's
offsets from the primary cube's centre tie, the closed form and bcc::LocateTetrahedron may
pick different tetrahedra of equal value), equals the maximum of the CPU barycentric
interpolator along each ray, to 8-bit rounding plus the step's sampling error; with and
without empty-space skipping. Needs a display (run under xvfb-run).
"""
import numpy as np
import pytest
import vtkbcc

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           point_camera)
from test_gpu_quintic_fetches import gray_mip_property, random_volume, ray_maxima

VIEWS = {
    "oblique": dict(direction=(-0.6, -0.5, -0.62)),
    "along-z": dict(direction=(0.0, 0.0, -1.0), up=(0, 1, 0)),
    "along-x": dict(direction=(-1.0, 0.0, 0.0)),
}


@pytest.mark.parametrize("skipping", [True, False])
@pytest.mark.parametrize("view", sorted(VIEWS))
def test_mip_equals_the_cpu_kernels_maximum_along_each_ray(view, skipping):
    data = random_volume()
    cpu_kernel = vtkbcc.vtkBCCInterpolatorFactory.NewByName("barycentric")
    assert cpu_kernel.Initialize(data)
    low, high = -0.2, 1.2
    size = 32
    mapper = vtkbcc.vtkBCCGPURayCastMapper()
    assert mapper.SetSchemeByName("barycentric")
    mapper.SetEmptySpaceSkipping(skipping)
    mapper.SetBlendModeToMaximumIntensity()
    mapper.SetAutoAdjustSampleDistances(0)
    h = min(data.GetSpacing()[2], data.GetSpacing()[0] / np.sqrt(2.0))
    mapper.SetSampleDistance(h / 16.0)
    scene = VolumeScene(data, mapper, gray_mip_property(low, high), size)
    camera = point_camera(scene.renderer.GetActiveCamera(), scale=1.2, **VIEWS[view])
    gpu = scene.rgb()[..., 0]
    cpu = (ray_maxima(cpu_kernel, camera, size, mapper.GetBounds(), h / 64.0) - low) / (high - low)
    hit = np.isfinite(cpu) & (cpu > 0.2)  # rays through the volume's middle
    assert hit.sum() > 150
    error = np.abs(gpu - np.clip(cpu, 0.0, 1.0))[hit]
    assert error.max() <= 2.0 / 255.0, (error.max() * 255, np.sort(error)[-5:] * 255)
