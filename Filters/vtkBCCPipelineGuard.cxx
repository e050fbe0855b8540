#include "vtkBCCPipelineGuard.h"

#include "vtkBCCImageData.h"

#include "vtkAlgorithm.h"
#include "vtkArrayCalculator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkBCCPipelineGuard);

namespace
{
// When a rule refuses an algorithm.
enum class RefusedOn
{
  AnyBCCVolume,   // a Cartesian fast path for every vtkImageData
  PlainBCCImage   // the vtkDataSet API: wrong only on a plain vtkImageData
};

// One refused (class, input port) pair; Port -1 means every port. Why says
// what the algorithm does, UseVTK and UseParaView what to use instead.
// Condition, when set, must also hold.
struct CartesianOnlyRule
{
  const char* ClassName;
  int Port;
  RefusedOn When;
  const char* Why;
  const char* UseVTK;
  const char* UseParaView;
  bool (*Condition)(vtkAlgorithm*);
};

// The replacements, as the VTK class and as the ParaView menu item.
#define BCC_SLICE "vtkBCCSliceFilter", "\"BCC Slice\" (vtkBCCSliceFilter)"
#define BCC_CLIP "vtkBCCClipFilter", "\"BCC Clip\" (vtkBCCClipFilter)"
#define BCC_CONTOUR "vtkBCCContourFilter", "\"BCC Contour\" (vtkBCCContourFilter)"
#define BCC_GRADIENT "vtkBCCGradientFilter", "\"BCC Gradient\" (vtkBCCGradientFilter)"
#define BCC_SUBSET "vtkBCCExtractVOI", "\"BCC Extract Subset\" (vtkBCCExtractVOI)"
#define BCC_LINE "vtkBCCProbeLineFilter", "\"BCC Plot Over Line\" (vtkBCCProbeLineFilter)"
#define BCC_PROBE                                                                                  \
  "vtkBCCProbeFilter with the BCC volume as its source",                                           \
    "\"BCC Probe\" (vtkBCCProbeFilter) with the BCC volume as its Source"
#define BCC_TO_CARTESIAN                                                                           \
  "vtkBCCResampleToCartesian", "\"Resample BCC To Cartesian\" (vtkBCCResampleToCartesian)"
#define BCC_TETRAHEDRA(vtkWhat, paraViewWhat)                                                      \
  "vtkBCCImageDataToUnstructuredGrid first and " vtkWhat " its output",                            \
    "\"BCC To Tetrahedra\" (vtkBCCImageDataToUnstructuredGrid) first and " paraViewWhat            \
    " its output"
#define BCC_VIEW                                                                                   \
  "vtkBCCImageData::GetBCCView() of the input (the algorithm is correct on a vtkBCCImageData)",    \
    "it on the output of a BCC filter or of a guarded stock filter (which is a vtkBCCImageData), " \
    "or \"BCC To Tetrahedra\" (vtkBCCImageDataToUnstructuredGrid) first"

// vtkArrayCalculator reads point coordinates through the variables its
// function names; ParaView's calculator names them coords, coordsX, ...
// (VTK's calculator keeps the names of user-added coordinate variables
// private, so only these are recognised).
bool UsesCoordinates(vtkAlgorithm* algorithm)
{
  auto* calculator = vtkArrayCalculator::SafeDownCast(algorithm);
  const char* function = calculator ? calculator->GetFunction() : nullptr;
  return function && std::strstr(function, "coords") != nullptr;
}

// Researched on the VTK 9.2 / ParaView 5.11 sources. Order matters: the
// first rule whose class the algorithm is wins (subclasses before their
// superclasses), the catch-all vtkImageAlgorithm comes last.
const CartesianOnlyRule Rules[] = {
  // Slice: ParaView's Slice drives vtkPlaneCutter / vtkCutter itself.
  { "vtkPVMetaSliceDataSet", 0, RefusedOn::AnyBCCVolume,
    "it slices image data on the Cartesian grid (flying edges or synchronized templates)",
    BCC_SLICE, nullptr },
  { "vtkPlaneCutter", 0, RefusedOn::AnyBCCVolume,
    "it slices image data on the Cartesian grid (flying edges)", BCC_SLICE, nullptr },
  { "vtkFlyingEdgesPlaneCutter", -1, RefusedOn::AnyBCCVolume,
    "it slices image data on the Cartesian grid", BCC_SLICE, nullptr },
  { "vtkStructuredDataPlaneCutter", -1, RefusedOn::AnyBCCVolume,
    "it slices image data on the Cartesian grid", BCC_SLICE, nullptr },
  { "vtkCutter", 0, RefusedOn::AnyBCCVolume,
    "it cuts image data with synchronized templates on the Cartesian grid", BCC_SLICE, nullptr },
  { "vtkSynchronizedTemplatesCutter3D", -1, RefusedOn::AnyBCCVolume,
    "it cuts image data on the Cartesian grid", BCC_SLICE, nullptr },
  // Clip: ParaView's Clip drives vtkTableBasedClipDataSet / vtkClipDataSet.
  { "vtkPVMetaClipDataSet", 0, RefusedOn::AnyBCCVolume,
    "it clips image data as Cartesian voxels", BCC_CLIP, nullptr },
  { "vtkTableBasedClipDataSet", 0, RefusedOn::AnyBCCVolume,
    "it clips image data as Cartesian voxels", BCC_CLIP, nullptr },
  { "vtkClipDataSet", 0, RefusedOn::AnyBCCVolume,
    "it clips image data with vtkClipVolume on the Cartesian grid", BCC_CLIP, nullptr },
  { "vtkClipVolume", -1, RefusedOn::AnyBCCVolume, "it clips the Cartesian voxels", BCC_CLIP,
    nullptr },
  // Contour.
  { "vtkContourFilter", 0, RefusedOn::AnyBCCVolume,
    "it contours image data with synchronized templates on the Cartesian grid", BCC_CONTOUR,
    nullptr },
  { "vtkMarchingCubes", -1, RefusedOn::AnyBCCVolume,
    "it extracts isosurfaces on the Cartesian grid", BCC_CONTOUR, nullptr },
  { "vtkFlyingEdges2D", -1, RefusedOn::AnyBCCVolume,
    "it extracts isolines on the Cartesian grid", BCC_CONTOUR, nullptr },
  { "vtkFlyingEdges3D", -1, RefusedOn::AnyBCCVolume,
    "it extracts isosurfaces on the Cartesian grid", BCC_CONTOUR, nullptr },
  { "vtkSynchronizedTemplates2D", -1, RefusedOn::AnyBCCVolume,
    "it extracts isolines on the Cartesian grid", BCC_CONTOUR, nullptr },
  { "vtkSynchronizedTemplates3D", -1, RefusedOn::AnyBCCVolume,
    "it extracts isosurfaces on the Cartesian grid", BCC_CONTOUR, nullptr },
  // Extract Subset: vtkPVExtractVOI drives vtkExtractVOI itself.
  { "vtkPVExtractVOI", 0, RefusedOn::AnyBCCVolume,
    "its sample rates subsample the storage indices as a Cartesian grid", BCC_SUBSET, nullptr },
  // In ParaView a plain vtkExtractVOI is the Slice representation's plane.
  { "vtkExtractVOI", -1, RefusedOn::AnyBCCVolume,
    "its sample rates subsample the storage indices as a Cartesian grid", "vtkBCCExtractVOI",
    "the \"BCC Slice\" representation (ParaView's Slice representation extracts its plane with "
    "vtkExtractVOI) or \"BCC Extract Subset\" (vtkBCCExtractVOI)",
    nullptr },
  // Plot Over Line (its cell-boundary sampling intersects the cells).
  { "vtkPVProbeLineFilter", 0, RefusedOn::AnyBCCVolume,
    "it probes along the line through a cell locator of the whole volume", BCC_LINE, nullptr },
  { "vtkProbeLineFilter", 0, RefusedOn::AnyBCCVolume,
    "it probes along the line through a cell locator of the whole volume", BCC_LINE, nullptr },
  // Probes: a BCC input's points are placed on the Cartesian grid; a BCC
  // source is interpolated through FindCell (correct on vtkBCCImageData).
  { "vtkResampleWithDataSet", 0, RefusedOn::AnyBCCVolume,
    "it places the points of an image input on the Cartesian grid", BCC_PROBE, nullptr },
  { "vtkResampleWithDataSet", 1, RefusedOn::PlainBCCImage,
    "it interpolates the source through its cells", BCC_VIEW, nullptr },
  { "vtkProbeFilter", 0, RefusedOn::AnyBCCVolume,
    "it places the probe points of an image input on the Cartesian grid", BCC_PROBE, nullptr },
  { "vtkProbeFilter", 1, RefusedOn::PlainBCCImage,
    "it interpolates the source through its cells", BCC_VIEW, nullptr },
  { "vtkResampleToImage", -1, RefusedOn::AnyBCCVolume,
    "it resamples image data on the Cartesian grid", BCC_TO_CARTESIAN, nullptr },
  // Gradients.
  { "vtkGradientFilter", 0, RefusedOn::AnyBCCVolume,
    "it differentiates image data with a Cartesian finite-difference stencil", BCC_GRADIENT,
    nullptr },
  { "vtkImageGradient", -1, RefusedOn::AnyBCCVolume,
    "it differentiates with a Cartesian finite-difference stencil", BCC_GRADIENT, nullptr },
  { "vtkImageGradientMagnitude", -1, RefusedOn::AnyBCCVolume,
    "it differentiates with a Cartesian finite-difference stencil", BCC_GRADIENT, nullptr },
  // Cell measures and meshes made from the extent.
  { "vtkCellSizeFilter", 0, RefusedOn::AnyBCCVolume,
    "it gives every cell of image data the volume of a Cartesian voxel",
    BCC_TETRAHEDRA("apply vtkCellSizeFilter to", "apply Cell Size to"), nullptr },
  { "vtkDataSetSurfaceFilter", 0, RefusedOn::AnyBCCVolume,
    "it builds the surface of image data from the Cartesian extent",
    BCC_TETRAHEDRA("extract the surface of", "apply Extract Surface to"),
    nullptr },
  { "vtkGeometryFilter", 0, RefusedOn::AnyBCCVolume,
    "it builds the surface of image data from the Cartesian extent",
    BCC_TETRAHEDRA("extract the surface of", "apply Extract Surface to"),
    nullptr },
  { "vtkDataSetTriangleFilter", 0, RefusedOn::AnyBCCVolume,
    "it tetrahedralizes image data as Cartesian voxels",
    "vtkBCCImageDataToUnstructuredGrid (the lattice's Delaunay tetrahedra)",
    "\"BCC To Tetrahedra\" (vtkBCCImageDataToUnstructuredGrid)", nullptr },
  { "vtkWarpScalar", 0, RefusedOn::AnyBCCVolume,
    "it turns image data into a Cartesian vtkStructuredGrid",
    BCC_TETRAHEDRA("warp", "apply Warp By Scalar to"), nullptr },
  { "vtkWarpVector", 0, RefusedOn::AnyBCCVolume,
    "it turns image data into a Cartesian vtkStructuredGrid",
    BCC_TETRAHEDRA("warp", "apply Warp By Vector to"), nullptr },
  { "vtkTransformFilter", 0, RefusedOn::AnyBCCVolume,
    "it turns image data into a Cartesian vtkStructuredGrid",
    BCC_TETRAHEDRA("transform", "apply Transform to"), nullptr },
  { "vtkImageDataToPointSet", -1, RefusedOn::AnyBCCVolume,
    "it makes a vtkStructuredGrid with the Cartesian points of the extent",
    BCC_TETRAHEDRA("use", "use"), nullptr },
  { "vtkImageDataGeometryFilter", -1, RefusedOn::AnyBCCVolume,
    "it makes points and faces on the Cartesian grid",
    BCC_TETRAHEDRA("extract the surface of", "apply Extract Surface to"), nullptr },
  // The vtkDataSet API: correct on a vtkBCCImageData only.
  { "vtkArrayCalculator", 0, RefusedOn::PlainBCCImage,
    "its function reads the point coordinates", BCC_VIEW, &UsesCoordinates },
  { "vtkThreshold", 0, RefusedOn::PlainBCCImage, "it copies the cells and points", BCC_VIEW,
    nullptr },
  { "vtkPVGlyphFilter", 0, RefusedOn::PlainBCCImage, "it places glyphs at the points", BCC_VIEW,
    nullptr },
  { "vtkGlyph3D", 0, RefusedOn::PlainBCCImage, "it places glyphs at the points", BCC_VIEW,
    nullptr },
  { "vtkCellCenters", 0, RefusedOn::PlainBCCImage, "it computes the centres of the cells",
    BCC_VIEW, nullptr },
  { "vtkPointDataToCellData", 0, RefusedOn::PlainBCCImage, "it averages over the cells",
    BCC_VIEW, nullptr },
  { "vtkCellDataToPointData", 0, RefusedOn::PlainBCCImage, "it averages over the cells",
    BCC_VIEW, nullptr },
  { "vtkShrinkFilter", 0, RefusedOn::PlainBCCImage, "it copies the cells and points", BCC_VIEW,
    nullptr },
  { "vtkExtractGeometry", 0, RefusedOn::PlainBCCImage, "it copies the cells and points",
    BCC_VIEW, nullptr },
  { "vtkExtractCells", 0, RefusedOn::PlainBCCImage, "it copies the cells and points", BCC_VIEW,
    nullptr },
  { "vtkMaskPoints", 0, RefusedOn::PlainBCCImage, "it copies the points", BCC_VIEW, nullptr },
  { "vtkElevationFilter", 0, RefusedOn::PlainBCCImage, "it reads the point coordinates",
    BCC_VIEW, nullptr },
  { "vtkOutlineFilter", 0, RefusedOn::PlainBCCImage, "it outlines the bounds", BCC_VIEW,
    nullptr },
  { "vtkIntegrateAttributes", 0, RefusedOn::PlainBCCImage, "it integrates over the cells",
    BCC_VIEW, nullptr },
  { "vtkStreamTracer", 0, RefusedOn::PlainBCCImage, "it interpolates through the cells",
    BCC_VIEW, nullptr },
  // Everything else that works on image samples as a grid.
  { "vtkImageAlgorithm", -1, RefusedOn::AnyBCCVolume,
    "image algorithms process the samples as a Cartesian grid", BCC_TO_CARTESIAN, nullptr },
};

#undef BCC_SLICE
#undef BCC_CLIP
#undef BCC_CONTOUR
#undef BCC_GRADIENT
#undef BCC_SUBSET
#undef BCC_LINE
#undef BCC_PROBE
#undef BCC_TO_CARTESIAN
#undef BCC_TETRAHEDRA
#undef BCC_VIEW

// The rule for (algorithm, port), or nullptr.
const CartesianOnlyRule* FindRule(vtkAlgorithm* algorithm, int port)
{
  if (!algorithm || std::strncmp(algorithm->GetClassName(), "vtkBCC", 6) == 0)
  {
    return nullptr;
  }
  bool classMatched = false;
  for (const CartesianOnlyRule& rule : Rules)
  {
    if (classMatched && !algorithm->IsA(rule.ClassName))
    {
      break; // the rules of the first matching class are over
    }
    if (algorithm->IsA(rule.ClassName))
    {
      classMatched = true;
      if ((rule.Port < 0 || rule.Port == port) &&
        (!rule.Condition || rule.Condition(algorithm)))
      {
        return &rule;
      }
    }
  }
  return nullptr;
}

// True when `object`, or a leaf of it when it is a composite data set,
// satisfies `test`.
template <typename Test>
bool AnyLeaf(vtkDataObject* object, Test test)
{
  if (test(object))
  {
    return true;
  }
  auto* composite = vtkCompositeDataSet::SafeDownCast(object);
  if (!composite)
  {
    return false;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    if (test(it->GetCurrentDataObject()))
    {
      return true;
    }
  }
  return false;
}

// True when `object` (or a leaf of it) is a plain vtkImageData carrying the
// description: its vtkDataSet API is the Cartesian grid's.
bool ContainsPlainBCCImage(vtkDataObject* object)
{
  return AnyLeaf(object, [](vtkDataObject* leaf) {
    return leaf && !vtkBCCImageData::SafeDownCast(leaf) &&
      vtkBCCImageData::HasLatticeDescription(leaf);
  });
}

// Access to vtkAlgorithm's (protected) default executive prototype.
class PrototypeAccess : public vtkAlgorithm
{
public:
  static vtkExecutive* Get() { return vtkAlgorithm::DefaultExecutivePrototype; }
};

// The prototype that was the default before Install().
vtkSmartPointer<vtkExecutive>& PreviousPrototype()
{
  static vtkSmartPointer<vtkExecutive> previous;
  return previous;
}
}

