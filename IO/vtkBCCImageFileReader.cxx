#include "vtkBCCImageFileReader.h"

#include "vtkBCCAllocation.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInflater.h"
#include "vtkBCCRawReader.h"
#include "vtkBCCSislReader.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLImageDataReader.h"

#include "bccFileAccess.h"
#include "bccImageFiles.h"
#include "bccSidecar.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>

#include <sys/stat.h>

vtkStandardNewMacro(vtkBCCImageFileReader);

struct vtkBCCImageFileReader::Internals
{
  // The pre-check of the file as last checked: the reader's MTime, the file's
  // name, time and size, and its sidecar's time and size (-1: none).
  vtkMTimeType CheckedMTime = 0;
  std::string CheckedFile;
  long long CheckedTime = -1;
  long long CheckedSize = -1;
  long long CheckedSidecarTime = -1;
  long long CheckedSidecarSize = -1;
  bcc::files::FileKind Kind = bcc::files::FileKind::Unknown;
  bcc::files::CheckResult Result;
  bcc::files::ImageFileDescription Description;
  unsigned long Code = vtkErrorCode::NoError;
  bool IsBCC = false;
  // A headerless raw file described by its sidecar (no content to sniff).
  bool Raw = false;
  bcc::sidecar::Sidecar RawSidecar;
};

namespace
{
// The name of a format recognised by its content; nullptr for the others.
const char* FormatName(bcc::files::FileKind kind)
{
  switch (kind)
  {
    case bcc::files::FileKind::Sisl:
      return "sisl";
    case bcc::files::FileKind::Nrrd:
      return "nrrd";
    case bcc::files::FileKind::MetaImage:
      return "metaimage";
    case bcc::files::FileKind::VTI:
      return "vti";
    default:
      return nullptr;
  }
}

unsigned long ErrorCodeOf(bcc::files::Failure failure)
{
  switch (failure)
  {
    case bcc::files::Failure::None:
      return vtkErrorCode::NoError;
    case bcc::files::Failure::CannotOpen:
      return vtkErrorCode::CannotOpenFileError;
    case bcc::files::Failure::PrematureEnd:
      return vtkErrorCode::PrematureEndOfFileError;
    default:
      return vtkErrorCode::FileFormatError;
  }
}

int VTKTypeOf(const std::string& name)
{
  if (name == "int8" || name == "Int8")
  {
    return VTK_SIGNED_CHAR;
  }
  if (name == "uint8" || name == "UInt8")
  {
    return VTK_UNSIGNED_CHAR;
  }
  if (name == "int16" || name == "Int16")
  {
    return VTK_SHORT;
  }
  if (name == "uint16" || name == "UInt16")
  {
    return VTK_UNSIGNED_SHORT;
  }
  if (name == "int32" || name == "Int32")
  {
    return VTK_INT;
  }
  if (name == "uint32" || name == "UInt32")
  {
    return VTK_UNSIGNED_INT;
  }
  if (name == "int64" || name == "Int64")
  {
    return VTK_LONG_LONG;
  }
  if (name == "uint64" || name == "UInt64")
  {
    return VTK_UNSIGNED_LONG_LONG;
  }
  if (name == "float32" || name == "Float32")
  {
    return VTK_FLOAT;
  }
  if (name == "float64" || name == "Float64")
  {
    return VTK_DOUBLE;
  }
  return 0;
}

// Collects the first error (and the warnings) an inner reader or its executive reports.
struct ErrorCollector
{
  std::string Error;
  std::vector<std::string> Warnings;
  static void Callback(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorCollector*>(clientData);
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      if (self->Error.empty() || self->Error.find("returned failure for request") != std::string::npos)
      {
        self->Error = text;
      }
    }
    else
    {
      self->Warnings.push_back(text);
    }
  }
};

// The reason of a VTK message, without its "ERROR: In file, line N\nClass (0x..): " head.
std::string CleanMessage(const std::string& text)
{
  std::string line = text;
  const auto newline = line.find('\n');
  if (line.compare(0, 3, "In ") == 0 && newline != std::string::npos)
  {
    line = line.substr(newline + 1);
  }
  const auto paren = line.find("): ");
  if (paren != std::string::npos && line.find("(0x") != std::string::npos &&
    line.find("(0x") < paren)
  {
    line = line.substr(paren + 3);
  }
  while (!line.empty() && (line.back() == '\n' || line.back() == ' '))
  {
    line.pop_back();
  }
  return line;
}
}

