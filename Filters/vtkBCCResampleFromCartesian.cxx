#include "vtkBCCResampleFromCartesian.h"

#include "bccLattice.h"
#include "bccReconstructionCartesian.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCResampleFromCartesian);

namespace
{
// Prefilters, in place, all lines of one axis of an interleaved
// multi-component volume of coefficients C (float or double) into cubic
// B-spline coefficients with the point-symmetric boundary of
// bccReconstructionCartesian.h (the spline of vtkBCCCartesianInterpolator's
// cubic B-spline): each line is filtered in one double line buffer per thread.
template <typename C>
struct PrefilterLines
{
  C* Coefficients;
  int Components;
  vtkIdType Dims[3];
  int Axis;

  vtkIdType NumberOfLines() const
  {
    return this->Components * this->Dims[0] * this->Dims[1] * this->Dims[2] /
      this->Dims[this->Axis];
  }
  void operator()(vtkIdType first, vtkIdType last) const
  {
    const vtkIdType n = this->Dims[this->Axis];
    const vtkIdType strides[3] = { 1, this->Dims[0], this->Dims[0] * this->Dims[1] };
    const int u = this->Axis == 0 ? 1 : 0;
    const int v = this->Axis == 2 ? 1 : 2;
    const vtkIdType step = strides[this->Axis] * this->Components;
    std::vector<double> line(static_cast<size_t>(n)), scratch(static_cast<size_t>(n));
    const std::vector<double> factors = bcc::CubicBSplineFactors(n - 2);
    for (vtkIdType l = first; l < last; ++l)
    {
      const vtkIdType component = l % this->Components;
      const vtkIdType rest = l / this->Components;
      const vtkIdType iu = rest % this->Dims[u];
      const vtkIdType iv = rest / this->Dims[u];
      C* start =
        this->Coefficients + component + this->Components * (iu * strides[u] + iv * strides[v]);
      for (vtkIdType i = 0; i < n; ++i)
      {
        line[i] = static_cast<double>(start[i * step]);
      }
      bcc::PrefilterCubicBSplineLine(line.data(), 1, n, factors.data(), scratch.data());
      for (vtkIdType i = 0; i < n; ++i)
      {
        start[i * step] = static_cast<C>(line[i]);
      }
    }
  }
};

//------------------------------------------------------------------------------
// The continuous input index along an axis (0 at the input extent's first
// sample) of the physical coordinate x, for the input's origin, spacing and
// extent minimum along that axis.
inline double InputIndex(double x, double origin, double spacing, int extentMin)
{
  return (x - origin) / spacing - extentMin;
}

// The continuous input index u (0 .. n-1 inside the box) of an output
// coordinate, clamped into the box: outside (rounding only) -> the nearest
// face; NaN -> the minimum.
inline double ClampedInputIndex(double u, vtkIdType n)
{
  return u > 0.0 ? std::min(u, static_cast<double>(n - 1)) : 0.0;
}

// The cubic B-spline weights along one axis for a list of output
// coordinates: 4 input indices and weights each. Taps beyond the box read the
// coefficients' point-symmetric extension c[-m] = 2 c[0] - c[m] (likewise at
// n - 1), folded into the taps inside it, so the spline is the one
// bccReconstructionCartesian.h defines.
struct AxisStencil
{
  static constexpr int Taps = 4;
  std::vector<vtkIdType> Index;
  std::vector<double> Weight;
  vtkIdType MinIndex = 0;
  vtkIdType MaxIndex = 0;

