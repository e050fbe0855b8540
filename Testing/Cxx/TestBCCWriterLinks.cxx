// Tests that the suite's C++ writers write through symbolic links
// (bcc::io::FollowLinks in AtomicFileWriter): a write to a link, a chain of
// links or a dangling link replaces the file the link points to, the links
// stay links, and nothing named "<link>.partial" is left behind.
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticSource.h"
#include "vtkBCCSislReader.h"
#include "vtkBCCSislWriter.h"

#include "vtkImageData.h"
#include "vtkNew.h"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
bool IsLink(const std::string& path)
{
  struct stat info;
  return ::lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode);
}

bool IsFile(const std::string& path)
{
  struct stat info;
  return ::lstat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

long FileSize(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? static_cast<long>(info.st_size) : -1;
}

/** Writes a BCC sphere of nx x nx x 2nx samples to `path`; the writer's status. */
int WriteSphere(const std::string& path, int nx)
{
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetLatticeToBCC();
  source->SetSizeModeToDimensions();
  source->SetDimensions(nx, nx, 2 * nx);
  vtkNew<vtkBCCSislWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  return writer->Write();
}

int ReadDimensionX(const std::string& path)
{
  vtkNew<vtkBCCSislReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  return image ? image->GetDimensions()[0] : -1;
}
}

int main(int argc, char* argv[])
{
  const std::string relativeDir = bcctest::TempDir(argc, argv) + "/TestBCCWriterLinks";
  ::mkdir(bcctest::TempDir(argc, argv).c_str(), 0755);
  ::mkdir(relativeDir.c_str(), 0755);
  char* absolute = ::realpath(relativeDir.c_str(), nullptr);
  const std::string dir = absolute ? absolute : relativeDir;
  std::free(absolute);
  const std::string real = dir + "/real.sisl";
  const std::string link = dir + "/link.sisl";
  const std::string chain = dir + "/chain.sisl";
  const std::string dangling = dir + "/dangling.sisl";
  const std::string later = dir + "/later.sisl";
  for (const std::string& path : { real, link, chain, dangling, later })
  {
    std::remove(path.c_str());
  }

  BCC_CHECK(WriteSphere(real, 4) == 1);
  BCC_CHECK(::symlink("real.sisl", link.c_str()) == 0); // relative target
  BCC_CHECK(::symlink(link.c_str(), chain.c_str()) == 0); // absolute, to a link
  const long small = FileSize(real);

  BCC_CHECK(WriteSphere(link, 6) == 1);
  BCC_CHECK(IsLink(link) && IsFile(real));
  BCC_CHECK(FileSize(real) > small);
  BCC_CHECK(ReadDimensionX(real) == 6);
  BCC_CHECK(!IsFile(link + ".partial") && !IsFile(real + ".partial"));

  BCC_CHECK(WriteSphere(chain, 5) == 1);
  BCC_CHECK(IsLink(chain) && IsLink(link) && IsFile(real));
  BCC_CHECK(ReadDimensionX(link) == 5);

  BCC_CHECK(::symlink("later.sisl", dangling.c_str()) == 0);
  BCC_CHECK(WriteSphere(dangling, 4) == 1);
  BCC_CHECK(IsLink(dangling) && IsFile(later));
  BCC_CHECK(ReadDimensionX(later) == 4);
  return bcctest::Finish("TestBCCWriterLinks");
}