//------------------------------------------------------------------------------
vtkBCCImageFileReader::vtkBCCImageFileReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkBCCImageFileReader::~vtkBCCImageFileReader()
{
  this->SetFileName(nullptr);
  this->SetReadOptions(nullptr);
  delete this->Internal;
}

//------------------------------------------------------------------------------
int vtkBCCImageFileReader::CanReadFile(const char* fileName)
{
  return fileName &&
      (bcc::files::SniffFile(fileName) != bcc::files::FileKind::Unknown ||
        bcc::sidecar::FormatOf(fileName) == bcc::sidecar::RawFormat)
    ? 1
    : 0;
}

//------------------------------------------------------------------------------
const char* vtkBCCImageFileReader::SniffFileFormat(const char* fileName)
{
  if (!fileName)
  {
    return "";
  }
  if (const char* name = FormatName(bcc::files::SniffFile(fileName)))
  {
    return name;
  }
  return bcc::io::IrregularFileReason(fileName).empty() &&
      bcc::sidecar::FormatOf(fileName) == bcc::sidecar::RawFormat
    ? "raw"
    : "";
}

//------------------------------------------------------------------------------
unsigned long long vtkBCCImageFileReader::GetMemoryBudget()
{
  return static_cast<unsigned long long>(bcc::files::MemoryBudget());
}

//------------------------------------------------------------------------------
const char* vtkBCCImageFileReader::GetFileFormat()
{
  const char* name = FormatName(this->Internal->Kind);
  return name ? name : (this->Internal->Raw ? "raw" : "");
}

//------------------------------------------------------------------------------
bool vtkBCCImageFileReader::CheckFile()
{
  Internals& in = *this->Internal;
  const std::string fileName = this->FileName ? this->FileName : "";
  struct stat info;
  const bool exists = !fileName.empty() && ::stat(fileName.c_str(), &info) == 0;
  const long long time = exists ? static_cast<long long>(info.st_mtime) : -1;
  const long long size = exists ? static_cast<long long>(info.st_size) : -1;
  struct stat sidecarInfo;
  const bool hasSidecar =
    exists && ::stat(bcc::sidecar::PathOf(fileName).c_str(), &sidecarInfo) == 0;
  const long long sidecarTime = hasSidecar ? static_cast<long long>(sidecarInfo.st_mtime) : -1;
  const long long sidecarSize = hasSidecar ? static_cast<long long>(sidecarInfo.st_size) : -1;
  if (exists && this->GetMTime() == in.CheckedMTime && fileName == in.CheckedFile &&
    time == in.CheckedTime && size == in.CheckedSize && sidecarTime == in.CheckedSidecarTime &&
    sidecarSize == in.CheckedSidecarSize)
  {
    return in.Result.Ok(); // the passes of one update share one check
  }
  in = Internals();
  in.CheckedMTime = this->GetMTime();
  in.CheckedFile = fileName;
  in.CheckedTime = time;
  in.CheckedSize = size;
  in.CheckedSidecarTime = sidecarTime;
  in.CheckedSidecarSize = sidecarSize;
  if (fileName.empty())
  {
    in.Result = { bcc::files::Failure::CannotOpen, "no FileName was set" };
    in.Code = vtkErrorCode::NoFileNameError;
    return false;
  }
  bool missing = false;
  const std::string irregular = bcc::io::IrregularFileReason(fileName, &missing);
  if (missing)
  {
    in.Result = { bcc::files::Failure::CannotOpen, "no such file" };
    in.Code = vtkErrorCode::FileNotFoundError;
    return false;
  }
  if (!irregular.empty() || !std::ifstream(fileName, std::ios::binary))
  {
    // A FIFO or a device is refused before it is opened (opening may block).
    in.Result = { bcc::files::Failure::CannotOpen,
      irregular.empty() ? std::string("the file cannot be opened for reading") : irregular };
    in.Code = vtkErrorCode::CannotOpenFileError;
    return false;
  }
  in.Kind = bcc::files::SniffFile(fileName);
  // The sidecar of a sisl or raw file: a FIFO or a device there is refused, never opened.
  const std::string sidecarPath = bcc::sidecar::PathOf(fileName);
  bool noSidecar = false;
  const std::string sidecarIrregular = bcc::io::IrregularFileReason(sidecarPath, &noSidecar);
  if ((in.Kind == bcc::files::FileKind::Sisl || in.Kind == bcc::files::FileKind::Unknown) &&
    !noSidecar && !sidecarIrregular.empty())
  {
    in.Result = { bcc::files::Failure::CannotOpen,
      "its sidecar " + sidecarPath + " cannot be read: " + sidecarIrregular };
    in.Code = vtkErrorCode::CannotOpenFileError;
    return false;
  }
  const bool options = this->ReadOptions && *this->ReadOptions;
  if (options && in.Kind != bcc::files::FileKind::Unknown &&
    in.Kind != bcc::files::FileKind::Sisl)
  {
    in.Result = { bcc::files::Failure::FileFormat,
      std::string(FormatName(in.Kind)) + " files take no read options (got " +
        this->ReadOptions + ")" };
    in.Code = vtkErrorCode::UserError;
    return false;
  }
  const bool rawName = fileName.size() >= 4 &&
    bcc::files::detail::Lower(fileName.substr(fileName.size() - 4)) == ".raw";
  if (in.Kind == bcc::files::FileKind::Unknown &&
    (options || rawName || bcc::sidecar::FormatOf(fileName) == bcc::sidecar::RawFormat))
  {
    return this->CheckRawFile(static_cast<std::uint64_t>(size));
  }
  if (in.Kind == bcc::files::FileKind::Unknown)
  {
    in.Result = { bcc::files::Failure::FileFormat,
      "its content is none of sisl, NRRD, MetaImage or VTK XML image data" };
    in.Code = vtkErrorCode::UnrecognizedFileTypeError;
    return false;
  }
  const bcc::files::Inflater inflater = bcc::files::CountingInflater();
  in.Result = bcc::files::CheckImageFile(fileName, in.Kind, in.Description, &inflater);
  in.Code = ErrorCodeOf(in.Result.Class);
  const auto& names = in.Description.FieldArrayNames;
  in.IsBCC = in.Kind == bcc::files::FileKind::Sisl ||
    std::find(names.begin(), names.end(), vtkBCCImageData::GetLatticeArrayName()) != names.end();
  return in.Result.Ok();
}