  // u: continuous input indices (0 .. n-1 inside the box); n >= 1.
  void Build(vtkIdType n, const std::vector<double>& u)
  {
    this->Index.assign(u.size() * Taps, 0);
    this->Weight.assign(u.size() * Taps, 0.0);
    this->MinIndex = n - 1;
    this->MaxIndex = 0;
    for (size_t m = 0; m < u.size(); ++m)
    {
      const double position = ClampedInputIndex(u[m], n);
      // Cubic B-spline weights beta3(t + 1), beta3(t), beta3(t - 1),
      // beta3(t - 2) for the taps i0 - 1 .. i0 + 2.
      const vtkIdType i0 = static_cast<vtkIdType>(std::floor(position));
      const double t = position - static_cast<double>(i0);
      const double s = 1.0 - t;
      const double weights[Taps] = { s * s * s / 6.0, (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0,
        (1.0 + 3.0 * t + 3.0 * t * t - 3.0 * t * t * t) / 6.0, t * t * t / 6.0 };
      // Folded taps: at most 4 distinct indices, as every extension tap of a
      // non-zero weight lands on taps of the same stencil.
      int count = 0;
      vtkIdType* index = &this->Index[m * Taps];
      double* weight = &this->Weight[m * Taps];
      for (int a = 0; a < Taps; ++a)
      {
        if (weights[a] != 0.0)
        {
          this->Add(i0 - 1 + a, weights[a], n, index, weight, count);
        }
      }
      for (int a = count; a < Taps; ++a)
      {
        index[a] = index[0]; // weight 0: never read
      }
      for (int a = 0; a < Taps; ++a)
      {
        this->MinIndex = std::min(this->MinIndex, index[a]);
        this->MaxIndex = std::max(this->MaxIndex, index[a]);
      }
    }
  }

private:
  // Adds weight w of the extended coefficient c[i] to the taps.
  static void Add(vtkIdType i, double w, vtkIdType n, vtkIdType* index, double* weight, int& count)
  {
    if (n == 1)
    {
      i = 0; // one plane: the spline is constant along the axis
    }
    if (i < 0 || i > n - 1)
    {
      const vtkIdType edge = i < 0 ? 0 : n - 1;
      Add(edge, 2.0 * w, n, index, weight, count);
      Add(2 * edge - i, -w, n, index, weight, count);
      return;
    }
    for (int a = 0; a < count; ++a)
    {
      if (index[a] == i)
      {
        weight[a] += w;
        return;
      }
    }
    if (count < Taps)
    {
      index[count] = i;
      weight[count] = w;
      ++count;
    }
  }
};

// Interpolates rows (j, k) of the output extent from a separable stencil on
// the source values S (input samples or B-spline coefficients): the y/z taps
// first collapse the needed input rows into one line, then the x taps
// interpolate along it. Zero weights are skipped, so a non-finite source
// value reaches only the outputs that give it a non-zero weight.
template <typename S>
struct InterpolateRows
{
  const S* Source;
  int Components;
  vtkIdType InDims[3];
  const AxisStencil* X[2]; // by plane parity
  const AxisStencil* Y[2];
  const AxisStencil* Z;
  int OutExtent[6];
  const bcc::ConvertingWriter* Writer;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const int nc = this->Components;
    const vtkIdType nx = this->OutExtent[1] - this->OutExtent[0] + 1;
    const vtkIdType ny = this->OutExtent[3] - this->OutExtent[2] + 1;
    std::vector<double> line;
    std::vector<double> out(static_cast<size_t>(nx * nc));
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const vtkIdType j = row % ny;
      const vtkIdType kLocal = row / ny;
      const int parity = bcc::Parity(this->OutExtent[4] + kLocal);
      const AxisStencil& xs = *this->X[parity];
      const AxisStencil& ys = *this->Y[parity];
      const AxisStencil& zs = *this->Z;
      const vtkIdType lineLength = (xs.MaxIndex - xs.MinIndex + 1) * nc;
      line.assign(static_cast<size_t>(lineLength), 0.0);
      for (int c = 0; c < zs.Taps; ++c)
      {
        const double wz = zs.Weight[kLocal * zs.Taps + c];
        if (wz == 0.0)
        {
          continue;
        }
        for (int b = 0; b < ys.Taps; ++b)
        {
          const double w = wz * ys.Weight[j * ys.Taps + b];
          if (w == 0.0)
          {
            continue;
          }
          const vtkIdType iy = ys.Index[j * ys.Taps + b];
          const vtkIdType iz = zs.Index[kLocal * zs.Taps + c];
          const S* src =
            this->Source + ((iz * this->InDims[1] + iy) * this->InDims[0] + xs.MinIndex) * nc;
          for (vtkIdType m = 0; m < lineLength; ++m)
          {
            line[m] += w * static_cast<double>(src[m]);
          }
        }
      }
      for (vtkIdType i = 0; i < nx; ++i)
      {
        double* value = &out[i * nc];
        std::fill(value, value + nc, 0.0);
        for (int a = 0; a < xs.Taps; ++a)
        {
          const double wx = xs.Weight[i * xs.Taps + a];
          if (wx == 0.0)
          {
            continue;
          }
          const double* src = &line[(xs.Index[i * xs.Taps + a] - xs.MinIndex) * nc];
          for (int comp = 0; comp < nc; ++comp)
          {
            value[comp] += wx * src[comp];
          }
        }
      }
      this->Writer->Write(row * nx * nc, out.data(), nx * nc);
    }
  }
};

// Runs InterpolateRows over all output rows; progress from progressStart to 1.
template <typename S>
bool InterpolateWithProgress(vtkAlgorithm* algorithm, const S* source, int components,
  const vtkIdType inDims[3], const AxisStencil xStencil[2], const AxisStencil yStencil[2],
  const AxisStencil& zStencil, const int outExtent[6], const bcc::ConvertingWriter& writer,
  double progressStart)
{
  InterpolateRows<S> interpolate{ source, components, { inDims[0], inDims[1], inDims[2] },
    { &xStencil[0], &xStencil[1] }, { &yStencil[0], &yStencil[1] }, &zStencil, {}, &writer };
  std::copy(outExtent, outExtent + 6, interpolate.OutExtent);
  const vtkIdType rows = static_cast<vtkIdType>(std::max(0, outExtent[3] - outExtent[2] + 1)) *
    std::max(0, outExtent[5] - outExtent[4] + 1);
  return bcc::ParallelForWithProgress(algorithm, 0, rows, interpolate, progressStart, 1.0);
}

