#include "vtkBCCContourFilter.h"

#include "bccGradientEstimators.h"
#include "bccMarchingTetrahedra.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCMarchingTetrahedra.h"

#include "vtkCellArray.h"
#include "vtkContourValues.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <memory>
#include <vector>

vtkStandardNewMacro(vtkBCCContourFilter);

namespace
{
/** One component of a point array of type T, read as doubles: the Grid of
 * the gradient estimators, and with the samples' classes the Field of the
 * marching-tetrahedra engine. */
template <typename T>
struct TypedSamples
{
  const T* Data = nullptr;
  int Stride = 1;
  bcc::Extent Box;
  bcc::Geometry Lattice;
  const unsigned char* Classes = nullptr;

  int Class(bcc::Index pid, bcc::Index, bcc::Index) const { return this->Classes[pid]; }
  double Value(bcc::Index pid, bcc::Index, bcc::Index) const
  {
    return static_cast<double>(this->Data[this->Stride * pid]);
  }
  double AtSite(const bcc::Lattice3& L) const
  {
    return static_cast<double>(this->Data[this->Stride * this->Box.PointId(L)]);
  }
};

template <typename T>
using Estimator = void (*)(const TypedSamples<T>&, const bcc::Lattice3&, double[3]);

template <typename T>
Estimator<T> EstimatorOf(int method)
{
  switch (method)
  {
    case 1:
      return bcc::CentralDifferences2<TypedSamples<T>>;
    case 2:
      return bcc::CentralDifferences3<TypedSamples<T>>;
    case 3:
      return bcc::Sobel<TypedSamples<T>>;
    case 4:
      return bcc::AdaptiveGreyLevel<TypedSamples<T>>;
    default:
      return bcc::CentralDifferences1<TypedSamples<T>>;
  }
}

struct ContourSettings
{
  std::vector<double> Values;
  bool ComputeScalars = true;
  bool ComputeNormals = true;
  int NormalMethod = 0;
  bool DoublePoints = false;
  /** Places the vertices at the roots of this reconstruction along their
   * edges (nullptr: linear interpolation, the default). */
  vtkBCCInterpolator* Root = nullptr;
  /** With Root null: the vertices at the cubic Hermite roots (CubicHermiteRoot). */
  bool Hermite = false;
};

/** A cut edge: its ends' point ids, its owner's storage index and direction
 * (the arguments of the engine's point callback) and where it is cut. */
struct CutEdge
{
  bcc::Index A, B, I, J, K;
  int D;
  double T;
  double V0, V1; ///< the samples at the two ends
};

/** Iterations of the bracketed root search along a cut edge. */
constexpr int RootIterations = 3;

/** At most this many Newton steps find a cubic Hermite root, stopping when
 * a step is below HermiteTolerance (in t). */
constexpr int HermiteIterations = 8;
constexpr double HermiteTolerance = 1e-9;

/**
 * Moves the cut of every edge in `edges` to the root of `scheme` - iso on the
 * edge: the Illinois variant of regula falsi (Dowell and Jarratt, "A modified
 * regula falsi method for computing the root of an equation", BIT 11, 1971),
 * started at the linear cut and
 * kept inside the bracket, RootIterations evaluations of the scheme at all
 * points at once. An edge whose ends the scheme does not place on opposite
 * sides of iso (a non-interpolating scheme) keeps the linear cut. An
 * interpolating scheme's values at the ends are the samples; others are
 * evaluated there. False when aborted.
 */
bool RefineCuts(vtkAlgorithm* self, vtkBCCInterpolator* scheme, const bcc::Geometry& geometry,
  double iso, std::vector<CutEdge>& edges, double p0, double p1)
{
  const vtkIdType n = static_cast<vtkIdType>(edges.size());
  if (n == 0)
  {
    return true;
  }
  std::vector<double> ends(static_cast<size_t>(6 * n)), x(static_cast<size_t>(3 * n));
  std::vector<double> values(static_cast<size_t>(2 * n));
  // Bracket [lo, hi] in t with f - iso at both ends.
  std::vector<double> lo(static_cast<size_t>(n), 0.0), hi(static_cast<size_t>(n), 1.0);
  std::vector<double> flo(static_cast<size_t>(n)), fhi(static_cast<size_t>(n));
  std::vector<signed char> side(static_cast<size_t>(n), 0); // Illinois: last end kept
  auto at = [&](vtkIdType m, double t, double* out) {
    const double* e = ends.data() + 6 * m;
    for (int c = 0; c < 3; ++c)
    {
      out[c] = e[c] + t * (e[3 + c] - e[c]);
    }
  };
  vtkBCCSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType m = b; m < e; ++m)
    {
      const CutEdge& c = edges[static_cast<size_t>(m)];
      bcc::EdgePosition(geometry, c.I, c.J, c.K, c.D, 0.0, ends.data() + 6 * m);
      bcc::EdgePosition(geometry, c.I, c.J, c.K, c.D, 1.0, ends.data() + 6 * m + 3);
    }
  });
  if (self->GetAbortExecute())
  {
    return false;
  }
  const bool interpolating = scheme->GetIsInterpolating();
  if (!interpolating)
  {
    // The scheme at the ends (both at once: 2n positions).
    scheme->EvaluateBatch(2 * n, ends.data(), values.data());
  }
  vtkBCCSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType m = b; m < e; ++m)
    {
      const size_t u = static_cast<size_t>(m);
      flo[u] = (interpolating ? edges[u].V0 : values[2 * u]) - iso;
      fhi[u] = (interpolating ? edges[u].V1 : values[2 * u + 1]) - iso;
      if (!(flo[u] * fhi[u] < 0.0))
      {
        side[u] = 2; // not bracketed: keep the linear cut
      }
      at(m, edges[u].T, x.data() + 3 * m);
    }
  });
  for (int iteration = 0; iteration < RootIterations; ++iteration)
  {
    if (self->GetAbortExecute())
    {
      return false;
    }
    scheme->EvaluateBatch(n, x.data(), values.data());
    vtkBCCSMPTools::For(0, n, [&](vtkIdType b, vtkIdType e) {
      for (vtkIdType m = b; m < e; ++m)
      {
        const size_t u = static_cast<size_t>(m);
        if (side[u] == 2)
        {
          continue;
        }
        const double f = values[u] - iso;
        double& t = edges[u].T;
        if (!std::isfinite(f))
        {
          side[u] = 2;
          continue;
        }
        if (f == 0.0)
        {
          lo[u] = hi[u] = t;
          flo[u] = fhi[u] = 0.0;
        }
        else if ((f < 0.0) == (flo[u] < 0.0))
        {
          lo[u] = t;
          flo[u] = f;
          if (side[u] == -1)
          {
            fhi[u] *= 0.5;
          }
          side[u] = -1;
        }
        else
        {
          hi[u] = t;
          fhi[u] = f;
          if (side[u] == 1)
          {
            flo[u] *= 0.5;
          }
          side[u] = 1;
        }
        const double denominator = fhi[u] - flo[u];
        t = denominator != 0.0 ? lo[u] - flo[u] * (hi[u] - lo[u]) / denominator : lo[u];
        t = std::min(hi[u], std::max(lo[u], t));
        at(m, t, x.data() + 3 * m);
      }
    });
    self->UpdateProgress(p0 + (p1 - p0) * (iteration + 1) / RootIterations);
  }
  return true;
}