//------------------------------------------------------------------------------
bool vtkBCCImageFileReader::CheckRawFile(std::uint64_t fileSize)
{
  Internals& in = *this->Internal;
  in.Raw = true;
  std::string error;
  bcc::sidecar::Sidecar& s = in.RawSidecar;
  const std::string options = this->ReadOptions ? this->ReadOptions : "";
  const bool described =
    bcc::sidecar::Read(this->FileName, s, error, options, bcc::sidecar::RawFormat);
  if (!error.empty() || !described)
  {
    in.Result = { bcc::files::Failure::FileFormat,
      described || !error.empty() ? error
                 : "a .raw file needs dims and scalar_type (give them as read options or in a "
                   ".json sidecar)" };
    // A missing description or a bad read option is the caller's to fix; a
    // sidecar that breaks its rules is the file's fault.
    in.Code = error.empty() || error.compare(0, 13, "read options:") == 0
      ? vtkErrorCode::UserError
      : vtkErrorCode::FileFormatError;
    return false;
  }
  const int elementSize = bcc::sidecar::ElementSizeOf(s.ScalarType);
  const long double bytes = static_cast<long double>(elementSize) * s.Components *
    s.Dimensions[0] * s.Dimensions[1] * s.Dimensions[2];
  std::ostringstream why;
  if (bytes > static_cast<long double>(bcc::files::MemoryBudget()))
  {
    why << "the sidecar's " << s.Dimensions[0] << "x" << s.Dimensions[1] << "x" << s.Dimensions[2]
        << " x " << s.Components << " samples need " << std::fixed << std::setprecision(0) << bytes
        << " bytes, over the memory budget of " << bcc::files::MemoryBudget()
        << " bytes (VTKBCC_MEMORY_BUDGET)";
    in.Result = { bcc::files::Failure::OverBudget, why.str() };
    in.Code = vtkErrorCode::FileFormatError;
    return false;
  }
  const long double expected = bytes + static_cast<long double>(s.HeaderSize);
  if (expected != static_cast<long double>(fileSize))
  {
    why << "the file has " << fileSize << " bytes, its sidecar describes " << std::fixed
        << std::setprecision(0) << expected;
    const bool shorter = static_cast<long double>(fileSize) < expected;
    in.Result = { shorter ? bcc::files::Failure::PrematureEnd : bcc::files::Failure::FileFormat,
      why.str() };
    in.Code = ErrorCodeOf(in.Result.Class);
    return false;
  }
  bcc::files::ImageFileDescription& d = in.Description;
  d.Components = s.Components;
  d.ScalarType = s.ScalarType;
  for (int a = 0; a < 3; ++a)
  {
    d.Dimensions[a] = s.Dimensions[a];
    d.Spacing[a] = s.Spacing[a];
    d.Origin[a] = s.Origin[a];
    d.WholeExtent[2 * a] = 0;
    d.WholeExtent[2 * a + 1] = s.Dimensions[a] - 1;
  }
  in.IsBCC = s.Lattice == "bcc";
  in.Result = bcc::files::CheckResult{};
  in.Code = vtkErrorCode::NoError;
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCImageFileReader::Fail(
  unsigned long code, const std::string& reason, vtkInformationVector* outputVector)
{
  this->SetErrorCode(code);
  // An inner reader's reason already names the file: said once.
  const std::string head = "Cannot read '" + std::string(this->FileName ? this->FileName : "") + "': ";
  const std::string why = reason.compare(0, head.size(), head) == 0 ? reason.substr(head.size()) : reason;
  vtkErrorMacro(<< head << why);
  if (outputVector)
  {
    if (vtkDataObject* output =
          outputVector->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
bool vtkBCCImageFileReader::OutputIsBCC(int)
{
  return this->Internal->IsBCC;
}

//------------------------------------------------------------------------------
int vtkBCCImageFileReader::RequestDataObject(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  // The output type follows the content (BCC or not); a refused file gets a
  // plain, empty vtkImageData and its error in RequestInformation.
  this->CheckFile();
  return this->Superclass::RequestDataObject(request, inInfo, outInfo);
}

//------------------------------------------------------------------------------
int vtkBCCImageFileReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->CheckFile())
  {
    return this->Fail(this->Internal->Code, this->Internal->Result.Reason, outputVector);
  }
  const bcc::files::ImageFileDescription& d = this->Internal->Description;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->Internal->Kind == bcc::files::FileKind::Sisl)
  {
    // The sisl reader knows its geometry (sidecar, defaults): ask it.
    vtkNew<vtkBCCSislReader> sisl;
    sisl->SetFileName(this->FileName);
    sisl->SetReadOptions(this->ReadOptions);
    ErrorCollector collector;
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&ErrorCollector::Callback);
    command->SetClientData(&collector);
    sisl->AddObserver(vtkCommand::ErrorEvent, command);
    sisl->AddObserver(vtkCommand::WarningEvent, command); // said once, by RequestData's reader
    sisl->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, command);
    sisl->UpdateInformation();
    if (!collector.Error.empty() || sisl->GetErrorCode())
    {
      return this->Fail(sisl->GetErrorCode() ? sisl->GetErrorCode() : vtkErrorCode::FileFormatError,
        collector.Error.empty() ? std::string("the sisl reader failed") : CleanMessage(collector.Error),
        outputVector);
    }
    vtkInformation* sislInfo = sisl->GetOutputInformation(0);
    outInfo->CopyEntry(sislInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    outInfo->CopyEntry(sislInfo, vtkDataObject::SPACING());
    outInfo->CopyEntry(sislInfo, vtkDataObject::ORIGIN());
    // Pieces: the requested extent is cut from the volume (RequestData).
    outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
    return 1;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), d.WholeExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), d.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), d.Origin, 3);
  if (const int type = VTKTypeOf(d.ScalarType))
  {
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, type, d.Components);
  }
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

