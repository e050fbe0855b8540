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
 * post-filter support stays intact) that refuses what vtkBCCPipelineGuard
 * refuses: before an algorithm executes, every input port for which
 * vtkBCCPipelineGuard::GetCartesianOnlyReason() gives a reason is checked
 * with vtkBCCPipelineGuard::ContainsBCCVolume(); on a BCC input the algorithm
 * does not run, an error naming the suite's alternative is reported on it and
 * its outputs are left empty and marked aborted.
 *
 * It also restores the lattice of BCC volumes that an algorithm delivers as
 * a plain vtkImageData carrying the lattice description (ParaView's XML
 * image reader opening a .vti written from a vtkBCCImageData, stock filters
 * that pass field data): after the algorithm executed, such an output is
 * replaced in the pipeline by a vtkBCCImageData sharing its arrays, so that
 * ParaView's data information (bounds, number of points and cells), the
 * filters downstream and Python see the BCC volume. Before the algorithm
 * executes again it gets its own output object back (it may deliver
 * Cartesian data next time). Cartesian images and other data are untouched.
 *
 * Install() makes it the default executive prototype, which ParaView clones
 * for every proxy created afterwards; the BCCVolume plugin calls it when it
 * loads.
 *
 * @sa vtkBCCPipelineGuard
 */
#ifndef vtkBCCParaViewPipelineGuard_h
#define vtkBCCParaViewPipelineGuard_h

#include "vtkPVCompositeDataPipeline.h"
#include "vtkSmartPointer.h" // For the stand-in outputs

#include <vector> // For the stand-in outputs

class vtkBCCImageData;
class vtkImageData;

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

  ///@{
  /**
   * The lattice restoration (see the class description): DeclareBCCOutputs()
   * puts a vtkBCCImageData in place of every plain vtkImageData output that
   * carries a valid lattice description; RestoreAlgorithmOutputs() gives
   * the algorithm its own objects back before it executes.
   */
  void DeclareBCCOutputs(vtkInformationVector* outInfoVec);
  void RestoreAlgorithmOutputs(vtkInformationVector* outInfoVec);
  struct StandIn
  {
    vtkSmartPointer<vtkImageData> AlgorithmOutput;
    vtkSmartPointer<vtkBCCImageData> BCC;
  };
  std::vector<StandIn> StandIns; // by output port
  ///@}
};

#endif
