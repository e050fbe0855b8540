#include "vtkBCCResampleToCartesian.h"

#include "bccLattice.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCResampleFromCartesian.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkBCCResampleToCartesian);

namespace
{
// The Delaunay tetrahedron of the box that contains L, with barycentric
// weights and point ids; false when L is outside every tetrahedron of the box.
bool TetrahedronInBox(
  const bcc::Extent& box, const double L[3], const double centre[3], vtkIdType ids[4], double w[4])
{
  auto inBox = [&box](const bcc::Tetrahedron& t) {
    for (int n = 0; n < 4; ++n)
    {
      if (!box.Contains(t.Vertex(n)))
      {
        return false;
      }
    }
    return true;
  };
  bcc::Tetrahedron t = bcc::LocateTetrahedron(L);
  if (!inBox(t))
  {
    // On a face shared with a tetrahedron of the box, LocateTetrahedron's
    // tie-breaking may pick the outer one: retry a hair towards the centre
    // and accept the result when it still contains L.
    double nudged[3];
    for (int a = 0; a < 3; ++a)
    {
      nudged[a] = L[a] + 1e-9 * (centre[a] > L[a] ? 1.0 : (centre[a] < L[a] ? -1.0 : 0.0));
    }
    t = bcc::LocateTetrahedron(nudged);
    if (!inBox(t))
    {
      return false;
    }
    t.Barycentric(L, w);
    if (std::min(std::min(w[0], w[1]), std::min(w[2], w[3])) < -1e-8)
    {
      return false;
    }
  }
  else
  {
    t.Barycentric(L, w);
  }
  for (int n = 0; n < 4; ++n)
  {
    ids[n] = box.PointId(t.Vertex(n));
  }
  return true;
}

// For L outside every tetrahedron of the box (the jagged boundary layer and
// beyond the sample bounds): a tetrahedron of the box that holds L clamped
// one doubled unit inside the box (two or three units where that point is
// still outside, near edges and corners), with L's (extrapolating)
// barycentric weights; false when there is none (boxes thinner than seven
// units).
bool BoundaryTetrahedron(const bcc::Extent& box, const double L[3], vtkIdType ids[4], double w[4])
{
  for (int margin = 1; margin <= 3; ++margin)
  {
    double inside[3];
    for (int a = 0; a < 3; ++a)
    {
      const double lo = static_cast<double>(box.LatticeLo(a)) + margin;
      const double hi = static_cast<double>(box.LatticeHi(a)) - margin;
      if (!(lo < hi))
      {
        return false;
      }
      inside[a] = std::min(std::max(L[a], lo), hi);
    }
    const bcc::Tetrahedron t = bcc::LocateTetrahedron(inside);
    bool contained = true;
    for (int n = 0; n < 4 && contained; ++n)
    {
      contained = box.Contains(t.Vertex(n));
    }
    if (contained)
    {
      for (int n = 0; n < 4; ++n)
      {
        ids[n] = box.PointId(t.Vertex(n));
      }
      t.Barycentric(L, w);
      return true;
    }
  }
  return false;
}

// Fills rows (j, k) of the Cartesian output from the BCC samples T.
template <typename T>
struct ResampleRows
{
  const T* Samples;
  int Components;
  bcc::Geometry Geometry;
  bcc::Extent Box;
  double Centre[3]; // lattice coordinates of the box centre
  bool Barycentric;
  double Origin[3];
  double Spacing[3];
  int OutExtent[6];
  const bcc::ConvertingWriter* Writer;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const int nc = this->Components;
    const vtkIdType nx = this->OutExtent[1] - this->OutExtent[0] + 1;
    const vtkIdType ny = this->OutExtent[3] - this->OutExtent[2] + 1;
    std::vector<double> out(static_cast<size_t>(nx * nc));
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const vtkIdType j = this->OutExtent[2] + row % ny;
      const vtkIdType k = this->OutExtent[4] + row / ny;
      for (vtkIdType i = 0; i < nx; ++i)
      {
        const double x[3] = { this->Origin[0] + (this->OutExtent[0] + i) * this->Spacing[0],
          this->Origin[1] + j * this->Spacing[1], this->Origin[2] + k * this->Spacing[2] };
        double L[3];
        this->Geometry.PositionToLattice(x, L);
        double* value = &out[i * nc];
        vtkIdType ids[4];
        double w[4];
        bool inside = false;
        bool extrapolated = false;
        if (this->Barycentric)
        {
          inside = TetrahedronInBox(this->Box, L, this->Centre, ids, w);
          extrapolated = !inside && BoundaryTetrahedron(this->Box, L, ids, w);
        }
        if (extrapolated)
        {
          // Linear extrapolation from a tetrahedron inside (over up to
          // about two lattice spacings): exact on linear fields.
          for (int c = 0; c < nc; ++c)
          {
            double sum = 0.0;
            for (int n = 0; n < 4; ++n)
            {
              sum += w[n] * static_cast<double>(this->Samples[ids[n] * nc + c]);
            }
            value[c] = sum;
          }
        }
        else if (inside)
        {
          std::fill(value, value + nc, 0.0);
          for (int n = 0; n < 4; ++n)
          {
            if (w[n] == 0.0)
            {
              continue;
            }
            const T* sample = this->Samples + ids[n] * nc;
            for (int c = 0; c < nc; ++c)
            {
              value[c] += w[n] * static_cast<double>(sample[c]);
            }
          }
        }
        else
        {
          bcc::Lattice3 site;
          bcc::NearestSampleInExtent(this->Geometry, this->Box, L, site);
          const T* sample = this->Samples + this->Box.PointId(site) * nc;
          for (int c = 0; c < nc; ++c)
          {
            value[c] = static_cast<double>(sample[c]);
          }
        }
      }
      this->Writer->Write(row * nx * nc, out.data(), nx * nc);
    }
  }
};