//------------------------------------------------------------------------------
vtkBCCPipelineGuard::vtkBCCPipelineGuard() = default;

//------------------------------------------------------------------------------
vtkBCCPipelineGuard::~vtkBCCPipelineGuard() = default;

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::Install()
{
  if (vtkBCCPipelineGuard::IsInstalled())
  {
    return;
  }
  PreviousPrototype() = PrototypeAccess::Get();
  vtkNew<vtkBCCPipelineGuard> prototype;
  vtkAlgorithm::SetDefaultExecutivePrototype(prototype);
}

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::Uninstall()
{
  if (!vtkBCCPipelineGuard::IsInstalled())
  {
    return;
  }
  vtkAlgorithm::SetDefaultExecutivePrototype(PreviousPrototype());
  PreviousPrototype() = nullptr;
}

//------------------------------------------------------------------------------
bool vtkBCCPipelineGuard::IsInstalled()
{
  vtkExecutive* prototype = PrototypeAccess::Get();
  // By name: the ParaView guard lives in the plugin, outside this module.
  return prototype &&
    (prototype->IsA("vtkBCCPipelineGuard") || prototype->IsA("vtkBCCParaViewPipelineGuard"));
}

//------------------------------------------------------------------------------
const char* vtkBCCPipelineGuard::GetCartesianOnlyReason(vtkAlgorithm* algorithm, int port)
{
  const CartesianOnlyRule* rule = FindRule(algorithm, port);
  return (rule && rule->When == RefusedOn::AnyBCCVolume) ? rule->Why : nullptr;
}

