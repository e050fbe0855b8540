# Pure-Python part of the `vtkbcc` package (the wrapped modules land beside it).
# (benchmarks/: the vtkbcc.benchmarks package, one module per benchmark on a shared harness)
set(bcc_python_files
  __init__.py
  __main__.py
  arguments.py
  cli.py
  commands.py
  io.py
  benchmarks/__init__.py
  benchmarks/gpu_ray_cast.py
  benchmarks/harness.py
  benchmarks/prefilters.py
  benchmarks/isotropic.py
  benchmarks/paraview_ops.py
  benchmarks/memory.py
  benchmarks/memory_scale.py
  benchmarks/projected.py
  benchmarks/reconstruction.py
  benchmarks/registry.py
  benchmarks/report.py
  benchmarks/shading.py
  benchmarks/slicing.py
  benchmarks/splines.py)
set(bcc_python_build_dir "${CMAKE_BINARY_DIR}/${BCC_PYTHON_SITE_DIR}/vtkbcc")
set(bcc_python_outputs)
foreach (file IN LISTS bcc_python_files)
  add_custom_command(
    OUTPUT  "${bcc_python_build_dir}/${file}"
    COMMAND "${CMAKE_COMMAND}" -E copy_if_different
            "${CMAKE_CURRENT_SOURCE_DIR}/vtkbcc/${file}" "${bcc_python_build_dir}/${file}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/vtkbcc/${file}")
  list(APPEND bcc_python_outputs "${bcc_python_build_dir}/${file}")
  get_filename_component(subdir "${file}" DIRECTORY)
  install(FILES "vtkbcc/${file}" DESTINATION "${BCC_PYTHON_SITE_DIR}/vtkbcc/${subdir}")
endforeach ()
add_custom_target(bcc_python_package ALL DEPENDS ${bcc_python_outputs})
# Where tests find the package in the build tree.
set(BCC_BUILD_PYTHONPATH "${CMAKE_BINARY_DIR}/${BCC_PYTHON_SITE_DIR}" CACHE INTERNAL "")
