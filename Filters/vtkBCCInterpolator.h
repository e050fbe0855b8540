/**
 * @class   vtkBCCInterpolator
 * @brief   abstract reconstruction of a continuous field from volume samples
 *
 * One interface for every reconstruction scheme of the suite, on BCC volumes
 * (thesis chapter 3 and later schemes) and on Cartesian ones (the
 * counterparts used for fair comparisons). A family of schemes is a
 * subclass, the scheme within it its InterpolationMode, and
 * vtkBCCInterpolatorFactory names and makes every scheme.
 * - Initialize(volume) takes a vtkBCCImageData, a plain vtkImageData carrying
 *   the lattice description, or a Cartesian vtkImageData for the Cartesian
 *   schemes. Schemes with GetNeedsDoubleSamples() false evaluate from the
 *   volume's own array in its own type (reduced to component Component when
 *   multi-component or non-contiguous); the others get component Component
 *   as doubles. Subclasses precompute what they need (e.g. coefficients).
 * - Evaluate(x) reconstructs at a world position, EvaluateWithGradient() adds
 *   the exact derivative where it is defined, EvaluateBatch() evaluates many
 *   points in parallel (the fast path).
 * - View-dependent schemes (IsViewDependent()) use ViewDirection, the
 *   direction rays travel in world coordinates; ties between principal axes
 *   go to the lower axis.
 * - OutOfDomainPolicy says what the samples beyond the volume are
 *   (bccSampleGrid.h): CLAMP (default), CONSTANT (OutOfDomainValue) or NAN.
 * Evaluation is thread-safe once Initialize() returned true (setting
 * properties while other threads evaluate is not).
 */
#ifndef vtkBCCInterpolator_h
#define vtkBCCInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkObject.h"

#include <memory> // For std::unique_ptr

class vtkDataObject;
class vtkDoubleArray;
class vtkImageData;
class vtkPoints;

#ifndef __VTK_WRAP__
#include "bccSampleGrid.h" // For bcc::SampleGridOf (DispatchSamples)
#endif