template <typename T>
bool ResampleWithProgress(vtkAlgorithm* algorithm, ResampleRows<T>& resample)
{
  const vtkIdType rows =
    static_cast<vtkIdType>(std::max(0, resample.OutExtent[3] - resample.OutExtent[2] + 1)) *
    std::max(0, resample.OutExtent[5] - resample.OutExtent[4] + 1);
  return bcc::ParallelForWithProgress(algorithm, 0, rows, resample);
}

template <typename T>
bool Resample(vtkAlgorithm* algorithm, const T* samples, int components,
  const bcc::Geometry& geometry, const bcc::Extent& box, bool barycentric,
  const double origin[3], const double spacing[3], const int outExtent[6],
  const bcc::ConvertingWriter& writer)
{
  ResampleRows<T> resample{ samples, components, geometry, box, {}, barycentric, {}, {}, {},
    &writer };
  for (int a = 0; a < 3; ++a)
  {
    resample.Centre[a] = 0.5 * (box.LatticeLo(a) + box.LatticeHi(a));
    resample.Origin[a] = origin[a];
    resample.Spacing[a] = spacing[a];
  }
  std::copy(outExtent, outExtent + 6, resample.OutExtent);
  return ResampleWithProgress(algorithm, resample);
}
}

//------------------------------------------------------------------------------
vtkBCCResampleToCartesian::vtkBCCResampleToCartesian()
{
  this->SizeMode = SOURCE_GRID;
  this->SpacingFactor = 0.70710678118654752;
  this->OutputDimensions[0] = 64;
  this->OutputDimensions[1] = 64;
  this->OutputDimensions[2] = 64;
}

