//VTK::BCCLatticeSampling::Dec
// Shared by the BCC GPU mappers: from the Cartesian texture reading of a BCC
// volume to doubled lattice coordinates, and lattice-site fetches.
//
// The volume texture holds the samples in VTK point order (nx, ny, nz), which
// for a BCC volume is the thesis's storage (eq. 1.9): sample (i, j, k) sits at
// origin + ((i + p/2) sx, (j + p/2) sy, k sz), p = k mod 2 on the ABSOLUTE
// plane index. In doubled lattice coordinates L = (X, Y, Z) (Core/bccLattice.h)
// that sample is the site (2 i + p, 2 j + p, k); sites are the integer triples
// whose three coordinates share one parity.

// Uniforms, declared by the host mapper (vtkBCCLatticeUniforms.glsl, or VTK's
// custom uniforms):
// - vec3 bccIndexScale, bccIndexOffset: u = tc * bccIndexScale + bccIndexOffset
//   is the continuous sample index (i, j, k) of texture coordinate tc, with the
//   half shift of the odd planes NOT applied (x = origin + u.x sx); the mapper
//   may widen the texture's box to the BCC bounds, which these undo;
// - int bccFirstParity: parity of the texture's first plane (VTK rebases
//   extents to 0);
// - vec3 bccDoubledSpacing: physical length of one doubled lattice unit per
//   axis, (sx/2, sy/2, sz).

/** Continuous sample index of texture coordinate tc (see above). */
vec3 bccIndexCoordinates(vec3 tc)
{
  return tc * bccIndexScale + bccIndexOffset;
}

/**
 * Thesis 3.6 eq. 3.4/3.5: the inverse shear of continuous index u onto the
 * index grid read as Cartesian, by the tent offset o = t/2 above even planes
 * and (1 - t)/2 above odd ones (t = k - floor k); `slope` = do/dk.
 */
vec3 bccInverseShear(vec3 u, out float slope)
{
  float fk = floor(u.z);
  float t = u.z - fk;
  bool evenPlane = ((int(fk) + bccFirstParity) & 1) == 0;
  float offset = evenPlane ? 0.5 * t : 0.5 * (1.0 - t);
  slope = evenPlane ? 0.5 : -0.5;
  return vec3(u.x - offset, u.y - offset, u.z);
}

/**
 * Trilinear form of eight corner values c[e0 + 2 e1 + 4 e2] at t in [0, 1]^3:
 * (d/dt0, d/dt1, d/dt2, value).
 */
vec4 bccTrilinearWithDerivatives(float c[8], vec3 t)
{
  float x00 = mix(c[0], c[1], t.x), x10 = mix(c[2], c[3], t.x);
  float x01 = mix(c[4], c[5], t.x), x11 = mix(c[6], c[7], t.x);
  float y0 = mix(x00, x10, t.y), y1 = mix(x01, x11, t.y);
  float e00 = c[1] - c[0], e10 = c[3] - c[2], e01 = c[5] - c[4], e11 = c[7] - c[6];
  float dx = mix(mix(e00, e10, t.y), mix(e01, e11, t.y), t.z);
  float dy = mix(x10 - x00, x11 - x01, t.z);
  return vec4(dx, dy, y1 - y0, mix(y0, y1, t.z));
}

/** Continuous doubled lattice coordinates of texture coordinate tc. */
vec3 bccLatticeCoordinates(vec3 tc)
{
  vec3 u = bccIndexCoordinates(tc);
  return vec3(2.0 * u.x, 2.0 * u.y, u.z + float(bccFirstParity));
}

/**
 * The texel of lattice site L (integer, one parity) of a texture whose
 * first plane has parity bccFirstParity, shifted by `pad` texels (for
 * textures padded beyond the volume), clamped to the texture.
 */
ivec3 bccSiteTexel(sampler3D volume, ivec3 L, ivec3 pad)
{
  int p = L.z & 1; // two's complement: the parity of negative planes too
  ivec3 texel = ivec3((L.x - p) >> 1, (L.y - p) >> 1, L.z - bccFirstParity) + pad;
  return clamp(texel, ivec3(0), textureSize(volume, 0) - ivec3(1));
}

/** The sample at lattice site L (see bccSiteTexel). */
vec4 bccSite(sampler3D volume, ivec3 L)
{
  return texelFetch(volume, bccSiteTexel(volume, L, ivec3(0)), 0);
}

/** Component c of the eight index-grid texels around continuous index u (clamped); t: weights. */
void bccIndexCell(sampler3D volume, vec3 u, int c, out float v[8], out vec3 t)
{
  ivec3 size = textureSize(volume, 0);
  vec3 cu = clamp(u, vec3(0.0), vec3(size - ivec3(1)));
  vec3 f0 = floor(cu);
  t = cu - f0;
  ivec3 i0 = ivec3(f0);
  ivec3 i1 = min(i0 + ivec3(1), size - ivec3(1));
  for (int n = 0; n < 8; ++n)
  {
    ivec3 texel = ivec3((n & 1) != 0 ? i1.x : i0.x, (n & 2) != 0 ? i1.y : i0.y,
      (n & 4) != 0 ? i1.z : i0.z);
    v[n] = texelFetch(volume, texel, 0)[c];
  }
}

/**
 * Trilinear interpolation on the index grid (i, j, k) of the texture at
 * continuous index u: one hardware fetch with linear filtering
 * (BCC_HARDWARE_FILTERING), else eight texel fetches with the same weights.
 */
vec4 bccIndexTrilinear(sampler3D volume, vec3 u)
{
  ivec3 size = textureSize(volume, 0);
#if BCC_HARDWARE_FILTERING
  return texture(volume, (u + 0.5) / vec3(size));
#else
  vec3 c = clamp(u, vec3(0.0), vec3(size - ivec3(1)));
  vec3 f0 = floor(c);
  vec3 t = c - f0;
  ivec3 i0 = ivec3(f0);
  ivec3 i1 = min(i0 + ivec3(1), size - ivec3(1));
  vec4 s000 = texelFetch(volume, i0, 0);
  vec4 s100 = texelFetch(volume, ivec3(i1.x, i0.y, i0.z), 0);
  vec4 s010 = texelFetch(volume, ivec3(i0.x, i1.y, i0.z), 0);
  vec4 s110 = texelFetch(volume, ivec3(i1.x, i1.y, i0.z), 0);
  vec4 s001 = texelFetch(volume, ivec3(i0.x, i0.y, i1.z), 0);
  vec4 s101 = texelFetch(volume, ivec3(i1.x, i0.y, i1.z), 0);
  vec4 s011 = texelFetch(volume, ivec3(i0.x, i1.y, i1.z), 0);
  vec4 s111 = texelFetch(volume, i1, 0);
  vec4 y0 = mix(mix(s000, s100, t.x), mix(s010, s110, t.x), t.y);
  vec4 y1 = mix(mix(s001, s101, t.x), mix(s011, s111, t.x), t.y);
  return mix(y0, y1, t.z);
#endif
}
