#include "vtkBCCRayCastMapper.h"

#include "bccLattice.h"
#include "vtkAutoInit.h"
#include "vtkBCCAnalyticField.h"
#include "vtkBCCGraphicsReleaseHook.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCSMPTools.h"
#include "vtkBCCTransferFunctionTable.h"
#include "vtkBCCVolumeMapperHelper.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRayCastImageDisplayHelper.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

// The OpenGL implementation of vtkRayCastImageDisplayHelper (object factory override).
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

namespace
{
constexpr int TableSize = 4096;        // entries of the 1D transfer-function tables
constexpr vtkIdType BatchRays = 16384; // rays per batch
constexpr int SamplesPerRound = 32;    // samples per active ray and evaluation round
constexpr double MaxSamplesPerRay = 1.0e6;

/** A 2D (value x gradient magnitude) RGBA table, bilinear and clamped. */
struct Table2D
{
  int Size[2] = { 0, 0 };
  double Origin[2] = { 0.0, 0.0 };
  double Spacing[2] = { 1.0, 1.0 };
  std::vector<double> Values; // 4 per texel, x fastest

  void Lookup(double value, double magnitude, double rgba[4]) const
  {
    const double u[2] = { (value - this->Origin[0]) / this->Spacing[0],
      (magnitude - this->Origin[1]) / this->Spacing[1] };
    int i0[2], i1[2];
    double f[2];
    for (int a = 0; a < 2; ++a)
    {
      const double t = std::min(std::max(u[a], 0.0), static_cast<double>(this->Size[a] - 1));
      i0[a] = static_cast<int>(t);
      i1[a] = std::min(i0[a] + 1, this->Size[a] - 1);
      f[a] = t - i0[a];
    }
    for (int c = 0; c < 4; ++c)
    {
      auto at = [&](int i, int j) { return this->Values[4 * (i + this->Size[0] * j) + c]; };
      rgba[c] = (1.0 - f[1]) * ((1.0 - f[0]) * at(i0[0], i0[1]) + f[0] * at(i1[0], i0[1])) +
        f[1] * ((1.0 - f[0]) * at(i0[0], i1[1]) + f[0] * at(i1[0], i1[1]));
    }
  }
};

using LightSource = vtkBCCVolumeMapperHelper::Light; // data coordinates

/** Everything one frame needs, set up on the calling thread. */
struct Frame
{
  double NDCToData[16]; // row-major, homogeneous
  int Width = 0;
  int Height = 0;
  bool TexelCentresSpanViewport = false;
  double Bounds[6];
  double Step = 0.0;
  double Termination = 0.99;

  bcc::TransferFunctionTable Color;
  bcc::TransferFunctionTable Opacity;
  bool UseGradientOpacity = false;
  bcc::TransferFunctionTable GradientOpacity;
  bool Use2D = false;
  Table2D Transfer2D;
  double UnitDistance = 0.0; // of the opacity (bcc::CorrectOpacity)

  bool Shade = false;
  double Ambient = 0.0, Diffuse = 0.0, Specular = 0.0, SpecularPower = 1.0;
  std::vector<LightSource> Lights;

  bool NeedsGradient() const { return this->Shade || this->UseGradientOpacity || this->Use2D; }
};

struct Ray
{
  double Origin[3];
  double Direction[3]; // unit length, data coordinates
  std::int64_t Next;   // index m of the next sample (at Origin + m Step Direction)
  std::int64_t Last;
  double RGBA[4];
};

void Transform(const double m[16], const double in[4], double out[4])
{
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[4 * r] * in[0] + m[4 * r + 1] * in[1] + m[4 * r + 2] * in[2] + m[4 * r + 3] * in[3];
  }
}

/** Sets up the ray of pixel (i, j); false when it misses the volume. */
bool SetupRay(const Frame& frame, int i, int j, Ray& ray)
{
  const auto pixel = [&](int p, int n) {
    if (frame.TexelCentresSpanViewport)
    {
      return n > 1 ? static_cast<double>(p) * n / (n - 1) : 0.5 * n;
    }
    return p + 0.5;
  };
  const double ndcX = 2.0 * pixel(i, frame.Width) / frame.Width - 1.0;
  const double ndcY = 2.0 * pixel(j, frame.Height) / frame.Height - 1.0;
  const double nearNDC[4] = { ndcX, ndcY, -1.0, 1.0 };
  const double farNDC[4] = { ndcX, ndcY, 1.0, 1.0 };
  double nearH[4], farH[4];
  Transform(frame.NDCToData, nearNDC, nearH);
  Transform(frame.NDCToData, farNDC, farH);
  if (nearH[3] == 0.0 || farH[3] == 0.0)
  {
    return false;
  }
  double length = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    ray.Origin[a] = nearH[a] / nearH[3];
    ray.Direction[a] = farH[a] / farH[3] - ray.Origin[a];
    length += ray.Direction[a] * ray.Direction[a];
  }
  length = std::sqrt(length);
  if (!(length > 0.0) || !std::isfinite(length))
  {
    return false;
  }
  double tEnter = 0.0, tExit = length;
  for (int a = 0; a < 3; ++a)
  {
    ray.Direction[a] /= length;
    const double lo = frame.Bounds[2 * a], hi = frame.Bounds[2 * a + 1];
    if (std::abs(ray.Direction[a]) < 1e-300)
    {
      if (ray.Origin[a] < lo || ray.Origin[a] > hi)
      {
        return false;
      }
      continue;
    }
    double t0 = (lo - ray.Origin[a]) / ray.Direction[a];
    double t1 = (hi - ray.Origin[a]) / ray.Direction[a];
    if (t0 > t1)
    {
      std::swap(t0, t1);
    }
    tEnter = std::max(tEnter, t0);
    tExit = std::min(tExit, t1);
  }
  if (!(tEnter <= tExit))
  {
    return false;
  }
  ray.Next = static_cast<std::int64_t>(std::ceil(tEnter / frame.Step));
  ray.Last = static_cast<std::int64_t>(std::floor(tExit / frame.Step));
  ray.RGBA[0] = ray.RGBA[1] = ray.RGBA[2] = ray.RGBA[3] = 0.0;
  return ray.Next <= ray.Last;
}