//------------------------------------------------------------------------------
void vtkBCCResampleToCartesian::SetInterpolator(vtkBCCInterpolator* interpolator)
{
  if (this->Interpolator != interpolator)
  {
    this->Interpolator = interpolator;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCResampleToCartesian::GetInterpolator()
{
  return this->Interpolator;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCResampleToCartesian::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Interpolator)
  {
    time = std::max(time, this->Interpolator->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
bool vtkBCCResampleToCartesian::ResampleWithScheme(vtkBCCImageData* input,
  const double origin[3], const double spacing[3], const int outExtent[6], vtkDataArray* values)
{
  const int components = values->GetNumberOfComponents();
  vtkSmartPointer<vtkBCCInterpolator> interpolator = this->Interpolator;
  if (!interpolator)
  {
    interpolator =
      vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(this->Scheme));
    if (!interpolator)
    {
      vtkErrorMacro("Cannot create the reconstruction scheme " << this->Scheme << ".");
      return false;
    }
  }
  if (!interpolator->GetRequiresBCC())
  {
    vtkErrorMacro("The scheme '" << interpolator->GetSchemeName()
                                 << "' reconstructs Cartesian volumes; the input is BCC.");
    return false;
  }
  vtkIdType dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = std::max(0, outExtent[2 * a + 1] - outExtent[2 * a] + 1);
  }
  const vtkIdType n = dims[0] * dims[1] * dims[2];
  std::vector<double> result(static_cast<size_t>(n * components));
  const vtkIdType block = std::max<vtkIdType>(1024, (n + 9) / 10);
  std::vector<double> xyz, reconstructed;
  const int userComponent = interpolator->GetComponent();
  bool completed = true;
  for (int c = 0; c < components && completed; ++c)
  {
    interpolator->SetComponent(c);
    bool initialized;
    {
      // Per component: the set-up (a prefilter can take long) is the first
      // half of its share of the progress, the evaluation the second.
      const bcc::ProgressForwarder forward(
        this, interpolator, static_cast<double>(c) / components, (c + 0.5) / components);
      initialized = interpolator->Initialize(input);
    }
    if (!initialized)
    {
      interpolator->SetComponent(userComponent);
      vtkErrorMacro("The scheme '" << interpolator->GetSchemeName()
                                   << "' cannot reconstruct the input (see the previous error).");
      return false;
    }
    for (vtkIdType begin = 0; begin < n; begin += block)
    {
      if (this->GetAbortExecute())
      {
        completed = false;
        break;
      }
      const vtkIdType count = std::min(block, n - begin);
      xyz.resize(static_cast<size_t>(3 * count));
      reconstructed.resize(static_cast<size_t>(count));
      for (vtkIdType m = 0; m < count; ++m)
      {
        const vtkIdType id = begin + m;
        const vtkIdType index[3] = { id % dims[0], (id / dims[0]) % dims[1],
          id / (dims[0] * dims[1]) };
        for (int a = 0; a < 3; ++a)
        {
          xyz[3 * m + a] = origin[a] + (outExtent[2 * a] + index[a]) * spacing[a];
        }
      }
      interpolator->EvaluateBatch(count, xyz.data(), reconstructed.data());
      for (vtkIdType m = 0; m < count; ++m)
      {
        result[static_cast<size_t>((begin + m) * components + c)] = reconstructed[m];
      }
      this->UpdateProgress((c + 0.5 + 0.5 * static_cast<double>(begin + count) / n) / components);
    }
  }
  interpolator->SetComponent(userComponent);
  if (completed)
  {
    bcc::ConvertingWriter(values).Write(0, result.data(), n * components);
  }
  return completed;
}

//------------------------------------------------------------------------------
vtkBCCResampleToCartesian::~vtkBCCResampleToCartesian() = default;

//------------------------------------------------------------------------------
bool vtkBCCResampleToCartesian::FindSourceGrid(
  vtkDataObject* input, const int extent[6], const double origin[3], const double spacing[3])
{
  this->HasSourceGrid = false;
  if (this->SizeMode != SOURCE_GRID)
  {
    return true;
  }
  std::string error;
  const int found = vtkBCCResampleFromCartesian::GetCartesianGrid(input, extent, origin, spacing,
    this->SourceGridDimensions, this->SourceGridOrigin, this->SourceGridSpacing, &error);
  if (found < 0)
  {
    vtkErrorMacro(<< error);
    return false;
  }
  this->HasSourceGrid = found > 0;
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCResampleToCartesian::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->HasSourceGrid = false;
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  if (this->SizeMode == SOURCE_GRID && inInfo &&
    inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    // The record is field data: bring the input up to date first (the whole
    // volume as one piece, which RequestUpdateExtent() asks for anyway).
    int wholeExtent[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
    int port = 0;
    vtkAlgorithm* producer = this->GetInputAlgorithm(0, 0, port);
    auto* executive = producer
      ? vtkStreamingDemandDrivenPipeline::SafeDownCast(producer->GetExecutive())
      : nullptr;
    if (executive)
    {
      bcc::RequestInputExtent(inInfo, wholeExtent);
      executive->Update(port);
    }
    double origin[3] = { 0.0, 0.0, 0.0 }, spacing[3] = { 1.0, 1.0, 1.0 };
    if (inInfo->Has(vtkDataObject::ORIGIN()))
    {
      inInfo->Get(vtkDataObject::ORIGIN(), origin);
    }
    if (inInfo->Has(vtkDataObject::SPACING()))
    {
      inInfo->Get(vtkDataObject::SPACING(), spacing);
    }
    if (!this->FindSourceGrid(vtkDataObject::GetData(inInfo), wholeExtent, origin, spacing))
    {
      if (auto* output = vtkImageData::GetData(outputVector))
      {
        output->Initialize();
      }
      return 0;
    }
  }
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
bool vtkBCCResampleToCartesian::OutputIsBCC(int)
{
  return false;
}

//------------------------------------------------------------------------------
int vtkBCCResampleToCartesian::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBCCResampleToCartesian::ComputeOutputGeometry(const int inExtent[6],
  const double inOrigin[3], const double inSpacing[3], int dims[3], double origin[3],
  double spacing[3])
{
  bcc::Geometry geometry;
  for (int a = 0; a < 3; ++a)
  {
    if (inExtent[2 * a + 1] < inExtent[2 * a])
    {
      vtkErrorMacro("The input is empty (extent [" << inExtent[2 * a] << ", "
                                                   << inExtent[2 * a + 1] << "] on axis " << a
                                                   << ").");
      return false;
    }
    if (!(inSpacing[a] > 0.0) || !std::isfinite(inSpacing[a]) || !std::isfinite(inOrigin[a]))
    {
      vtkErrorMacro("The input spacing must be positive and finite and the origin finite; axis "
        << a << " has spacing " << inSpacing[a] << " and origin " << inOrigin[a] << ".");
      return false;
    }
    geometry.Origin[a] = inOrigin[a];
    geometry.Spacing[a] = inSpacing[a];
  }
  if (this->OutputScalarType != -1 && this->OutputScalarType != VTK_FLOAT &&
    this->OutputScalarType != VTK_DOUBLE)
  {
    vtkErrorMacro("OutputScalarType must be VTK_FLOAT, VTK_DOUBLE or -1 (input type), not "
      << this->OutputScalarType << ".");
    return false;
  }
  this->UsedSourceGrid = this->SizeMode == SOURCE_GRID && this->HasSourceGrid;
  if (this->UsedSourceGrid)
  {
    std::copy(this->SourceGridOrigin, this->SourceGridOrigin + 3, origin);
    std::copy(this->SourceGridSpacing, this->SourceGridSpacing + 3, spacing);
    const double count[3] = { static_cast<double>(this->SourceGridDimensions[0]),
      static_cast<double>(this->SourceGridDimensions[1]),
      static_cast<double>(this->SourceGridDimensions[2]) };
    return this->StoreDimensions(count, dims);
  }
  double bounds[6];
  bcc::Extent::FromInts(inExtent).Bounds(geometry, bounds);
  double count[3];
  for (int a = 0; a < 3; ++a)
  {
    const double length = bounds[2 * a + 1] - bounds[2 * a];
    origin[a] = bounds[2 * a];
    if (this->SizeMode != DIMENSIONS)
    {
      const double f = this->SpacingFactor;
      if (!(f > 0.0) || !std::isfinite(f))
      {
        vtkErrorMacro("SpacingFactor must be positive and finite, not " << f << ".");
        return false;
      }
      spacing[a] = f * (a < 2 ? inSpacing[a] : 2.0 * inSpacing[a]);
      // A relative 1e-12 keeps exact fits from being lost to rounding.
      count[a] = std::floor(length / spacing[a] * (1.0 + 1e-12)) + 1.0;
    }
    else
    {
      count[a] = this->OutputDimensions[a];
      if (count[a] < 1)
      {
        vtkErrorMacro("OutputDimensions must be at least 1 per axis, not ("
          << this->OutputDimensions[0] << ", " << this->OutputDimensions[1] << ", "
          << this->OutputDimensions[2] << ").");
        return false;
      }
      spacing[a] = count[a] > 1 ? length / (count[a] - 1.0) : (length > 0.0 ? length : 1.0);
    }
  }
  return this->StoreDimensions(count, dims);
}

//------------------------------------------------------------------------------
int vtkBCCResampleToCartesian::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No output image data.");
    return 0;
  }
  output->Initialize();
  vtkSmartPointer<vtkBCCImageData> input = this->GetBCCInput(inputVector);
  if (!input)
  {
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
  if (!this->FindSourceGrid(
        vtkDataObject::GetData(inputVector[0]), inExtent, input->GetOrigin(), input->GetSpacing()))
  {
    return 0;
  }
  int dims[3];
  double origin[3], spacing[3];
  if (!this->ComputeOutputGeometry(
        inExtent, input->GetOrigin(), input->GetSpacing(), dims, origin, spacing))
  {
    return 0;
  }
  bcc::Geometry geometry;
  bcc::Extent box;
  input->GetLatticeGeometry(geometry);
  input->GetLatticeExtent(box);
  const int nc = scalars->GetNumberOfComponents();
  if (scalars->GetNumberOfTuples() != box.NumberOfSamples() || nc < 1)
  {
    vtkErrorMacro("The input scalars have " << scalars->GetNumberOfTuples()
                                            << " tuples for an extent of "
                                            << box.NumberOfSamples() << " samples.");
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
  const vtkIdType outSamples = static_cast<vtkIdType>(std::max(0, outExtent[1] - outExtent[0] + 1)) *
    std::max(0, outExtent[3] - outExtent[2] + 1) * std::max(0, outExtent[5] - outExtent[4] + 1);

  const int outType =
    this->OutputScalarType == -1 ? scalars->GetDataType() : this->OutputScalarType;
  auto values = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(outType));
  values->SetName(scalars->GetName());
  values->SetNumberOfComponents(nc);
  // Up front: the output, the double copy of an input in a non-standard
  // layout, and with a scheme its double results, its blocks of positions
  // and values (ResampleWithScheme) and its set-up (one component at a time:
  // vtkBCCInterpolator::EstimateInitializeBytes). Measured at 128^3 (uint8,
  // barycentric: 1.48 B per BCC sample; quintic box spline: 22.6), as
  // counted here.
  double bytes = static_cast<double>(outSamples) * nc * values->GetDataTypeSize() +
    (scalars->HasStandardMemoryLayout() ? 0.0 : box.NumberOfSamples() * nc * sizeof(double));
  if (this->Interpolator || this->Scheme >= 0)
  {
    vtkSmartPointer<vtkBCCInterpolator> scheme = this->Interpolator;
    if (!scheme && this->Scheme < vtkBCCInterpolatorFactory::NUMBER_OF_SCHEMES)
    {
      scheme = vtkSmartPointer<vtkBCCInterpolator>::Take(
        vtkBCCInterpolatorFactory::New(this->Scheme));
    }
    const double block = static_cast<double>(std::max<vtkIdType>(1024, (outSamples + 9) / 10));
    bytes += static_cast<double>(outSamples) * nc * sizeof(double) +
      4.0 * sizeof(double) * block + (scheme ? scheme->EstimateInitializeBytes(input) : 0.0);
  }
  if (!bcc::CheckMemoryBudget(this, bytes,
        "Resampling to Cartesian (output, scheme set-up and work space)",
        "use fewer output samples (a larger SpacingFactor or a sub-extent), a scheme without "
        "a prefilter or a smaller volume",
        static_cast<double>(outSamples)))
  {
    output->Initialize();
    return 0;
  }
  if (!bcc::AllocateTuples(this, values, outSamples))
  {
    output->Initialize();
    return 0;
  }
  const bcc::ConvertingWriter writer(values);

  vtkSmartPointer<vtkDataArray> source = scalars;
  if (!scalars->HasStandardMemoryLayout())
  {
    auto copy = vtkSmartPointer<vtkDoubleArray>::New();
    copy->DeepCopy(scalars);
    source = copy;
  }
  if (this->Interpolator || this->Scheme >= 0)
  {
    if (!this->ResampleWithScheme(input, origin, spacing, outExtent, values))
    {
      output->Initialize();
      return this->GetAbortExecute() ? 1 : 0;
    }
    output->GetPointData()->SetScalars(values);
    return 1;
  }
  const bool barycentric = this->Method == BARYCENTRIC;
  bool completed = true;
  switch (source->GetDataType())
  {
    vtkTemplateMacro(
      completed = Resample(this, static_cast<const VTK_TT*>(source->GetVoidPointer(0)), nc,
        geometry, box, barycentric, origin, spacing, outExtent, writer));
    default:
      vtkErrorMacro("Unsupported input scalar type " << source->GetDataTypeAsString() << ".");
      return 0;
  }
  if (!completed)
  {
    output->Initialize();
    return 1;
  }
  output->GetPointData()->SetScalars(values);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCResampleToCartesian::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == NEAREST ? "Nearest" : "Barycentric") << "\n";
  os << indent << "UsedSourceGrid: " << (this->UsedSourceGrid ? "yes" : "no") << "\n";
  const char* scheme = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
  os << indent << "Scheme: " << this->Scheme << " (" << (scheme ? scheme : "use Method") << ")\n";
  os << indent << "Interpolator: "
     << (this->Interpolator ? this->Interpolator->GetSchemeName() : "(none)") << "\n";
}
