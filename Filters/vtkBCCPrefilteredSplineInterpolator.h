/**
 * @class   vtkBCCPrefilteredSplineInterpolator
 * @brief   base of the BCC spline interpolators whose coefficients come from a global prefilter
 *
 * The spline schemes whose coefficients depend on every sample
 * (vtkBCCQuinticBoxSplineInterpolator with its global prefilters,
 * vtkBCCTwoLatticeBSplineInterpolator) share this class: the coefficients
 * are stored, in float or double, on the volume's box grown by a padding
 * that covers the kernel of every point within the sample bounds (the
 * boundary extension the prefilter defines), so evaluation reads no clamped
 * value there; beyond the sample bounds the out-of-domain policy decides
 * (CLAMP: the value at the nearest point of the bounds, the gradient
 * component along a clamped axis 0; CONSTANT: OutOfDomainValue with a zero
 * gradient; NAN: NaN). The support radius is infinite. GetCoefficients()
 * hands the coefficients of any extent to consumers that evaluate the spline
 * themselves (the GPU mappers). A set-up reports progress per parallel pass
 * of its solver (MakeParallelFor).
 *
 * Subclasses implement Prepare() (calling the helpers), the evaluation at
 * doubled lattice coordinates and the coefficient of a site.
 *
 * @sa vtkBCCQuinticBoxSplineInterpolator vtkBCCTwoLatticeBSplineInterpolator
 */
#ifndef vtkBCCPrefilteredSplineInterpolator_h
#define vtkBCCPrefilteredSplineInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCInterpolator.h"
#include "vtkBCCSMPTools.h" // For vtkBCCSMPTools (MakeParallelFor)

#include <algorithm> // For std::min (MakeParallelFor)
#include <memory>    // For std::unique_ptr, std::make_shared
#include <vector>    // For std::vector (StoreMirroredCoefficients)

class vtkFloatArray;

class VTKBCCFILTERS_EXPORT vtkBCCPrefilteredSplineInterpolator : public vtkBCCInterpolator
{
public:
  vtkTypeMacro(vtkBCCPrefilteredSplineInterpolator, vtkBCCInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The spline coefficients of the lattice sites of `extent` (absolute
   * sample indices of the input's lattice; it may reach beyond the volume,
   * where the coefficients are the boundary extension the reconstruction
   * uses), one component in VTK point order, written into `coefficients`
   * (resized). For consumers that evaluate the spline themselves, e.g. the
   * GPU ray caster. Needs a successful Initialize(); false (with an error)
   * otherwise.
   */
  bool GetCoefficients(const int extent[6], vtkFloatArray* coefficients);

  /** Infinite while the coefficients come from a global prefilter. */
  double GetSupportRadius() override;

protected:
  vtkBCCPrefilteredSplineInterpolator();
  ~vtkBCCPrefilteredSplineInterpolator() override;

  /**
   * True (default) when the coefficients come from the global prefilter
   * (the padded store and the policy beyond the sample bounds apply); a
   * subclass with local variants returns false for them and then evaluates
   * with its own boundary handling.
   */
  virtual bool GetUsesGlobalPrefilter() const { return true; }

  /** The support radius of the local variants (GetUsesGlobalPrefilter() false). */
  virtual double GetLocalSupportRadius() { return 0.0; }

  /** Value at doubled lattice coordinates L, dValue/dL in gradient when not null. */
  virtual double EvaluateLattice(const double L[3], double* gradient) const = 0;


  /** Evaluates through EvaluateLattice, with the policy beyond the sample bounds. */
  void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const override;

  /**
   * Starts a set-up: marks the coefficients invalid and, unless `what` is
   * null, checks that the volume has at least 2 samples along each axis
   * (else an error naming `what` and false).
   */
  bool BeginPrepare(const char* what);

  /** True when every sample is finite (read in its own type). */
  bool HasFiniteSamples() const;

  /** Marks the coefficients valid and records the sample bounds. */
  void EndPrepare();

#ifndef __VTK_WRAP__
  /** The coefficient of lattice site L (GetCoefficients). */
  virtual double CoefficientAt(const bcc::Lattice3& L) const = 0;

  /**
   * A parallel-for for the Core solvers (bcc::SolveMirroredConvolution and
   * friends) over vtkBCCSMPTools that reports progress from `from` towards
   * `to`, reaching `to` after `passes` calls (and staying there).
   */
  auto MakeParallelFor(double from, double to, double passes)
  {
    return [this, from, to, passes, done = std::make_shared<double>(0.0)](
             bcc::Index begin, bcc::Index end, const auto& body)
    {
      vtkBCCSMPTools::For(static_cast<vtkIdType>(begin), static_cast<vtkIdType>(end),
        [&](vtkIdType b, vtkIdType e)
        { body(static_cast<bcc::Index>(b), static_cast<bcc::Index>(e)); });
      *done += 1.0;
      this->ReportProgress(from + (to - from) * std::min(1.0, *done / passes));
    };
  }

  /** `box` grown by `padding` (indices along x and y, planes along z). */
  static bcc::Extent PaddedBox(const bcc::Extent& box, const bcc::Index padding[3]);

  /**
   * The mirror extension (bcc::MirrorIntoBox) of the coefficients of `box`
   * held in the first box.NumberOfSamples() entries of `storage` (VTK point
   * order) onto PaddedBox(box, padding), in place, and `grid` pointed at it
   * (the samples' geometry, CLAMP beyond the store). With PaddedBox's sample
   * count reserved before the solve fills `storage`, the store needs no
   * second array.
   */
  void StoreMirroredCoefficients(const bcc::Extent& box, const bcc::Index padding[3],
    std::vector<float>& storage, bcc::SampleGridOf<float>& grid);
#endif

  /** False until the last Prepare() succeeded. */
  bool GetCoefficientsValid() const;

private:
  vtkBCCPrefilteredSplineInterpolator(const vtkBCCPrefilteredSplineInterpolator&) = delete;
  void operator=(const vtkBCCPrefilteredSplineInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