//------------------------------------------------------------------------------
// The trilinear path. Nothing of the volume's size is allocated: the x taps of
// one row of each plane parity are a table of the output's row length (made
// once, on the calling thread), the y and z taps are computed per row, and
// the values go through a small stack buffer into the output in its type
// (ConvertingWriter). All input types share one loop functor
// (LinearResampling), so the parallel-loop machinery is instantiated once;
// the per-type work is the LinearRows function it points to.

// The linear tap of a continuous input index along an axis of n >= 2 samples:
// the offset of the lower sample i0 (i0 + 1 < n, times the stride) and the
// weights of i0 and i0 + 1.
struct LinearTap
{
  vtkIdType Offset;
  double W[2];

  LinearTap() = default;
  LinearTap(double u, vtkIdType n, vtkIdType stride)
  {
    const double position = ClampedInputIndex(u, n);
    const vtkIdType i0 = std::min(static_cast<vtkIdType>(std::floor(position)), n - 2);
    const double t = position - static_cast<double>(i0);
    this->Offset = i0 * stride;
    this->W[0] = 1.0 - t;
    this->W[1] = t;
  }
};

struct LinearContext
{
  const void* Source;                  // Components interleaved values over InDims (AoS)
  const bcc::ConvertingWriter* Writer; // into the output over OutExtent
  int Components;
  vtkIdType InDims[3];
  int InExtentMin[3];
  double InOrigin[3];
  double InSpacing[3];
  int OutExtent[6];
  bcc::Geometry Geometry;     // the output's sample positions
  const LinearTap* XTaps[2];  // per plane parity, one per output column

  // The continuous input index of position x along `axis`.
  double InputIndexOf(int axis, double x) const
  {
    return InputIndex(x, this->InOrigin[axis], this->InSpacing[axis], this->InExtentMin[axis]);
  }
};

// Collects computed values and stores them, converted, at consecutive output
// value indices from `start`.
class BufferedOutput
{
public:
  BufferedOutput(const bcc::ConvertingWriter* writer, vtkIdType start)
    : Writer(writer)
    , Start(start)
  {
  }
  ~BufferedOutput() { this->Flush(); }
  void Push(double value)
  {
    this->Values[this->Count++] = value;
    if (this->Count == Size)
    {
      this->Flush();
    }
  }

private:
  void Flush()
  {
    this->Writer->Write(this->Start, this->Values, this->Count);
    this->Start += this->Count;
    this->Count = 0;
  }
  static constexpr int Size = 256;
  const bcc::ConvertingWriter* Writer;
  vtkIdType Start;
  int Count = 0;
  double Values[Size];
};

// One output row: up to four input rows `rows` of weights `weights` (the z
// and y taps, zero weights left out; Count of them, or `count` when Count is
// 0) collapsed at the two x taps of each output sample. The sum runs in the
// order z, y then x; zero x weights are skipped, so a non-finite input sample
// reaches only the outputs that give it a non-zero weight.
template <typename S, int Count>
void LinearRow(const S* const rows[4], const double weights[4], int count, const LinearTap* taps,
  vtkIdType nx, int nc, BufferedOutput& out)
{
  const int n = Count > 0 ? Count : count;
  for (vtkIdType i = 0; i < nx; ++i)
  {
    const LinearTap& tap = taps[i];
    for (int comp = 0; comp < nc; ++comp)
    {
      double value = 0.0;
      for (int a = 0; a < 2; ++a)
      {
        if (tap.W[a] != 0.0)
        {
          const vtkIdType offset = tap.Offset + a * nc + comp;
          double line = 0.0;
          for (int r = 0; r < n; ++r)
          {
            line += weights[r] * static_cast<double>(rows[r][offset]);
          }
          value += tap.W[a] * line;
        }
      }
      out.Push(value);
    }
  }
}