namespace
{
// Decodes a NRRD payload from the header the pre-check parsed into a new image
// (`result`); on failure returns the reason and sets `code`.
std::string ReadNrrdPayload(vtkAlgorithm* self, const bcc::files::ImageFileDescription& d,
  vtkSmartPointer<vtkImageData>& result, unsigned long& code)
{
  const int type = VTKTypeOf(d.ScalarType);
  vtkSmartPointer<vtkDataArray> scalars;
  scalars.TakeReference(vtkDataArray::CreateDataArray(type));
  scalars->SetName("Scalars");
  scalars->SetNumberOfComponents(d.Components);
  const vtkIdType tuples = static_cast<vtkIdType>(d.Dimensions[0]) * d.Dimensions[1] * d.Dimensions[2];
  if (!bcc::AllocateTuples(self, scalars, tuples))
  {
    code = vtkErrorCode::FileFormatError;
    return "cannot allocate memory for the samples";
  }
  auto* storage = static_cast<char*>(scalars->GetVoidPointer(0));
  std::ifstream in(d.DataFile, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(d.DataOffset));
  std::string error;
  if (d.PayloadCompression == bcc::files::Compression::None)
  {
    in.read(storage, static_cast<std::streamsize>(d.PayloadBytes));
    if (static_cast<std::uint64_t>(in.gcount()) != d.PayloadBytes)
    {
      error = "the payload changed while it was read";
    }
  }
  else
  {
    const std::string packed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string unpacked;
    std::uint64_t produced = 0;
    error = bcc::files::InflateStream(d.PayloadCompression,
      reinterpret_cast<const unsigned char*>(packed.data()), packed.size(), d.PayloadBytes,
      produced, &unpacked);
    if (error.empty() && unpacked.size() != d.PayloadBytes)
    {
      error = "the payload changed while it was read";
    }
    std::copy(unpacked.begin(), unpacked.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(unpacked.size(), d.PayloadBytes)), storage);
  }
  if (!error.empty())
  {
    code = vtkErrorCode::PrematureEndOfFileError;
    return error;
  }
  const bool bigHost = bcc::io::HostByteOrder() == bcc::io::ByteOrder::Big;
  if (d.BigEndian != bigHost)
  {
    bcc::io::SwapBytes(storage, static_cast<std::uint64_t>(tuples) * d.Components,
      static_cast<unsigned>(scalars->GetDataTypeSize()));
  }
  result = vtkSmartPointer<vtkImageData>::New();
  result->SetExtent(0, d.Dimensions[0] - 1, 0, d.Dimensions[1] - 1, 0, d.Dimensions[2] - 1);
  result->SetSpacing(d.Spacing);
  result->SetOrigin(d.Origin);
  result->GetPointData()->SetScalars(scalars);
  return std::string();
}

