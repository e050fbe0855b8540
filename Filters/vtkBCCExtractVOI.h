/**
 * @class   vtkBCCExtractVOI
 * @brief   extracts a volume of interest of a BCC volume, subsampled at rates that keep a lattice
 *
 * The BCC counterpart of vtkExtractVOI (ParaView's Extract Subset): VOI is a
 * box of storage indices (imin, imax, jmin, jmax, kmin, kmax), clamped to the
 * input's whole extent, and SampleRate (rx, ry, rz) keeps every rz-th plane
 * from kmin and, within the kept planes, every rx-th / ry-th sample.
 *
 * Sample (i, j, k) of a BCC volume sits at ((i + p/2) sx, (j + p/2) sy, k sz)
 * with p = k mod 2 (vtkBCCImageData). A subsample is again a BCC lattice,
 * of spacing (rx sx, ry sy, rz sz), exactly when its odd planes are offset by
 * half the new spacing from its even planes:
 * - rz odd: consecutive kept planes alternate in parity, and the offset
 *   (r - 1)/2 + 1/2 samples must equal r/2, so the odd planes start (r - 1)/2
 *   samples further in; this needs rx and ry odd;
 * - rz even: every kept plane has the parity of kmin, and the offset must be
 *   r/2 whole samples, so the odd output planes start r/2 samples further in;
 *   this needs rx and ry even.
 * Rates of mixed parity are refused with that reason. The output is a
 * vtkBCCImageData whose samples are input samples, values copied exactly
 * (all point arrays; cell data, which belong to the tetrahedra, are dropped):
 * output sample (I, J, K) of plane parity P = K mod 2 is input sample
 * (imin + I rx + P ax, jmin + J ry + P ay, kmin + (K - K0) rz), with
 * (ax, ay) the offsets above and K0 = kmin mod 2 for odd rz (so that P is
 * the input plane's parity), 0 for even rz. All output planes have the same
 * number of samples, so the last sample of the unshifted planes may be
 * dropped. With true BCC input (sx = sy = 2 sz) the output is a true BCC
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