class VTKBCCFILTERS_EXPORT vtkBCCInterpolator : public vtkObject
{
public:
  vtkTypeMacro(vtkBCCInterpolator, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OutOfDomainPolicies
  {
    OUT_OF_DOMAIN_CLAMP = 0,
    OUT_OF_DOMAIN_CONSTANT = 1,
    OUT_OF_DOMAIN_NAN = 2
  };

  ///@{
  /**
   * What the samples beyond the volume are (default CLAMP). Changing it
   * after Initialize() takes effect at once.
   */
  void SetOutOfDomainPolicy(int policy);
  vtkGetMacro(OutOfDomainPolicy, int);
  void SetOutOfDomainPolicyToClamp() { this->SetOutOfDomainPolicy(OUT_OF_DOMAIN_CLAMP); }
  void SetOutOfDomainPolicyToConstant() { this->SetOutOfDomainPolicy(OUT_OF_DOMAIN_CONSTANT); }
  void SetOutOfDomainPolicyToNaN() { this->SetOutOfDomainPolicy(OUT_OF_DOMAIN_NAN); }
  void SetOutOfDomainValue(double value);
  vtkGetMacro(OutOfDomainValue, double);
  ///@}

  ///@{
  /**
   * Component of the active scalars to reconstruct (default 0).
   */
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  ///@}

  ///@{
  /**
   * Direction in which rays travel (world coordinates, need not be unit
   * length; default (0, 0, 1)). Only view-dependent schemes use it.
   */
  void SetViewDirection(double x, double y, double z);
  void SetViewDirection(const double d[3]) { this->SetViewDirection(d[0], d[1], d[2]); }
  vtkGetVector3Macro(ViewDirection, double);
  ///@}

  /**
   * Takes the volume and prepares evaluation. Returns false, with an error
   * naming the reason, for a volume the scheme cannot use (wrong lattice, no
   * scalars, component out of range, too few samples). Schemes that read
   * the samples in their own type keep a reference to the volume's scalar
   * array and read it in place: call Initialize() again after the volume's
   * samples change.
   */
  bool Initialize(vtkDataObject* volume);
  bool IsInitialized() { return this->Initialized; }

  /**
   * The reconstructed value at world position x (NaN before Initialize()).
   */
  double Evaluate(const double x[3]);
  double Evaluate(double x, double y, double z)
  {
    const double p[3] = { x, y, z };
    return this->Evaluate(p);
  }

  /**
   * The value and the gradient of the reconstruction at x; false before
   * Initialize().
   */
  bool EvaluateWithGradient(const double x[3], double& value, double gradient[3]);

  /**
   * Values (and gradients, 3 per point, when `gradients` is not null) at n
   * points xyz[3n], in parallel (vtkBCCSMPTools).
   */
  void EvaluateBatch(vtkIdType n, const double* xyz, double* values, double* gradients = nullptr);

  /**
   * EvaluateBatch for a vtkPoints (Python-friendly): fills `values` (one
   * component) and, when given, `gradients` (three components).
   */
  void EvaluatePoints(vtkPoints* points, vtkDoubleArray* values, vtkDoubleArray* gradients = nullptr);

  /**
   * The scheme's name: its entry in vtkBCCInterpolatorFactory's table, found
   * from the class and GetInterpolationMode() (nullptr for a class the
   * factory does not know).
   */
  const char* GetSchemeName();

  /**
   * The scheme within the class's family (vtkBCCImageInterpolator,
   * vtkBCCCartesianInterpolator: their InterpolationMode); 0 for the classes
   * that implement one scheme.
   */
  virtual int GetInterpolationMode() { return 0; }

  ///@{
  /**
   * Properties of the scheme.
   */
  /** True for schemes defined on BCC volumes, false for Cartesian ones. */
  virtual bool GetRequiresBCC() { return true; }
  virtual bool GetIsViewDependent() { return false; }
  /** The reconstruction passes through the samples. */
  virtual bool GetIsInterpolating() = 0;
  /** Linear fields are reproduced exactly (away from the boundary). */
  virtual bool GetHasLinearPrecision() = 0;
  /** Radius (world units) beyond which samples do not influence a point. */
  virtual double GetSupportRadius() = 0;
  /**
   * True (default) when the scheme reads the samples as doubles (its
   * prefilter or evaluation uses GetSamples().Data); schemes that read them
   * in their own type (DispatchSamples()) return false, and Initialize()
   * then copies nothing from a one-component contiguous array.
   */
  virtual bool GetNeedsDoubleSamples() { return true; }
  /**
   * The bytes per sample the set-up (Prepare: prefilter coefficients, their
   * padding and scratch) allocates, beyond the copy of the samples that
   * Initialize() makes when the scheme needs doubles; 0 (default) for the
   * schemes that precompute nothing per sample. Figures of the prefiltered
   * schemes are measured peaks (`python3 -m vtkbcc memory`) with a margin.
   */
  virtual double GetSetUpBytesPerSample() { return 0.0; }
  ///@}

  /**
   * The peak bytes Initialize(volume) would allocate: the copy of the
   * samples it needs (none, the component in its own type, or doubles) and
   * GetSetUpBytesPerSample() per sample; 0 for a volume it would refuse for
   * another reason. Initialize() refuses up front, naming these bytes, when
   * they exceed the memory budget (vtkBCCAllocation.h).
   */
  double EstimateInitializeBytes(vtkDataObject* volume);

protected:
  vtkBCCInterpolator();
  ~vtkBCCInterpolator() override;

  /**
   * Subclass hook called by Initialize() once the samples are in place:
   * validate and precompute. Return false (after vtkErrorMacro) to refuse.
   * A long Prepare() reports its progress with ReportProgress().
   */
  virtual bool Prepare() { return true; }

  /**
   * Invokes vtkCommand::ProgressEvent with `progress` (call data: a double
   * in [0, 1]). Initialize() sends 0 before and 1.0 after a successful
   * Prepare(); prefilters report their stages in between.
   */
  void ReportProgress(double progress);

  /**
   * Progress of an iterative stage of unknown length that runs from `from`
   * to `to`: after `steps` steps it is from + (to - from) steps / (steps +
   * halfway), reported every 8 steps.
   */
  void ReportIterativeProgress(long long steps, double from, double to, double halfway);

  /**
   * Subclass hook: evaluate n points (world coordinates xyz[3n]); gradients
   * may be null. Called concurrently on disjoint ranges: must not modify the
   * object.
   */
  virtual void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const = 0;

  /**
   * Called by SetViewDirection() after the direction changed (subclasses
   * update their view-dependent choices here).
   */
  virtual void ViewDirectionChanged() {}

#ifndef __VTK_WRAP__
  /**
   * The geometry and out-of-domain policy of the samples (valid after
   * Initialize()); Data holds them as doubles when GetNeedsDoubleSamples()
   * or the input is double, else it is null (use DispatchSamples()).
   */
  const bcc::SampleGrid& GetSamples() const;

  /**
   * Calls f(grid) with grid a bcc::SampleGridOf<T> over the samples in their
   * own type T (the volume's array, not a copy), with the current
   * out-of-domain policy. Valid after Initialize().
   */
  template <class F>
  void DispatchSamples(F&& f) const
  {
    const bcc::SampleGrid& grid = this->GetSamples();
    const void* data = this->GetSampleData();
    switch (this->GetSampleType())
    {
      case VTK_UNSIGNED_CHAR:
        f(grid.Retyped(static_cast<const unsigned char*>(data)));
        break;
      case VTK_SIGNED_CHAR:
        f(grid.Retyped(static_cast<const signed char*>(data)));
        break;
      case VTK_SHORT:
        f(grid.Retyped(static_cast<const short*>(data)));
        break;
      case VTK_UNSIGNED_SHORT:
        f(grid.Retyped(static_cast<const unsigned short*>(data)));
        break;
      case VTK_INT:
        f(grid.Retyped(static_cast<const int*>(data)));
        break;
      case VTK_UNSIGNED_INT:
        f(grid.Retyped(static_cast<const unsigned int*>(data)));
        break;
      case VTK_FLOAT:
        f(grid.Retyped(static_cast<const float*>(data)));
        break;
      default: // VTK_DOUBLE
        f(grid.Retyped(static_cast<const double*>(data)));
        break;
    }
  }
#endif

  double ViewDirection[3];
  int OutOfDomainPolicy;
  double OutOfDomainValue;
  int Component;

private:
  vtkBCCInterpolator(const vtkBCCInterpolator&) = delete;
  /** The VTK type of the samples DispatchSamples() reads, and their first value. */
  int GetSampleType() const;
  const void* GetSampleData() const;
  void operator=(const vtkBCCInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
  bool Initialized;
};

#endif