//------------------------------------------------------------------------------
std::string vtkBCCPipelineGuard::GetRefusal(
  vtkAlgorithm* algorithm, int port, vtkDataObject* input, int style)
{
  const CartesianOnlyRule* rule = FindRule(algorithm, port);
  if (!rule)
  {
    return std::string();
  }
  const bool plainOnly = rule->When == RefusedOn::PlainBCCImage;
  if (plainOnly ? !ContainsPlainBCCImage(input) : !vtkBCCPipelineGuard::ContainsBCCVolume(input))
  {
    return std::string();
  }
  std::string message = algorithm->GetClassName();
  message += " would treat the samples of a BCC lattice as Cartesian (BCC volume on input port ";
  message += std::to_string(port);
  message += "): ";
  message += rule->Why;
  if (plainOnly)
  {
    message += ", and its input is a plain vtkImageData carrying the lattice description, whose "
               "points and cells are those of the Cartesian grid";
  }
  message += "; use ";
  message += style == PARAVIEW_MENU ? rule->UseParaView : rule->UseVTK;
  message += " instead.";
  return message;
}

//------------------------------------------------------------------------------
bool vtkBCCPipelineGuard::ContainsBCCVolume(vtkDataObject* object)
{
  return AnyLeaf(object, &vtkBCCImageData::HasLatticeDescription);
}