// Output rows [rowBegin, rowEnd) (row = j + ny k over the output extent) from
// input samples of type S.
template <typename S>
void LinearRows(const LinearContext& c, vtkIdType rowBegin, vtkIdType rowEnd)
{
  const S* source = static_cast<const S*>(c.Source);
  const int nc = c.Components;
  const vtkIdType nx = c.OutExtent[1] - c.OutExtent[0] + 1;
  const vtkIdType ny = c.OutExtent[3] - c.OutExtent[2] + 1;
  const vtkIdType rowStride = c.InDims[0] * nc;
  BufferedOutput out(c.Writer, rowBegin * nx * nc);
  for (vtkIdType row = rowBegin; row < rowEnd; ++row)
  {
    const vtkIdType j = c.OutExtent[2] + row % ny;
    const vtkIdType k = c.OutExtent[4] + row / ny;
    double x[3];
    c.Geometry.IndexToPosition(0, j, k, x);
    const LinearTap ty(c.InputIndexOf(1, x[1]), c.InDims[1], rowStride);
    const LinearTap tz(c.InputIndexOf(2, x[2]), c.InDims[2], rowStride * c.InDims[1]);
    const S* rows[4];
    double weights[4];
    int count = 0;
    for (int cz = 0; cz < 2; ++cz)
    {
      for (int by = 0; by < 2 && tz.W[cz] != 0.0; ++by)
      {
        const double w = tz.W[cz] * ty.W[by];
        if (w != 0.0)
        {
          rows[count] =
            source + tz.Offset + cz * rowStride * c.InDims[1] + ty.Offset + by * rowStride;
          weights[count++] = w;
        }
      }
    }
    const LinearTap* taps = c.XTaps[bcc::Parity(k)];
    switch (count)
    {
      case 4:
        LinearRow<S, 4>(rows, weights, count, taps, nx, nc, out);
        break;
      case 2:
        LinearRow<S, 2>(rows, weights, count, taps, nx, nc, out);
        break;
      case 1:
        LinearRow<S, 1>(rows, weights, count, taps, nx, nc, out);
        break;
      default: // 3: a product of weights that underflowed
        LinearRow<S, 0>(rows, weights, count, taps, nx, nc, out);
        break;
    }
  }
}

struct LinearResampling
{
  const LinearContext* Context;
  void (*Rows)(const LinearContext&, vtkIdType, vtkIdType);
  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    this->Rows(*this->Context, rowBegin, rowEnd);
  }
};

bool IsIdentity(vtkMatrix3x3* m)
{
  return !m || m->IsIdentity();
}

/**
 * Continuous input indices of the output coordinates, per axis (and per
 * plane parity for x and y), from the lattice core's sample positions, as
 * cubic B-spline stencils.
 */
void BuildAxisStencils(const double origin[3], const double spacing[3],
  const double* inOrigin, const double* inSpacing, const int inExtent[6],
  const vtkIdType inDims[3], const int outExtent[6], AxisStencil xStencil[2],
  AxisStencil yStencil[2], AxisStencil& zStencil)
{
  bcc::Geometry geometry;
  std::copy(origin, origin + 3, geometry.Origin);
  std::copy(spacing, spacing + 3, geometry.Spacing);
  auto inputIndex = [&](int axis, double x) {
    return InputIndex(x, inOrigin[axis], inSpacing[axis], inExtent[2 * axis]);
  };
  for (int parity = 0; parity < 2; ++parity)
  {
    std::vector<double> ux, uy;
    for (vtkIdType i = outExtent[0]; i <= outExtent[1]; ++i)
    {
      double x[3];
      geometry.IndexToPosition(i, 0, parity, x);
      ux.push_back(inputIndex(0, x[0]));
    }
    for (vtkIdType j = outExtent[2]; j <= outExtent[3]; ++j)
    {
      double x[3];
      geometry.IndexToPosition(0, j, parity, x);
      uy.push_back(inputIndex(1, x[1]));
    }
    xStencil[parity].Build(inDims[0], ux);
    yStencil[parity].Build(inDims[1], uy);
  }
  std::vector<double> uz;
  for (vtkIdType k = outExtent[4]; k <= outExtent[5]; ++k)
  {
    double x[3];
    geometry.IndexToPosition(0, 0, k, x);
    uz.push_back(inputIndex(2, x[2]));
  }
  zStencil.Build(inDims[2], uz);
}

/** Outcome of InterpolateScalars. */
enum class InterpolationResult
{
  Done,
  Aborted,
  Failed
};

template <typename T, typename C>
void CopyValues(const T* in, vtkIdType n, C* out)
{
  std::transform(in, in + n, out, [](T value) { return static_cast<C>(value); });
}

/**
 * The cubic B-spline path: one array of coefficients C of the input's size
 * (filled from the input, then prefiltered in place along x, y and z), then
 * the interpolation from it; nothing else of the input's size is allocated.
 */
template <typename C>
InterpolationResult InterpolateCubicBSpline(vtkAlgorithm* self, vtkDataArray* scalars, int nc,
  const vtkIdType inDims[3], const AxisStencil xStencil[2], const AxisStencil yStencil[2],
  const AxisStencil& zStencil, const int outExtent[6], const bcc::ConvertingWriter& writer)
{
  const vtkIdType inValues = inDims[0] * inDims[1] * inDims[2] * nc;
  std::vector<C> coefficients(static_cast<size_t>(inValues));
  if (scalars->HasStandardMemoryLayout())
  {
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(CopyValues(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)),
        inValues, coefficients.data()));
      default:
        vtkErrorWithObjectMacro(
          self, "Unsupported input scalar type " << scalars->GetDataTypeAsString() << ".");
        return InterpolationResult::Failed;
    }
  }
  else
  {
    // Other array implementations are read value by value (serially: not
    // every implementation's GetComponent is thread-safe).
    for (vtkIdType m = 0; m < inValues; ++m)
    {
      coefficients[m] = static_cast<C>(scalars->GetComponent(m / nc, static_cast<int>(m % nc)));
    }
  }
  bool completed = true;
  for (int axis = 0; axis < 3 && completed; ++axis)
  {
    PrefilterLines<C> prefilter{ coefficients.data(), nc, { inDims[0], inDims[1], inDims[2] },
      axis };
    completed = bcc::ParallelForWithProgress(
      self, 0, prefilter.NumberOfLines(), prefilter, 0.1 * axis, 0.1 * (axis + 1));
  }
  if (completed)
  {
    completed = InterpolateWithProgress(self, static_cast<const C*>(coefficients.data()), nc,
      inDims, xStencil, yStencil, zStencil, outExtent, writer, 0.3);
  }
  return completed ? InterpolationResult::Done : InterpolationResult::Aborted;
}

