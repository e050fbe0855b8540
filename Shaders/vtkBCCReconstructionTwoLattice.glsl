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
//
// Windows (BCC_TWO_LATTICE_WINDOWS 1, the ray caster): a second texture of the
// same dims, bccTwoLatticeWindows (four channels,
// vtkBCCGLSLReconstruction::TwoLatticeWindows), holds at texel (x, y, z) the
// coefficients of texels z - 1 .. z + 2 of its block. A fetch at the two folded
// positions along x and y and at the centre of texel z = floor(q.z) (no
// filtering along z: the weight of the next plane is 0) gives the bilinear
// folds of all four planes a point reaches, which the cubic weights along z
// (or their derivatives) combine exactly: 4 fetches per sub-lattice for the
// value, 12 for value and gradient (x and y derivatives fold as above; d/dz
// reuses the value's fetches), 8 and 24 per point.

#ifndef BCC_TWO_LATTICE_PAD
#define BCC_TWO_LATTICE_PAD 3
#endif
#ifndef BCC_TWO_LATTICE_WINDOWS
#define BCC_TWO_LATTICE_WINDOWS 0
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

#if BCC_TWO_LATTICE_WINDOWS
/** The cubic B-spline's four weights at fraction t (taps floor(q) - 1 .. floor(q) + 2). */
vec4 bccCubicWeights(float t)
{
  float s = 1.0 - t;
  vec4 w = vec4(s * s * s, 0.0, 0.0, t * t * t) / 6.0;
  w.y = (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0;
  w.z = 1.0 - w.x - w.y - w.w;
  return w;
}

/** The same for their derivatives d/dt. */
vec4 bccCubicDerivativeWeights(float t)
{
  vec4 d = vec4(-0.5 * (1.0 - t) * (1.0 - t), t * (1.5 * t - 2.0), 0.0, 0.5 * t * t);
  d.z = -(d.x + d.y + d.w);
  return d;
}

/**
 * The 2 x 2 fetches of the windows at the folded positions px, py (texel units) and texture z
 * `tz`, weighted by wx, wy: each combined with the z weights `wz` (x) and with `dz` (y).
 */
vec2 bccTwoLatticeWindowSum(vec3 size, vec2 px, vec2 py, float tz, vec2 wx, vec2 wy, vec4 wz,
  vec4 dz)
{
  vec2 tx = (px + 0.5) / size.x, ty = (py + 0.5) / size.y;
  vec4 f00 = texture(bccTwoLatticeWindows, vec3(tx.x, ty.x, tz));
  vec4 f10 = texture(bccTwoLatticeWindows, vec3(tx.y, ty.x, tz));
  vec4 f01 = texture(bccTwoLatticeWindows, vec3(tx.x, ty.y, tz));
  vec4 f11 = texture(bccTwoLatticeWindows, vec3(tx.y, ty.y, tz));
  vec4 f = wy.x * (wx.x * f00 + wx.y * f10) + wy.y * (wx.x * f01 + wx.y * f11);
  return vec2(dot(wz, f), dot(dz, f));
}
#endif

/**
 * (df/dL, f) at doubled lattice coordinates L; with `derivatives` false only f
 * (the other components 0).
 */
vec4 bccTwoLattice(sampler3D volume, vec3 L, bool derivatives)
{
#if BCC_TWO_LATTICE_WINDOWS
  vec3 size = vec3(textureSize(bccTwoLatticeWindows, 0));
  float block = 0.5 * size.z;
  vec4 sum = vec4(0.0);
  for (int s = 0; s < 2; ++s)
  {
    // Texel coordinates in block s, kept where every tap lies in the block (the padding keeps
    // the points of the volume there).
    vec3 q = clamp(0.5 * (L - float(s)) +
        vec3(float(BCC_TWO_LATTICE_PAD), float(BCC_TWO_LATTICE_PAD),
          float(BCC_TWO_LATTICE_PAD - ((bccFirstParity - s + 1) >> 1))),
      vec3(1.0), vec3(size.x, size.y, block) - 2.001);
    float iz = floor(q.z);
    float tz = (iz + float(s) * block + 0.5) / size.z;
    vec4 wz = bccCubicWeights(q.z - iz);
    vec4 dz = derivatives ? bccCubicDerivativeWeights(q.z - iz) : vec4(0.0);
    vec2 px, py, wx, wy;
    bccCubicFetches(q.x, px, wx);
    bccCubicFetches(q.y, py, wy);
    vec2 value = bccTwoLatticeWindowSum(size, px, py, tz, wx, wy, wz, dz);
    sum.zw += value.yx;
    if (derivatives)
    {
      vec2 dpx, dpy, dwx, dwy;
      bccCubicDerivativeFetches(q.x, dpx, dwx);
      bccCubicDerivativeFetches(q.y, dpy, dwy);
      sum.x += bccTwoLatticeWindowSum(size, dpx, py, tz, dwx, wy, wz, dz).x;
      sum.y += bccTwoLatticeWindowSum(size, px, dpy, tz, wx, dwy, wz, dz).x;
    }
  }
  // Halve the doubled coefficients; dq/dL = 1/2.
  return vec4(0.25 * sum.xyz, 0.5 * sum.w);
#else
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
#endif
}

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  return vec4(bccTwoLattice(volume, bccLatticeCoordinates(tc), false).w);
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  return bccTwoLattice(volume, bccLatticeCoordinates(tc), true).xyz;
}