// A vtkImageReader2 for a headerless Cartesian raw file described by its sidecar.
vtkSmartPointer<vtkAlgorithm> MakeCartesianRawReader(
  const char* fileName, const bcc::sidecar::Sidecar& s)
{
  auto cartesian = vtkSmartPointer<vtkImageReader2>::New();
  cartesian->SetFileName(fileName);
  cartesian->SetFileDimensionality(3);
  cartesian->SetDataExtent(0, s.Dimensions[0] - 1, 0, s.Dimensions[1] - 1, 0, s.Dimensions[2] - 1);
  cartesian->SetDataScalarType(VTKTypeOf(s.ScalarType)); // a valid sidecar names a valid type
  cartesian->SetNumberOfScalarComponents(s.Components);
  if (s.ByteOrder == "big")
  {
    cartesian->SetDataByteOrderToBigEndian();
  }
  else
  {
    cartesian->SetDataByteOrderToLittleEndian();
  }
  cartesian->SetHeaderSize(static_cast<unsigned long>(s.HeaderSize));
  cartesian->SetDataSpacing(s.Spacing[0], s.Spacing[1], s.Spacing[2]);
  cartesian->SetDataOrigin(s.Origin[0], s.Origin[1], s.Origin[2]);
  cartesian->FileLowerLeftOn();
  return cartesian;
}

// The inner reader for a checked file of the given kind (not NRRD).
vtkSmartPointer<vtkAlgorithm> MakeInnerReader(const char* fileName, const char* readOptions,
  bcc::files::FileKind kind, bool raw, bool isBCC, const bcc::sidecar::Sidecar& s)
{
  if (raw && isBCC)
  {
    auto bccRaw = vtkSmartPointer<vtkBCCRawReader>::New(); // applies the sidecar itself
    bccRaw->SetFileName(fileName);
    bccRaw->SetReadOptions(readOptions);
    return bccRaw;
  }
  if (raw)
  {
    return MakeCartesianRawReader(fileName, s);
  }
  if (kind == bcc::files::FileKind::Sisl)
  {
    auto sisl = vtkSmartPointer<vtkBCCSislReader>::New();
    sisl->SetFileName(fileName);
    sisl->SetReadOptions(readOptions);
    return sisl;
  }
  if (kind == bcc::files::FileKind::MetaImage)
  {
    auto meta = vtkSmartPointer<vtkMetaImageReader>::New();
    meta->SetFileName(fileName);
    return meta;
  }
  auto xml = vtkSmartPointer<vtkXMLImageDataReader>::New();
  xml->SetFileName(fileName);
  return xml;
}

