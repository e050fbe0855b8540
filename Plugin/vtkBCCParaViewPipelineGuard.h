/**
 * @class   vtkBCCParaViewPipelineGuard
 * @brief   ParaView executive that applies vtkBCCPipelineGuard's rule
 *
 * ParaView replaces every proxy algorithm's executive that is not a
 * vtkPVCompositeDataPipeline (vtkSISourceProxy), so vtkBCCPipelineGuard, a
 * vtkCompositeDataPipeline, would be replaced and stock filters such as
 * Contour would run their Cartesian fast paths on BCC volumes unchecked.
 * This executive is a vtkPVCompositeDataPipeline (kept by ParaView, post
 * filters intact) that applies vtkBCCPipelineGuard's rule and output
 * bookkeeping, naming the ParaView menu item to use instead (e.g. "BCC Slice"
 * for Slice, with the VTK class in parentheses). It also refuses the Python
 * Calculator on BCC data when its expression uses a function of the cells
 * (gradient, curl, volume, area, ...: numpy_interface maps per-tetrahedron
 * results back to the points wrongly or measures Cartesian voxels); value
 * expressions are correct. Algorithms whose class overrides
 * CreateDefaultExecutive() (Probe Location's vtkPProbeFilter, Integrate
 * Variables, Stream Tracer) get ParaView's plain executive and are not
 * guarded; they use the vtkDataSet API and are correct on the
 * vtkBCCImageData a guarded producer hands them. Install() makes it the
 * default executive prototype; the BCCVolume plugin calls it when it loads.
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
