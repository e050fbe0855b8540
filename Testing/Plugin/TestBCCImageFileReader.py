"""pvbatch test of the plugin's checked reader (vtkBCCImageFileReader).

Usage: pvbatch TestBCCImageFileReader.py <plugin .so> <Testing/Data> <Testing/Temporary>

ParaView users get the protected path: every corrupt regression file of
Testing/Data/corrupt opened through "BCC Checked Image Reader" ends in an
error and empty data (the process goes on), a valid BCC .vti opens as a BCC
volume (its lattice description arrives in ParaView), a sisl file named *.bcc
is named by its content, and the Cartesian test volume reads as declared.
Exits non-zero on any failure. The refusals are logged as ParaView logs them
(that is what a user sees); the checks count them through observers.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

PLUGIN, DATA_DIR, TEMP_DIR = sys.argv[1:4]
CORRUPT = os.path.join(DATA_DIR, "corrupt")
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


LoadPlugin(PLUGIN, remote=False, ns=globals())
check("BCCCheckedImageReader" in globals(), "the plugin defines BCC Checked Image Reader")


def open_checked(path):
    """(fetched data, error messages) of the checked reader on ``path``."""
    reader = BCCCheckedImageReader(FileName=path)  # noqa: F821 -- defined by LoadPlugin
    errors = []
    algorithm = reader.GetClientSideObject()
    catch = calldata_type(VTK_STRING)(lambda caller, event, message: errors.append(message))
    algorithm.AddObserver("ErrorEvent", catch)
    algorithm.GetExecutive().AddObserver("ErrorEvent", lambda caller, event: None)
    # The proxy's creation already ran the information pass (its error went to
    # the log, as a ParaView user sees it); run the pipeline again, observed.
    algorithm.Modified()
    reader.UpdatePipeline()
    data = servermanager.Fetch(reader)
    return data, errors, algorithm.GetErrorCode()


corrupt = sorted(name for name in os.listdir(CORRUPT)
                 if os.path.splitext(name)[1] in (".nrrd", ".mha", ".vti")
                 and "_ok." not in name)
check(len(corrupt) >= 30, "%d corrupt NRRD, MetaImage and VTI files" % len(corrupt))
for name in corrupt:
    data, errors, code = open_checked(os.path.join(CORRUPT, name))
    check(errors and all("Cannot read" in e for e in errors) and code != 0
          and (data is None or data.GetNumberOfPoints() == 0),
          "%s: an error (%d reports), error code %d, no samples (%s)"
          % (name, len(errors), code, errors[0].strip().splitlines()[-1] if errors else "no error"))

data, errors, code = open_checked(os.path.join(CORRUPT, "vti_lattice_ok.vti"))
lattice = data.GetFieldData().GetArray("BCCLattice") if data else None
check(not errors and data.GetNumberOfPoints() == 60 and lattice is not None,
      "a valid BCC .vti opens as BCC (its lattice description arrives)")
data, errors, code = open_checked(os.path.join(CORRUPT, "sisl_named_bcc_ok.bcc"))
check(not errors and data.GetNumberOfPoints() > 0
      and data.GetFieldData().GetArray("BCCLattice") is not None,
      "a sisl file named *.bcc opens as BCC (named by its content)")
data, errors, code = open_checked(os.path.join(DATA_DIR, "fuel_64x64x64_uint8.nhdr"))
check(not errors and data.GetDimensions() == (64, 64, 64)
      and data.GetFieldData().GetArray("BCCLattice") is None,
      "the Cartesian Fuel .nhdr reads as declared, not as BCC")

# Special files (a FIFO sidecar used to block pvbatch forever): refused, never opened.
special = os.path.join(TEMP_DIR, "TestBCCImageFileReader_special_py")
os.makedirs(special, exist_ok=True)
sisl = os.path.join(special, "x.sisl")
for path in (sisl, sisl + ".json", os.path.join(special, "pipe.vti")):
    if os.path.lexists(path):
        os.remove(path)
with open(os.path.join(CORRUPT, "sisl_named_bcc_ok.bcc"), "rb") as source, open(sisl, "wb") as copy:
    copy.write(source.read())
os.mkfifo(sisl + ".json")
os.mkfifo(os.path.join(special, "pipe.vti"))
for path, reason in ((sisl, "FIFO"), (os.path.join(special, "pipe.vti"), "FIFO"),
                     ("/dev/zero", "character device")):
    data, errors, code = open_checked(path)
    check(errors and reason in errors[0] and code != 0
          and (data is None or data.GetNumberOfPoints() == 0),
          "%s: refused as a %s (%s)" % (os.path.basename(path), reason,
                                        errors[0].strip().splitlines()[-1] if errors else "no error"))

if failures:
    print("%d failure(s)" % len(failures))
    sys.exit(1)
print("all checks passed")
