/**
 * @class   vtkBCCClipFilter
 * @brief   clip a BCC volume by a plane or by a scalar value into tetrahedra
 *
 * vtkBCCClipFilter clips the Delaunay tetrahedra of a BCC volume (the mesh of
 * vtkBCCImageDataToUnstructuredGrid, never built here) and outputs the kept
 * part as a vtkUnstructuredGrid of VTK_TETRA cells, positively oriented. It is
 * exact for the piecewise-linear (barycentric) reconstruction: the clip value
 * is linear in each tetrahedron, so the cut is a plane section of each one.
 *
 * The clip function is a vtkPlane (SetClipFunction), or none: then the point
 * array to process (SetInputArrayToProcess, by default the active scalars;
 * its first component) is clipped at Value. As in vtkTableBasedClipDataSet
 * (ParaView's Clip), a point is inside where the function (the plane's
 * signed distance, or the scalar) is >= Value, or < Value with InsideOut on
 * (ParaView's "Invert"); a plane clips at its own zero. The two sides are
 * complements: their outputs add up to the whole mesh, a sample exactly at
 * Value belonging to the side of InsideOut off.
 *
 * A tetrahedron with one inside vertex becomes one tetrahedron, with two or
 * three a prism cut into three tetrahedra by the rule of Dompierre et al.
 * ("How to subdivide pyramids, prisms and hexahedra into tetrahedra", 8th
 * International Meshing Roundtable, 1999; diagonals through the vertex of
 * lowest global key), so the output is conforming; one with no inside
 * volume or a NaN vertex value is dropped. Output points: the samples used,
 * once, then one point per cut lattice edge, point data interpolated along
 * it; per-tetrahedron cell data are copied, voxel cell data dropped with a
 * warning, field data passed except the lattice description. A plane clip
 * visits only the kept and cut tetrahedra (work proportional to the output);
 * scalar clipping reads every sample. Threads: vtkBCCSMPTools, output
 * independent of their number.
 *
 * The input is a vtkBCCImageData or a plain vtkImageData carrying the lattice
 * description; anything else is refused with an error. Pieces: only the
 * tetrahedra the piece owns (bcc::PieceOwnership, from the input's point
 * ghost array) are clipped, so the pieces' outputs together are the serial
 * output, each cell once (request one ghost level).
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
