//VTK::BCCReconstructionTwoLattice::Dec
// Two-lattice cubic B-spline on the GPU (BCC_SCHEME_TWO_LATTICE_CUBIC_BSPLINE; Csebfalvi, IEEE TVCG
// 16(3), 2010, and Csebfalvi and Hadwiger, VMV 2006, for hardware-accelerated
// rendering), the reconstruction of Core/bccReconstructionTwoLattice.h: the
// sum over both Cartesian sub-lattices (even planes, sites 2m; odd planes,
// sites 2m + 1, doubled lattice coordinates) of the tensor-product cubic
// B-spline of scale T on that sub-lattice's coefficients.
//
// Texture (vtkBCCGLSLReconstruction::TwoLatticeCoefficients): the two
// sub-lattices' coefficients, doubled, as two Cartesian grids stacked along
// texture z (sub-lattice s in planes [s B, (s + 1) B), B = size.z / 2), each
// padded by BCC_TWO_LATTICE_PAD sites on every side; texel (x, y, z) of block
// s holds 2 c at m = (x, y, z + m0_s) - pad, m0_s = (bccFirstParity - s + 1) / 2
// the first plane of sub-lattice s. Doubled coefficients make each block's
// weights sum to one after the final halving, so the texture's affine
// normalisation (scale and bias) commutes with the reconstruction.
//
// Evaluation (Sigg and Hadwiger, "Fast third-order texture filtering", GPU
// Gems 2, ch. 20, 2005): per axis the four B-spline weights w0..w3 at the
// fraction t fold into two linear fetches, at i - 1 + w1 / (w0 + w1) and
// i + 1 + w3 / (w2 + w3) with weights w0 + w1 and w2 + w3 (valid as all
// weights are positive), so a tricubic is 8 hardware trilinear fetches and a
// point 16. The derivative weights (w0', w1' <= 0 <= w2', w3') fold the same
// way: each gradient component is 8 more fetches per sub-lattice (64 per
// point for value and gradient). Needs linear texture filtering.

#ifndef BCC_TWO_LATTICE_PAD
#define BCC_TWO_LATTICE_PAD 3
#endif

/** The cubic B-spline's weights at index coordinate q folded into two fetch positions and weights. */
void bccCubicFetches(float q, out vec2 position, out vec2 weight)
{
  float i = floor(q);
  float t = q - i;
  float s = 1.0 - t;
  float w0 = s * s * s / 6.0;
  float w1 = (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0;
  float w3 = t * t * t / 6.0;
  float w2 = 1.0 - w0 - w1 - w3;
  weight = vec2(w0 + w1, w2 + w3);
  position = vec2(i - 1.0 + w1 / weight.x, i + 1.0 + w3 / weight.y);
}

/** The same for the derivative d/dq of the weights (w0' + w1' = t^2 - t - 1/2 < 0). */
void bccCubicDerivativeFetches(float q, out vec2 position, out vec2 weight)
{
  float i = floor(q);
  float t = q - i;
  float d0 = -0.5 * (1.0 - t) * (1.0 - t);
  float d1 = t * (1.5 * t - 2.0);
  float d3 = 0.5 * t * t;
  float d2 = -(d0 + d1 + d3);
  weight = vec2(d0 + d1, d2 + d3);
  position = vec2(i - 1.0 + d1 / weight.x, i + 1.0 + d3 / weight.y);
}

/**
 * The 8 hardware trilinear fetches of block s at the folded positions (texel units, clamped
 * into the block: its padding keeps the points of the volume away from the clamp, which keeps
 * the fetches from blending the other block in), weighted. `size`: the texture's size.
 */
float bccTwoLatticeSum(sampler3D volume, vec3 size, int s, vec2 px, vec2 py, vec2 pz, vec2 wx,
  vec2 wy, vec2 wz)
{
  float block = 0.5 * size.z;
  vec2 tx = (clamp(px, 0.0, size.x - 1.0) + 0.5) / size.x;
  vec2 ty = (clamp(py, 0.0, size.y - 1.0) + 0.5) / size.y;
  vec2 tz = (clamp(pz, 0.0, block - 1.0) + 0.5 + float(s) * block) / size.z;
  vec2 wxy0 = wx * wy.x, wxy1 = wx * wy.y;
  float sum = 0.0;
  for (int c = 0; c < 2; ++c)
  {
    sum += wz[c] * (wxy0.x * texture(volume, vec3(tx.x, ty.x, tz[c])).r +
                     wxy0.y * texture(volume, vec3(tx.y, ty.x, tz[c])).r +
                     wxy1.x * texture(volume, vec3(tx.x, ty.y, tz[c])).r +
                     wxy1.y * texture(volume, vec3(tx.y, ty.y, tz[c])).r);
  }
  return sum;
}

/**
 * (df/dL, f) at doubled lattice coordinates L; with `derivatives` false only f
 * (the other components 0).
 */
vec4 bccTwoLattice(sampler3D volume, vec3 L, bool derivatives)
{
  vec3 size = vec3(textureSize(volume, 0));
  vec4 sum = vec4(0.0);
  for (int s = 0; s < 2; ++s)
  {
    // Texel coordinates in block s (texel centres on integers).
    vec3 q = 0.5 * (L - float(s)) +
      vec3(float(BCC_TWO_LATTICE_PAD), float(BCC_TWO_LATTICE_PAD),
        float(BCC_TWO_LATTICE_PAD - ((bccFirstParity - s + 1) >> 1)));
    vec2 px, py, pz, wx, wy, wz;
    bccCubicFetches(q.x, px, wx);
    bccCubicFetches(q.y, py, wy);
    bccCubicFetches(q.z, pz, wz);
    sum.w += bccTwoLatticeSum(volume, size, s, px, py, pz, wx, wy, wz);
    if (derivatives)
    {
      vec2 dpx, dpy, dpz, dwx, dwy, dwz;
      bccCubicDerivativeFetches(q.x, dpx, dwx);
      bccCubicDerivativeFetches(q.y, dpy, dwy);
      bccCubicDerivativeFetches(q.z, dpz, dwz);
      sum.x += bccTwoLatticeSum(volume, size, s, dpx, py, pz, dwx, wy, wz);
      sum.y += bccTwoLatticeSum(volume, size, s, px, dpy, pz, wx, dwy, wz);
      sum.z += bccTwoLatticeSum(volume, size, s, px, py, dpz, wx, wy, dwz);
    }
  }
  // Halve the doubled coefficients; dq/dL = 1/2.
  return vec4(0.25 * sum.xyz, 0.5 * sum.w);
}

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  return vec4(bccTwoLattice(volume, bccLatticeCoordinates(tc), false).w);
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  return bccTwoLattice(volume, bccLatticeCoordinates(tc), true).xyz;
}