template <typename T>
TypedSamples<T> MakeSamples(const T* data, int components, int component, const bcc::Extent& extent,
  const bcc::Geometry& geometry)
{
  TypedSamples<T> samples;
  samples.Data = data + component;
  samples.Stride = components;
  samples.Box = extent;
  samples.Lattice = geometry;
  return samples;
}

/** Classifies row (j, k) of `samples` against `iso`: 1 at or above, 0 below, 2 NaN. */
template <typename T>
void ClassifyRow(const TypedSamples<T>& samples, unsigned char* classes, bcc::Index j, bcc::Index k,
  double iso)
{
  const bcc::Extent& extent = samples.Box;
  const bcc::Index start = extent.PointId(extent.Lo[0], j, k);
  const T* row = samples.Data + samples.Stride * start;
  unsigned char* cls = classes + start;
  const int stride = samples.Stride;
  for (bcc::Index i = 0, n = extent.Dimension(0); i < n; ++i)
  {
    const double value = static_cast<double>(row[stride * i]);
    cls[i] = value >= iso ? 1 : (value == value ? 0 : 2);
  }
}

/** The trim of a classified row `cls` of `extent`: its first and last class changes. */
void TrimClassifiedRow(const unsigned char* cls, const bcc::Extent& extent, bcc::RowTrim& t)
{
  const bcc::Index n = extent.Dimension(0);
  t.ClassLo = cls[0] == 1;
  t.ClassHi = cls[n - 1] == 1;
  bcc::Index first = 0;
  while (first < n && (cls[first] == 1) == t.ClassLo)
  {
    ++first;
  }
  t.Changes = first < n;
  if (!t.Changes)
  {
    t.Lo = extent.Hi[0] + 1;
    t.Hi = extent.Lo[0] - 1;
    return;
  }
  bcc::Index last = n - 1;
  while ((cls[last] == 1) == t.ClassHi)
  {
    --last;
  }
  t.Lo = extent.Lo[0] + first;
  t.Hi = extent.Lo[0] + last;
}

