//VTK::BCCGPURayCastGradient::Dec
// Replaces VTK's computeGradient() (vtkVolumeShaderComposer.h, central
// differences: six extra reconstructions per sample) in the BCC GPU ray
// caster with the exact derivative of the BCC scheme (bccReconstructGradient),
// returned as VTK's callers expect it: the gradient in the volume's data
// coordinates, and with BCC_GRADIENT_MAGNITUDE the unit direction plus the
// magnitude normalised as VTK does for gradient opacity (|grad| times the
// mean cell spacing over a quarter of the scalar range, clamped to [0, 1]).
vec4 computeGradient(in vec3 texPos, in int c, in sampler3D volume, in int index)
{
  // d/dL in texture units -> data units per world unit (dL/dx = 1 / bccDoubledSpacing).
  vec3 g = bccReconstructGradient(volume, texPos, c) / bccDoubledSpacing *
    in_volume_scale[index][c];
#if BCC_GRADIENT_MAGNITUDE
  float range = in_scalarsRange[4 * index + c][1] - in_scalarsRange[4 * index + c][0];
  range = range != 0.0 ? range : 1.0;
  g *= range;
  float avgSpacing = (in_cellSpacing[index].x + in_cellSpacing[index].y +
    in_cellSpacing[index].z) / 3.0;
  float magnitude = length(g);
  return vec4(magnitude > 0.0 ? g / magnitude : vec3(0.0),
    clamp(magnitude * avgSpacing / (0.25 * range), 0.0, 1.0));
#else
  return vec4(g, -1.0);
#endif
}
