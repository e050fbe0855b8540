/**
 * @class   vtkBCCPipelineGuard
 * @brief   executive that refuses stock algorithms which would treat BCC samples as Cartesian
 *
 * Many stock VTK algorithms take a fast path for vtkImageData that reads the
 * extent, origin and spacing and never asks for points or cells
 * (GetCartesianOnlyReason lists them); on a BCC volume they would silently
 * use the wrong sample positions. This vtkCompositeDataPipeline checks an
 * algorithm's inputs against a rule table before it executes: a rule refuses
 * it for any BCC volume (the fast paths) or only for a plain vtkImageData
 * carrying the lattice description (vtkDataSet-API algorithms, correct on a
 * vtkBCCImageData). A refused algorithm does not run: one error names the
 * replacement (again only after the algorithm is modified) and its outputs
 * stay empty. The suite's own classes ("vtkBCC...") are never refused.
 *
 * After execution, a plain image output carrying the description is handed
 * on as a vtkBCCImageData sharing its arrays (the algorithm gets its own
 * object back before it runs again); the description is removed from outputs
 * that are not image data and from image outputs whose first input is not
 * BCC. Refusals name VTK classes (VTK_CLASSES); vtkBCCParaViewPipelineGuard
 * names ParaView menu items. Install() makes it the default executive
 * prototype; `import vtkbcc` installs it. docs/lattice.md has the rules.
 *
 * @sa vtkBCCImageData vtkBCCImageDataToUnstructuredGrid vtkBCCParaViewPipelineGuard
 */
#ifndef vtkBCCPipelineGuard_h
#define vtkBCCPipelineGuard_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkCompositeDataPipeline.h"

#include "vtkSmartPointer.h" // For StandIns

#include <string>  // For GetRefusal
#include <utility> // For StandIns
#include <vector>  // For StandIns

class vtkAlgorithm;
class vtkDataObject;

class VTKBCCFILTERS_EXPORT vtkBCCPipelineGuard : public vtkCompositeDataPipeline
{
public:
  static vtkBCCPipelineGuard* New();
  vtkTypeMacro(vtkBCCPipelineGuard, vtkCompositeDataPipeline);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Install() makes the guard the default executive of algorithms created
   * afterwards (it remembers the previous default prototype); Uninstall()
   * restores that previous prototype. IsInstalled() tells whether the
   * current default prototype is a guard: this class or the ParaView
   * plugin's vtkBCCParaViewPipelineGuard (which applies the same rule to
   * ParaView's executive); Install() then leaves it in place.
   *
   * Install() makes it the default executive prototype
   * (vtkAlgorithm::SetDefaultExecutivePrototype). It only affects algorithms
   * whose executive is created afterwards; executives are created lazily, on
   * an algorithm's first connection, update or GetExecutive() call, so install
   * the guard before building a pipeline. Importing the `vtkbcc` Python
   * package installs it. Algorithms given an executive explicitly
   * (SetExecutive), and classes that override CreateDefaultExecutive()
   * (vtkCompositeDataProbeFilter and its subclasses, vtkStreamTracer,
   * vtkIntegrateAttributes, vtkPVGeometryFilter, ...), are not guarded; those
   * named use the vtkDataSet API and are correct on a vtkBCCImageData, which
   * the output replacement above hands them whenever their producer is
   * guarded.
   */
  static void Install();
  static void Uninstall();
  static bool IsInstalled();
  ///@}

  /**
   * How a refusal names the replacement: VTK classes, or the ParaView menu
   * items (with the VTK class in parentheses).
   */
  enum MessageStyle
  {
    VTK_CLASSES = 0,
    PARAVIEW_MENU = 1
  };