/**
 * Passes 1-4 for every contour value: classifies the samples into
 * `classes` (those of `field`), trims the rows and builds the plans; sums their points
 * and triangles. Returns false when aborted.
 */
template <typename T>
bool PlanContours(vtkAlgorithm* self, const ContourSettings& settings,
  const TypedSamples<T>& field, unsigned char* classes,
  std::vector<bcc::MarchingTetrahedraPlan>& plans,
  vtkIdType& numberOfPoints, vtkIdType& numberOfTriangles)
{
  const bcc::Extent& extent = field.Box;
  const int numberOfValues = static_cast<int>(settings.Values.size());
  for (int v = 0; v < numberOfValues; ++v)
  {
    const double iso = settings.Values[v];
    // Pass 1 classifies every sample once and trims its row.
    auto trim = [&](bcc::Index j, bcc::Index k, bcc::RowTrim& t) {
      ClassifyRow(field, classes, j, k, iso);
      TrimClassifiedRow(classes + extent.PointId(extent.Lo[0], j, k), extent, t);
    };
    const double p0 = 0.5 * v / numberOfValues, p1 = 0.5 * (v + 1) / numberOfValues;
    if (!plans[v].Build(self, extent, iso, field, trim, p0, p1))
    {
      return false;
    }
    numberOfPoints += plans[v].GetNumberOfPoints();
    numberOfTriangles += plans[v].GetNumberOfTriangles();
  }
  return true;
}

/**
 * Central differences 2 (bccGradientEstimators.h) at the sample of storage
 * index (i, j, k): read through point-id offsets where its 8 nearest
 * neighbours are in the box (the same sums as the general estimator, which
 * handles the others).
 */
template <typename T>
class NearestNeighbourGradient
{
public:
  explicit NearestNeighbourGradient(const TypedSamples<T>& samples)
    : Samples(samples)
  {
    const bcc::Extent& box = samples.Box;
    const bcc::Index nx = box.Dimension(0), nxy = nx * box.Dimension(1);
    for (int p = 0; p < 2; ++p)
    {
      for (int c = 0; c < 8; ++c)
      {
        // Neighbour (dx, dy, dz) of a site on a plane of parity p: storage
        // offset ((2p + dx - 1) / 2, (2p + dy - 1) / 2, dz) (bccLattice.h).
        const bcc::Index dx = (c & 1) ? 1 : -1, dy = (c & 2) ? 1 : -1, dz = (c & 4) ? 1 : -1;
        this->Offsets[p][c] = (2 * p + dx - 1) / 2 + nx * ((2 * p + dy - 1) / 2) + nxy * dz;
      }
    }
    bcc::SubLatticeSteps(samples.Lattice, this->H);
  }

