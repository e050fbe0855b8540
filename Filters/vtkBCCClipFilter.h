/**
 * @class   vtkBCCClipFilter
 * @brief   clip a BCC volume by a plane or by a scalar value into tetrahedra
 *
 * Clips the Delaunay tetrahedra of a BCC volume (the mesh of
 * vtkBCCImageDataToUnstructuredGrid, never built here) and outputs the kept
 * part as a vtkUnstructuredGrid of positively oriented VTK_TETRA cells; exact
 * for the barycentric reconstruction (the clip value is linear in each
 * tetrahedron). The clip function is a vtkPlane (SetClipFunction), or none:
 * then the first component of the array to process (default the active
 * scalars) is clipped at Value. As in vtkTableBasedClipDataSet, a point is
 * inside where the function is >= Value (< Value with InsideOut); the two
 * sides are complements. Cut tetrahedra become one tetrahedron or a prism
 * split into three by the rule of Dompierre et al. ("How to subdivide
 * pyramids, prisms and hexahedra into tetrahedra", 8th International Meshing
 * Roundtable, 1999), so the output is conforming; tetrahedra with no inside
 * volume or a NaN vertex are dropped. Output points: the samples used, then
 * one per cut lattice edge (point data interpolated); per-tetrahedron cell
 * data are copied, voxel cell data dropped with a warning. The input is a
 * vtkBCCImageData or a vtkImageData carrying the lattice description
 * (anything else is an error); a piece clips only the tetrahedra it owns
 * (bcc::PieceOwnership), so pieces add up to the serial output.
 *
 * @sa vtkBCCImageDataToUnstructuredGrid vtkClipDataSet vtkTableBasedClipDataSet bccLattice.h
 */
#ifndef vtkBCCClipFilter_h
#define vtkBCCClipFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkImplicitFunction;

class VTKBCCFILTERS_EXPORT vtkBCCClipFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBCCClipFilter* New();
  vtkTypeMacro(vtkBCCClipFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The clip plane (a vtkPlane), or nullptr (the default) to clip the input
   * scalars at Value. Any other implicit function is refused when the filter
   * runs.
   */
  virtual void SetClipFunction(vtkImplicitFunction*);
  vtkGetObjectMacro(ClipFunction, vtkImplicitFunction);
  ///@}

  ///@{
  /**
   * The scalar value at which scalars are clipped (default 0). Not used with
   * a plane.
   */
  vtkSetMacro(Value, double);
  vtkGetMacro(Value, double);
  ///@}

  ///@{
  /**
   * Off (the default): keep where the function is >= Value. On: keep where
   * it is < Value (ParaView's "Invert", on by default there).
   */
  vtkSetMacro(InsideOut, vtkTypeBool);
  vtkGetMacro(InsideOut, vtkTypeBool);
  vtkBooleanMacro(InsideOut, vtkTypeBool);
  ///@}

  /** Accounts for the clip function's modification time. */
  vtkMTimeType GetMTime() override;

  /**
   * Reports a failed allocation as an error and a failed request instead of
   * letting VTK's std::bad_alloc abort the process.
   */
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBCCClipFilter();
  ~vtkBCCClipFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkImplicitFunction* ClipFunction = nullptr;
  double Value = 0.0;
  vtkTypeBool InsideOut = false;

private:
  vtkBCCClipFilter(const vtkBCCClipFilter&) = delete;
  void operator=(const vtkBCCClipFilter&) = delete;
};

#endif