/**
 * The cubic B-spline resampling of `scalars` (nc components over inDims)
 * into `values` over outExtent, from coefficients of type `coefficientType`
 * (VTK_FLOAT or VTK_DOUBLE).
 */
InterpolationResult ResampleCubicBSpline(vtkAlgorithm* self, int coefficientType,
  vtkDataArray* scalars, int nc, const vtkIdType inDims[3], const double origin[3],
  const double spacing[3], const double* inOrigin, const double* inSpacing,
  const int inExtent[6], const int outExtent[6], vtkDataArray* values)
{
  AxisStencil xStencil[2], yStencil[2], zStencil;
  BuildAxisStencils(origin, spacing, inOrigin, inSpacing, inExtent, inDims, outExtent, xStencil,
    yStencil, zStencil);
  const bcc::ConvertingWriter writer(values);
  return coefficientType == VTK_FLOAT
    ? InterpolateCubicBSpline<float>(
        self, scalars, nc, inDims, xStencil, yStencil, zStencil, outExtent, writer)
    : InterpolateCubicBSpline<double>(
        self, scalars, nc, inDims, xStencil, yStencil, zStencil, outExtent, writer);
}

/**
 * The trilinear resampling of `scalars` (nc components over inDims) into
 * `values` (the input's type, float or double) over outExtent, from the
 * samples in place. Arrays in another layout than the standard (AoS) one are
 * copied first, into an AoS array of their own type.
 */
InterpolationResult ResampleTrilinear(vtkAlgorithm* self, vtkDataArray* scalars, int nc,
  const vtkIdType inDims[3], const double origin[3], const double spacing[3],
  const double* inOrigin, const double* inSpacing, const int inExtent[6], const int outExtent[6],
  vtkDataArray* values)
{
  vtkSmartPointer<vtkDataArray> source = scalars;
  if (!scalars->HasStandardMemoryLayout())
  {
    source = vtkSmartPointer<vtkDataArray>::Take(
      vtkDataArray::CreateDataArray(scalars->GetDataType()));
    source->DeepCopy(scalars);
  }
  const bcc::ConvertingWriter writer(values);
  LinearContext context{ source->GetVoidPointer(0), &writer, nc,
    { inDims[0], inDims[1], inDims[2] }, { inExtent[0], inExtent[2], inExtent[4] },
    { inOrigin[0], inOrigin[1], inOrigin[2] }, { inSpacing[0], inSpacing[1], inSpacing[2] }, {},
    {}, {} };
  std::copy(outExtent, outExtent + 6, context.OutExtent);
  std::copy(origin, origin + 3, context.Geometry.Origin);
  std::copy(spacing, spacing + 3, context.Geometry.Spacing);
  // The x taps of a row, per plane parity.
  const vtkIdType nx = std::max(0, outExtent[1] - outExtent[0] + 1);
  std::unique_ptr<LinearTap[]> xTaps(new LinearTap[2 * nx]);
  for (int parity = 0; parity < 2; ++parity)
  {
    for (vtkIdType i = 0; i < nx; ++i)
    {
      double x[3];
      context.Geometry.IndexToPosition(outExtent[0] + i, 0, parity, x);
      xTaps[parity * nx + i] = LinearTap(context.InputIndexOf(0, x[0]), inDims[0], nc);
    }
    context.XTaps[parity] = xTaps.get() + parity * nx;
  }
  LinearResampling resampling{ &context, nullptr };
  switch (source->GetDataType())
  {
    vtkTemplateMacro(resampling.Rows = &LinearRows<VTK_TT>);
    default:
      vtkErrorWithObjectMacro(
        self, "Unsupported input scalar type " << source->GetDataTypeAsString() << ".");
      return InterpolationResult::Failed;
  }
  const vtkIdType rows = static_cast<vtkIdType>(std::max(0, outExtent[3] - outExtent[2] + 1)) *
    std::max(0, outExtent[5] - outExtent[4] + 1);
  return bcc::ParallelForWithProgress(self, 0, rows, resampling) ? InterpolationResult::Done
                                                                  : InterpolationResult::Aborted;
}
}

//------------------------------------------------------------------------------
vtkBCCResampleFromCartesian::vtkBCCResampleFromCartesian()
{
  this->SpacingFactor = 1.4142135623730951;
  this->OutputDimensions[0] = 45;
  this->OutputDimensions[1] = 45;
  this->OutputDimensions[2] = 90;
}

