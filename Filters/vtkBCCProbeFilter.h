/**
 * @class   vtkBCCProbeFilter
 * @brief   samples a BCC (or Cartesian) volume at the points of any dataset
 *          with a chosen reconstruction scheme
 *
 * Like vtkProbeFilter: input 0 is any vtkDataSet whose points are sampled,
 * the source (port 1) the volume: a BCC volume (vtkBCCImageData or a
 * vtkImageData carrying the lattice description) or, for the Cartesian
 * schemes, a plain vtkImageData; a source that does not fit the scheme is
 * refused with an error. The reconstruction is the interpolator given to
 * SetInterpolator(), used as configured, or else a new one of Scheme
 * (vtkBCCInterpolatorFactory numbering, default BARYCENTRIC) with this
 * filter's ViewDirection, OutOfDomainPolicy, OutOfDomainValue and Component.
 * It is initialized again only when the source, the interpolator or its
 * settings change, so probing new points of the same volume costs only the
 * evaluation.
 *
 * Output: the input's structure and data plus the point arrays "<name>" (the
 * reconstructed component, double, the source scalars' name or "Scalars",
 * active), "vtkValidPointMask" (1 inside the source's sample bounds,
 * inclusive; outside, the value is what OutOfDomainPolicy gives, not 0 as in
 * vtkProbeFilter) and, with ComputeGradients, "Gradient" (world units).
 *
 * @sa vtkBCCInterpolator vtkBCCInterpolatorFactory vtkProbeFilter
 */
#ifndef vtkBCCProbeFilter_h
#define vtkBCCProbeFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkDataSetAlgorithm.h"
#include "vtkSmartPointer.h" // For the interpolators
#include "vtkTimeStamp.h"    // For InitializeTime

class vtkBCCInterpolator;

class VTKBCCFILTERS_EXPORT vtkBCCProbeFilter : public vtkDataSetAlgorithm
{
public:
  static vtkBCCProbeFilter* New();
  vtkTypeMacro(vtkBCCProbeFilter, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The volume to sample (input port 1).
   */
  void SetSourceConnection(vtkAlgorithmOutput* output);
  void SetSourceData(vtkDataObject* source);
  vtkDataObject* GetSource();
  ///@}

  ///@{
  /**
   * The reconstruction scheme, a vtkBCCInterpolatorFactory::Scheme (default
   * BARYCENTRIC). Ignored while an interpolator is set.
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  ///@}

  ///@{
  /**
   * A user-configured interpolator to use instead of Scheme (default none).
   */
  void SetInterpolator(vtkBCCInterpolator* interpolator);
  vtkBCCInterpolator* GetInterpolator();
  ///@}

  ///@{
  /**
   * Forwarded to the interpolator created for Scheme (see vtkBCCInterpolator).
   */
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  vtkSetClampMacro(OutOfDomainPolicy, int, 0, 2);
  vtkGetMacro(OutOfDomainPolicy, int);
  vtkSetMacro(OutOfDomainValue, double);
  vtkGetMacro(OutOfDomainValue, double);
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /**
   * Also write the "Gradient" array (default off).
   */
  vtkSetMacro(ComputeGradients, bool);
  vtkGetMacro(ComputeGradients, bool);
  vtkBooleanMacro(ComputeGradients, bool);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkBCCProbeFilter();
  ~vtkBCCProbeFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Scheme;
  double ViewDirection[3] = { 0.0, 0.0, 1.0 };
  int OutOfDomainPolicy = 0;
  double OutOfDomainValue = 0.0;
  int Component = 0;
  bool ComputeGradients = false;

private:
  vtkBCCProbeFilter(const vtkBCCProbeFilter&) = delete;
  void operator=(const vtkBCCProbeFilter&) = delete;

  vtkSmartPointer<vtkBCCInterpolator> Interpolator;        // set by the user
  vtkSmartPointer<vtkBCCInterpolator> SchemeInterpolator;  // created for Scheme
  int SchemeInterpolatorScheme = -1;
  // What the interpolator was last initialized with (compared, never used).
  vtkBCCInterpolator* InitializedInterpolator = nullptr;
  vtkDataObject* InitializedSource = nullptr;
  vtkTimeStamp InitializeTime;
};

#endif
