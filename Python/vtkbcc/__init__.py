"""vtkbcc: Body-Centered Cubic (BCC) volumes for VTK and ParaView.

Import it next to ``import vtk``; it brings the suite's wrapped VTK modules
(``vtkBCCDataModel``, ``vtkBCCFilters``, ``vtkBCCIO``, ``vtkBCCRendering``) into
one namespace.

The import has one process-wide effect beyond loading those modules, and it is
deliberate: it installs vtkBCCPipelineGuard as VTK's default executive prototype
(``vtkAlgorithm.SetDefaultExecutivePrototype``), the way loading the ParaView
plugin installs its guard. Stock VTK algorithms with a vtkImageData fast path
(vtkContourFilter, vtkCutter, vtkProbeFilter, every vtkImageAlgorithm, ...) would
otherwise return a silently wrong result for a BCC volume, and an opt-in guard
would come too late: VTK creates executives lazily, on an algorithm's first
connection or update, so it only guards pipelines built after it is installed.
Algorithms on Cartesian data run as with vtkCompositeDataPipeline. To get the
stock executive back, call ``vtkbcc.vtkBCCPipelineGuard.Uninstall()`` (it restores
the previous prototype) before building the pipeline.
"""
from .vtkBCCDataModel import *  # noqa: F401,F403
from .vtkBCCFilters import *  # noqa: F401,F403
from .vtkBCCIO import *  # noqa: F401,F403
from .vtkBCCRendering import *  # noqa: F401,F403

# The one import-time effect (see the module docstring): stock filters must not treat BCC as
# Cartesian.
vtkBCCPipelineGuard.Install()  # noqa: F405

__version__ = "0.1.0"


def as_bcc(data_object):
    """Return a vtkBCCImageData view of ``data_object`` (no samples copied).

    ``data_object`` is returned as it is when it already is a vtkBCCImageData;
    a plain vtkImageData carrying the lattice description (what ParaView, the
    XML reader and vtkImageData.ShallowCopy hand back) is wrapped. Anything
    else raises TypeError.
    """
    from .vtkBCCDataModel import vtkBCCImageData

    if isinstance(data_object, vtkBCCImageData):
        return data_object
    if not vtkBCCImageData.HasLatticeDescription(data_object):
        raise TypeError(
            "%s is not a BCC volume (no '%s' field-data description)"
            % (type(data_object).__name__, vtkBCCImageData.GetLatticeArrayName()))
    view = vtkBCCImageData()
    view.ShallowCopy(data_object)
    return view


def is_bcc(data_object):
    """True when ``data_object`` is a BCC volume (type or field-data description)."""
    from .vtkBCCDataModel import vtkBCCImageData

    return bool(vtkBCCImageData.HasLatticeDescription(data_object))