//------------------------------------------------------------------------------
vtkBCCResampleFromCartesian::~vtkBCCResampleFromCartesian() = default;

//------------------------------------------------------------------------------
int vtkBCCResampleFromCartesian::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBCCResampleFromCartesian::ComputeOutputGeometry(const int inExtent[6],
  const double inOrigin[3], const double inSpacing[3], int dims[3], double origin[3],
  double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    if (inExtent[2 * a + 1] - inExtent[2 * a] < 1)
    {
      vtkErrorMacro("The input needs at least 2 samples along every axis; axis "
        << a << " has extent [" << inExtent[2 * a] << ", " << inExtent[2 * a + 1] << "].");
      return false;
    }
    if (!(inSpacing[a] > 0.0) || !std::isfinite(inSpacing[a]) || !std::isfinite(inOrigin[a]))
    {
      vtkErrorMacro("The input spacing must be positive and finite and the origin finite; axis "
        << a << " has spacing " << inSpacing[a] << " and origin " << inOrigin[a] << ".");
      return false;
    }
  }
  if (this->OutputScalarType != -1 && this->OutputScalarType != VTK_FLOAT &&
    this->OutputScalarType != VTK_DOUBLE)
  {
    vtkErrorMacro("OutputScalarType must be VTK_FLOAT, VTK_DOUBLE or -1 (input type), not "
      << this->OutputScalarType << ".");
    return false;
  }
  if (this->CoefficientScalarType != -1 && this->CoefficientScalarType != VTK_FLOAT &&
    this->CoefficientScalarType != VTK_DOUBLE)
  {
    vtkErrorMacro("CoefficientScalarType must be VTK_FLOAT, VTK_DOUBLE or -1 (automatic), not "
      << this->CoefficientScalarType << ".");
    return false;
  }
  double length[3];
  for (int a = 0; a < 3; ++a)
  {
    length[a] = (inExtent[2 * a + 1] - inExtent[2 * a]) * inSpacing[a];
    origin[a] = inOrigin[a] + inExtent[2 * a] * inSpacing[a];
  }
  double count[3];
  if (this->SizeMode == SPACING_FACTOR)
  {
    const double f = this->SpacingFactor;
    if (!(f > 0.0) || !std::isfinite(f))
    {
      vtkErrorMacro("SpacingFactor must be positive and finite, not " << f << ".");
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      spacing[a] = a < 2 ? f * inSpacing[a] : 0.5 * f * inSpacing[a];
      // A relative 1e-12 keeps exact fits (e.g. f = 1) from being lost to
      // rounding; the sample that may overshoot by rounding is clamped.
      const double ratio = length[a] / spacing[a] * (1.0 + 1e-12);
      count[a] = std::max(1.0, std::floor(a < 2 ? ratio - 0.5 : ratio) + 1.0);
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      count[a] = this->OutputDimensions[a];
      if (count[a] < 1)
      {
        vtkErrorMacro("OutputDimensions must be at least 1 per axis, not ("
          << this->OutputDimensions[0] << ", " << this->OutputDimensions[1] << ", "
          << this->OutputDimensions[2] << ").");
        return false;
      }
      if (count[a] == 1)
      {
        spacing[a] = length[a];
      }
      else
      {
        spacing[a] = length[a] / (a < 2 ? count[a] - 0.5 : count[a] - 1.0);
      }
    }
  }
  return this->StoreDimensions(count, dims);
}

