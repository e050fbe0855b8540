"""The checked read of a valid .vti against vtkXMLImageDataReader: time and peak memory.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \
        Testing/Benchmarks/BenchmarkCheckedVTIRead.py [VOLUME] [WORKDIR]

writes VOLUME (default the MNI152 brain of /work/shared/data/volumes) as a .vti with
uncompressed and with zlib-compressed appended data, then reads each in fresh processes,
alternating the two readers, five times: the median time of Update() and the peak resident
memory over the process's memory before the read (VmHWM reset through /proc/self/clear_refs).
Prints a table; nothing is asserted.
"""
import os, sys, subprocess, time, statistics, json
VOLUME = sys.argv[1] if len(sys.argv) > 1 and sys.argv[1] != "one" else \
    "/work/shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr"
D = sys.argv[2] if len(sys.argv) > 2 and sys.argv[1] != "one" else "/tmp/bcc_checked_vti_read"
if sys.argv[1:2] == ["one"]:
    import resource
    import vtk
    import vtkbcc
    which, path = sys.argv[2], sys.argv[3]
    r = vtkbcc.vtkBCCImageFileReader() if which == "checked" else vtk.vtkXMLImageDataReader()
    def status(key):
        for line in open("/proc/self/status"):
            if line.startswith(key):
                return int(line.split()[1])
    with open("/proc/self/clear_refs", "w") as f:
        f.write("5")  # reset the peak RSS (VmHWM) to the current RSS
    base = status("VmRSS:")
    t = time.perf_counter()
    r.SetFileName(path)
    r.Update()
    dt = time.perf_counter() - t
    n = r.GetOutput().GetNumberOfPoints()
    peak = status("VmHWM:")
    print(json.dumps({"t": dt, "mb": (peak - base) / 1024.0, "n": n}))
    sys.exit(0)
import vtk, vtkbcc
from vtkbcc import io as bccio
os.makedirs(D, exist_ok=True)
src = bccio.read(VOLUME)
for name, compress in (("raw", False), ("zlib", True)):
    p = os.path.join(D, "volume_%s.vti" % name)
    if not os.path.exists(p):
        bccio.write(src, p, compress=compress)
print("| file | size MB | reader | time s (median of 5) | peak RSS over baseline MB |")
print("|---|---|---|---|---|")
for name in ("raw", "zlib"):
    p = os.path.join(D, "volume_%s.vti" % name)
    res = {"checked": [], "stock": []}
    for rep in range(5):
        for which in ("checked", "stock"):
            out = subprocess.run([sys.executable, __file__, "one", which, p], capture_output=True, text=True)
            res[which].append(json.loads(out.stdout.strip().splitlines()[-1]))
    for which in ("stock", "checked"):
        t = statistics.median(x["t"] for x in res[which]); m = statistics.median(x["mb"] for x in res[which])
        res[which + "_m"] = (t, m)
        print("| %s | %.1f | %s | %.4f | %.1f |" % (name, os.path.getsize(p) / 1e6,
              "vtkXMLImageDataReader" if which == "stock" else "vtkBCCImageFileReader", t, m))
    (ts, ms), (tc, mc) = res["stock_m"], res["checked_m"]
    print("| %s | | checked / stock | %.2fx | %.2fx |" % (name, tc / ts, mc / ms))
