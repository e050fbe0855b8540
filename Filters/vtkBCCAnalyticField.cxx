#include "vtkBCCAnalyticField.h"

#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

vtkStandardNewMacro(vtkBCCAnalyticField);

namespace
{
constexpr double Pi = 3.14159265358979323846;

// Uniform double in [lo, hi] from one raw std::mt19937 output (the raw
// sequence is fixed by the standard; std::uniform_real_distribution is not).
double UniformFrom(std::mt19937& generator, double lo, double hi)
{
  const double u = (static_cast<double>(generator()) + 0.5) / 4294967296.0;
  return lo + (hi - lo) * u;
}
}

//------------------------------------------------------------------------------
vtkBCCAnalyticField::vtkBCCAnalyticField()
{
  this->BuildBlobs();
  this->BuildWaves();
}

//------------------------------------------------------------------------------
vtkBCCAnalyticField::~vtkBCCAnalyticField() = default;

//------------------------------------------------------------------------------
const char* vtkBCCAnalyticField::GetFieldTypeAsString(int fieldType)
{
  switch (fieldType)
  {
    case MARSCHNER_LOBB:
      return "MarschnerLobb";
    case SPHERE:
      return "Sphere";
    case RADIAL_CHIRP:
      return "RadialChirp";
    case GAUSSIAN_BLOBS:
      return "GaussianBlobs";
    case LINEAR:
      return "Linear";
    case QUADRATIC:
      return "Quadratic";
    case ISOTROPIC_WAVES:
      return "IsotropicWaves";
    case PLANE_WAVE:
      return "PlaneWave";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
const char* vtkBCCAnalyticField::GetFieldTypeAsString()
{
  return vtkBCCAnalyticField::GetFieldTypeAsString(this->FieldType);
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetNumberOfBlobs(int count)
{
  count = std::min(std::max(count, 1), 1024);
  if (count != this->NumberOfBlobs)
  {
    this->NumberOfBlobs = count;
    this->BuildBlobs();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetBlobSeed(unsigned int seed)
{
  if (seed != this->BlobSeed)
  {
    this->BlobSeed = seed;
    this->BuildBlobs();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetBlobWidth(double width)
{
  // NaN stays NaN (reported by ValidateParameters); non-positive is clamped.
  if (!(width > 0.0) && !std::isnan(width))
  {
    width = 1e-6;
  }
  if (width != this->BlobWidth)
  {
    this->BlobWidth = width;
    this->BuildBlobs();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetQuadraticCoefficients(const double q[10])
{
  if (!std::equal(q, q + 10, this->QuadraticCoefficients))
  {
    std::copy(q, q + 10, this->QuadraticCoefficients);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::GetQuadraticCoefficients(double q[10])
{
  std::copy(this->QuadraticCoefficients, this->QuadraticCoefficients + 10, q);
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::BuildBlobs()
{
  std::mt19937 generator(this->BlobSeed);
  this->Blobs.resize(static_cast<size_t>(this->NumberOfBlobs));
  for (Blob& blob : this->Blobs)
  {
    for (double& c : blob.Center)
    {
      c = UniformFrom(generator, -0.7, 0.7);
    }
    blob.Amplitude = UniformFrom(generator, 0.5, 1.0);
    blob.Sigma = this->BlobWidth * UniformFrom(generator, 0.75, 1.25);
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetNumberOfWaveDirections(int count)
{
  count = std::min(std::max(count, 1), 100000);
  if (count != this->NumberOfWaveDirections)
  {
    this->NumberOfWaveDirections = count;
    this->BuildWaves();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::SetWaveSeed(unsigned int seed)
{
  if (seed != this->WaveSeed)
  {
    this->WaveSeed = seed;
    this->BuildWaves();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::BuildWaves()
{
  // Directions: the Fibonacci sphere (points of equal area, z spaced evenly,
  // azimuth advancing by the golden angle); phases from the raw generator.
  const int count = this->NumberOfWaveDirections;
  const double goldenAngle = Pi * (3.0 - std::sqrt(5.0));
  std::mt19937 generator(this->WaveSeed);
  this->Waves.resize(static_cast<size_t>(count));
  for (int n = 0; n < count; ++n)
  {
    Wave& wave = this->Waves[n];
    const double z = 1.0 - (2.0 * n + 1.0) / count;
    const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double azimuth = goldenAngle * n;
    wave.Direction[0] = radius * std::cos(azimuth);
    wave.Direction[1] = radius * std::sin(azimuth);
    wave.Direction[2] = z;
    wave.Phase = UniformFrom(generator, 0.0, 2.0 * Pi);
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::GetWaveDirection(int n, double direction[3])
{
  if (n < 0 || n >= static_cast<int>(this->Waves.size()))
  {
    vtkErrorMacro("Wave index " << n << " out of range [0, " << this->Waves.size() << ").");
    return;
  }
  std::copy(this->Waves[n].Direction, this->Waves[n].Direction + 3, direction);
}

//------------------------------------------------------------------------------
double vtkBCCAnalyticField::GetWavePhase(int n)
{
  if (n < 0 || n >= static_cast<int>(this->Waves.size()))
  {
    vtkErrorMacro("Wave index " << n << " out of range [0, " << this->Waves.size() << ").");
    return 0.0;
  }
  return this->Waves[n].Phase;
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::GetBlobCenter(int k, double center[3])
{
  if (k < 0 || k >= static_cast<int>(this->Blobs.size()))
  {
    vtkErrorMacro("Blob index " << k << " out of range [0, " << this->Blobs.size() << ").");
    return;
  }
  std::copy(this->Blobs[k].Center, this->Blobs[k].Center + 3, center);
}

//------------------------------------------------------------------------------
double vtkBCCAnalyticField::GetBlobAmplitude(int k)
{
  if (k < 0 || k >= static_cast<int>(this->Blobs.size()))
  {
    vtkErrorMacro("Blob index " << k << " out of range [0, " << this->Blobs.size() << ").");
    return 0.0;
  }
  return this->Blobs[k].Amplitude;
}

//------------------------------------------------------------------------------
double vtkBCCAnalyticField::GetBlobSigma(int k)
{
  if (k < 0 || k >= static_cast<int>(this->Blobs.size()))
  {
    vtkErrorMacro("Blob index " << k << " out of range [0, " << this->Blobs.size() << ").");
    return 0.0;
  }
  return this->Blobs[k].Sigma;
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::PlaneWaveUnitDirection(double d[3]) const
{
  const double* v = this->PlaneWaveDirection;
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int a = 0; a < 3; ++a)
  {
    d[a] = v[a] / length; // a zero direction is refused by ValidateParameters (NaN here)
  }
}

//------------------------------------------------------------------------------
double vtkBCCAnalyticField::Evaluate(const double x[3]) const
{
  switch (this->FieldType)
  {
    case MARSCHNER_LOBB:
    {
      // The test signal of Marschner & Lobb (Visualization 1994).
      const double alpha = this->MarschnerLobbAlpha;
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
      const double rho = std::cos(2.0 * Pi * this->MarschnerLobbFM * std::cos(Pi * r / 2.0));
      return (1.0 - std::sin(Pi * x[2] / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha));
    }
    case SPHERE:
      return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - this->SphereRadius;
    case RADIAL_CHIRP:
    {
      const double c2 = this->ChirpC * this->ChirpC;
      return std::cos(c2 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
    }
    case GAUSSIAN_BLOBS:
    {
      double sum = 0.0;
      for (const Blob& blob : this->Blobs)
      {
        const double dx = x[0] - blob.Center[0];
        const double dy = x[1] - blob.Center[1];
        const double dz = x[2] - blob.Center[2];
        sum += blob.Amplitude *
          std::exp(-(dx * dx + dy * dy + dz * dz) / (2.0 * blob.Sigma * blob.Sigma));
      }
      return sum;
    }
    case LINEAR:
    {
      const double* a = this->LinearCoefficients;
      return a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + a[3];
    }
    case ISOTROPIC_WAVES:
    {
      const double k = this->WaveNumber;
      double sum = 0.0;
      for (const Wave& wave : this->Waves)
      {
        const double* d = wave.Direction;
        sum += std::cos(k * (d[0] * x[0] + d[1] * x[1] + d[2] * x[2]) + wave.Phase);
      }
      return std::sqrt(2.0 / this->Waves.size()) * sum;
    }
    case PLANE_WAVE:
    {
      double d[3];
      this->PlaneWaveUnitDirection(d);
      return std::cos(
        this->WaveNumber * (d[0] * x[0] + d[1] * x[1] + d[2] * x[2]) + this->PlaneWavePhase);
    }
    default: // QUADRATIC
    {
      const double* q = this->QuadraticCoefficients;
      return q[0] * x[0] * x[0] + q[1] * x[1] * x[1] + q[2] * x[2] * x[2] + q[3] * x[0] * x[1] +
        q[4] * x[1] * x[2] + q[5] * x[0] * x[2] + q[6] * x[0] + q[7] * x[1] + q[8] * x[2] + q[9];
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::EvaluateGradient(const double x[3], double g[3]) const
{
  switch (this->FieldType)
  {
    case MARSCHNER_LOBB:
    {
      // d/dr rho = sin(2 pi f_M cos(pi r/2)) * 2 pi f_M * (pi/2) sin(pi r/2),
      // and d r/dx = x / r; sin(pi r/2)/r -> pi/2 as r -> 0.
      const double alpha = this->MarschnerLobbAlpha;
      const double fm = this->MarschnerLobbFM;
      const double norm = 1.0 / (2.0 * (1.0 + alpha));
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
      const double sinOverR = r > 1e-12 ? std::sin(Pi * r / 2.0) / r : Pi / 2.0;
      const double dRhoOverR =
        std::sin(2.0 * Pi * fm * std::cos(Pi * r / 2.0)) * Pi * Pi * fm * sinOverR;
      g[0] = norm * alpha * dRhoOverR * x[0];
      g[1] = norm * alpha * dRhoOverR * x[1];
      g[2] = -norm * (Pi / 2.0) * std::cos(Pi * x[2] / 2.0);
      return;
    }
    case SPHERE:
    {
      const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      for (int a = 0; a < 3; ++a)
      {
        g[a] = r > 0.0 ? x[a] / r : 0.0;
      }
      return;
    }
    case RADIAL_CHIRP:
    {
      const double c2 = this->ChirpC * this->ChirpC;
      const double s = -2.0 * c2 * std::sin(c2 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
      for (int a = 0; a < 3; ++a)
      {
        g[a] = s * x[a];
      }
      return;
    }
    case GAUSSIAN_BLOBS:
    {
      g[0] = g[1] = g[2] = 0.0;
      for (const Blob& blob : this->Blobs)
      {
        const double d[3] = { x[0] - blob.Center[0], x[1] - blob.Center[1],
          x[2] - blob.Center[2] };
        const double s2 = blob.Sigma * blob.Sigma;
        const double e =
          blob.Amplitude * std::exp(-(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (2.0 * s2));
        for (int a = 0; a < 3; ++a)
        {
          g[a] -= e * d[a] / s2;
        }
      }
      return;
    }
    case LINEAR:
      std::copy(this->LinearCoefficients, this->LinearCoefficients + 3, g);
      return;
    case ISOTROPIC_WAVES:
    {
      const double k = this->WaveNumber;
      g[0] = g[1] = g[2] = 0.0;
      for (const Wave& wave : this->Waves)
      {
        const double* d = wave.Direction;
        const double s = std::sin(k * (d[0] * x[0] + d[1] * x[1] + d[2] * x[2]) + wave.Phase);
        for (int a = 0; a < 3; ++a)
        {
          g[a] -= s * d[a];
        }
      }
      const double scale = k * std::sqrt(2.0 / this->Waves.size());
      for (int a = 0; a < 3; ++a)
      {
        g[a] *= scale;
      }
      return;
    }
    case PLANE_WAVE:
    {
      double d[3];
      this->PlaneWaveUnitDirection(d);
      const double k = this->WaveNumber;
      const double s =
        -k * std::sin(k * (d[0] * x[0] + d[1] * x[1] + d[2] * x[2]) + this->PlaneWavePhase);
      for (int a = 0; a < 3; ++a)
      {
        g[a] = s * d[a];
      }
      return;
    }
    default: // QUADRATIC
    {
      const double* q = this->QuadraticCoefficients;
      g[0] = 2.0 * q[0] * x[0] + q[3] * x[1] + q[5] * x[2] + q[6];
      g[1] = 2.0 * q[1] * x[1] + q[3] * x[0] + q[4] * x[2] + q[7];
      g[2] = 2.0 * q[2] * x[2] + q[4] * x[1] + q[5] * x[0] + q[8];
      return;
    }
  }
}

//------------------------------------------------------------------------------
std::string vtkBCCAnalyticField::ValidateParameters() const
{
  std::ostringstream why;
  auto finite = [&why](const char* name, double v) {
    if (!std::isfinite(v))
    {
      why << name << " is " << v << " (must be finite). ";
    }
  };
  switch (this->FieldType)
  {
    case MARSCHNER_LOBB:
      finite("MarschnerLobbFM", this->MarschnerLobbFM);
      finite("MarschnerLobbAlpha", this->MarschnerLobbAlpha);
      if (this->MarschnerLobbAlpha == -1.0)
      {
        why << "MarschnerLobbAlpha must not be -1 (the normalisation divides by 1 + alpha). ";
      }
      break;
    case SPHERE:
      finite("SphereRadius", this->SphereRadius);
      break;
    case RADIAL_CHIRP:
      finite("ChirpC", this->ChirpC);
      break;
    case GAUSSIAN_BLOBS:
      finite("BlobWidth", this->BlobWidth);
      break;
    case ISOTROPIC_WAVES:
      finite("WaveNumber", this->WaveNumber);
      break;
    case PLANE_WAVE:
    {
      finite("WaveNumber", this->WaveNumber);
      finite("PlaneWavePhase", this->PlaneWavePhase);
      const double* d = this->PlaneWaveDirection;
      const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (!std::isfinite(length) || !(length > 0.0))
      {
        why << "PlaneWaveDirection (" << d[0] << ", " << d[1] << ", " << d[2]
            << ") must be finite and non-zero. ";
      }
      break;
    }
    case LINEAR:
      for (double v : this->LinearCoefficients)
      {
        finite("a LinearCoefficient", v);
      }
      break;
    default:
      for (double v : this->QuadraticCoefficients)
      {
        finite("a QuadraticCoefficient", v);
      }
      break;
  }
  return why.str();
}

//------------------------------------------------------------------------------
void vtkBCCAnalyticField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldType: " << this->GetFieldTypeAsString() << "\n";
  os << indent << "MarschnerLobbFM: " << this->MarschnerLobbFM << "\n";
  os << indent << "MarschnerLobbAlpha: " << this->MarschnerLobbAlpha << "\n";
  os << indent << "SphereRadius: " << this->SphereRadius << "\n";
  os << indent << "ChirpC: " << this->ChirpC << "\n";
  os << indent << "NumberOfBlobs: " << this->NumberOfBlobs << "\n";
  os << indent << "BlobSeed: " << this->BlobSeed << "\n";
  os << indent << "BlobWidth: " << this->BlobWidth << "\n";
  os << indent << "LinearCoefficients: (" << this->LinearCoefficients[0] << ", "
     << this->LinearCoefficients[1] << ", " << this->LinearCoefficients[2] << ", "
     << this->LinearCoefficients[3] << ")\n";
  os << indent << "WaveNumber: " << this->WaveNumber << "\n";
  os << indent << "NumberOfWaveDirections: " << this->NumberOfWaveDirections << "\n";
  os << indent << "WaveSeed: " << this->WaveSeed << "\n";
  os << indent << "PlaneWaveDirection: (" << this->PlaneWaveDirection[0] << ", "
     << this->PlaneWaveDirection[1] << ", " << this->PlaneWaveDirection[2] << ")\n";
  os << indent << "PlaneWavePhase: " << this->PlaneWavePhase << "\n";
  os << indent << "QuadraticCoefficients: (";
  for (int n = 0; n < 10; ++n)
  {
    os << this->QuadraticCoefficients[n] << (n < 9 ? ", " : ")\n");
  }
}