/** Phong shading (two-sided) of colour c with gradient g, viewer towards -dir. */
void ShadeSample(const Frame& frame, const double x[3], const double g[3], const double dir[3],
  double c[3])
{
  const double magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(magnitude > 1e-12) || !std::isfinite(magnitude))
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] = std::min(1.0, c[k] * (frame.Ambient + frame.Diffuse));
    }
    return;
  }
  double n[3] = { g[0] / magnitude, g[1] / magnitude, g[2] / magnitude };
  const double v[3] = { -dir[0], -dir[1], -dir[2] };
  if (vtkMath::Dot(n, v) < 0.0)
  {
    n[0] = -n[0];
    n[1] = -n[1];
    n[2] = -n[2];
  }
  double diffuse[3] = { 0.0, 0.0, 0.0 }, specular[3] = { 0.0, 0.0, 0.0 };
  for (const LightSource& light : frame.Lights)
  {
    double l[3];
    if (light.Positional)
    {
      for (int k = 0; k < 3; ++k)
      {
        l[k] = light.Vector[k] - x[k];
      }
      if (vtkMath::Normalize(l) == 0.0)
      {
        continue;
      }
    }
    else
    {
      l[0] = light.Vector[0];
      l[1] = light.Vector[1];
      l[2] = light.Vector[2];
    }
    const double nl = vtkMath::Dot(n, l);
    if (nl <= 0.0)
    {
      continue;
    }
    const double r[3] = { 2.0 * nl * n[0] - l[0], 2.0 * nl * n[1] - l[1], 2.0 * nl * n[2] - l[2] };
    const double rv = std::max(0.0, vtkMath::Dot(r, v));
    const double s = rv > 0.0 ? std::pow(rv, frame.SpecularPower) : 0.0;
    for (int k = 0; k < 3; ++k)
    {
      diffuse[k] += nl * light.Diffuse[k];
      specular[k] += s * light.Specular[k];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    const double shaded =
      c[k] * (frame.Ambient + frame.Diffuse * diffuse[k]) + frame.Specular * specular[k];
    c[k] = std::min(1.0, std::max(0.0, shaded));
  }
}

}

//------------------------------------------------------------------------------
struct vtkBCCRayCastMapper::Internals
{
  explicit Internals(vtkVolumeMapper* mapper)
    : Helper(mapper)
  {
  }

  vtkBCCVolumeMapperHelper Helper;
  // Releases the display helper's texture and program when the window
  // releases its resources, also while another mapper is on the volume (the
  // helper's program comes from the window's shader cache, which the window
  // empties).
  vtkNew<vtkBCCGraphicsReleaseHook> ReleaseHook;
  vtkSmartPointer<vtkBCCInterpolator> DefaultInterpolator; // of DefaultScheme
  int DefaultScheme = -1;
  vtkSmartPointer<vtkBCCInterpolator> GradientInterpolators[3];

  // What the active interpolator was initialized with.
  vtkDataObject* InitializedInput = nullptr;
  vtkMTimeType InitializedInputTime = 0;
  vtkBCCInterpolator* InitializedInterpolator = nullptr;
  vtkMTimeType InitializedInterpolatorTime = 0;
  std::string InitializedGradientKey; // what GradientInterpolators reconstruct
  vtkMTimeType InitializedGradientTime = 0;
  int FrameGradientSource = 0; // the resolved GradientSource of the frame being cast

  // The gradients estimated at the samples (GRADIENT_FROM_ESTIMATE).
  vtkSmartPointer<vtkDataArray> EstimatedGradient;
  vtkDataArray* EstimatedFrom = nullptr;
  int EstimatedMethod = -1;
  vtkMTimeType EstimatedTime = 0;

  // The input with the mapped scalars active (when they are not the active ones).
  vtkSmartPointer<vtkImageData> MappedInput;
  vtkImageData* MappedInputSource = nullptr;
  vtkDataArray* MappedScalars = nullptr;
  vtkMTimeType MappedInputTime = 0;

  /** `image`, or a shallow copy of it whose active point scalars are `scalars`. */
  vtkImageData* WithActiveScalars(vtkImageData* image, vtkDataArray* scalars)
  {
    if (!scalars || scalars == image->GetPointData()->GetScalars())
    {
      return image;
    }
    const vtkMTimeType time = std::max(image->GetMTime(), scalars->GetMTime());
    if (!this->MappedInput || this->MappedInputSource != image || this->MappedScalars != scalars ||
      this->MappedInputTime < time)
    {
      this->MappedInput.TakeReference(image->NewInstance());
      this->MappedInput->ShallowCopy(image);
      this->MappedInput->GetPointData()->SetScalars(scalars);
      this->MappedInputSource = image;
      this->MappedScalars = scalars;
      this->MappedInputTime = time;
    }
    return this->MappedInput;
  }

  // The progress of the frame being cast (vtkBCCVolumeMapperHelper::FrameProgress) and its
  // set-up stages.
  vtkBCCVolumeMapperHelper::FrameProgress* Progress = nullptr;
  int InterpolatorStage = -1, EstimateStage = -1, GradientStage = -1;

  /** Begins `stage` of the frame being cast; `source`'s progress, when given, is forwarded
   * into it until the returned tag is passed to EndForwarding. */
  unsigned long Begin(int stage, vtkObject* source = nullptr)
  {
    if (!this->Progress)
    {
      return 0;
    }
    this->Progress->Begin(stage);
    return source ? source->AddObserver(vtkCommand::ProgressEvent, this->Progress->GetForwarder())
                  : 0;
  }
  static void EndForwarding(vtkObject* source, unsigned long tag)
  {
    if (tag)
    {
      source->RemoveObserver(tag);
    }
  }