  void operator()(bcc::Index i, bcc::Index j, bcc::Index k, double g[3]) const
  {
    const bcc::Extent& box = this->Samples.Box;
    if (i > box.Lo[0] && i < box.Hi[0] && j > box.Lo[1] && j < box.Hi[1] && k > box.Lo[2] &&
      k < box.Hi[2])
    {
      const bcc::Index pid = box.PointId(i, j, k);
      const bcc::Index* offsets = this->Offsets[bcc::Parity(k)];
      double f[8];
      for (int c = 0; c < 8; ++c)
      {
        f[c] = this->Samples.Value(pid + offsets[c], 0, 0);
      }
      bcc::CentralDifferences2Interior(f, this->H, g);
      return;
    }
    bcc::CentralDifferences2(this->Samples, bcc::IndexToLattice(i, j, k), g);
  }

private:
  const TypedSamples<T>& Samples;
  bcc::Index Offsets[2][8];
  double H[3];
};

/**
 * The root in [0, 1] of the cubic Hermite interpolant of an edge whose ends
 * have the values a = f0 - iso and b = f1 - iso (of opposite signs) and the
 * derivatives d0, d1 along it (per unit t), starting from t (the linear
 * cut). The derivatives are first limited as Fritsch and Carlson do
 * ("Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2),
 * 1980: the sign of the secant b - a, (d0, d1) / (b - a) inside the circle
 * of radius 3), so the cubic is monotone on the edge and its root unique;
 * then Newton's iteration kept inside the bracket (bisection where a step
 * leaves it). Without a bracket or with a non-finite derivative t is kept.
 */
double CubicHermiteRoot(double a, double b, double d0, double d1, double t)
{
  if (!(a * b < 0.0) || !std::isfinite(d0 + d1))
  {
    return t;
  }
  const double s = b - a;
  double alpha = std::max(0.0, d0 / s), beta = std::max(0.0, d1 / s);
  const double r2 = alpha * alpha + beta * beta;
  if (r2 > 9.0)
  {
    const double tau = 3.0 / std::sqrt(r2);
    alpha *= tau;
    beta *= tau;
  }
  d0 = alpha * s;
  d1 = beta * s;
  // p(t) = a + d0 t + c2 t^2 + c3 t^3, the Hermite form expanded.
  const double c2 = 3.0 * s - 2.0 * d0 - d1, c3 = d0 + d1 - 2.0 * s;
  double lo = 0.0, hi = 1.0;
  for (int iteration = 0; iteration < HermiteIterations; ++iteration)
  {
    const double p = a + t * (d0 + t * (c2 + t * c3));
    if (p == 0.0)
    {
      return t;
    }
    ((p < 0.0) == (a < 0.0) ? lo : hi) = t;
    const double slope = d0 + t * (2.0 * c2 + 3.0 * t * c3);
    // A step to the bracket's end that is t itself converged; one beyond
    // the bracket bisects.
    double next = slope != 0.0 ? t - p / slope : 0.5 * (lo + hi);
    if (!(next >= lo && next <= hi))
    {
      next = 0.5 * (lo + hi);
    }
    const bool converged = std::abs(next - t) <= HermiteTolerance;
    t = next;
    if (converged)
    {
      break;
    }
  }
  return t;
}

/**
 * The unit normal at the cut t of an edge whose ends have the gradient
 * estimates g0 and g1: minus their linear interpolation, normalized, into
 * `normal`. A gradient that read a NaN sample is left out (a zero normal
 * when both did).
 */
void CutNormal(const double g0[3], const double g1[3], double t, float* normal)
{
  const bool finite0 = std::isfinite(g0[0] + g0[1] + g0[2]);
  const bool finite1 = std::isfinite(g1[0] + g1[1] + g1[2]);
  double g[3];
  for (int c = 0; c < 3; ++c)
  {
    g[c] = finite0 && finite1 ? g0[c] + t * (g1[c] - g0[c])
                              : (finite0 ? g0[c] : (finite1 ? g1[c] : 0.0));
  }
  const double length = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  const double s = length > 0.0 ? -1.0 / length : 0.0;
  for (int c = 0; c < 3; ++c)
  {
    normal[c] = static_cast<float>(s * g[c]);
  }
}

