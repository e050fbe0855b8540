/**
 * @class   vtkBCCAnalyticSource
 * @brief   samples a vtkBCCAnalyticField on a BCC or a Cartesian lattice
 *
 * Fills a physical box (Bounds, default [-1,1]^3) with samples of its Field,
 * on a BCC lattice (output vtkBCCImageData) or a Cartesian grid (output
 * vtkImageData), so that both lattices can be compared on the same analytic
 * truth at equal sample counts. In a box of size (Lx, Ly, Lz) with
 * (nx, ny, nz) samples, origin the box minimum:
 * - BCC: sx = Lx / (nx - 0.5), sy = Ly / (ny - 0.5), sz = Lz / (nz - 1);
 *   even planes span [xmin, xmax - sx/2], odd planes [xmin + sx/2, xmax].
 *   With nz = 2 nx and a cubic box this is a true BCC lattice.
 * - CARTESIAN: spacing L / (n - 1).
 * A single sample along an axis sits at the box minimum with the box length
 * as its spacing. SizeMode DIMENSIONS uses Dimensions (default 45 45 90, the
 * thesis's BCC partner of a 64^3 grid); SAMPLE_BUDGET picks the dimensions
 * whose sample count is closest to SampleBudget (default 64^3): n x n x 2n
 * (BCC) or n^3 for a cubic box, scaled per axis with the box otherwise. Any
 * requested sub-extent is produced; a plane's parity is that of its
 * absolute index k.
 *
 * @sa vtkBCCAnalyticField vtkBCCImageData
 */
#ifndef vtkBCCAnalyticSource_h
#define vtkBCCAnalyticSource_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCImageAlgorithm.h"
#include "vtkSmartPointer.h" // For Field

#include <string> // For ScalarArrayName

class vtkBCCAnalyticField;

class VTKBCCFILTERS_EXPORT vtkBCCAnalyticSource : public vtkBCCImageAlgorithm
{
public:
  static vtkBCCAnalyticSource* New();
  vtkTypeMacro(vtkBCCAnalyticSource, vtkBCCImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Lattices
  {
    BCC = 0,
    CARTESIAN = 1
  };
  enum SizeModes
  {
    DIMENSIONS = 0,
    SAMPLE_BUDGET = 1
  };

  ///@{
  /**
   * Output lattice: BCC (default; a vtkBCCImageData) or CARTESIAN (a plain
   * vtkImageData).
   */
  vtkSetClampMacro(Lattice, int, BCC, CARTESIAN);
  vtkGetMacro(Lattice, int);
  void SetLatticeToBCC() { this->SetLattice(BCC); }
  void SetLatticeToCartesian() { this->SetLattice(CARTESIAN); }
  ///@}

  ///@{
  /**
   * The physical box (xmin, xmax, ymin, ymax, zmin, zmax), default [-1,1]^3.
   * Each axis must have min < max, finite.
   */
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /**
   * How the number of samples is chosen (default DIMENSIONS).
   */
  vtkSetClampMacro(SizeMode, int, DIMENSIONS, SAMPLE_BUDGET);
  vtkGetMacro(SizeMode, int);
  void SetSizeModeToDimensions() { this->SetSizeMode(DIMENSIONS); }
  void SetSizeModeToSampleBudget() { this->SetSizeMode(SAMPLE_BUDGET); }
  ///@}

  ///@{
  /**
   * Samples per axis for SizeMode DIMENSIONS (default 45 45 90; each >= 1).
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Total number of samples aimed at by SizeMode SAMPLE_BUDGET (default
   * 262144; from 1 to 2^40).
   */
  vtkSetMacro(SampleBudget, vtkIdType);
  vtkGetMacro(SampleBudget, vtkIdType);
  ///@}

  ///@{
  /**
   * Scalar type of the samples: VTK_FLOAT (default) or VTK_DOUBLE.
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToFloat() { this->SetOutputScalarType(VTK_FLOAT); }
  void SetOutputScalarTypeToDouble() { this->SetOutputScalarType(VTK_DOUBLE); }
  ///@}

  ///@{
  /**
   * Name of the scalar array; empty (default) means the field's name
   * (vtkBCCAnalyticField::GetFieldTypeAsString()).
   */
  vtkSetStdStringFromCharMacro(ScalarArrayName);
  vtkGetCharFromStdStringMacro(ScalarArrayName);
  ///@}

  ///@{
  /**
   * The sampled field. Never null: setting nullptr restores a default
   * (Marschner-Lobb) field.
   */
  void SetField(vtkBCCAnalyticField* field);
  vtkBCCAnalyticField* GetField();
  ///@}

  ///@{
  /**
   * Forwarded to the Field (for the ParaView plugin's property panel).
   */
  void SetFieldType(int fieldType);
  int GetFieldType();
  void SetMarschnerLobbFM(double fm);
  double GetMarschnerLobbFM();
  void SetMarschnerLobbAlpha(double alpha);
  double GetMarschnerLobbAlpha();
  void SetChirpC(double c);
  double GetChirpC();
  void SetSphereRadius(double radius);
  double GetSphereRadius();
  void SetNumberOfBlobs(int count);
  int GetNumberOfBlobs();
  void SetBlobSeed(unsigned int seed);
  unsigned int GetBlobSeed();
  void SetWaveNumber(double k);
  double GetWaveNumber();
  void SetNumberOfWaveDirections(int count);
  int GetNumberOfWaveDirections();
  void SetWaveSeed(unsigned int seed);
  unsigned int GetWaveSeed();
  void SetPlaneWaveDirection(double x, double y, double z);
  void SetPlaneWaveDirection(const double direction[3]);
  double* GetPlaneWaveDirection() VTK_SIZEHINT(3);
  void SetPlaneWavePhase(double phase);
  double GetPlaneWavePhase();
  ///@}

  /**
   * The dimensions the current settings produce, or false (and an error)
   * when the settings are invalid.
   */
  bool ComputeDimensions(int dims[3]);

  /**
   * Includes the Field's modification time.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkBCCAnalyticSource();
  ~vtkBCCAnalyticSource() override;

  bool OutputIsBCC(int port) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Lattice = BCC;
  double Bounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  int SizeMode = DIMENSIONS;
  int Dimensions[3] = { 45, 45, 90 };
  vtkIdType SampleBudget = 262144;
  int OutputScalarType = VTK_FLOAT;
  std::string ScalarArrayName;
  vtkSmartPointer<vtkBCCAnalyticField> Field;

private:
  vtkBCCAnalyticSource(const vtkBCCAnalyticSource&) = delete;
  void operator=(const vtkBCCAnalyticSource&) = delete;

  bool ComputeGeometry(int dims[3], double origin[3], double spacing[3]);
  void BudgetDimensions(int dims[3]);
};

#endif