  std::vector<LightSource> Lights; // of the frame being cast, data coordinates
  std::vector<float> Image;
  std::vector<unsigned char> DisplayImage;
};

vtkStandardNewMacro(vtkBCCRayCastMapper);
vtkCxxSetObjectMacro(vtkBCCRayCastMapper, Interpolator, vtkBCCInterpolator);
vtkCxxSetObjectMacro(vtkBCCRayCastMapper, AnalyticField, vtkBCCAnalyticField);

//------------------------------------------------------------------------------
vtkBCCRayCastMapper::vtkBCCRayCastMapper()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
  , Interpolator(nullptr)
  , AnalyticField(nullptr)
  , SampleDistance(0.0)
  , EarlyRayTerminationThreshold(0.99)
  , GradientSource(GRADIENT_AUTOMATIC)
  , GradientMethod(vtkBCCGradientFilter::CENTRAL_DIFFERENCES_3)
  , GradientArrayName("Gradient")
  , Internal(new Internals(this))
  , DisplayHelper(vtkRayCastImageDisplayHelper::New())
{
  this->Internal->ReleaseHook->OnRelease = [this](vtkWindow* window) {
    this->DisplayHelper->ReleaseGraphicsResources(window);
  };
}

//------------------------------------------------------------------------------
vtkBCCRayCastMapper::~vtkBCCRayCastMapper()
{
  this->Internal->ReleaseHook->OnRelease = nullptr;
  this->SetInterpolator(nullptr);
  this->SetAnalyticField(nullptr);
  if (this->DisplayHelper)
  {
    this->DisplayHelper->Delete();
  }
  delete this->Internal;
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::SetScheme(int scheme)
{
  if (!vtkBCCInterpolatorFactory::GetSchemeName(scheme))
  {
    vtkErrorMacro("Unknown reconstruction scheme " << scheme << " (vtkBCCInterpolatorFactory "
                                                   << "numbers 0 to "
                                                   << vtkBCCInterpolatorFactory::NUMBER_OF_SCHEMES - 1
                                                   << ").");
    return;
  }
  if (scheme != this->Scheme)
  {
    this->Scheme = scheme;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkBCCRayCastMapper::SetSchemeByName(const char* name)
{
  const int scheme = vtkBCCInterpolatorFactory::GetSchemeFromName(name);
  if (scheme < 0)
  {
    vtkErrorMacro("Unknown reconstruction scheme '" << (name ? name : "(null)") << "'.");
    return false;
  }
  this->SetScheme(scheme);
  return true;
}

//------------------------------------------------------------------------------
const char* vtkBCCRayCastMapper::GetSchemeName()
{
  return vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::SetGradientArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->GradientArrayName)
  {
    this->GradientArrayName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double* vtkBCCRayCastMapper::GetBounds()
{
  return this->Internal->Helper.ComputeBounds(this->Bounds);
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::GetBounds(double bounds[6])
{
  std::copy_n(this->GetBounds(), 6, bounds);
}

//------------------------------------------------------------------------------
double vtkBCCRayCastMapper::GetEffectiveSampleDistance()
{
  if (this->SampleDistance > 0.0)
  {
    return this->SampleDistance;
  }
  auto* image = vtkImageData::SafeDownCast(this->GetInput());
  if (!image)
  {
    return 0.0;
  }
  const double t = vtkBCCVolumeMapperHelper::GetLattice(image).GetSmallestCubeEdge();
  return t > 0.0 && std::isfinite(t) ? 0.5 * t : 0.0;
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->DisplayHelper)
  {
    this->DisplayHelper->ReleaseGraphicsResources(window);
  }
}

namespace
{
/**
 * The geometry of the frame: sample bounds, step, and the inverse of the
 * camera's projection. False (after an error) when the step is unusable or
 * the projection singular.
 */
bool SetUpGeometry(vtkObject* self, vtkImageData* image, vtkMatrix4x4* dataToNDC, double step,
  Frame& frame)
{
  vtkBCCVolumeMapperHelper::GetSampleBounds(image, frame.Bounds);
  frame.Step = step;
  if (!(frame.Step > 0.0) || !std::isfinite(frame.Step))
  {
    vtkErrorWithObjectMacro(
      self, "The sample distance must be positive and finite (spacing or SampleDistance).");
    return false;
  }
  double extent2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double length = frame.Bounds[2 * a + 1] - frame.Bounds[2 * a];
    extent2 += length * length;
  }
  if (std::sqrt(extent2) / frame.Step > MaxSamplesPerRay)
  {
    vtkErrorWithObjectMacro(self, "Sample distance " << frame.Step << " would take more than "
                                                     << MaxSamplesPerRay << " samples per ray.");
    return false;
  }
  if (std::abs(dataToNDC->Determinant()) < 1e-300)
  {
    vtkErrorWithObjectMacro(self,
      "The camera's projection is singular (e.g. the view-up is parallel to the "
      "direction of projection).");
    return false;
  }
  vtkNew<vtkMatrix4x4> ndcToData;
  vtkMatrix4x4::Invert(dataToNDC, ndcToData);
  std::copy_n(&ndcToData->Element[0][0], 16, frame.NDCToData);
  for (double m : frame.NDCToData)
  {
    if (!std::isfinite(m))
    {
      vtkErrorWithObjectMacro(self, "The camera's projection is not invertible.");
      return false;
    }
  }
  return true;
}

/** The property's 2D transfer function as frame.Transfer2D; false (after an error) if malformed. */
bool SetUp2DTable(vtkObject* self, vtkImageData* table2D, Frame& frame)
{
  vtkDataArray* values = table2D->GetPointData()->GetScalars();
  int dims[3];
  table2D->GetDimensions(dims);
  if (!values || values->GetNumberOfComponents() != 4 || dims[2] != 1 || dims[0] < 1 ||
    dims[1] < 1 || !(table2D->GetSpacing()[0] > 0.0) || !(table2D->GetSpacing()[1] > 0.0))
  {
    vtkErrorWithObjectMacro(self,
      "The 2D transfer function must be a 2D image with 4-component scalars and "
      "positive spacing.");
    return false;
  }
  frame.Use2D = true;
  frame.Transfer2D.Size[0] = dims[0];
  frame.Transfer2D.Size[1] = dims[1];
  for (int a = 0; a < 2; ++a)
  {
    frame.Transfer2D.Origin[a] = table2D->GetOrigin()[a];
    frame.Transfer2D.Spacing[a] = table2D->GetSpacing()[a];
  }
  const vtkIdType n = values->GetNumberOfTuples();
  frame.Transfer2D.Values.resize(static_cast<size_t>(4 * n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    values->GetTuple(id, frame.Transfer2D.Values.data() + 4 * id);
  }
  return true;
}

/**
 * The classification and shading of the frame from component 0 of the
 * property (class doc). False (after an error) for a malformed 2D table.
 */
bool SetUpClassification(vtkObject* self, vtkVolumeProperty* property, Frame& frame)
{
  frame.Color = vtkBCCTransferFunctionTable::TabulateColourOverRange(property, 0, TableSize);
  frame.Opacity =
    vtkBCCTransferFunctionTable::TabulateOverRange(property->GetScalarOpacity(0), TableSize);
  vtkPiecewiseFunction* gradientOpacity = property->GetStoredGradientOpacity(0);
  frame.UseGradientOpacity = gradientOpacity && !property->GetDisableGradientOpacity(0);
  if (frame.UseGradientOpacity)
  {
    frame.GradientOpacity =
      vtkBCCTransferFunctionTable::TabulateOverRange(gradientOpacity, TableSize);
  }
  vtkImageData* table2D = property->GetTransferFunction2D(0);
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D && table2D &&
    !SetUp2DTable(self, table2D, frame))
  {
    return false;
  }
  frame.UnitDistance = property->GetScalarOpacityUnitDistance(0);
  frame.Shade = property->GetShade(0) != 0;
  frame.Ambient = property->GetAmbient(0);
  frame.Diffuse = property->GetDiffuse(0);
  frame.Specular = property->GetSpecular(0);
  frame.SpecularPower = property->GetSpecularPower(0);
  return true;
}

/**
 * Colour and opacity (before the distance correction) of a sample of
 * `value` and gradient magnitude `magnitude`.
 */
void ClassifySample(const Frame& frame, double value, double magnitude, double color[3],
  double& alpha)
{
  if (frame.Use2D)
  {
    double sample[4];
    frame.Transfer2D.Lookup(value, magnitude, sample);
    std::copy_n(sample, 3, color);
    alpha = sample[3];
    return;
  }
  frame.Color.Lookup(value, color);
  frame.Opacity.Lookup(value, &alpha);
  if (frame.UseGradientOpacity)
  {
    double scale;
    frame.GradientOpacity.Lookup(magnitude, &scale);
    alpha *= scale;
  }
}

/**
 * The field of a frame at batches of points: values everywhere, gradients
 * (when asked for) only where the sample can contribute: a finite value of
 * non-zero scalar opacity (every finite one under a 2D transfer function,
 * which looks the gradient up first); zero elsewhere. Gradients come from
 * the analytic field, the component interpolators of a gradient array or
 * estimate (GradientComponents non-null), or the interpolator's derivative.
 */
class FieldEvaluator
{
public:
  FieldEvaluator(const Frame& frame, vtkBCCAnalyticField* field, vtkBCCInterpolator* interpolator,
    vtkBCCInterpolator* const* gradientComponents)
    : FrameRef(frame)
    , Field(field)
    , Interpolator(interpolator)
    , GradientComponents(gradientComponents)
  {
  }

  void Evaluate(vtkIdType n, const double* xyz, double* values, double* gradients)
  {
    if (this->Field)
    {
      vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType p = begin; p < end; ++p)
        {
          values[p] = this->Field->Evaluate(xyz + 3 * p);
        }
      });
    }
    else
    {
      this->Interpolator->EvaluateBatch(n, xyz, values, nullptr);
    }
    if (gradients)
    {
      this->EvaluateGradients(n, xyz, values, gradients);
    }
  }

private:
  void EvaluateGradients(vtkIdType n, const double* xyz, const double* values, double* gradients)
  {
    std::vector<vtkIdType>& shaded = this->Shaded;
    shaded.clear();
    for (vtkIdType p = 0; p < n; ++p)
    {
      double alpha = 1.0;
      if (std::isfinite(values[p]) && !this->FrameRef.Use2D)
      {
        this->FrameRef.Opacity.Lookup(values[p], &alpha);
      }
      if (std::isfinite(values[p]) && alpha > 0.0)
      {
        shaded.push_back(p);
      }
    }
    const vtkIdType m = static_cast<vtkIdType>(shaded.size());
    std::fill(gradients, gradients + 3 * n, 0.0);
    this->XYZ.resize(static_cast<size_t>(3 * m));
    this->Gradients.resize(static_cast<size_t>(3 * m));
    this->Values.resize(static_cast<size_t>(m));
    for (vtkIdType q = 0; q < m; ++q)
    {
      std::copy_n(xyz + 3 * shaded[static_cast<size_t>(q)], 3, &this->XYZ[3 * q]);
    }
    if (this->Field)
    {
      vtkBCCSMPTools::For(0, m, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType q = begin; q < end; ++q)
        {
          this->Field->EvaluateGradient(&this->XYZ[3 * q], &this->Gradients[3 * q]);
        }
      });
    }
    else if (this->GradientComponents)
    {
      this->Component.resize(static_cast<size_t>(m));
      for (int c = 0; c < 3; ++c)
      {
        this->GradientComponents[c]->EvaluateBatch(m, this->XYZ.data(), this->Component.data());
        for (vtkIdType q = 0; q < m; ++q)
        {
          this->Gradients[3 * q + c] = this->Component[static_cast<size_t>(q)];
        }
      }
    }
    else
    {
      this->Interpolator->EvaluateBatch(
        m, this->XYZ.data(), this->Values.data(), this->Gradients.data());
    }
    for (vtkIdType q = 0; q < m; ++q)
    {
      std::copy_n(&this->Gradients[3 * q], 3, gradients + 3 * shaded[static_cast<size_t>(q)]);
    }
  }

  const Frame& FrameRef;
  vtkBCCAnalyticField* Field;
  vtkBCCInterpolator* Interpolator;
  vtkBCCInterpolator* const* GradientComponents;
  std::vector<vtkIdType> Shaded;
  std::vector<double> XYZ, Values, Gradients, Component;
};