/** Puts points, triangles, point data and field data (without the lattice) into `output`. */
void AssembleContour(vtkBCCImageData* bccInput, bcc::OutputCoordinates& coordinates,
  vtkIdTypeArray* offsets, vtkIdTypeArray* connectivity, vtkPointData* outPD,
  vtkDataArray* scalars, vtkFloatArray* normals, vtkPolyData* output)
{
  bcc::SetTriangleOutput(output, coordinates, offsets, connectivity, outPD);
  if (scalars)
  {
    output->GetPointData()->SetScalars(scalars);
  }
  if (normals)
  {
    output->GetPointData()->SetNormals(normals);
  }
  vtkNew<vtkFieldData> fieldData;
  if (bccInput->GetFieldData())
  {
    fieldData->ShallowCopy(bccInput->GetFieldData());
  }
  fieldData->RemoveArray(vtkBCCImageData::GetLatticeArrayName());
  output->SetFieldData(fieldData);
}

/**
 * Writes output point `id`, the cut of lattice edge (a, b) from storage
 * index (i, j, k) along edge direction d at parameter t (the linear cut or a
 * root scheme's): its position (moved to the edge's cubic Hermite root with
 * Settings.Hermite), normal, scalar and interpolated point data.
 */
template <typename T>
struct CutPointWriter
{
  const ContourSettings& Settings;
  const TypedSamples<T>& Samples;
  const bcc::Geometry& Lattice;
  const Estimator<T> Gradient;
  const NearestNeighbourGradient<T>& HermiteGradient;
  const double Iso;
  bcc::OutputCoordinates& Coordinates;
  float* Normals; // null without ComputeNormals
  const bcc::ConvertingWriter& ScalarWriter;
  bcc::EdgeAttributeInterpolator& Attributes;

  void operator()(bcc::Index id, bcc::Index a, bcc::Index b, bcc::Index i, bcc::Index j,
    bcc::Index k, int d, double t) const
  {
    const auto off = bcc::EdgeEndStorageOffset(d, bcc::Parity(k));
    const bcc::Index i1 = i + off[0], j1 = j + off[1], k1 = k + off[2];
    double x0[3], x1[3];
    this->Lattice.IndexToPosition(i, j, k, x0);
    this->Lattice.IndexToPosition(i1, j1, k1, x1);
    // Gradients at the two ends: those of the Hermite cut, reused for the
    // normals when NormalMethod is the same estimator (CENTRAL_DIFFERENCES_2).
    double h0[3], h1[3];
    if (this->Settings.Hermite)
    {
      this->HermiteGradient(i, j, k, h0);
      this->HermiteGradient(i1, j1, k1, h1);
      double d0 = 0.0, d1 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        d0 += h0[c] * (x1[c] - x0[c]);
        d1 += h1[c] * (x1[c] - x0[c]);
      }
      t = CubicHermiteRoot(this->Samples.Value(a, 0, 0) - this->Iso,
        this->Samples.Value(b, 0, 0) - this->Iso, d0, d1, t);
    }
    double x[3];
    for (int c = 0; c < 3; ++c)
    {
      x[c] = x0[c] + t * (x1[c] - x0[c]);
    }
    this->Coordinates.Set(id, x);
    if (this->Normals)
    {
      if (!this->Settings.Hermite || this->Settings.NormalMethod != 1)
      {
        this->Gradient(this->Samples, bcc::IndexToLattice(i, j, k), h0);
        this->Gradient(this->Samples, bcc::IndexToLattice(i1, j1, k1), h1);
      }
      CutNormal(h0, h1, t, this->Normals + 3 * id);
    }
    if (this->Settings.ComputeScalars)
    {
      this->ScalarWriter.Write(id, &this->Iso, 1);
    }
    this->Attributes.Interpolate(id, a, b, t);
  }
};

/** The contour of `samples` (a component of `array`) into `output`: 1 done
 * (or aborted, empty output), 0 failed. */
