"""The cross-hatch metric of the shading benchmark (harness.flat_region_roughness) on the GPU ray
caster: the prefiltered schemes with their default (exact) gradients are no rougher over flat
surfaces than the barycentric default (central differences).

Data: Fuel (Testing/Data, 64^3 uint8) resampled to BCC as the shading benchmark does
(trilinear), its surface transfer function, 128 pixels, step T/2. Reference: the Cartesian
original under the CC cubic B-spline with its exact derivative (CPU, step T/4), independent of
every BCC scheme (the benchmark's own reference, the BCC quintic box spline, shares the
quintic's prefilter and would hide what it adds). Measured on this machine: barycentric 4.04%,
quintic box spline 3.80%, two-lattice cubic B-spline 3.22%. Needs a display.
"""
import pytest

from vtkbcc.benchmarks import harness, shading
from vtkbcc import vtkBCCRendering as rendering
from vtkbcc.vtkBCCFilters import vtkBCCInterpolatorFactory

from volume_scenes import close_windows, display_keeper  # noqa: F401 (fixtures)

SIZE = 128


@pytest.fixture(scope="module")
def roughness(data_dir):
    cc, bcc = harness.data_volumes(str(data_dir), "fuel_64x64x64_uint8.nhdr", 1)
    low, high = bcc.GetPointData().GetScalars().GetRange()
    T = min(bcc.GetSpacing()[0], bcc.GetSpacing()[1], 2.0 * bcc.GetSpacing()[2])
    prop = shading.surface_property(low, high, 0.3, 0.5 * T)
    camera = harness.orthographic_camera(bcc.GetBounds(), harness.OBLIQUE_VIEW)
    reference_mapper = rendering.vtkBCCRayCastMapper()
    reference_mapper.SetInputData(cc)
    reference_mapper.SetInterpolator(vtkBCCInterpolatorFactory.NewByName("cc-cubic-bspline"))
    reference_mapper.SetGradientSourceToInterpolator()
    reference_mapper.SetSampleDistance(0.25 * T)
    reference = harness.render_to_image(reference_mapper, camera, SIZE, prop)[0]
    result = {}
    for scheme in ("barycentric", "quintic-box-spline", "two-lattice-cubic-bspline"):
        mapper = shading.new_mapper("gpu", {"scheme": scheme, "source": 2}, 0.5 * T)  # automatic
        scene = harness.VolumeScene(bcc, mapper, prop, SIZE)
        scene.frame(camera)
        result[scheme] = harness.flat_region_roughness(scene.rgb(), reference)
        scene.close()
    return result


@pytest.mark.parametrize("scheme", ["quintic-box-spline", "two-lattice-cubic-bspline"])
def test_prefiltered_schemes_are_no_rougher_than_barycentric(roughness, scheme):
    assert roughness[scheme] <= roughness["barycentric"], roughness
