#include "vtkBCCExtractVOI.h"

#include "vtkBCCImageData.h"
#include "vtkBCCSMPTools.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <sstream>

vtkStandardNewMacro(vtkBCCExtractVOI);

namespace
{
// The output's layout in terms of the input's storage indices.
struct Subsample
{
  int Begin[3];      // clamped VOI lower corner (i0, j0, k0)
  int Rate[3];       // (rx, ry, rz)
  int Shift[2];      // extra i / j start on the odd output planes
  int FirstPlane;    // output extent's first k (its parity is that of plane 0)
  int Count[3];      // output samples along i, j, k
};

int Parity(int k)
{
  return ((k % 2) + 2) % 2;
}

// Computes the layout; false (with `error`) when the VOI is empty.
bool MakeSubsample(const int whole[6], const int voi[6], const int rate[3], Subsample& s,
  std::string& error)
{
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = std::max(voi[2 * a], whole[2 * a]);
    hi[a] = std::min(voi[2 * a + 1], whole[2 * a + 1]);
    if (lo[a] > hi[a])
    {
      error = "the VOI does not intersect the input's extent";
      return false;
    }
    s.Begin[a] = lo[a];
    s.Rate[a] = rate[a];
  }
  const bool oddRz = rate[2] % 2 == 1;
  for (int a = 0; a < 2; ++a)
  {
    s.Shift[a] = oddRz ? (rate[a] - 1) / 2 : rate[a] / 2;
  }
  s.FirstPlane = oddRz ? Parity(lo[2]) : 0;
  s.Count[2] = (hi[2] - lo[2]) / rate[2] + 1;
  // Output planes of parity P = 0 and, when present, P = 1.
  const bool hasEven = s.FirstPlane == 0 || s.Count[2] > 1;
  const bool hasOdd = s.FirstPlane == 1 || s.Count[2] > 1;
  for (int a = 0; a < 2; ++a)
  {
    int count = VTK_INT_MAX;
    if (hasEven)
    {
      count = std::min(count, (hi[a] - lo[a]) / rate[a] + 1);
    }
    if (hasOdd)
    {
      const int span = hi[a] - lo[a] - s.Shift[a];
      count = std::min(count, span < 0 ? 0 : span / rate[a] + 1);
    }
    s.Count[a] = count;
  }
  if (s.Count[0] <= 0 || s.Count[1] <= 0)
  {
    error = "the VOI is too narrow for the shifted odd planes at these sample rates";
    return false;
  }
  return true;
}

// Output origin and spacing (see the class description).
void OutputGeometry(const Subsample& s, const double origin[3], const double spacing[3],
  double outOrigin[3], double outSpacing[3])
{
  const int P = s.FirstPlane;          // parity of the first output plane
  const int p = Parity(s.Begin[2]);    // parity of the input plane it comes from
  for (int a = 0; a < 2; ++a)
  {
    outSpacing[a] = s.Rate[a] * spacing[a];
    outOrigin[a] = origin[a] + (s.Begin[a] + P * s.Shift[a] + 0.5 * p) * spacing[a] -
      0.5 * P * outSpacing[a];
  }
  outSpacing[2] = s.Rate[2] * spacing[2];
  outOrigin[2] = origin[2] + s.Begin[2] * spacing[2] - P * outSpacing[2];
}
}

//------------------------------------------------------------------------------
vtkBCCExtractVOI::vtkBCCExtractVOI() = default;

//------------------------------------------------------------------------------
vtkBCCExtractVOI::~vtkBCCExtractVOI() = default;

//------------------------------------------------------------------------------
bool vtkBCCExtractVOI::KeepsLattice(const int rate[3])
{
  return vtkBCCExtractVOI::GetSampleRateError(rate).empty();
}

//------------------------------------------------------------------------------
std::string vtkBCCExtractVOI::GetSampleRateError(const int rate[3])
{
  std::ostringstream why;
  if (rate[0] < 1 || rate[1] < 1 || rate[2] < 1)
  {
    why << "the sample rates must be positive";
  }
  else if (rate[0] % 2 != rate[2] % 2 || rate[1] % 2 != rate[2] % 2)
  {
    why << "sample rates (" << rate[0] << ", " << rate[1] << ", " << rate[2]
        << ") do not keep a BCC lattice: the odd planes of a subsample must be offset by half "
           "its spacing, which takes rates that are all odd (the odd planes then start "
           "(r - 1)/2 samples in) or all even (r/2 samples in)";
  }
  return why.str();
}