//------------------------------------------------------------------------------
int vtkBCCResampleFromCartesian::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  if (!output)
  {
    vtkErrorMacro("No output image data.");
    return 0;
  }
  output->Initialize();
  if (!input)
  {
    vtkErrorMacro("No input image data.");
    return 0;
  }
  if (vtkBCCImageData::HasLatticeDescription(input))
  {
    vtkErrorMacro("The input is already a BCC volume; vtkBCCResampleFromCartesian resamples "
                  "Cartesian vtkImageData only.");
    return 0;
  }
  if (!IsIdentity(input->GetDirectionMatrix()))
  {
    vtkErrorMacro("The input has a non-identity direction matrix; only axis-aligned images "
                  "are supported (reorient it first, e.g. with vtkImageReslice).");
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The input has no active point scalars to resample.");
    return 0;
  }
  int inExtent[6];
  input->GetExtent(inExtent);
  int dims[3];
  double origin[3], spacing[3];
  if (!this->ComputeOutputGeometry(
        inExtent, input->GetOrigin(), input->GetSpacing(), dims, origin, spacing))
  {
    return 0;
  }
  const vtkIdType inDims[3] = { inExtent[1] - inExtent[0] + 1, inExtent[3] - inExtent[2] + 1,
    inExtent[5] - inExtent[4] + 1 };
  const int nc = scalars->GetNumberOfComponents();
  if (scalars->GetNumberOfTuples() != inDims[0] * inDims[1] * inDims[2] || nc < 1)
  {
    vtkErrorMacro("The input scalars have " << scalars->GetNumberOfTuples()
                                            << " tuples for an extent of "
                                            << inDims[0] * inDims[1] * inDims[2] << " samples.");
    return 0;
  }

  int outExtent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), outExtent);
  for (int a = 0; a < 3; ++a)
  {
    outExtent[2 * a] = std::max(outExtent[2 * a], 0);
    outExtent[2 * a + 1] = std::min(outExtent[2 * a + 1], dims[a] - 1);
  }
  output->SetExtent(outExtent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);
  const vtkIdType outDims[3] = { std::max(0, outExtent[1] - outExtent[0] + 1),
    std::max(0, outExtent[3] - outExtent[2] + 1), std::max(0, outExtent[5] - outExtent[4] + 1) };
  const vtkIdType rows = outDims[1] * outDims[2];

  const int outType =
    this->OutputScalarType == -1 ? scalars->GetDataType() : this->OutputScalarType;
  auto values = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(outType));
  values->SetName(scalars->GetName());
  values->SetNumberOfComponents(nc);
  // Up front: the output, and the work space of the input's size: the
  // B-spline coefficients (ComputeCoefficientType), or for the trilinear
  // method the copy (in its own type) of an input array in a non-standard
  // layout. The stencils are per axis (cubic) or none (trilinear).
  const int coefficientType = this->ComputeCoefficientType(scalars->GetDataType());
  const double outSamples = static_cast<double>(outDims[0] * rows);
  const double inValues = static_cast<double>(inDims[0] * inDims[1] * inDims[2] * nc);
  const double workBytes = this->Method == CUBIC_BSPLINE
    ? vtkDataArray::GetDataTypeSize(coefficientType)
    : (scalars->HasStandardMemoryLayout() ? 0 : scalars->GetDataTypeSize());
  const double bytes = outSamples * nc * values->GetDataTypeSize() + workBytes * inValues;
  if (!bcc::CheckMemoryBudget(this, bytes,
        std::string("Resampling to BCC (") +
          (this->Method == CUBIC_BSPLINE ? "cubic B-spline" : "trilinear") +
          ", output and work space)",
        this->Method == CUBIC_BSPLINE
          ? "use the trilinear method, fewer output samples or a smaller volume"
          : "use fewer output samples (a larger SpacingFactor) or a smaller volume",
        outSamples))
  {
    output->Initialize();
    return 0;
  }
  if (!bcc::AllocateTuples(this, values, outDims[0] * rows))
  {
    output->Initialize();
    return 0;
  }
  const double* inOrigin = input->GetOrigin();
  const double* inSpacing = input->GetSpacing();
  const InterpolationResult interpolated = this->Method == CUBIC_BSPLINE
    ? ResampleCubicBSpline(this, coefficientType, scalars, nc, inDims, origin, spacing, inOrigin,
        inSpacing, inExtent, outExtent, values)
    : ResampleTrilinear(
        this, scalars, nc, inDims, origin, spacing, inOrigin, inSpacing, inExtent, outExtent, values);
  if (interpolated == InterpolationResult::Failed)
  {
    return 0;
  }
  if (interpolated == InterpolationResult::Aborted)
  {
    output->Initialize();
    return 1;
  }
  output->GetPointData()->SetScalars(values);
  const int bccExtent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  const int gridDims[3] = { static_cast<int>(inDims[0]), static_cast<int>(inDims[1]),
    static_cast<int>(inDims[2]) };
  double gridOrigin[3];
  for (int a = 0; a < 3; ++a)
  {
    gridOrigin[a] = inOrigin[a] + inExtent[2 * a] * inSpacing[a];
  }
  vtkBCCResampleFromCartesian::AddCartesianGrid(
    output, bccExtent, origin, spacing, gridDims, gridOrigin, inSpacing);
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
constexpr int CartesianGridVersion = 1;
constexpr vtkIdType CartesianGridValues = 22;
}

//------------------------------------------------------------------------------
const char* vtkBCCResampleFromCartesian::GetCartesianGridArrayName()
{
  return vtkBCCImageData::GetCartesianGridArrayName();
}

//------------------------------------------------------------------------------
void vtkBCCResampleFromCartesian::AddCartesianGrid(vtkImageData* bcc, const int bccExtent[6],
  const double bccOrigin[3], const double bccSpacing[3], const int dims[3],
  const double origin[3], const double spacing[3])
{
  if (!bcc)
  {
    return;
  }
  auto record = vtkSmartPointer<vtkDoubleArray>::New();
  record->SetName(vtkBCCResampleFromCartesian::GetCartesianGridArrayName());
  record->SetNumberOfTuples(CartesianGridValues);
  double* v = record->GetPointer(0);
  v[0] = CartesianGridVersion;
  for (int a = 0; a < 3; ++a)
  {
    v[1 + a] = dims[a];
    v[4 + a] = origin[a];
    v[7 + a] = spacing[a];
    v[10 + 2 * a] = bccExtent[2 * a];
    v[11 + 2 * a] = bccExtent[2 * a + 1];
    v[16 + a] = bccOrigin[a];
    v[19 + a] = bccSpacing[a];
  }
  bcc->GetFieldData()->AddArray(record);
}

