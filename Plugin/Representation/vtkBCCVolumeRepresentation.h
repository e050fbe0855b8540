/**
 * @class   vtkBCCVolumeRepresentation
 * @brief   ParaView volume representation of image data drawn by vtkBCCProjectedTetrahedraMapper
 *
 * The "BCC Volume" representation of the BCCVolume plugin: a
 * vtkImageVolumeRepresentation whose volume mapper is a
 * vtkBCCProjectedTetrahedraMapper. Everything else is ParaView's: the colour
 * array, the colour and opacity transfer functions (the LookupTable and
 * ScalarOpacityFunction that ParaView's colour-map editor edits),
 * ScalarOpacityUnitDistance and Shade/Ambient/Diffuse/Specular/SpecularPower
 * reach the mapper through the representation's vtkVolumeProperty as for
 * the stock "Volume" representation. The mapper's own settings (optical
 * model, shading model, visibility order, pre-integration table sizes,
 * gradients) are forwarded by the setters below, and its statistics are
 * readable (information properties in the proxy).
 *
 * ParaView hands the mapper a plain vtkImageData; what makes it BCC is the
 * lattice description in its field data ("BCCLattice",
 * vtkBCCImageData::HasLatticeDescription), which the mapper checks itself:
 * BCC volumes are drawn on their Delaunay tetrahedra, Cartesian ones on the
 * 5-tetrahedra split of their cubes. The superclass's cache is a
 * vtkImageData::ShallowCopy of the input, which keeps field data; this class
 * only corrects the bounds that ParaView uses for the outline, the camera
 * and ordered compositing, which vtkImageData computes without the half
 * shift of a BCC volume's odd planes.
 *
 * Only vtkImageData inputs are accepted (no rectilinear grids or composite
 * data: the mapper draws one image).
 *
 * @sa vtkBCCProjectedTetrahedraMapper vtkImageVolumeRepresentation
 */
#ifndef vtkBCCVolumeRepresentation_h
#define vtkBCCVolumeRepresentation_h

#include "vtkBCCParaViewRenderingModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"

class vtkBCCProjectedTetrahedraMapper;

class VTKBCCPARAVIEWRENDERING_EXPORT vtkBCCVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkBCCVolumeRepresentation* New();
  vtkTypeMacro(vtkBCCVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Forwarded to vtkBCCProjectedTetrahedraMapper (see there for the values
   * and defaults).
   */
  void SetOpticalModel(int model);
  void SetShadingModel(int model);
  void SetVisibilityOrder(int order);
  void SetPreIntegrationScalarResolution(int resolution);
  void SetPreIntegrationLengthResolution(int resolution);
  void SetShadingExtinction(double extinction);
  void SetGradientMethod(int method);
  void SetGradientArrayName(const char* name);
  ///@}

  /** The mapper this representation draws with. */
  vtkBCCProjectedTetrahedraMapper* GetBCCMapper();

  ///@{
  /**
   * State of the last frame, from the mapper: 1 when the input was drawn as
   * a BCC lattice, 0 for Cartesian data (or nothing drawn yet); its
   * tetrahedra, those of non-zero opacity, those drawn in the last frame,
   * and the time of the last Render() in seconds.
   */
  int GetRenderingBCC();
  vtkIdType GetNumberOfTetrahedra();
  vtkIdType GetNumberOfVisibleTetrahedra();
  vtkIdType GetNumberOfDrawnTetrahedra();
  double GetLastRenderTime();
  ///@}

protected:
  vtkBCCVolumeRepresentation();
  ~vtkBCCVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBCCVolumeRepresentation(const vtkBCCVolumeRepresentation&) = delete;
  void operator=(const vtkBCCVolumeRepresentation&) = delete;
};

#endif