//------------------------------------------------------------------------------
int vtkBCCExtractVOI::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  double origin[3], spacing[3];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  inInfo->Get(vtkDataObject::ORIGIN(), origin);
  inInfo->Get(vtkDataObject::SPACING(), spacing);
  Subsample s;
  std::string error;
  if (!vtkBCCExtractVOI::KeepsLattice(this->SampleRate) ||
    !MakeSubsample(whole, this->VOI, this->SampleRate, s, error))
  {
    // An empty output; RequestData reports why.
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    return 1;
  }
  double outOrigin[3], outSpacing[3];
  OutputGeometry(s, origin, spacing, outOrigin, outSpacing);
  const int outWhole[6] = { 0, s.Count[0] - 1, 0, s.Count[1] - 1, s.FirstPlane,
    s.FirstPlane + s.Count[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), outWhole, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), outOrigin, 3);
  outInfo->Set(vtkDataObject::SPACING(), outSpacing, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCExtractVOI::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6], extent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(this->VOI[2 * a], whole[2 * a]);
    extent[2 * a + 1] = std::min(this->VOI[2 * a + 1], whole[2 * a + 1]);
    if (extent[2 * a] > extent[2 * a + 1])
    {
      std::copy(whole, whole + 6, extent); // refused in RequestData
      break;
    }
  }
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCExtractVOI::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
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
  std::string error = vtkBCCExtractVOI::GetSampleRateError(this->SampleRate);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot extract the subset: " << error << ".");
    return 0;
  }
  int whole[6], extent[6];
  inputVector[0]->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  input->GetExtent(extent);
  Subsample s;
  if (!MakeSubsample(whole, this->VOI, this->SampleRate, s, error))
  {
    vtkErrorMacro("Cannot extract the subset: " << error << ".");
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    const int last = s.Begin[a] + (s.Count[a] - 1) * s.Rate[a] + (a < 2 ? s.Shift[a] : 0);
    if (s.Begin[a] < extent[2 * a] || last > extent[2 * a + 1])
    {
      vtkErrorMacro("The input's extent does not hold the VOI.");
      return 0;
    }
  }

  // Input id of every output sample, in output order.
  const vtkIdType nx = extent[1] - extent[0] + 1;
  const vtkIdType ny = extent[3] - extent[2] + 1;
  const vtkIdType plane = static_cast<vtkIdType>(s.Count[0]) * s.Count[1];
  const vtkIdType n = plane * s.Count[2];
  vtkNew<vtkIdList> from;
  from->SetNumberOfIds(n);
  vtkIdType* ids = from->GetPointer(0);
  vtkBCCSMPTools::For(0, s.Count[2], [&](vtkIdType kBegin, vtkIdType kEnd) {
    for (vtkIdType K = kBegin; K < kEnd; ++K)
    {
      const int P = Parity(s.FirstPlane + static_cast<int>(K));
      const vtkIdType k = s.Begin[2] + K * s.Rate[2] - extent[4];
      for (vtkIdType J = 0; J < s.Count[1]; ++J)
      {
        const vtkIdType j = s.Begin[1] + P * s.Shift[1] + J * s.Rate[1] - extent[2];
        vtkIdType* row = ids + K * plane + J * s.Count[0];
        const vtkIdType i0 = s.Begin[0] + P * s.Shift[0] - extent[0];
        for (vtkIdType I = 0; I < s.Count[0]; ++I)
        {
          row[I] = i0 + I * s.Rate[0] + nx * (j + ny * k);
        }
      }
    }
  });
  this->UpdateProgress(0.5);

  double origin[3], spacing[3], outOrigin[3], outSpacing[3];
  input->GetOrigin(origin);
  input->GetSpacing(spacing);
  OutputGeometry(s, origin, spacing, outOrigin, outSpacing);
  output->SetExtent(
    0, s.Count[0] - 1, 0, s.Count[1] - 1, s.FirstPlane, s.FirstPlane + s.Count[2] - 1);
  output->SetOrigin(outOrigin);
  output->SetSpacing(outSpacing);
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(n);
  vtkIdType* toIds = to->GetPointer(0);
  vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      toIds[id] = id;
    }
  });
  vtkPointData* outPD = output->GetPointData();
  outPD->CopyAllocate(input->GetPointData(), n);
  outPD->CopyData(input->GetPointData(), from, to);
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkBCCImageData::AddLatticeDescription(output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCExtractVOI::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VOI: (" << this->VOI[0] << ", " << this->VOI[1] << ", " << this->VOI[2]
     << ", " << this->VOI[3] << ", " << this->VOI[4] << ", " << this->VOI[5] << ")\n";
  os << indent << "SampleRate: (" << this->SampleRate[0] << ", " << this->SampleRate[1] << ", "
     << this->SampleRate[2] << ")\n";
}