template <typename T>
int RunContour(vtkAlgorithm* self, const ContourSettings& settings, vtkBCCImageData* bccInput,
  vtkDataArray* array, const TypedSamples<T>& samples, vtkPolyData* output)
{
  const bcc::Extent& extent = samples.Box;
  const bcc::Geometry& geometry = samples.Lattice;
  // Passes 1-4 for every contour value.
  const int numberOfValues = static_cast<int>(settings.Values.size());
  std::vector<bcc::MarchingTetrahedraPlan> plans(static_cast<size_t>(numberOfValues));
  std::unique_ptr<unsigned char[]> classes(new unsigned char[static_cast<size_t>(
    numberOfValues > 0 ? extent.NumberOfSamples() : 0)]);
  TypedSamples<T> field = samples;
  field.Classes = classes.get();
  vtkIdType numberOfPoints = 0, numberOfTriangles = 0;
  if (!PlanContours(self, settings, field, classes.get(), plans, numberOfPoints, numberOfTriangles))
  {
    output->Initialize();
    return 1;
  }

  // Output arrays, allocated once.
  bcc::OutputCoordinates coordinates;
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkSmartPointer<vtkDataArray> scalars = vtkSmartPointer<vtkDataArray>::Take(array->NewInstance());
  scalars->SetName(array->GetName());
  if (!coordinates.Allocate(self, settings.DoublePoints, numberOfPoints) ||
    !bcc::AllocateTuples(self, offsets, numberOfTriangles + 1) ||
    !bcc::AllocateTuples(self, connectivity, 3 * numberOfTriangles) ||
    (settings.ComputeNormals && !bcc::AllocateTuples(self, normals, numberOfPoints)) ||
    (settings.ComputeScalars && !bcc::AllocateTuples(self, scalars, numberOfPoints)))
  {
    output->Initialize();
    return 0;
  }
  vtkNew<vtkPointData> outPD;
  bcc::EdgeAttributeInterpolator attributes;
  if (!attributes.Initialize(self, bccInput->GetPointData(), outPD, numberOfPoints, array))
  {
    output->Initialize();
    return 0;
  }

  // Pass 5.
  const Estimator<T> gradient = EstimatorOf<T>(settings.NormalMethod);
  const NearestNeighbourGradient<T> hermiteGradient(samples);
  float* n = settings.ComputeNormals ? normals->GetPointer(0) : nullptr;
  const bcc::ConvertingWriter scalarWriter(scalars);
  const bool computeScalars = settings.ComputeScalars;
  vtkIdType pointBase = 0, triangleBase = 0;
  for (int v = 0; v < numberOfValues; ++v)
  {
    const double iso = settings.Values[v];
    const CutPointWriter<T> write{ settings, samples, geometry, gradient, hermiteGradient, iso,
      coordinates, n, scalarWriter, attributes };
    // With a root scheme the cuts are recorded, refined, then written.
    std::vector<CutEdge> cuts(settings.Root ? static_cast<size_t>(plans[v].GetNumberOfPoints()) : 0);
    auto point = [&](bcc::Index out, bcc::Index a, bcc::Index b, bcc::Index i, bcc::Index j,
                   bcc::Index k, int d, double t) {
      if (settings.Root)
      {
        cuts[static_cast<size_t>(out)] =
          CutEdge{ a, b, i, j, k, d, t, samples.Value(a, 0, 0), samples.Value(b, 0, 0) };
      }
      else
      {
        write(pointBase + out, a, b, i, j, k, d, t);
      }
    };
    const double p0 = 0.5 + 0.5 * v / numberOfValues, p1 = 0.5 + 0.5 * (v + 1) / numberOfValues;
    const double pGenerate = settings.Root ? p0 + 0.3 * (p1 - p0) : p1;
    if (numberOfValues > 1)
    {
      // The classes of the last value built are in place; reclassify.
      vtkBCCSMPTools::For(extent.Lo[2], extent.Hi[2] + 1, [&](vtkIdType k0, vtkIdType k1) {
        for (bcc::Index k = k0; k < k1; ++k)
        {
          for (bcc::Index j = extent.Lo[1]; j <= extent.Hi[1]; ++j)
          {
            ClassifyRow(samples, classes.get(), j, k, iso);
          }
        }
      });
    }
    if (!plans[v].Generate(self, field, point, connectivity->GetPointer(0) + 3 * triangleBase,
          pointBase, true, p0, pGenerate))
    {
      output->Initialize();
      return 1;
    }
    if (settings.Root)
    {
      if (!RefineCuts(self, settings.Root, geometry, iso, cuts, pGenerate, p0 + 0.9 * (p1 - p0)) ||
        !bcc::ParallelForWithProgress(
          self, 0, static_cast<vtkIdType>(cuts.size()),
          [&](vtkIdType begin, vtkIdType end) {
            for (vtkIdType m = begin; m < end; ++m)
            {
              const CutEdge& c = cuts[static_cast<size_t>(m)];
              write(pointBase + m, c.A, c.B, c.I, c.J, c.K, c.D, c.T);
            }
          },
          p0 + 0.9 * (p1 - p0), p1, 2))
      {
        output->Initialize();
        return 1;
      }
    }
    pointBase += plans[v].GetNumberOfPoints();
    triangleBase += plans[v].GetNumberOfTriangles();
    plans[v] = bcc::MarchingTetrahedraPlan(); // release the plan's buffers
  }
  bcc::FillTriangleOffsets(offsets->GetPointer(0), numberOfTriangles);

  AssembleContour(bccInput, coordinates, offsets, connectivity, outPD,
    computeScalars ? scalars.Get() : nullptr, settings.ComputeNormals ? normals.Get() : nullptr,
    output);
  self->UpdateProgress(1.0);
  return 1;
}

}

