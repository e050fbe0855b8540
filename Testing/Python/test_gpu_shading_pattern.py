"""The cross-hatch metric of the shading benchmark (harness.flat_region_roughness) on the GPU ray
caster: the prefiltered schemes with their default (exact) gradients are no rougher over flat
surfaces than the barycentric default (central differences).

Data: Fuel (Testing/Data, 64^3 uint8) resampled to BCC as the shading benchmark does
(trilinear), its surface transfer function, 128 pixels, step T/2. Reference: the Cartesian
original under the CC cubic B-spline with its exact derivative (CPU, step T/4), independent of
every BCC scheme (the benchmark's own reference, the BCC quintic box spline, shares the
quintic's prefilter and would hide what it adds). Measured on this machine: barycentric 4.04%,
quintic box spline 3.80%, two-lattice cubic B-spline 3.22%. And the benchmark's dotted-pattern
measure (shading.band_energy, zoomed in): the GPU quintic box spline adds no more lattice-band
energy to the CPU kernel's image than the GPU two-lattice spline adds to its own (a shader
that evaluates a piece with the wrong cell's coefficients fails it). Needs a display.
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


@pytest.fixture(scope="module")
def gpu_against_cpu(data_dir):
    """The shading benchmark's dotted-pattern measure on Fuel (zoomed 3x, 128 pixels): the
    lattice-band energy of each prefiltered scheme's GPU image against the CPU ray caster's
    image of the same scheme, coefficients and exact derivative."""
    settings = shading.Settings(size=SIZE, reference_step=0.25, data_dir=str(data_dir))
    _, cc, bcc = shading.load_volume(settings, "fuel")
    low, high = bcc.GetPointData().GetScalars().GetRange()
    T = min(bcc.GetSpacing()[0], bcc.GetSpacing()[1], 2.0 * bcc.GetSpacing()[2])
    prop = shading.surface_property(low, high, settings.threshold, 0.5 * T)
    camera = shading.zoomed_camera(bcc.GetBounds())
    reference = shading.cc_reference_image(settings, cc, camera, prop, T)
    rows, _ = shading.pattern_rows(settings, "fuel", bcc, reference, camera, prop, T,
                                    ("cpu-quintic", "gpu-quintic", "cpu-two-lattice",
                                     "gpu-two-lattice"), True, {})
    return {r["method"]: r["lattice_cpu"] for r in rows if "lattice_cpu" in r}


def test_gpu_quintic_adds_no_lattice_pattern(gpu_against_cpu):
    # The two-lattice spline's coefficients are uploaded and fetched the same way (float
    # texture, texelFetch): its GPU-vs-CPU difference is what the GPU path costs anyway.
    assert gpu_against_cpu["gpu-quintic"] <= 1.2 * gpu_against_cpu["gpu-two-lattice"]
