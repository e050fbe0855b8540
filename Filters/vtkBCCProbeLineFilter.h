/**
 * @class   vtkBCCProbeLineFilter
 * @brief   samples a BCC volume along a line with a reconstruction scheme (BCC Plot Over Line)
 *
 * The BCC counterpart of ParaView's Plot Over Line (vtkProbeLineFilter with
 * uniform sampling): Resolution + 1 points evenly spaced from Point1 to
 * Point2. The input is the volume: a BCC volume (vtkBCCImageData or a
 * vtkImageData carrying the lattice description) or, for the Cartesian
 * schemes, a plain vtkImageData. Every numeric point array, each component,
 * is reconstructed at the points by vtkBCCProbeFilter with Scheme
 * (vtkBCCInterpolatorFactory numbering, default BARYCENTRIC, exact for
 * linear fields), OutOfDomainPolicy and OutOfDomainValue. The probes are
 * kept while the volume is unchanged, so moving the line costs only the
 * evaluation.
 *
 * Output, like Plot Over Line's: a vtkPolyData of the points and one
 * polyline through them, with the point arrays "arc_length" (the distance
 * from Point1), "vtkValidPointMask" (vtkBCCProbeFilter's mask) and one
 * double array per input point array, with its name and components (the
 * active scalars stay active).
 *
 * @sa vtkBCCProbeFilter vtkBCCInterpolatorFactory vtkProbeLineFilter
 */
#ifndef vtkBCCProbeLineFilter_h
#define vtkBCCProbeLineFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For the probes
#include "vtkTimeStamp.h"    // For ChannelTime

#include <vector> // For the probes

class vtkBCCProbeFilter;
class vtkImageData;

class VTKBCCFILTERS_EXPORT vtkBCCProbeLineFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkBCCProbeLineFilter* New();
  vtkTypeMacro(vtkBCCProbeLineFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The line's end points (default (0, 0, 0) and (1, 1, 1)).
   */
  vtkSetVector3Macro(Point1, double);
  vtkGetVector3Macro(Point1, double);
  vtkSetVector3Macro(Point2, double);
  vtkGetVector3Macro(Point2, double);
  ///@}

  ///@{
  /**
   * The number of segments; the line has Resolution + 1 points (default
   * 1000, as Plot Over Line).
   */
  vtkSetClampMacro(Resolution, int, 1, VTK_INT_MAX - 1);
  vtkGetMacro(Resolution, int);
  ///@}

  ///@{
  /**
   * The reconstruction, forwarded to vtkBCCProbeFilter (default
   * vtkBCCInterpolatorFactory::BARYCENTRIC, Clamp, 0).
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  vtkSetClampMacro(OutOfDomainPolicy, int, 0, 2);
  vtkGetMacro(OutOfDomainPolicy, int);
  vtkSetMacro(OutOfDomainValue, double);
  vtkGetMacro(OutOfDomainValue, double);
  ///@}

protected:
  vtkBCCProbeLineFilter();
  ~vtkBCCProbeLineFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Point1[3] = { 0.0, 0.0, 0.0 };
  double Point2[3] = { 1.0, 1.0, 1.0 };
  int Resolution = 1000;
  int Scheme;
  int OutOfDomainPolicy = 0;
  double OutOfDomainValue = 0.0;

private:
  vtkBCCProbeLineFilter(const vtkBCCProbeLineFilter&) = delete;
  void operator=(const vtkBCCProbeLineFilter&) = delete;

  // One probe per (array, component) of ChannelVolume, as of ChannelTime.
  std::vector<vtkSmartPointer<vtkBCCProbeFilter>> Channels;
  vtkImageData* ChannelVolume = nullptr; // compared, never used
  vtkTimeStamp ChannelTime;
};

#endif
