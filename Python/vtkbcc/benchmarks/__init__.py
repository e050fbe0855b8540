"""vtkbcc.benchmarks: the suite's benchmarks (speed and accuracy, reported, never asserted).

Modules
-------
harness
    What every benchmark shares: PSNR/RMS, markdown tables and number formatting, json,
    figures, cameras, the machine description, threads, progress and duration announcements,
    field sampling and scheme construction. Its docstring documents the API and how to add a
    benchmark.
reconstruction
    Speed against error of every reconstruction scheme (``python3 -m vtkbcc report``, first
    part): errors against analytic fields, gradient angles, throughput, ray-cast PSNR,
    ray-casting times beside the thesis's Table 7.2, popping.
projected
    The projected-tetrahedra mapper against stock VTK, its CC mode and the GPU ray caster
    (``python3 -m vtkbcc projected``).
prefilters
    The projection prefilters (``python3 -m vtkbcc prefilters``): their theory on isotropic
    plane waves, the 27-tap FIR fit and the setup time and memory of every prefilter.
isotropic
    Isotropic band-limited fields (``python3 -m vtkbcc isotropic``): every scheme variant at several
    |k| h on CC and on BCC of equal and of 0.707x the sample count, single-threaded time per point,
    the BCC and CC frontiers, exact Fourier error kernels beside the measurements, the error per
    direction.
splines
    The two-lattice cubic B-spline beside the quintic box spline (``python3 -m vtkbcc
    splines``): Marschner-Lobb near the faces, isotropic plane waves, ringing on CT/MRI, cubic
    precision, the spline targets.
report
    The full report: reconstruction, then the benchmarks of ``report.COMPOSED`` (projected,
    gpu_ray_cast, slicing, isotropic), one folder, one report.md with a summary of each; its
    Settings are reconstruction's plus a switch per composed benchmark.
registry
    How a benchmark declares its command: ``COMMAND = Command(...)`` and its options as
    Settings fields (``option(default, help, ...)``); ``BENCHMARKS`` lists the modules with a
    command, and vtkbcc.cli builds one subcommand per entry (see "Adding an option" below).

Adding an option
----------------
A new setting that the command line should set is one field::

    size: int = option(512, "window side in pixels (default 512)", type=positive_int,
                       metavar="PIXELS")

(``--size``; ``flag="--other-name"`` to name it otherwise, ``nargs="+"`` for a list, which
becomes a tuple; a bool field is a flag, ``flag="--no-x"`` for a True default). Its value,
when given, replaces the field of ``Settings()`` or of ``Settings.quick_settings()`` under
``--quick``; nothing else changes. What one field per option cannot say (two options for one
field, a check across options) goes in the module's ``apply_arguments(settings, args)``. A
field without ``option`` is not on the command line.

Every benchmark prints its estimated duration first and then each step with the time used
and the time left; docs/benchmarks/README.md gives the measured durations. No module here
imports another one's private names, and only ``report`` imports other benchmarks.
"""