// Why the image read is not what the header declared, with finite geometry ("" if it is).
// `checkShape`: compare the dimensions and components with the header's.
std::string OutputProblem(
  vtkImageData* result, const bcc::files::ImageFileDescription& d, bool checkShape)
{
  std::ostringstream why;
  double spacing[3], origin[3];
  int extent[6];
  result->GetSpacing(spacing);
  result->GetOrigin(origin);
  result->GetExtent(extent);
  for (int a = 0; a < 3 && why.str().empty(); ++a)
  {
    if (!std::isfinite(spacing[a]) || !std::isfinite(origin[a]))
    {
      why << "non-finite spacing or origin";
    }
    else if (!(spacing[a] > 0.0))
    {
      why << "spacing " << spacing[0] << " " << spacing[1] << " " << spacing[2] << " is not positive";
    }
    else if (!std::isfinite(origin[a] + extent[2 * a] * spacing[a]) ||
      !std::isfinite(origin[a] + extent[2 * a + 1] * spacing[a]))
    {
      why << "the bounds overflow";
    }
  }
  vtkDataArray* scalars = result->GetPointData()->GetScalars();
  if (why.str().empty() && result->GetNumberOfPoints() == 0)
  {
    why << "the reader produced no samples";
  }
  if (why.str().empty() && scalars && scalars->GetNumberOfTuples() != result->GetNumberOfPoints())
  {
    why << scalars->GetNumberOfTuples() << " samples for " << result->GetNumberOfPoints() << " points";
  }
  if (why.str().empty() && checkShape)
  {
    int dims[3];
    result->GetDimensions(dims);
    if (dims[0] != d.Dimensions[0] || dims[1] != d.Dimensions[1] || dims[2] != d.Dimensions[2])
    {
      why << "the reader made " << dims[0] << "x" << dims[1] << "x" << dims[2]
          << " samples, the header declares " << d.Dimensions[0] << "x" << d.Dimensions[1] << "x"
          << d.Dimensions[2];
    }
    else if (scalars && scalars->GetNumberOfComponents() != d.Components)
    {
      why << "the reader made " << scalars->GetNumberOfComponents()
          << " components, the header declares " << d.Components;
    }
  }
  if (why.str().empty())
  {
    const std::string latticeError = vtkBCCImageData::GetLatticeDescriptionError(result);
    if (!latticeError.empty())
    {
      why << latticeError;
    }
  }
  return why.str();
}

// A piece (distributed work): the requested extent, ghost planes included, cut from the
// volume read whole (the formats behind this reader are read whole); the pipeline then
// marks the ghost planes (vtkBCCImageData::GenerateGhostArray on a BCC output).
void CropToUpdateExtent(vtkImageData* output, vtkInformation* outInfo)
{
  if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    return;
  }
  int requested[6], have[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
  output->GetExtent(have);
  bool inside = true;
  bool smaller = false;
  for (int a = 0; a < 3; ++a)
  {
    requested[2 * a] = std::max(requested[2 * a], have[2 * a]);
    requested[2 * a + 1] = std::min(requested[2 * a + 1], have[2 * a + 1]);
    inside = inside && requested[2 * a] <= requested[2 * a + 1];
    smaller = smaller || requested[2 * a] > have[2 * a] || requested[2 * a + 1] < have[2 * a + 1];
  }
  if (!inside)
  {
    output->Initialize(); // a piece beyond the volume's planes: empty
  }
  else if (smaller)
  {
    output->Crop(requested);
  }
}
}