/**
 * Casts batches of rays: sets up each pixel's ray, samples all active rays
 * in rounds of up to SamplesPerRound samples evaluated at once, classifies,
 * shades and composites them front to back, and retires the rays that leave
 * the volume or reach the termination opacity.
 */
class BatchCaster
{
public:
  BatchCaster(const Frame& frame, FieldEvaluator& field)
    : FrameRef(frame)
    , Field(field)
  {
  }

  /** Pixels first .. first + count - 1 (row-major) into rgba (4 floats each). */
  void Cast(vtkIdType first, vtkIdType count, float* rgba)
  {
    this->SetUpRays(first, count);
    while (!this->Active.empty())
    {
      this->GatherSamples();
      const bool needsGradient = this->FrameRef.NeedsGradient();
      this->Field.Evaluate(static_cast<vtkIdType>(this->Values.size()), this->XYZ.data(),
        this->Values.data(), needsGradient ? this->Gradients.data() : nullptr);
      this->CompositeSamples();
      this->Active.erase(std::remove_if(this->Active.begin(), this->Active.end(),
                           [&](vtkIdType r) {
                             const Ray& ray = this->Rays[static_cast<size_t>(r)];
                             return ray.Next > ray.Last;
                           }),
        this->Active.end());
    }
    vtkBCCSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const Ray& ray = this->Rays[static_cast<size_t>(r)];
        float* out = rgba + 4 * (first + r);
        for (int c = 0; c < 4; ++c)
        {
          out[c] = static_cast<float>(std::min(1.0, std::max(0.0, ray.RGBA[c])));
        }
      }
    });
  }