//------------------------------------------------------------------------------
bool vtkBCCResampleFromCartesian::GetCartesianGrid(
  vtkImageData* bcc, int dims[3], double origin[3], double spacing[3])
{
  if (!bcc)
  {
    return false;
  }
  std::string error;
  const int found = vtkBCCResampleFromCartesian::GetCartesianGrid(
    bcc, bcc->GetExtent(), bcc->GetOrigin(), bcc->GetSpacing(), dims, origin, spacing, &error);
  if (found < 0)
  {
    vtkErrorWithObjectMacro(bcc, << error);
  }
  return found > 0;
}

//------------------------------------------------------------------------------
int vtkBCCResampleFromCartesian::GetCartesianGrid(vtkDataObject* object, const int bccExtent[6],
  const double bccOrigin[3], const double bccSpacing[3], int dims[3], double origin[3],
  double spacing[3], std::string* error)
{
  vtkFieldData* fieldData = object ? object->GetFieldData() : nullptr;
  vtkAbstractArray* array =
    fieldData ? fieldData->GetAbstractArray(vtkBCCResampleFromCartesian::GetCartesianGridArrayName())
              : nullptr;
  if (!array)
  {
    return 0;
  }
  auto malformed = [&](const std::string& why) {
    if (error)
    {
      *error = std::string("The field-data array ") +
        vtkBCCResampleFromCartesian::GetCartesianGridArrayName() +
        " (the Cartesian grid a BCC volume was resampled from) is malformed: " + why +
        "; remove it or size the output explicitly.";
    }
    return -1;
  };
  auto* values = vtkDataArray::SafeDownCast(array);
  if (!values)
  {
    return malformed("it is not a numeric array");
  }
  if (values->GetNumberOfValues() != CartesianGridValues)
  {
    return malformed("it has " + std::to_string(values->GetNumberOfValues()) + " values, not " +
      std::to_string(CartesianGridValues));
  }
  double v[CartesianGridValues];
  for (vtkIdType m = 0; m < CartesianGridValues; ++m)
  {
    v[m] = values->GetComponent(m / values->GetNumberOfComponents(),
      static_cast<int>(m % values->GetNumberOfComponents()));
    if (!std::isfinite(v[m]))
    {
      return malformed("value " + std::to_string(m) + " is not finite");
    }
  }
  if (v[0] != CartesianGridVersion)
  {
    return malformed("its version is " + std::to_string(v[0]) + ", not " +
      std::to_string(CartesianGridVersion));
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(v[1 + a] >= 1.0 && v[1 + a] <= VTK_INT_MAX && v[1 + a] == std::floor(v[1 + a])))
    {
      return malformed("the dimensions must be integers from 1 to 2^31-1");
    }
    if (!(v[7 + a] > 0.0) || !(v[19 + a] > 0.0))
    {
      return malformed("the spacings must be positive");
    }
    for (int b = 0; b < 2; ++b)
    {
      const double e = v[10 + 2 * a + b];
      if (!(e >= VTK_INT_MIN && e <= VTK_INT_MAX && e == std::floor(e)))
      {
        return malformed("the BCC extent must be integers");
      }
    }
  }
  // The record applies to the volume it was made for only.
  for (int a = 0; a < 3; ++a)
  {
    const double tolerance = 1e-9 * v[19 + a];
    if (bccExtent[2 * a] != v[10 + 2 * a] || bccExtent[2 * a + 1] != v[11 + 2 * a] ||
      !(std::abs(bccSpacing[a] - v[19 + a]) <= tolerance) ||
      !(std::abs(bccOrigin[a] - v[16 + a]) <= tolerance))
    {
      return 0;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(v[1 + a]);
    origin[a] = v[4 + a];
    spacing[a] = v[7 + a];
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCResampleFromCartesian::ComputeCoefficientType(int inputScalarType) const
{
  if (this->CoefficientScalarType == VTK_FLOAT || this->CoefficientScalarType == VTK_DOUBLE)
  {
    return this->CoefficientScalarType;
  }
  const int t = inputScalarType;
  const bool floatHoldsInput = t == VTK_FLOAT || t == VTK_CHAR || t == VTK_SIGNED_CHAR ||
    t == VTK_UNSIGNED_CHAR || t == VTK_SHORT || t == VTK_UNSIGNED_SHORT;
  return floatHoldsInput && this->OutputScalarType != VTK_DOUBLE ? VTK_FLOAT : VTK_DOUBLE;
}

//------------------------------------------------------------------------------
void vtkBCCResampleFromCartesian::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == TRILINEAR ? "Trilinear" : "CubicBSpline") << "\n";
  os << indent << "CoefficientScalarType: " << this->CoefficientScalarType << "\n";
}
