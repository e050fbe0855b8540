/**
 * @class   vtkBCCOutlineRepresentation
 * @brief   ParaView's "Outline" representation, drawing a BCC volume's true bounds
 *
 * ParaView's vtkOutlineRepresentation whose geometry filter draws the box of
 * a BCC volume's lattice bounds (vtkBCCImageData::GetBounds: the odd planes'
 * samples lie half a spacing further in x and y, design.md's lattice) instead
 * of the Cartesian index box that vtkPVGeometryFilter computes for image data
 * from origin, spacing and extent. A volume is BCC when it is a
 * vtkBCCImageData or a vtkImageData carrying the lattice description
 * (vtkBCCImageData::GetBCCView); the box is that of the whole extent, drawn on
 * piece 0 as the superclass does. In composite data (e.g. Group Datasets) each
 * BCC leaf's box is the lattice bounds of the leaf's own extent. Everything
 * else is drawn by the superclass.
 * The BCCVolume plugin registers this class as the "OutlineRepresentation"
 * proxy, so the "Outline" representation of every data type uses it.
 *
 * @sa vtkOutlineRepresentation vtkPVGeometryFilter vtkBCCImageData
 */
#ifndef vtkBCCOutlineRepresentation_h
#define vtkBCCOutlineRepresentation_h

#include "vtkBCCParaViewRenderingModule.h" // For export macro
#include "vtkOutlineRepresentation.h"

class VTKBCCPARAVIEWRENDERING_EXPORT vtkBCCOutlineRepresentation : public vtkOutlineRepresentation
{
public:
  static vtkBCCOutlineRepresentation* New();
  vtkTypeMacro(vtkBCCOutlineRepresentation, vtkOutlineRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkBCCOutlineRepresentation();
  ~vtkBCCOutlineRepresentation() override;

private:
  vtkBCCOutlineRepresentation(const vtkBCCOutlineRepresentation&) = delete;
  void operator=(const vtkBCCOutlineRepresentation&) = delete;
};

#endif