private:
  void SetUpRays(vtkIdType first, vtkIdType count)
  {
    const Frame& frame = this->FrameRef;
    this->Rays.resize(static_cast<size_t>(count));
    std::vector<char> hits(static_cast<size_t>(count));
    vtkBCCSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType r = begin; r < end; ++r)
      {
        const vtkIdType pixel = first + r;
        Ray& ray = this->Rays[static_cast<size_t>(r)];
        ray.RGBA[0] = ray.RGBA[1] = ray.RGBA[2] = ray.RGBA[3] = 0.0;
        hits[static_cast<size_t>(r)] = SetupRay(frame, static_cast<int>(pixel % frame.Width),
          static_cast<int>(pixel / frame.Width), ray);
      }
    });
    this->Active.clear();
    for (vtkIdType r = 0; r < count; ++r)
    {
      if (hits[static_cast<size_t>(r)])
      {
        this->Active.push_back(r);
      }
    }
  }

  /** The positions of the next samples of every active ray (Offsets, XYZ). */
  void GatherSamples()
  {
    const Frame& frame = this->FrameRef;
    const vtkIdType numberActive = static_cast<vtkIdType>(this->Active.size());
    this->Offsets.resize(this->Active.size() + 1);
    this->Offsets[0] = 0;
    for (size_t a = 0; a < this->Active.size(); ++a)
    {
      const Ray& ray = this->Rays[static_cast<size_t>(this->Active[a])];
      this->Offsets[a + 1] = this->Offsets[a] +
        static_cast<vtkIdType>(std::min<std::int64_t>(SamplesPerRound, ray.Last - ray.Next + 1));
    }
    const vtkIdType numberOfSamples = this->Offsets.back();
    this->XYZ.resize(static_cast<size_t>(3 * numberOfSamples));
    this->Values.resize(static_cast<size_t>(numberOfSamples));
    this->Gradients.resize(frame.NeedsGradient() ? static_cast<size_t>(3 * numberOfSamples) : 0);
    vtkBCCSMPTools::For(0, numberActive, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType a = begin; a < end; ++a)
      {
        const Ray& ray = this->Rays[static_cast<size_t>(this->Active[static_cast<size_t>(a)])];
        for (vtkIdType s = this->Offsets[a]; s < this->Offsets[a + 1]; ++s)
        {
          const double t = static_cast<double>(ray.Next + (s - this->Offsets[a])) * frame.Step;
          for (int c = 0; c < 3; ++c)
          {
            // Clamped into the sample bounds against rounding at the ends.
            this->XYZ[3 * s + c] = std::min(
              std::max(ray.Origin[c] + t * ray.Direction[c], frame.Bounds[2 * c]),
              frame.Bounds[2 * c + 1]);
          }
        }
      }
    });
  }

  /** Classifies, shades and composites the evaluated samples into their rays. */
  void CompositeSamples()
  {
    const Frame& frame = this->FrameRef;
    const bool needsGradient = frame.NeedsGradient();
    const vtkIdType numberActive = static_cast<vtkIdType>(this->Active.size());
    vtkBCCSMPTools::For(0, numberActive, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType a = begin; a < end; ++a)
      {
        Ray& ray = this->Rays[static_cast<size_t>(this->Active[static_cast<size_t>(a)])];
        for (vtkIdType s = this->Offsets[a]; s < this->Offsets[a + 1]; ++s)
        {
          ++ray.Next;
          const double value = this->Values[s];
          if (!std::isfinite(value))
          {
            continue;
          }
          double g[3] = { 0.0, 0.0, 0.0 };
          double magnitude = 0.0;
          if (needsGradient)
          {
            std::copy_n(&this->Gradients[3 * s], 3, g);
            magnitude = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
            if (!std::isfinite(magnitude))
            {
              g[0] = g[1] = g[2] = magnitude = 0.0;
            }
          }
          double color[3], alpha;
          ClassifySample(frame, value, magnitude, color, alpha);
          alpha = std::min(std::max(alpha, 0.0), 1.0);
          if (!(alpha > 0.0))
          {
            continue;
          }
          alpha = bcc::CorrectOpacity(alpha, frame.Step, frame.UnitDistance);
          if (frame.Shade)
          {
            ShadeSample(frame, &this->XYZ[3 * s], g, ray.Direction, color);
          }
          const double weight = (1.0 - ray.RGBA[3]) * alpha;
          ray.RGBA[0] += weight * color[0];
          ray.RGBA[1] += weight * color[1];
          ray.RGBA[2] += weight * color[2];
          ray.RGBA[3] += weight;
          if (ray.RGBA[3] >= frame.Termination)
          {
            ray.Next = ray.Last + 1;
            break;
          }
        }
      }
    });
  }

  const Frame& FrameRef;
  FieldEvaluator& Field;
  std::vector<Ray> Rays;
  std::vector<vtkIdType> Active, Offsets;
  std::vector<double> XYZ, Values, Gradients;
};
}