//------------------------------------------------------------------------------
vtkBCCContourFilter::vtkBCCContourFilter()
  : ContourValues(vtkContourValues::New())
  , Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkBCCContourFilter::~vtkBCCContourFilter()
{
  this->ContourValues->Delete();
}

//------------------------------------------------------------------------------
void vtkBCCContourFilter::SetValue(int i, double value)
{
  this->ContourValues->SetValue(i, value);
}
double vtkBCCContourFilter::GetValue(int i)
{
  return this->ContourValues->GetValue(i);
}
double* vtkBCCContourFilter::GetValues()
{
  return this->ContourValues->GetValues();
}
void vtkBCCContourFilter::GetValues(double* contourValues)
{
  this->ContourValues->GetValues(contourValues);
}
void vtkBCCContourFilter::SetNumberOfContours(int number)
{
  this->ContourValues->SetNumberOfContours(number);
}
vtkIdType vtkBCCContourFilter::GetNumberOfContours()
{
  return this->ContourValues->GetNumberOfContours();
}
void vtkBCCContourFilter::GenerateValues(int numContours, double range[2])
{
  this->ContourValues->GenerateValues(numContours, range);
}
void vtkBCCContourFilter::GenerateValues(int numContours, double rangeStart, double rangeEnd)
{
  this->ContourValues->GenerateValues(numContours, rangeStart, rangeEnd);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCContourFilter::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->ContourValues->GetMTime());
}

