/**
 * @class   vtkBCCProbeFilter
 * @brief   samples a BCC (or Cartesian) volume at the points of any dataset
 *          with a chosen reconstruction scheme
 *
 * Like vtkProbeFilter: input 0 is any vtkDataSet whose points are sampled,
 * the source (port 1, SetSourceConnection / SetSourceData) is the volume: a
 * BCC volume (vtkBCCImageData or a vtkImageData carrying the lattice
 * description) or, for the Cartesian schemes, a plain vtkImageData.
 *
 * The reconstruction is the interpolator set with SetInterpolator() or, when
 * none is set, a new one of Scheme (vtkBCCInterpolatorFactory numbering,
 * default BARYCENTRIC), configured with this filter's ViewDirection,
 * OutOfDomainPolicy, OutOfDomainValue and Component. A user-supplied
 * interpolator is used as it is configured. The interpolator is initialized
 * again (a copy of the source's samples) only when the source, the
 * interpolator or its settings changed, so that probing new points of the
 * same volume costs only the evaluation. A source whose lattice does not
 * fit the scheme (a BCC scheme on a Cartesian volume or the reverse) is
 * refused with an error.
 *
 * Output: the input's structure (shallow copy) with its point, cell and field
 * data, plus the point arrays
 * - "<name>": the reconstructed component (double; the source scalars' name,
 *   or "Scalars" when they have none), made the active scalars;
 * - "vtkValidPointMask" (char): 1 where the point lies inside the bounds of
 *   the source's samples (inclusive), else 0. Outside, the value is whatever
 *   the scheme gives under OutOfDomainPolicy (e.g. NaN for the NaN policy);
 *   unlike vtkProbeFilter it is not replaced by 0.
 * - "Gradient" (3 components, world units) when ComputeGradients is on.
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