//------------------------------------------------------------------------------
// Everything shared by Render() and RenderToImage() once the input is
// prepared and the image size checked (positive): sets up the frame's
// geometry, classification and field, casts the rays in batches and writes
// premultiplied RGBA (4 floats per pixel, rows upwards).
// `scalars` are the mapper's scalars (reconstructed in place of the active
// ones), `dataToNDC` maps data coordinates to normalized device coordinates,
// `viewDirection` and the lights (Internal->Lights) are in data coordinates.
bool vtkBCCRayCastMapper::CastRays(vtkImageData* image, vtkDataArray* scalars,
  vtkVolumeProperty* property, vtkMatrix4x4* dataToNDC, const double viewDirection[3], int width,
  int height, bool texelCentresSpanViewport, float* rgba)
{
  if (!property)
  {
    vtkErrorMacro("The ray caster needs a vtkVolumeProperty.");
    return false;
  }
  Frame frame;
  frame.Width = width;
  frame.Height = height;
  frame.TexelCentresSpanViewport = texelCentresSpanViewport;
  frame.Termination = this->EarlyRayTerminationThreshold;
  frame.Lights = this->Internal->Lights;
  if (!SetUpGeometry(this, image, dataToNDC, this->GetEffectiveSampleDistance(), frame) ||
    !SetUpClassification(this, property, frame))
  {
    return false;
  }

  // The frame's progress: the set-ups that run (relative costs: an interpolator's
  // Initialize, the gradient estimate, the three gradient components' set-ups), then the
  // rays (every frame: the frame's work).
  vtkBCCVolumeMapperHelper::FrameProgress progress(this, nullptr);
  Internals& internal = *this->Internal;
  internal.Progress = &progress;
  const char* scheme =
    this->Interpolator ? this->Interpolator->GetSchemeName() : this->GetSchemeName();
  internal.InterpolatorStage = progress.AddStage(
    std::string("Initializing the ") + (scheme ? scheme : "") + " interpolator", 2.0);
  internal.EstimateStage = progress.AddStage("Estimating the gradients", 1.0);
  internal.GradientStage = progress.AddStage("Initializing the gradient interpolators", 3.0);
  const int casting = progress.AddStage("Casting rays", 4.0);
  struct ProgressEnd // ends the frame's progress on every return
  {
    Internals& In;
    ~ProgressEnd()
    {
      this->In.Progress->Finish();
      this->In.Progress = nullptr;
    }
  } progressEnd{ internal };

  vtkBCCInterpolator* interpolator = nullptr;
  if (!this->AnalyticField)
  {
    interpolator = this->PrepareInterpolator(
      this->Internal->WithActiveScalars(image, scalars), viewDirection, frame.NeedsGradient());
    if (!interpolator)
    {
      return false;
    }
  }
  const bool gradientFromSamples = !this->AnalyticField && frame.NeedsGradient() &&
    this->Internal->FrameGradientSource != GRADIENT_FROM_INTERPOLATOR;
  vtkBCCInterpolator* gradientComponents[3] = { this->Internal->GradientInterpolators[0],
    this->Internal->GradientInterpolators[1], this->Internal->GradientInterpolators[2] };
  FieldEvaluator field(
    frame, this->AnalyticField, interpolator, gradientFromSamples ? gradientComponents : nullptr);
  BatchCaster caster(frame, field);
  const vtkIdType numberOfRays = static_cast<vtkIdType>(width) * height;
  progress.Begin(casting);
  for (vtkIdType first = 0; first < numberOfRays; first += BatchRays)
  {
    caster.Cast(first, std::min(BatchRays, numberOfRays - first), rgba);
    progress.Report(static_cast<double>(std::min(first + BatchRays, numberOfRays)) / numberOfRays);
  }
  return true;
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCRayCastMapper::PrepareInterpolator(
  vtkImageData* image, const double viewDirection[3], bool needsGradient)
{
  Internals& internal = *this->Internal;
  const bool isBCC = vtkBCCVolumeMapperHelper::IsBCC(image);
  vtkBCCInterpolator* interpolator = this->Interpolator;
  if (!interpolator)
  {
    const int scheme = isBCC || !vtkBCCInterpolatorFactory::IsBCCScheme(this->Scheme)
      ? this->Scheme
      : static_cast<int>(vtkBCCInterpolatorFactory::CC_TRILINEAR);
    if (!internal.DefaultInterpolator || internal.DefaultScheme != scheme)
    {
      internal.DefaultInterpolator.TakeReference(vtkBCCInterpolatorFactory::New(scheme));
      internal.DefaultScheme = scheme;
    }
    interpolator = internal.DefaultInterpolator;
    if (!interpolator)
    {
      vtkErrorMacro("No interpolator for the scheme "
        << vtkBCCInterpolatorFactory::GetSchemeName(scheme) << " is available.");
      return nullptr;
    }
  }
  if (interpolator != internal.InitializedInterpolator || image != internal.InitializedInput ||
    image->GetMTime() > internal.InitializedInputTime ||
    interpolator->GetMTime() > internal.InitializedInterpolatorTime)
  {
    internal.InitializedInterpolator = nullptr;
    internal.InitializedGradientKey.clear();
    const unsigned long tag = internal.Begin(internal.InterpolatorStage, interpolator);
    const bool initialized = interpolator->Initialize(image);
    Internals::EndForwarding(interpolator, tag);
    if (!initialized)
    {
      vtkErrorMacro("The " << interpolator->GetSchemeName()
                           << " interpolator cannot reconstruct the input (see its error).");
      return nullptr;
    }
    internal.InitializedInterpolator = interpolator;
    internal.InitializedInput = image;
    internal.InitializedInputTime = image->GetMTime();
  }
  interpolator->SetViewDirection(viewDirection);
  internal.InitializedInterpolatorTime = interpolator->GetMTime();

  internal.FrameGradientSource = GRADIENT_FROM_INTERPOLATOR;
  if (!needsGradient)
  {
    return interpolator;
  }
  // The gradient array of the frame: the input's (FROM_ARRAY, or AUTOMATIC
  // when the input has it) or the estimate at the samples.
  vtkDataArray* given = image->GetPointData()->GetArray(this->GradientArrayName.c_str());
  const bool hasArray = given && given->GetNumberOfComponents() == 3 &&
    given->GetNumberOfTuples() == image->GetNumberOfPoints();
  int source = this->GradientSource;
  if (source == GRADIENT_AUTOMATIC)
  {
    const char* name = interpolator->GetSchemeName();
    const int scheme = name ? vtkBCCInterpolatorFactory::GetSchemeFromName(name) : -1;
    source = hasArray                                           ? GRADIENT_FROM_ARRAY
      : vtkBCCVolumeMapperHelper::HasContinuousGradient(scheme) ? GRADIENT_FROM_INTERPOLATOR
                                                                : GRADIENT_FROM_ESTIMATE;
  }
  internal.FrameGradientSource = source;
  if (source == GRADIENT_FROM_INTERPOLATOR)
  {
    return interpolator;
  }
  if (source == GRADIENT_FROM_ARRAY && !hasArray)
  {
    vtkErrorMacro("GRADIENT_FROM_ARRAY needs a 3-component point array named '"
      << this->GradientArrayName << "'.");
    return nullptr;
  }
  vtkDataArray* gradient = given;
  std::string key = "array:" + this->GradientArrayName;
  vtkMTimeType gradientTime = hasArray ? given->GetMTime() : 0;
  if (source == GRADIENT_FROM_ESTIMATE)
  {
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    const vtkMTimeType scalarsTime = std::max(image->GetMTime(), scalars->GetMTime());
    if (!internal.EstimatedGradient || internal.EstimatedFrom != scalars ||
      internal.EstimatedMethod != this->GradientMethod || internal.EstimatedTime < scalarsTime)
    {
      internal.Begin(internal.EstimateStage);
      internal.EstimatedGradient = vtkBCCVolumeMapperHelper::EstimateGradients(image, scalars,
        this->GradientMethod, internal.Progress ? internal.Progress->GetForwarder() : nullptr);
      if (!internal.EstimatedGradient)
      {
        vtkErrorMacro("Could not estimate gradients at the samples (see the gradient filter's error).");
        return nullptr;
      }
      internal.EstimatedFrom = scalars;
      internal.EstimatedMethod = this->GradientMethod;
      internal.EstimatedTime = scalarsTime;
      internal.EstimatedGradient->Modified();
    }
    gradient = internal.EstimatedGradient;
    key = "estimate:" + std::to_string(this->GradientMethod);
    gradientTime = gradient->GetMTime();
  }
  if (internal.InitializedGradientKey != key ||
    internal.InitializedGradientTime < internal.InitializedInterpolatorTime ||
    internal.InitializedGradientTime < gradientTime)
  {
    internal.InitializedGradientKey.clear();
    internal.Begin(internal.GradientStage);
    vtkNew<vtkImageData> gradientImage;
    gradientImage->ShallowCopy(image);
    gradientImage->GetPointData()->SetScalars(gradient);
    for (int c = 0; c < 3; ++c)
    {
      vtkSmartPointer<vtkBCCInterpolator>& component = internal.GradientInterpolators[c];
      component.TakeReference(vtkBCCInterpolatorFactory::NewLike(interpolator));
      component->SetOutOfDomainPolicy(interpolator->GetOutOfDomainPolicy());
      component->SetOutOfDomainValue(interpolator->GetOutOfDomainValue());
      component->SetComponent(c);
      // The three set-ups share the stage: each is a third of it.
      vtkNew<vtkCallbackCommand> third;
      std::pair<Internals*, int> thirdData(&internal, c);
      third->SetClientData(&thirdData);
      third->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
        auto* data = static_cast<std::pair<Internals*, int>*>(clientData);
        if (callData && data->first->Progress)
        {
          data->first->Progress->Report((data->second + *static_cast<double*>(callData)) / 3.0);
        }
      });
      component->AddObserver(vtkCommand::ProgressEvent, third);
      const bool initialized = component->Initialize(gradientImage);
      component->RemoveObserver(third);
      if (!initialized)
      {
        vtkErrorMacro("The " << interpolator->GetSchemeName()
                             << " interpolator cannot reconstruct the gradients.");
        return nullptr;
      }
    }
    internal.InitializedGradientKey = key;
    internal.InitializedGradientTime =
      std::max(internal.InitializedInterpolatorTime, std::max(gradientTime, gradient->GetMTime()));
  }
  for (int c = 0; c < 3; ++c)
  {
    internal.GradientInterpolators[c]->SetViewDirection(viewDirection);
  }
  return interpolator;
}

