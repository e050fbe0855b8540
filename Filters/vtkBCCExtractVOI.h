/**
 * @class   vtkBCCExtractVOI
 * @brief   extracts a volume of interest of a BCC volume, subsampled at rates that keep a lattice
 *
 * The BCC counterpart of vtkExtractVOI (ParaView's Extract Subset): VOI is a
 * box of storage indices (imin, imax, jmin, jmax, kmin, kmax), clamped to the
 * input's whole extent, and SampleRate (rx, ry, rz) keeps every rz-th plane
 * from kmin and, within the kept planes, every rx-th / ry-th sample.
 *
 * A subsample of the lattice of vtkBCCImageData is again a BCC lattice, of
 * spacing (rx sx, ry sy, rz sz), exactly when its odd planes are offset by
 * half the new spacing from its even planes: for odd rz this needs odd rx
 * and ry (the odd planes start (r - 1)/2 samples further in), for even rz
 * even rx and ry (r/2 samples further in). Rates of mixed parity are refused
 * with that reason. The output is a vtkBCCImageData of input samples, values
 * copied exactly (all point arrays; cell data, which belong to the
 * tetrahedra, are dropped), with the same number of samples in every plane
 * (so the last sample of the unshifted planes may be dropped); the index map
 * is in Filters/README.md. With true BCC input the output is a true BCC
 * lattice for rx = ry = rz and a scaled one otherwise.
 *
 * @sa vtkBCCImageData vtkExtractVOI vtkBCCPipelineGuard
 */
#ifndef vtkBCCExtractVOI_h
#define vtkBCCExtractVOI_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCImageAlgorithm.h"

#include <string> // For KeepsLattice

class VTKBCCFILTERS_EXPORT vtkBCCExtractVOI : public vtkBCCImageAlgorithm
{
public:
  static vtkBCCExtractVOI* New();
  vtkTypeMacro(vtkBCCExtractVOI, vtkBCCImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The box of storage indices to extract (default: everything).
   */
  vtkSetVector6Macro(VOI, int);
  vtkGetVector6Macro(VOI, int);
  ///@}

  ///@{
  /**
   * The sample rates along i, j, k (default 1, 1, 1); all odd or all even.
   */
  vtkSetVector3Macro(SampleRate, int);
  vtkGetVector3Macro(SampleRate, int);
  ///@}

  ///@{
  /**
   * Whether sample rates (rx, ry, rz) keep a BCC lattice; when not,
   * GetSampleRateError() says why (it is empty for rates that do).
   */
  static bool KeepsLattice(const int rate[3]);
  static std::string GetSampleRateError(const int rate[3]);
  ///@}

protected:
  vtkBCCExtractVOI();
  ~vtkBCCExtractVOI() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int VOI[6] = { 0, VTK_INT_MAX, 0, VTK_INT_MAX, 0, VTK_INT_MAX };
  int SampleRate[3] = { 1, 1, 1 };

private:
  vtkBCCExtractVOI(const vtkBCCExtractVOI&) = delete;
  void operator=(const vtkBCCExtractVOI&) = delete;
};

#endif