//------------------------------------------------------------------------------
int vtkBCCContourFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCContourFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  vtkSmartPointer<vtkBCCImageData> bccInput = bcc::GetBCCInput(this, input,
    "Contour Cartesian data with vtkContourFilter, or resample it with "
    "vtkBCCResampleFromCartesian first.");
  if (!bccInput)
  {
    return 0;
  }
  bcc::Geometry geometry;
  bcc::Extent extent;
  bccInput->GetLatticeGeometry(geometry);
  bccInput->GetLatticeExtent(extent);
  const vtkIdType numberOfSamples = extent.NumberOfSamples();

  vtkDataArray* array = this->GetInputArrayToProcess(0, bccInput);
  if (!array)
  {
    vtkErrorMacro("No point array to contour: set the input array to process to a point array "
                  "of the input (the active scalars by default, and the input has none).");
    return 0;
  }
  if (array->GetNumberOfTuples() != numberOfSamples ||
    bccInput->GetPointData()->GetAbstractArray(array->GetName()) != array)
  {
    vtkErrorMacro("The array to contour ('" << (array->GetName() ? array->GetName() : "")
                                            << "') is not a point array with one tuple per "
                                               "sample ("
                                            << numberOfSamples << ").");
    return 0;
  }
  if (this->ArrayComponent >= array->GetNumberOfComponents())
  {
    vtkErrorMacro("ArrayComponent " << this->ArrayComponent << " is out of range: the array '"
                                    << (array->GetName() ? array->GetName() : "") << "' has "
                                    << array->GetNumberOfComponents() << " component(s).");
    return 0;
  }

  vtkSmartPointer<vtkDataArray> source = array;
  if (!array->HasStandardMemoryLayout())
  {
    source = vtkSmartPointer<vtkDoubleArray>::New();
    source->DeepCopy(array);
  }
  ContourSettings settings;
  for (vtkIdType v = 0; v < this->ContourValues->GetNumberOfContours(); ++v)
  {
    settings.Values.push_back(this->ContourValues->GetValue(static_cast<int>(v)));
  }
  settings.ComputeScalars = this->ComputeScalars != 0;
  settings.ComputeNormals = this->ComputeNormals != 0;
  settings.NormalMethod = this->NormalMethod;
  settings.DoublePoints = this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION;
  settings.Hermite = this->VertexPlacement == CUBIC_HERMITE &&
    this->Scheme == vtkBCCInterpolatorFactory::BARYCENTRIC;
  if (this->Scheme != vtkBCCInterpolatorFactory::BARYCENTRIC)
  {
    if (!vtkBCCInterpolatorFactory::IsBCCScheme(this->Scheme))
    {
      const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
      vtkErrorMacro("Scheme " << this->Scheme << " (" << (name ? name : "unknown")
                              << ") is not a BCC reconstruction scheme.");
      return 0;
    }
    settings.Root = this->GetRootScheme(bccInput, array);
    if (!settings.Root)
    {
      return 0;
    }
  }
  else
  {
    this->ReleaseRootScheme();
  }
  int status = -1;
  switch (source->GetDataType())
  {
    vtkTemplateMacro(status = RunContour(this, settings, bccInput, array,
                       MakeSamples(static_cast<const VTK_TT*>(source->GetVoidPointer(0)),
                         source->GetNumberOfComponents(), this->ArrayComponent, extent, geometry),
                       output));
  }
  if (status < 0)
  {
    vtkErrorMacro("The array to contour has an unsupported type ("
      << array->GetDataTypeAsString() << ").");
    return 0;
  }
  return status;
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCContourFilter::GetRootScheme(vtkBCCImageData* input, vtkDataArray* array)
{
  // The set-up is kept while the scheme, the component, the array and the
  // lattice are those it was made for.
  RootSchemeKey key;
  key.Scheme = this->Scheme;
  key.Component = this->ArrayComponent;
  key.Array = array;
  key.ArrayTime = array->GetMTime();
  input->GetOrigin(key.Origin);
  input->GetSpacing(key.Spacing);
  input->GetExtent(key.Extent);
  if (this->Root && key == this->RootKey)
  {
    return this->Root;
  }
  this->ReleaseRootScheme();
  // The contoured array as the active scalars of a shallow copy.
  vtkNew<vtkBCCImageData> volume;
  volume->ShallowCopy(input);
  volume->GetPointData()->SetScalars(array);
  vtkSmartPointer<vtkBCCInterpolator> root =
    vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(this->Scheme));
  if (!root)
  {
    vtkErrorMacro("Cannot create the interpolator of scheme " << this->Scheme << ".");
    return nullptr;
  }
  root->SetComponent(this->ArrayComponent);
  if (!root->Initialize(volume))
  {
    vtkErrorMacro("The scheme " << vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme)
                                << " cannot reconstruct the array '"
                                << (array->GetName() ? array->GetName() : "") << "'.");
    return nullptr;
  }
  this->Root = root;
  this->RootKey = key;
  return this->Root;
}

//------------------------------------------------------------------------------
void vtkBCCContourFilter::ReleaseRootScheme()
{
  this->Root = nullptr;
  this->RootKey = RootSchemeKey();
}

//------------------------------------------------------------------------------
void vtkBCCContourFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->ContourValues->PrintSelf(os, indent.GetNextIndent());
  os << indent << "ComputeScalars: " << this->ComputeScalars << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
  os << indent << "NormalMethod: " << this->NormalMethod << "\n";
  os << indent << "ArrayComponent: " << this->ArrayComponent << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "VertexPlacement: " << this->GetVertexPlacementAsString() << "\n";
}

//------------------------------------------------------------------------------
const char* vtkBCCContourFilter::GetVertexPlacementAsString()
{
  return this->VertexPlacement == CUBIC_HERMITE ? "CubicHermite" : "LinearCut";
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCContourFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}