namespace
{
/** The camera's direction of projection in data coordinates. */
void ViewDirectionInData(vtkCamera* camera, vtkMatrix4x4* worldToData, double out[3])
{
  double dop[3];
  camera->GetDirectionOfProjection(dop);
  vtkBCCVolumeMapperHelper::TransformDirection(worldToData, dop, out);
}
}

//------------------------------------------------------------------------------
vtkImageData* vtkBCCRayCastMapper::RenderToImage(
  vtkCamera* camera, int width, int height, vtkVolumeProperty* property)
{
  if (!camera)
  {
    vtkErrorMacro("RenderToImage needs a camera.");
    return nullptr;
  }
  if (width <= 0 || height <= 0)
  {
    vtkErrorMacro("The image size must be positive, got " << width << " x " << height << ".");
    return nullptr;
  }
  vtkBCCVolumeMapperHelper::Input input;
  if (!this->Internal->Helper.PrepareInput(!this->AnalyticField, input))
  {
    return nullptr;
  }
  vtkNew<vtkMatrix4x4> identity;
  double viewDirection[3];
  ViewDirectionInData(camera, identity, viewDirection);
  this->Internal->Lights.assign(1, vtkBCCVolumeMapperHelper::Headlight(camera, identity));
  vtkMatrix4x4* dataToNDC = camera->GetCompositeProjectionTransformMatrix(
    static_cast<double>(width) / height, -1.0, 1.0);

  vtkNew<vtkFloatArray> rgba;
  rgba->SetName("RGBA");
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  if (!this->CastRays(input.Image, input.Scalars, property, dataToNDC, viewDirection, width, height, false,
        rgba->GetPointer(0)))
  {
    return nullptr;
  }
  vtkImageData* image = vtkImageData::New();
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(rgba);
  return image;
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  if (!renderer || !volume)
  {
    vtkErrorMacro("Render needs a renderer and a volume.");
    return;
  }
  if (!this->DisplayHelper)
  {
    vtkErrorMacro("No vtkRayCastImageDisplayHelper implementation is available to draw the image.");
    return;
  }
  vtkBCCVolumeMapperHelper::Input input;
  if (!this->Internal->Helper.PrepareInput(!this->AnalyticField, input))
  {
    return;
  }
  int width, height, x0, y0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  if (width <= 0 || height <= 0)
  {
    return;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkNew<vtkMatrix4x4> dataToNDC;
  vtkMatrix4x4::Multiply4x4(
    camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0),
    volume->GetMatrix(), dataToNDC);
  vtkNew<vtkMatrix4x4> worldToData;
  vtkMatrix4x4::Invert(volume->GetMatrix(), worldToData);

  double viewDirection[3];
  ViewDirectionInData(camera, worldToData, viewDirection);
  this->Internal->Lights = vtkBCCVolumeMapperHelper::CollectLights(renderer, worldToData);

  std::vector<float>& image = this->Internal->Image;
  image.resize(static_cast<size_t>(4) * width * height);
  if (!this->CastRays(input.Image, input.Scalars, volume->GetProperty(), dataToNDC, viewDirection, width, height,
        true, image.data()))
  {
    return;
  }
  std::vector<unsigned char>& display = this->Internal->DisplayImage;
  display.resize(image.size());
  std::transform(image.begin(), image.end(), display.begin(),
    [](float v) { return static_cast<unsigned char>(std::lround(255.0f * v)); });
  int size[2] = { width, height };
  int origin[2] = { 0, 0 };
  if (auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()))
  {
    this->Internal->ReleaseHook->Watch(glWindow);
    glWindow->MakeCurrent(); // the progress observers may have drawn elsewhere
  }
  this->DisplayHelper->SetPreMultipliedColors(1);
  // A requested depth outside (0, 1] draws the image at the depth of the volume's centre.
  this->DisplayHelper->RenderTexture(
    volume, renderer, size, size, size, origin, -1.0f, display.data());
}

//------------------------------------------------------------------------------
void vtkBCCRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << this->GetSchemeName() << "\n";
  os << indent << "Interpolator: "
     << (this->Interpolator ? this->Interpolator->GetSchemeName() : "(none: Scheme)") << "\n";
  os << indent << "AnalyticField: " << static_cast<void*>(this->AnalyticField) << "\n";
  os << indent << "SampleDistance: " << this->SampleDistance
     << (this->SampleDistance > 0.0 ? "\n" : " (automatic: T / 2)\n");
  os << indent << "EarlyRayTerminationThreshold: " << this->EarlyRayTerminationThreshold << "\n";
  const char* sources[] = { "interpolator", "array", "estimate", "automatic" };
  os << indent << "GradientSource: " << sources[this->GradientSource] << "\n";
  os << indent << "GradientMethod: " << this->GradientMethod << "\n";
  os << indent << "GradientArrayName: " << this->GradientArrayName << "\n";
  os << indent << "DisplayHelper: " << static_cast<void*>(this->DisplayHelper) << "\n";
}
