#include "vtkBCCAnalyticSource.h"

#include "bccLattice.h"
#include "vtkBCCAnalyticField.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkBCCAnalyticSource);

namespace
{
// Largest sample count the source accepts (2^40, i.e. 4 TiB of floats).
constexpr double MaximumSamples = 1099511627776.0;

// Fills rows (j, k) of an extent with field values; T is float or double.
template <typename T>
struct FillRows
{
  const vtkBCCAnalyticField* Field;
  bcc::Geometry Geometry; // origin and spacing of the output
  bool IsBCC;
  int Extent[6];
  T* Values;

  void operator()(vtkIdType rowBegin, vtkIdType rowEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (vtkIdType row = rowBegin; row < rowEnd; ++row)
    {
      const bcc::Index j = this->Extent[2] + row % ny;
      const bcc::Index k = this->Extent[4] + row / ny;
      T* out = this->Values + row * nx;
      for (bcc::Index i = this->Extent[0]; i <= this->Extent[1]; ++i)
      {
        double x[3];
        if (this->IsBCC)
        {
          this->Geometry.IndexToPosition(i, j, k, x);
        }
        else
        {
          const double index[3] = { static_cast<double>(i), static_cast<double>(j),
            static_cast<double>(k) };
          for (int a = 0; a < 3; ++a)
          {
            x[a] = this->Geometry.Origin[a] + index[a] * this->Geometry.Spacing[a];
          }
        }
        *out++ = static_cast<T>(this->Field->Evaluate(x));
      }
    }
  }
};
}

//------------------------------------------------------------------------------
vtkBCCAnalyticSource::vtkBCCAnalyticSource()
  : Field(vtkSmartPointer<vtkBCCAnalyticField>::New())
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkBCCAnalyticSource::~vtkBCCAnalyticSource() = default;