  /**
   * Why `algorithm` must not receive any BCC volume on input port `port`,
   * with the suite's alternative (VTK classes); nullptr when it may, or when
   * it is refused only for a plain vtkImageData carrying the description.
   * This is the guard's rule without data.
   *
   * Many stock VTK algorithms take a fast path for vtkImageData that reads the
   * extent, origin and spacing and never asks the data set for its points or
   * cells (VTK 9.2: vtkContourFilter, vtkCutter and vtkPlaneCutter run
   * synchronized templates or flying edges, vtkClipDataSet runs vtkClipVolume,
   * vtkTableBasedClipDataSet clips voxels, vtkDataSetSurfaceFilter and
   * vtkGeometryFilter build faces from the extent, vtkProbeFilter places the
   * points of an image input on the Cartesian grid, vtkGradientFilter
   * differentiates on the Cartesian stencil, vtkCellSizeFilter multiplies the
   * spacing, vtkImageDataToPointSet and the warps and transforms built on it
   * make a Cartesian vtkStructuredGrid, and every vtkImageAlgorithm,
   * vtkMarchingCubes, vtkFlyingEdges2D/3D, vtkSynchronizedTemplates2D/3D,
   * vtkImageDataGeometryFilter, vtkResampleToImage and vtkProbeLineFilter work
   * on the Cartesian grid). ParaView's wrappers (vtkPVMetaSliceDataSet,
   * vtkPVMetaClipDataSet, vtkPVExtractVOI, vtkPVProbeLineFilter) drive such
   * algorithms through ProcessRequest() without their executive, so they are
   * refused themselves. Given a BCC volume these would silently return a
   * result for the wrong sample positions.
   */
  static const char* GetCartesianOnlyReason(vtkAlgorithm* algorithm, int port);

  /**
   * The refusal of `algorithm` given `input` on input port `port`: the whole
   * error message, or an empty string when it may execute.
   */
  static std::string GetRefusal(
    vtkAlgorithm* algorithm, int port, vtkDataObject* input, int style = VTK_CLASSES);

  /**
   * True when `object` is a BCC volume or a composite data set with a BCC
   * leaf.
   */
  static bool ContainsBCCVolume(vtkDataObject* object);

  /**
   * The first input port of `algorithm` whose rule refuses its input, or -1
   * when the algorithm may execute; `message` receives the error. Shared by
   * every guarding executive.
   */
  static int CheckInputs(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec, int style,
    std::string* message);

  /**
   * CheckInputs() for an executive about to run `algorithm`: true when it is
   * refused. The error is reported on the algorithm unless it was reported
   * already for the algorithm as it is, i.e. unless the algorithm was not
   * modified since `*lastReported` (which it updates).
   */
  static bool Refuse(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec, int style,
    vtkMTimeType* lastReported);

#ifndef __VTK_WRAP__
  ///@{
  /**
   * The output bookkeeping every guarding executive does around an
   * execution: FinishOutputs() makes the replacement (remembering, per
   * output port, the vtkBCCImageData put in place and the algorithm's own
   * output in `standIns`) and removes the description where it does not
   * belong (see the class description); RestorePlainOutputs() gives the
   * algorithm its own output objects back before it executes again;
   * EmptyOutputs() initializes the outputs of a refused algorithm.
   */
  using StandIns =
    std::vector<std::pair<vtkSmartPointer<vtkDataObject>, vtkSmartPointer<vtkDataObject>>>;
  static void RestorePlainOutputs(vtkInformationVector* outInfoVec, StandIns& standIns);
  static void FinishOutputs(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec, StandIns& standIns);
  static void EmptyOutputs(vtkInformationVector* outInfoVec);
  ///@}
#endif

protected:
  vtkBCCPipelineGuard();
  ~vtkBCCPipelineGuard() override;

  int ExecuteData(vtkInformation* request, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec) override;

private:
  vtkBCCPipelineGuard(const vtkBCCPipelineGuard&) = delete;
  void operator=(const vtkBCCPipelineGuard&) = delete;

  vtkMTimeType LastRefusal = 0;
#ifndef __VTK_WRAP__
  StandIns Replaced;
#endif
};

#endif