//------------------------------------------------------------------------------
int vtkBCCImageFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->CheckFile())
  {
    return this->Fail(this->Internal->Code, this->Internal->Result.Reason, outputVector);
  }
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  if (!output)
  {
    return this->Fail(vtkErrorCode::UnknownError, "the output is not image data", outputVector);
  }
  const bcc::files::ImageFileDescription& d = this->Internal->Description;
  // Up front: the decoded samples the header declares; the stock XML reader
  // holds the file's encoded blocks beside them (a 2x peak on a zlib .vti,
  // the memory benchmark's measurement), the other readers the array alone (10% margin).
  const double samples = static_cast<double>(d.Dimensions[0]) * d.Dimensions[1] * d.Dimensions[2];
  const int scalarType = VTKTypeOf(d.ScalarType);
  const double payload = samples * d.Components *
    (scalarType ? vtkAbstractArray::GetDataTypeSize(scalarType) : 8);
  const bool xml = this->Internal->Kind == bcc::files::FileKind::VTI;
  if (!bcc::CheckMemoryBudget(this, payload * (xml ? 2.2 : 1.1),
        "Reading '" + std::string(this->FileName) + "' (" +
          (d.ScalarType.empty() ? "" : d.ScalarType + " ") + "samples" +
          (xml ? " and the encoded file" : "") + ")",
        "read a sub-extent (UpdateExtent) or a smaller volume", samples))
  {
    this->SetErrorCode(vtkErrorCode::UnknownError);
    output->Initialize();
    return 0;
  }
  vtkSmartPointer<vtkImageData> result;
  this->UpdateProgress(0.0);
  if (this->Internal->Kind == bcc::files::FileKind::Nrrd)
  {
    // Decoded here from the header the pre-check parsed.
    unsigned long code = vtkErrorCode::NoError;
    const std::string error = ReadNrrdPayload(this, d, result, code);
    if (!error.empty())
    {
      return this->Fail(code, error, outputVector);
    }
  }
  else
  {
    const bcc::sidecar::Sidecar& s = this->Internal->RawSidecar;
    vtkSmartPointer<vtkAlgorithm> reader = MakeInnerReader(this->FileName, this->ReadOptions,
      this->Internal->Kind, this->Internal->Raw, this->Internal->IsBCC, s);
    ErrorCollector collector;
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&ErrorCollector::Callback);
    command->SetClientData(&collector);
    reader->AddObserver(vtkCommand::ErrorEvent, command);
    reader->AddObserver(vtkCommand::WarningEvent, command);
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, command);
    const int status = reader->GetExecutive()->Update();
    for (const auto& warning : collector.Warnings)
    {
      const std::string text = CleanMessage(warning);
      const std::string named = "'" + std::string(this->FileName) + "': ";
      vtkWarningMacro(<< (text.compare(0, named.size(), named) == 0 ? "" : named) << text);
    }
    if (!status || !collector.Error.empty() || reader->GetErrorCode())
    {
      return this->Fail(reader->GetErrorCode() ? reader->GetErrorCode() : vtkErrorCode::FileFormatError,
        collector.Error.empty() ? std::string("the reader failed") : CleanMessage(collector.Error),
        outputVector);
    }
    result = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    if (!result)
    {
      return this->Fail(vtkErrorCode::FileFormatError, "the reader produced no image", outputVector);
    }
    vtkPointData* pd = result->GetPointData();
    if (!pd->GetScalars() && pd->GetNumberOfArrays() > 0)
    {
      pd->SetActiveScalars(pd->GetArrayName(0));
    }
    if (this->Internal->Raw && !this->Internal->IsBCC && pd->GetScalars())
    {
      pd->GetScalars()->SetName(s.ArrayName.c_str()); // vtkImageReader2 has no name setting
    }
  }

  // The output must be what the header declared, with finite geometry.
  const bool checkShape = this->Internal->Kind != bcc::files::FileKind::Sisl &&
    !(this->Internal->Raw && this->Internal->IsBCC);
  const std::string why = OutputProblem(result, d, checkShape);
  if (!why.empty())
  {
    return this->Fail(vtkErrorCode::FileFormatError, why, outputVector);
  }
  output->ShallowCopy(result);
  if (vtkBCCImageData::SafeDownCast(output))
  {
    vtkBCCImageData::AddLatticeDescription(output); // restores it on a BCC output
  }
  CropToUpdateExtent(output, outputVector->GetInformationObject(0));
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCImageFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileFormat: " << this->GetFileFormat() << "\n";
}
