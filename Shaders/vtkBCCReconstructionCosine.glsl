//VTK::BCCReconstructionCosine::Dec
// Cosine-weighted B-spline on the GPU (BCC_SCHEME_COSINE_BSPLINE; Csebfalvi, IEEE TVCG
// 19(9), 2013; the CPU kernel is Core/bccReconstructionCosine.h): trilinear
// B-splines on the primary (all-even) and secondary (all-odd) sub-lattices,
// blended by w = 1/2 + (lambda/6)(cos pi X + cos pi Y + cos pi Z).

// Uniform (declared by the host): float bccCosineLambda, the weight parameter.

/**
 * Bilinear interpolation on plane Z of the lattice at in-plane doubled
 * coordinates (X, Y): one hardware fetch at the plane's texel centre with
 * linear filtering (BCC_HARDWARE_FILTERING), else four texel fetches.
 */
vec4 bccPlaneBilinear(sampler3D volume, int Z, vec2 XY)
{
  int p = Z & 1;
  vec2 ij = 0.5 * (XY - float(p)); // continuous in-plane sample index
#if BCC_HARDWARE_FILTERING
  ivec3 size = textureSize(volume, 0);
  float k = clamp(float(Z - bccFirstParity), 0.0, float(size.z - 1));
  return texture(volume, vec3(ij + 0.5, k + 0.5) / vec3(size));
#else
  vec2 f = floor(ij);
  vec2 t = ij - f;
  ivec2 s = 2 * ivec2(f) + ivec2(p);
  vec4 s00 = bccSite(volume, ivec3(s, Z));
  vec4 s10 = bccSite(volume, ivec3(s.x + 2, s.y, Z));
  vec4 s01 = bccSite(volume, ivec3(s.x, s.y + 2, Z));
  vec4 s11 = bccSite(volume, ivec3(s.x + 2, s.y + 2, Z));
  return mix(mix(s00, s10, t.x), mix(s01, s11, t.x), t.y);
#endif
}

/** Trilinear B-spline of one sub-lattice in its cube with corner `base` (corners base + {0, 2}^3). */
vec4 bccSubLatticeTrilinear(sampler3D volume, vec3 base, vec3 L)
{
  vec3 t = 0.5 * (L - base);
  int Z = int(base.z);
  vec4 lower = bccPlaneBilinear(volume, Z, L.xy);
  vec4 upper = bccPlaneBilinear(volume, Z + 2, L.xy);
  return mix(lower, upper, t.z);
}

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  vec3 L = bccLatticeCoordinates(tc);
  vec3 primary = 2.0 * floor(0.5 * L);
  vec3 secondary = 2.0 * floor(0.5 * (L - 1.0)) + 1.0;
  vec3 phase = 3.14159265358979 * (L - primary); // an even shift keeps cos(pi X)
  float w = 0.5 + bccCosineLambda / 6.0 * (cos(phase.x) + cos(phase.y) + cos(phase.z));
  return w * bccSubLatticeTrilinear(volume, primary, L) +
    (1.0 - w) * bccSubLatticeTrilinear(volume, secondary, L);
}

/** Trilinear B-spline of component c of one sub-lattice with its derivatives (d/dL, value). */
vec4 bccSubLatticeTrilinearWithDerivatives(sampler3D volume, vec3 base, vec3 L, int c)
{
  float v[8];
  ivec3 b = ivec3(base);
  for (int n = 0; n < 8; ++n)
  {
    v[n] = bccSite(volume, b + 2 * ivec3(n & 1, (n >> 1) & 1, (n >> 2) & 1))[c];
  }
  vec4 d = bccTrilinearWithDerivatives(v, 0.5 * (L - base));
  return vec4(0.5 * d.xyz, d.w);
}

/** grad f = w grad f0 + (1 - w) grad f1 + (f0 - f1) grad w (exact inside the cubes). */
vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  vec3 L = bccLatticeCoordinates(tc);
  vec3 primary = 2.0 * floor(0.5 * L);
  vec3 secondary = 2.0 * floor(0.5 * (L - 1.0)) + 1.0;
  vec3 phase = 3.14159265358979 * (L - primary);
  float w = 0.5 + bccCosineLambda / 6.0 * (cos(phase.x) + cos(phase.y) + cos(phase.z));
  vec3 dw = -bccCosineLambda / 6.0 * 3.14159265358979 * sin(phase);
  vec4 f0 = bccSubLatticeTrilinearWithDerivatives(volume, primary, L, c);
  vec4 f1 = bccSubLatticeTrilinearWithDerivatives(volume, secondary, L, c);
  return w * f0.xyz + (1.0 - w) * f1.xyz + (f0.w - f1.w) * dw;
}
