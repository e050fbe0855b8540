#include "vtkBCCVolumeMapperHelper.h"

#include "vtkAlgorithm.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkVolumeMapper.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

//------------------------------------------------------------------------------
vtkBCCVolumeMapperHelper::vtkBCCVolumeMapperHelper(vtkVolumeMapper* mapper)
  : Mapper(mapper)
{
}

//------------------------------------------------------------------------------
double vtkBCCVolumeMapperHelper::Lattice::GetSmallestCubeEdge() const
{
  return std::min({ this->CubeEdge[0], this->CubeEdge[1], this->CubeEdge[2] });
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::IsBCC(vtkDataObject* object)
{
  return object && vtkBCCImageData::HasLatticeDescription(object);
}

//------------------------------------------------------------------------------
vtkBCCVolumeMapperHelper::Lattice vtkBCCVolumeMapperHelper::GetLattice(vtkImageData* image)
{
  Lattice lattice;
  if (!image)
  {
    return lattice;
  }
  image->GetSpacing(lattice.CubeEdge);
  std::copy_n(lattice.CubeEdge, 3, lattice.EquivalentCartesianSpacing);
  lattice.View = vtkBCCImageData::GetBCCView(image);
  lattice.IsBCC = lattice.View != nullptr;
  if (lattice.IsBCC)
  {
    lattice.FirstPlaneParity = vtkBCCImageData::GetSubLatticeOfPlane(image->GetExtent()[4]);
    lattice.CubeEdge[2] *= 2.0;
    lattice.View->GetEquivalentCartesianSpacing(lattice.EquivalentCartesianSpacing);
  }
  return lattice;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::GetSampleBounds(vtkImageData* image, double bounds[6])
{
  // A BCC view computes BCC-correct bounds (the odd planes' half shift).
  if (vtkSmartPointer<vtkBCCImageData> view = vtkBCCImageData::GetBCCView(image))
  {
    view->GetBounds(bounds);
    return;
  }
  image->GetBounds(bounds);
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::GetOwnedBounds(vtkImageData* image, double bounds[6])
{
  GetSampleBounds(image, bounds);
  int owned[6];
  bool closedHi[3];
  if (!vtkBCCImageData::GetPieceOwnership(image, owned, closedHi))
  {
    return false;
  }
  const int* extent = image->GetExtent();
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    if (extent[2 * a] < owned[2 * a])
    {
      bounds[2 * a] = origin[a] + owned[2 * a] * spacing[a];
    }
    if (!closedHi[a])
    {
      bounds[2 * a + 1] = origin[a] + owned[2 * a + 1] * spacing[a];
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::IsPiece(vtkImageData* image)
{
  int owned[6];
  bool closedHi[3];
  return image && vtkBCCImageData::GetPieceOwnership(image, owned, closedHi) &&
    !std::equal(owned, owned + 6, image->GetExtent());
}

//------------------------------------------------------------------------------
double* vtkBCCVolumeMapperHelper::ComputeBounds(double bounds[6])
{
  if (vtkAlgorithm* algorithm = this->Mapper->GetInputAlgorithm())
  {
    algorithm->UpdateInformation();
    algorithm->Update();
  }
  auto* image = vtkImageData::SafeDownCast(this->Mapper->GetInput());
  if (!image || image->GetNumberOfPoints() == 0)
  {
    vtkMath::UninitializeBounds(bounds);
    return bounds;
  }
  GetSampleBounds(image, bounds);
  return bounds;
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::PrepareInput(bool requireScalars, Input& input)
{
  vtkVolumeMapper* mapper = this->Mapper;
  input = Input();
  if (vtkAlgorithm* algorithm = mapper->GetInputAlgorithm())
  {
    algorithm->Update();
  }
  auto* image = vtkImageData::SafeDownCast(mapper->GetInput());
  if (!image)
  {
    vtkErrorWithObjectMacro(mapper, "No vtkImageData input.");
    return false;
  }
  if (image->GetNumberOfPoints() == 0)
  {
    vtkErrorWithObjectMacro(mapper, "The input is empty (no points).");
    return false;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (requireScalars && !scalars)
  {
    vtkErrorWithObjectMacro(mapper, "The input has no scalars to render (scalar mode " << mapper->GetScalarModeAsString()
        << ").");
    return false;
  }
  if (requireScalars && cellFlag)
  {
    vtkErrorWithObjectMacro(mapper, "The mapper renders point scalars, not cell scalars.");
    return false;
  }
  input.Image = image;
  input.Scalars = cellFlag ? nullptr : scalars;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::GetFiniteRange(
  vtkDataArray* scalars, int component, double range[2])
{
  if (!scalars || component < 0 || component >= scalars->GetNumberOfComponents())
  {
    return false;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (vtkIdType id = 0; id < n; ++id)
  {
    const double v = scalars->GetComponent(id, component);
    if (std::isfinite(v))
    {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi))
  {
    return false;
  }
  range[0] = lo;
  range[1] = hi;
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCVolumeMapperHelper::TransformDirection(
  vtkMatrix4x4* matrix, const double d[3], double out[3])
{
  for (int r = 0; r < 3; ++r)
  {
    out[r] = matrix->GetElement(r, 0) * d[0] + matrix->GetElement(r, 1) * d[1] +
      matrix->GetElement(r, 2) * d[2];
  }
  return vtkMath::Normalize(out);
}

//------------------------------------------------------------------------------
vtkBCCVolumeMapperHelper::Light vtkBCCVolumeMapperHelper::Headlight(
  vtkCamera* camera, vtkMatrix4x4* worldToTarget)
{
  Light light;
  const double* position = camera->GetPosition();
  const double* focal = camera->GetFocalPoint();
  const double towards[3] = { position[0] - focal[0], position[1] - focal[1],
    position[2] - focal[2] };
  TransformDirection(worldToTarget, towards, light.Vector);
  return light;
}

//------------------------------------------------------------------------------
std::vector<vtkBCCVolumeMapperHelper::Light> vtkBCCVolumeMapperHelper::CollectLights(
  vtkRenderer* renderer, vtkMatrix4x4* worldToTarget)
{
  std::vector<Light> lights;
  vtkLightCollection* collection = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch() || light->GetIntensity() <= 0.0)
    {
      continue;
    }
    Light source;
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    if (light->GetPositional())
    {
      source.Positional = true;
      const double p[4] = { position[0], position[1], position[2], 1.0 };
      double q[4];
      worldToTarget->MultiplyPoint(p, q);
      for (int a = 0; a < 3; ++a)
      {
        source.Vector[a] = q[3] != 0.0 ? q[a] / q[3] : q[a];
      }
    }
    else
    {
      light->GetTransformedFocalPoint(focal);
      const double towards[3] = { position[0] - focal[0], position[1] - focal[1],
        position[2] - focal[2] };
      if (TransformDirection(worldToTarget, towards, source.Vector) == 0.0)
      {
        continue; // no direction: the light shines nowhere
      }
    }
    const double intensity = light->GetIntensity();
    for (int a = 0; a < 3; ++a)
    {
      source.Diffuse[a] = light->GetDiffuseColor()[a] * intensity;
      source.Specular[a] = light->GetSpecularColor()[a] * intensity;
    }
    lights.push_back(source);
  }
  if (lights.empty())
  {
    lights.push_back(Headlight(renderer->GetActiveCamera(), worldToTarget));
  }
  return lights;
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeMapperHelper::HasContinuousGradient(int scheme)
{
  return scheme == vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE ||
    scheme == vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE_PROJECTION ||
    scheme == vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE_PROJECTION_FIR ||
    scheme == vtkBCCInterpolatorFactory::TWO_LATTICE_CUBIC_BSPLINE ||
    scheme == vtkBCCInterpolatorFactory::CC_CUBIC_BSPLINE ||
    scheme == vtkBCCInterpolatorFactory::CC_CUBIC_BSPLINE_PROJECTION ||
    scheme == vtkBCCInterpolatorFactory::CC_CATMULL_ROM;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkDataArray> vtkBCCVolumeMapperHelper::EstimateGradients(
  vtkImageData* image, vtkDataArray* scalars, int method, vtkCommand* progress)
{
  if (!image || !scalars)
  {
    return nullptr;
  }
  if (IsBCC(image))
  {
    vtkNew<vtkImageData> copy;
    copy->ShallowCopy(vtkBCCImageData::GetBCCView(image));
    copy->GetPointData()->SetScalars(scalars);
    vtkNew<vtkBCCGradientFilter> filter;
    filter->SetInputData(copy);
    filter->SetMethod(method);
    if (progress)
    {
      filter->AddObserver(vtkCommand::ProgressEvent, progress);
    }
    filter->Update();
    vtkImageData* output = filter->GetOutput();
    return output ? output->GetPointData()->GetArray("Gradient") : nullptr;
  }
  int dimensions[3];
  image->GetDimensions(dimensions);
  const double* spacing = image->GetSpacing();
  const std::int64_t nx = dimensions[0], ny = dimensions[1], nz = dimensions[2];
  if (scalars->GetNumberOfTuples() != nx * ny * nz)
  {
    return nullptr;
  }
  auto gradients = vtkSmartPointer<vtkFloatArray>::New();
  gradients->SetName("Gradient");
  gradients->SetNumberOfComponents(3);
  gradients->SetNumberOfTuples(nx * ny * nz);
  const std::int64_t stride[3] = { 1, nx, nx * ny };
  const std::int64_t dims[3] = { nx, ny, nz };
  for (std::int64_t k = 0; k < nz; ++k)
  {
    for (std::int64_t j = 0; j < ny; ++j)
    {
      for (std::int64_t i = 0; i < nx; ++i)
      {
        const std::int64_t ijk[3] = { i, j, k };
        const std::int64_t id = i + nx * (j + ny * k);
        float g[3] = { 0.0f, 0.0f, 0.0f };
        for (int a = 0; a < 3; ++a)
        {
          const std::int64_t lo = ijk[a] > 0 ? 1 : 0, hi = ijk[a] + 1 < dims[a] ? 1 : 0;
          if (lo + hi == 0)
          {
            continue;
          }
          const double d =
            scalars->GetComponent(id + hi * stride[a], 0) - scalars->GetComponent(id - lo * stride[a], 0);
          g[a] = static_cast<float>(d / ((lo + hi) * spacing[a]));
        }
        gradients->SetTypedTuple(static_cast<vtkIdType>(id), g);
      }
    }
  }
  return gradients;
}

//------------------------------------------------------------------------------
vtkBCCVolumeMapperHelper::FrameProgress::FrameProgress(
  vtkAlgorithm* mapper, vtkRenderWindow* window)
  : Mapper(mapper)
  , Window(window)
{
}

//------------------------------------------------------------------------------
vtkBCCVolumeMapperHelper::FrameProgress::~FrameProgress()
{
  this->Finish();
}

//------------------------------------------------------------------------------
int vtkBCCVolumeMapperHelper::FrameProgress::AddStage(const std::string& text, double cost)
{
  this->Texts.push_back(text);
  this->Costs.push_back(std::max(0.0, cost));
  return static_cast<int>(this->Texts.size()) - 1;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::FrameProgress::Begin(int id)
{
  if (this->Finished || id < 0 || id >= static_cast<int>(this->Texts.size()) || id <= this->Current)
  {
    return;
  }
  const bool first = this->Current < 0;
  if (!first)
  {
    // The previous stage is done (reported with the new stage's text below).
    this->Last = std::min(std::max(this->Last, this->StageTo), std::nextafter(1.0, 0.0));
  }
  this->Current = id;
  this->Mapper->SetProgressText(this->Texts[id].c_str());
  if (first)
  {
    this->Mapper->InvokeEvent(vtkCommand::StartEvent, nullptr);
    this->Emit(0.0);
  }
  // The stage's share of what is left: the stages passed over give theirs up.
  double remaining = 0.0;
  for (std::size_t s = static_cast<std::size_t>(id); s < this->Costs.size(); ++s)
  {
    remaining += this->Costs[s];
  }
  this->StageFrom = this->Last;
  this->StageTo = remaining > 0.0
    ? this->Last + (1.0 - this->Last) * this->Costs[id] / remaining
    : this->Last;  if (!first)
  {
    this->Emit(this->Last); // the new stage's text, at the progress reached
  }
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::FrameProgress::Report(double fraction)
{
  if (this->Current < 0 || this->Finished)
  {
    return;
  }
  const double f = std::min(1.0, std::max(0.0, fraction));
  const double value = this->StageFrom + (this->StageTo - this->StageFrom) * f;
  // Below 1.0 until Finish(): the last stage reaches it only there.
  if (value > this->Last && value < 1.0)
  {
    this->Emit(value);
  }
}

//------------------------------------------------------------------------------
vtkCommand* vtkBCCVolumeMapperHelper::FrameProgress::GetForwarder()
{
  if (!this->Forwarder)
  {
    this->Forwarder = vtkSmartPointer<vtkCallbackCommand>::New();
    this->Forwarder->SetClientData(this);
    this->Forwarder->SetCallback(&FrameProgress::Forward);
  }
  return this->Forwarder;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::FrameProgress::Forward(
  vtkObject*, unsigned long, void* clientData, void* callData)
{
  if (clientData && callData)
  {
    static_cast<FrameProgress*>(clientData)->Report(*static_cast<const double*>(callData));
  }
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::FrameProgress::Finish()
{
  if (this->Forwarder)
  {
    this->Forwarder->SetClientData(nullptr);
    this->Forwarder->SetCallback(nullptr);
  }
  if (this->Current < 0 || this->Finished)
  {
    return;
  }
  this->Finished = true;
  this->Emit(1.0);
  this->Mapper->InvokeEvent(vtkCommand::EndEvent, nullptr);
  this->Mapper->SetProgressText(nullptr);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeMapperHelper::FrameProgress::Emit(double value)
{
  this->Last = value;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->Window);
  if (window)
  {
    window->GetState()->PushFramebufferBindings();
  }
  this->Mapper->UpdateProgress(value);
  if (window)
  {
    window->MakeCurrent();
    window->GetState()->PopFramebufferBindings();
  }
}
