/**
 * @class   vtkBCCParaViewPipelineGuard
 * @brief   ParaView executive that applies vtkBCCPipelineGuard's rule
 *
 * ParaView gives every proxy's algorithm a vtkPVCompositeDataPipeline: after
 * creating the algorithm, vtkSISourceProxy replaces its executive unless that
 * executive already is one (IsA("vtkPVCompositeDataPipeline")). The guard of
 * the VTK modules, vtkBCCPipelineGuard, is a vtkCompositeDataPipeline, so
 * ParaView would replace it and stock filters such as Contour would run their
 * Cartesian fast paths on BCC volumes unchecked.
 *
 * This executive is a vtkPVCompositeDataPipeline (ParaView keeps it, and its
 * post-filter support stays intact) that applies vtkBCCPipelineGuard's rule
 * and output bookkeeping: a refused algorithm does not run, one error naming
 * the ParaView menu item to use instead (e.g. "BCC Slice" for Slice, "Resample
 * BCC To Cartesian" for Resample To Image, with the VTK class in parentheses)
 * is reported on it and its outputs are left empty; plain
 * image outputs carrying the lattice description become vtkBCCImageData.
 *
 * It also refuses the Python Calculator on BCC data when its expression uses
 * a function that works on the cells (gradient, curl, volume, area, ...;
 * numpy_interface maps the per-tetrahedron results back to the points
 * wrongly or measures Cartesian voxels); value expressions are correct.
 *
 * ParaView creates the executive of a proxy by name (vtkPVCompositeDataPipeline)
 * when the algorithm's own is not one. Algorithms whose class overrides
 * CreateDefaultExecutive() (Probe Location's vtkPProbeFilter, Integrate
 * Variables, Stream Tracer) therefore get ParaView's plain executive and are
 * not guarded; they use the vtkDataSet API and are correct on the
 * vtkBCCImageData a guarded producer hands them.
 *
 * Install() makes it the default executive prototype, which ParaView clones
 * for every proxy created afterwards; the BCCVolume plugin calls it when it
 * loads.
 *
 * @sa vtkBCCPipelineGuard
 */
#ifndef vtkBCCParaViewPipelineGuard_h
#define vtkBCCParaViewPipelineGuard_h

#include "vtkBCCPipelineGuard.h" // For StandIns
#include "vtkPVCompositeDataPipeline.h"

class vtkBCCParaViewPipelineGuard : public vtkPVCompositeDataPipeline
{
public:
  static vtkBCCParaViewPipelineGuard* New();
  vtkTypeMacro(vtkBCCParaViewPipelineGuard, vtkPVCompositeDataPipeline);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Install() makes this guard the default executive of algorithms (and
   * ParaView proxies) created afterwards; IsInstalled() tells whether the
   * current default executive prototype is one.
   */
  static void Install();
  static bool IsInstalled();
  ///@}

protected:
  vtkBCCParaViewPipelineGuard();
  ~vtkBCCParaViewPipelineGuard() override;

  int ExecuteData(vtkInformation* request, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec) override;

private:
  vtkBCCParaViewPipelineGuard(const vtkBCCParaViewPipelineGuard&) = delete;
  void operator=(const vtkBCCParaViewPipelineGuard&) = delete;

  vtkMTimeType LastRefusal = 0;
  vtkBCCPipelineGuard::StandIns Replaced;
};

#endif