//------------------------------------------------------------------------------
int vtkBCCPipelineGuard::CheckInputs(
  vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec, int style, std::string* message)
{
  for (int port = 0; algorithm && port < algorithm->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inInfoVec[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* inInfo = inInfoVec[port]->GetInformationObject(i);
      std::string refusal = vtkBCCPipelineGuard::GetRefusal(
        algorithm, port, inInfo->Get(vtkDataObject::DATA_OBJECT()), style);
      if (!refusal.empty())
      {
        if (message)
        {
          *message = refusal;
        }
        return port;
      }
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
bool vtkBCCPipelineGuard::Refuse(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec,
  int style, vtkMTimeType* lastReported)
{
  std::string message;
  if (vtkBCCPipelineGuard::CheckInputs(algorithm, inInfoVec, style, &message) < 0)
  {
    return false;
  }
  // The same refusal is reported once: again only once the algorithm was
  // modified. (Not the inputs: ParaView regenerates an empty image output's
  // upstream on every update, since the empty extent never satisfies the
  // request.)
  const vtkMTimeType stamp = algorithm->GetMTime();
  if (!lastReported || stamp > *lastReported)
  {
    vtkErrorWithObjectMacro(algorithm, << message.c_str());
    if (lastReported)
    {
      *lastReported = stamp;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::RestorePlainOutputs(
  vtkInformationVector* outInfoVec, StandIns& standIns)
{
  const int ports = outInfoVec ? outInfoVec->GetNumberOfInformationObjects() : 0;
  for (int port = 0; port < ports && port < static_cast<int>(standIns.size()); ++port)
  {
    vtkInformation* outInfo = outInfoVec->GetInformationObject(port);
    auto& standIn = standIns[port];
    if (standIn.first && outInfo->Get(vtkDataObject::DATA_OBJECT()) == standIn.first)
    {
      // The algorithm gets its own output object back (it may deliver
      // Cartesian data next time; a caller may hold it). Not SetOutputData():
      // that would reset the pipeline information.
      outInfo->Set(vtkDataObject::DATA_OBJECT(), standIn.second);
    }
    standIn.first = nullptr;
    standIn.second = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::EmptyOutputs(vtkInformationVector* outInfoVec)
{
  for (int port = 0; outInfoVec && port < outInfoVec->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output =
          outInfoVec->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::FinishOutputs(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec,
  vtkInformationVector* outInfoVec, StandIns& standIns)
{
  if (!algorithm || std::strncmp(algorithm->GetClassName(), "vtkBCC", 6) == 0)
  {
    return; // the suite's algorithms make their outputs right themselves
  }
  // Whether the first input is BCC (an algorithm without inputs, a reader,
  // makes its description itself).
  bool firstInputIsBCC = algorithm->GetNumberOfInputPorts() == 0;
  for (int i = 0; !firstInputIsBCC && algorithm->GetNumberOfInputPorts() > 0 &&
       i < inInfoVec[0]->GetNumberOfInformationObjects();
       ++i)
  {
    firstInputIsBCC = vtkBCCPipelineGuard::ContainsBCCVolume(
      inInfoVec[0]->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
  }
  const char* name = vtkBCCImageData::GetLatticeArrayName();
  for (int port = 0; outInfoVec && port < outInfoVec->GetNumberOfInformationObjects(); ++port)
  {
    vtkInformation* outInfo = outInfoVec->GetInformationObject(port);
    vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
    if (!output || vtkCompositeDataSet::SafeDownCast(output) || !output->GetFieldData() ||
      !output->GetFieldData()->GetAbstractArray(name))
    {
      continue;
    }
    const bool image = vtkImageData::SafeDownCast(output) != nullptr;
    if (!image || !firstInputIsBCC)
    {
      // Not a lattice (or not this input's lattice): drop the description
      // without touching field data the output may share with its input.
      vtkNew<vtkFieldData> fieldData;
      fieldData->ShallowCopy(output->GetFieldData());
      fieldData->RemoveArray(name);
      output->SetFieldData(fieldData);
      continue;
    }
    if (std::strcmp(output->GetClassName(), "vtkImageData") == 0 &&
      !outInfo->Get(vtkAlgorithm::ABORTED()) && vtkBCCImageData::HasLatticeDescription(output))
    {
      // A plain image carrying the description: hand consumers the
      // vtkBCCImageData view, whose points and cells are the lattice's.
      vtkNew<vtkBCCImageData> lattice;
      lattice->ShallowCopy(output);
      // What the pipeline recorded on the data it generated (piece, ghost
      // levels, time), so that it does not execute again for the request.
      vtkInformation* from = output->GetInformation();
      vtkInformation* to = lattice->GetInformation();
      to->CopyEntry(from, vtkDataObject::DATA_PIECE_NUMBER());
      to->CopyEntry(from, vtkDataObject::DATA_NUMBER_OF_PIECES());
      to->CopyEntry(from, vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS());
      to->CopyEntry(from, vtkDataObject::DATA_TIME_STEP());
      lattice->DataHasBeenGenerated();
      standIns.resize(std::max(standIns.size(), static_cast<size_t>(port + 1)));
      standIns[port] = { vtkSmartPointer<vtkDataObject>(lattice), output };
      outInfo->Set(vtkDataObject::DATA_OBJECT(), lattice);
    }
  }
}

//------------------------------------------------------------------------------
int vtkBCCPipelineGuard::ExecuteData(
  vtkInformation* request, vtkInformationVector** inInfoVec, vtkInformationVector* outInfoVec)
{
  vtkAlgorithm* algorithm = this->GetAlgorithm();
  vtkBCCPipelineGuard::RestorePlainOutputs(outInfoVec, this->Replaced);
  if (vtkBCCPipelineGuard::Refuse(algorithm, inInfoVec, VTK_CLASSES, &this->LastRefusal))
  {
    // Refused: the outputs are prepared as for an execution and left
    // empty, without running the algorithm.
    this->ExecuteDataStart(request, inInfoVec, outInfoVec);
    vtkBCCPipelineGuard::EmptyOutputs(outInfoVec);
    this->ExecuteDataEnd(request, inInfoVec, outInfoVec);
    return 1;
  }
  const int result = this->Superclass::ExecuteData(request, inInfoVec, outInfoVec);
  vtkBCCPipelineGuard::FinishOutputs(algorithm, inInfoVec, outInfoVec, this->Replaced);
  return result;
}

//------------------------------------------------------------------------------
void vtkBCCPipelineGuard::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (vtkBCCPipelineGuard::IsInstalled() ? "yes" : "no") << "\n";
}