//------------------------------------------------------------------------------
bool vtkBCCAnalyticSource::OutputIsBCC(int)
{
  return this->Lattice == BCC;
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticSource::SetField(vtkBCCAnalyticField* field)
{
  if (field == this->Field && field)
  {
    return;
  }
  this->Field = field ? vtkSmartPointer<vtkBCCAnalyticField>(field)
                      : vtkSmartPointer<vtkBCCAnalyticField>::New();
  this->Modified();
}

//------------------------------------------------------------------------------
vtkBCCAnalyticField* vtkBCCAnalyticSource::GetField()
{
  return this->Field;
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticSource::SetFieldType(int fieldType)
{
  this->Field->SetFieldType(fieldType);
}
int vtkBCCAnalyticSource::GetFieldType()
{
  return this->Field->GetFieldType();
}
void vtkBCCAnalyticSource::SetMarschnerLobbFM(double fm)
{
  this->Field->SetMarschnerLobbFM(fm);
}
double vtkBCCAnalyticSource::GetMarschnerLobbFM()
{
  return this->Field->GetMarschnerLobbFM();
}
void vtkBCCAnalyticSource::SetMarschnerLobbAlpha(double alpha)
{
  this->Field->SetMarschnerLobbAlpha(alpha);
}
double vtkBCCAnalyticSource::GetMarschnerLobbAlpha()
{
  return this->Field->GetMarschnerLobbAlpha();
}
void vtkBCCAnalyticSource::SetChirpC(double c)
{
  this->Field->SetChirpC(c);
}
double vtkBCCAnalyticSource::GetChirpC()
{
  return this->Field->GetChirpC();
}
void vtkBCCAnalyticSource::SetSphereRadius(double radius)
{
  this->Field->SetSphereRadius(radius);
}
double vtkBCCAnalyticSource::GetSphereRadius()
{
  return this->Field->GetSphereRadius();
}
void vtkBCCAnalyticSource::SetNumberOfBlobs(int count)
{
  this->Field->SetNumberOfBlobs(count);
}
int vtkBCCAnalyticSource::GetNumberOfBlobs()
{
  return this->Field->GetNumberOfBlobs();
}
void vtkBCCAnalyticSource::SetBlobSeed(unsigned int seed)
{
  this->Field->SetBlobSeed(seed);
}
unsigned int vtkBCCAnalyticSource::GetBlobSeed()
{
  return this->Field->GetBlobSeed();
}
void vtkBCCAnalyticSource::SetWaveNumber(double k)
{
  this->Field->SetWaveNumber(k);
}
double vtkBCCAnalyticSource::GetWaveNumber()
{
  return this->Field->GetWaveNumber();
}
void vtkBCCAnalyticSource::SetNumberOfWaveDirections(int count)
{
  this->Field->SetNumberOfWaveDirections(count);
}
int vtkBCCAnalyticSource::GetNumberOfWaveDirections()
{
  return this->Field->GetNumberOfWaveDirections();
}
void vtkBCCAnalyticSource::SetWaveSeed(unsigned int seed)
{
  this->Field->SetWaveSeed(seed);
}
unsigned int vtkBCCAnalyticSource::GetWaveSeed()
{
  return this->Field->GetWaveSeed();
}
void vtkBCCAnalyticSource::SetPlaneWaveDirection(double x, double y, double z)
{
  this->Field->SetPlaneWaveDirection(x, y, z);
}
void vtkBCCAnalyticSource::SetPlaneWaveDirection(const double direction[3])
{
  this->Field->SetPlaneWaveDirection(direction[0], direction[1], direction[2]);
}
double* vtkBCCAnalyticSource::GetPlaneWaveDirection()
{
  return this->Field->GetPlaneWaveDirection();
}
void vtkBCCAnalyticSource::SetPlaneWavePhase(double phase)
{
  this->Field->SetPlaneWavePhase(phase);
}
double vtkBCCAnalyticSource::GetPlaneWavePhase()
{
  return this->Field->GetPlaneWavePhase();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCAnalyticSource::GetMTime()
{
  return std::max(this->Superclass::GetMTime(), this->Field->GetMTime());
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticSource::BudgetDimensions(int dims[3])
{
  // Sample counts scale per axis with the box lengths: BCC has n x n x 2n
  // samples for a cube (two planes per cube edge T along z), Cartesian n^3.
  // Candidates n for the longest axis around the continuous solution; the
  // count closest to the budget wins (the smaller one on ties).
  const bool isBCC = this->Lattice == BCC;
  double length[3];
  for (int a = 0; a < 3; ++a)
  {
    length[a] = this->Bounds[2 * a + 1] - this->Bounds[2 * a];
  }
  const double longest = std::max(length[0], std::max(length[1], length[2]));
  const double zFactor = isBCC ? 2.0 : 1.0;
  const double volume = (length[0] / longest) * (length[1] / longest) * (length[2] / longest);
  const double budget = static_cast<double>(this->SampleBudget);
  const double estimate = std::cbrt(budget / (zFactor * volume)); // samples along the longest axis
  double bestError = std::numeric_limits<double>::infinity();
  const double first = std::max(1.0, std::floor(estimate) - 2.0);
  for (double m = first; m <= std::ceil(estimate) + 2.0; m += 1.0)
  {
    double candidate[3];
    double count = 1.0;
    for (int a = 0; a < 3; ++a)
    {
      const double scale = (a == 2 ? zFactor : 1.0) * m * length[a] / longest;
      candidate[a] = std::max(1.0, std::round(scale));
      count *= candidate[a];
    }
    const double error = std::abs(count - budget);
    if (error < bestError)
    {
      bestError = error;
      for (int a = 0; a < 3; ++a)
      {
        // Clamped to int; ComputeGeometry rejects what exceeds the limits.
        dims[a] = static_cast<int>(std::min(candidate[a], 2147483647.0));
      }
    }
  }
}

//------------------------------------------------------------------------------
bool vtkBCCAnalyticSource::ComputeDimensions(int dims[3])
{
  double origin[3], spacing[3];
  return this->ComputeGeometry(dims, origin, spacing);
}

//------------------------------------------------------------------------------
bool vtkBCCAnalyticSource::ComputeGeometry(int dims[3], double origin[3], double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = this->Bounds[2 * a], hi = this->Bounds[2 * a + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    {
      vtkErrorMacro("Invalid Bounds along axis " << a << ": [" << lo << ", " << hi
                                                 << "] (need finite min < max).");
      return false;
    }
  }
  if (this->SizeMode == SAMPLE_BUDGET)
  {
    if (this->SampleBudget < 1 || static_cast<double>(this->SampleBudget) > MaximumSamples)
    {
      vtkErrorMacro("Invalid SampleBudget " << this->SampleBudget << " (need 1 to 2^40).");
      return false;
    }
    this->BudgetDimensions(dims);
  }
  else
  {
    std::copy(this->Dimensions, this->Dimensions + 3, dims);
  }
  double total = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < 1)
    {
      vtkErrorMacro("Invalid Dimensions (" << dims[0] << ", " << dims[1] << ", " << dims[2]
                                           << "): each must be at least 1.");
      return false;
    }
    total *= dims[a];
  }
  if (total > MaximumSamples || dims[0] == 2147483647 || dims[1] == 2147483647 ||
    dims[2] == 2147483647)
  {
    vtkErrorMacro("Too many samples (" << dims[0] << " x " << dims[1] << " x " << dims[2]
                                       << "); the limit is 2^40.");
    return false;
  }
  const bool isBCC = this->Lattice == BCC;
  for (int a = 0; a < 3; ++a)
  {
    const double length = this->Bounds[2 * a + 1] - this->Bounds[2 * a];
    origin[a] = this->Bounds[2 * a];
    if (dims[a] == 1)
    {
      spacing[a] = length;
    }
    else if (isBCC && a < 2)
    {
      spacing[a] = length / (dims[a] - 0.5); // odd planes end at the box maximum
    }
    else
    {
      spacing[a] = length / (dims[a] - 1);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCAnalyticSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int dims[3];
  double origin[3], spacing[3];
  std::string why;
  bool valid = this->ComputeGeometry(dims, origin, spacing);
  if (valid && this->OutputScalarType != VTK_FLOAT && this->OutputScalarType != VTK_DOUBLE)
  {
    vtkErrorMacro("OutputScalarType must be VTK_FLOAT or VTK_DOUBLE, not "
      << this->OutputScalarType << ".");
    valid = false;
  }
  if (valid && !(why = this->Field->ValidateParameters()).empty())
  {
    vtkErrorMacro("Invalid parameters of the " << this->Field->GetFieldTypeAsString()
                                               << " field: " << why);
    valid = false;
  }
  if (!valid)
  {
    // No stale output from an earlier, valid configuration.
    if (auto* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  }
  const int wholeExtent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, this->OutputScalarType, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCAnalyticSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No output image data.");
    return 0;
  }
  int dims[3];
  double origin[3], spacing[3];
  if (!this->ComputeGeometry(dims, origin, spacing))
  {
    output->Initialize();
    return 0;
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(extent[2 * a], 0);
    extent[2 * a + 1] = std::min(extent[2 * a + 1], dims[a] - 1);
  }
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);

  const vtkIdType nx = std::max(0, extent[1] - extent[0] + 1);
  const vtkIdType rows =
    static_cast<vtkIdType>(std::max(0, extent[3] - extent[2] + 1)) * std::max(0, extent[5] - extent[4] + 1);
  auto values = vtkSmartPointer<vtkDataArray>::Take(
    vtkDataArray::CreateDataArray(this->OutputScalarType));
  values->SetName(
    this->ScalarArrayName.empty() ? this->Field->GetFieldTypeAsString() : this->ScalarArrayName.c_str());
  if (!bcc::AllocateTuples(this, values, nx * rows))
  {
    output->Initialize();
    return 0;
  }

  bcc::Geometry geometry;
  std::copy(origin, origin + 3, geometry.Origin);
  std::copy(spacing, spacing + 3, geometry.Spacing);
  bool completed;
  if (this->OutputScalarType == VTK_DOUBLE)
  {
    FillRows<double> fill{ this->Field, geometry, this->Lattice == BCC, {},
      static_cast<double*>(values->GetVoidPointer(0)) };
    std::copy(extent, extent + 6, fill.Extent);
    completed = bcc::ParallelForWithProgress(this, 0, rows, fill);
  }
  else
  {
    FillRows<float> fill{ this->Field, geometry, this->Lattice == BCC, {},
      static_cast<float*>(values->GetVoidPointer(0)) };
    std::copy(extent, extent + 6, fill.Extent);
    completed = bcc::ParallelForWithProgress(this, 0, rows, fill);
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
void vtkBCCAnalyticSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lattice: " << (this->Lattice == BCC ? "BCC" : "Cartesian") << "\n";
  os << indent << "Bounds: (" << this->Bounds[0] << ", " << this->Bounds[1] << ", "
     << this->Bounds[2] << ", " << this->Bounds[3] << ", " << this->Bounds[4] << ", "
     << this->Bounds[5] << ")\n";
  os << indent << "SizeMode: " << (this->SizeMode == DIMENSIONS ? "Dimensions" : "SampleBudget")
     << "\n";
  os << indent << "Dimensions: (" << this->Dimensions[0] << ", " << this->Dimensions[1] << ", "
     << this->Dimensions[2] << ")\n";
  os << indent << "SampleBudget: " << this->SampleBudget << "\n";
  os << indent << "OutputScalarType: " << vtkImageScalarTypeNameMacro(this->OutputScalarType)
     << "\n";
  os << indent << "ScalarArrayName: "
     << (this->ScalarArrayName.empty() ? "(the field's name)" : this->ScalarArrayName) << "\n";
  os << indent << "Field:\n";
  this->Field->PrintSelf(os, indent.GetNextIndent());
}
