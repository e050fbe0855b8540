//VTK::BCCReconstructionBoxSpline::Dec
// Quintic (8-direction) box spline on the GPU (BCC_SCHEME_QUINTIC_BOX_SPLINE; Entezari, Van De
// Ville, Moeller, IEEE TVCG 14(2), 2008), the exact evaluation of the CPU
// kernel (Core/bccReconstructionBoxSpline.h): with y = ((X+Y)/2, (X-Z)/2, (Y-Z)/2),
//   f(L) = integral_0^2 B(s) g(y + s (1, 1, 1)) ds,
// g the trilinear interpolant of the coefficients c_m on the integer grid of m
// (site L_m = (m1+m2-m3, m1-m2+m3, m1-m2-m3)), B the hat on [0, 2]: a quartic
// per piece between the cell crossings, integrated exactly by 3-point
// Gauss-Legendre (32 coefficient fetches: neighbouring cells share four). The texture
// holds the prefiltered coefficients, not the samples (the mapper uploads
// them in place of the scalars); only component 0 is reconstructed.

// BCC_BOX_SPLINE_SUB_LATTICES (host: vtkBCCGLSLReconstruction::Library) selects the
// coefficients' sub-lattice layout and the value by weights in the sorted frame (below), with
// BCC_BOX_SPLINE_LINEAR_FETCHES as 16 hardware linear fetches instead of 32 texel fetches.
#ifndef BCC_BOX_SPLINE_SUB_LATTICES
#define BCC_BOX_SPLINE_SUB_LATTICES 0
#endif
#ifndef BCC_BOX_SPLINE_LINEAR_FETCHES
#define BCC_BOX_SPLINE_LINEAR_FETCHES 0
#endif

#if BCC_BOX_SPLINE_SUB_LATTICES
// Sub-lattice layout (vtkBCCGLSLReconstruction::BoxSplineSubLattices): the
// two Cartesian sub-lattices' coefficients stacked along texture z
// (sub-lattice s = Z mod 2 in planes [s B, (s + 1) B), B = size.z / 2), each
// padded by BCC_BOX_SPLINE_PAD sites per side with the values the storage
// layout's clamped fetch reads there; texel (x, y, z) of block s holds the site
// L = 2 ((x, y, z + m0_s) - pad) + s, m0_s = (bccFirstParity - s + 1) / 2.
// Neighbouring texels of a block are sites 2 apart along one axis.

/** Texel coordinates (texel centres on integers) of site L in its block, before the block offset. */
vec3 bccSubLatticeTexel(vec3 L, int s)
{
  return 0.5 * (L - float(s)) +
    vec3(float(BCC_BOX_SPLINE_PAD), float(BCC_BOX_SPLINE_PAD),
      float(BCC_BOX_SPLINE_PAD - ((bccFirstParity - s + 1) >> 1)));
}

float bccCoefficient(sampler3D volume, ivec3 m)
{
  ivec3 L = ivec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z);
  int s = L.z & 1;
  ivec3 size = textureSize(volume, 0);
  int block = size.z / 2;
  ivec3 texel = ivec3(bccSubLatticeTexel(vec3(L), s));
  texel = clamp(texel, ivec3(0), ivec3(size.x - 1, size.y - 1, block - 1));
  return texelFetch(volume, texel + ivec3(0, 0, s * block), 0).r;
}
#else
float bccCoefficient(sampler3D volume, ivec3 m)
{
  return bccSite(volume, ivec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z)).r;
}
#endif

/**
 * (df/dy1, df/dy2, df/dy3, f) at doubled lattice coordinates L; with `derivatives` false
 * only f (the other components 0).
 */
vec4 bccBoxSplineIntegral(sampler3D volume, vec3 L, bool derivatives)
{
  vec3 y = vec3(0.5 * (L.x + L.y), 0.5 * (L.x - L.z), 0.5 * (L.y - L.z));
  vec3 fl = floor(y);
  ivec3 n = ivec3(fl);
  vec3 a = 1.0 - (y - fl); // u_i = y_i + s enters cell n_i + 1 at s = a_i (+ h)
  ivec3 order = ivec3(0, 1, 2); // axes by increasing a
  if (a[order.y] < a[order.x]) order.xy = order.yx;
  if (a[order.z] < a[order.y])
  {
    order.yz = order.zy;
    if (a[order.y] < a[order.x]) order.xy = order.yx;
  }
  const vec3 node = vec3(-0.7745966692414834, 0.0, 0.7745966692414834);
  const vec3 weight = vec3(5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0);
  // The coefficients of the current cell; a crossing into the next cell along axis a keeps the
  // four on its far side and fetches four: 8 + 6 x 4 = 32 fetches per point (the last cell of
  // h = 0 is the first of h = 1; the last crossing of h = 1 leads into the cell of its last piece).
  float c[8];
  for (int e = 0; e < 8; ++e)
  {
    c[e] = bccCoefficient(volume, n - ivec3(1) + ivec3(e & 1, (e >> 1) & 1, (e >> 2) & 1));
  }
  vec4 sum = vec4(0.0);
  for (int h = 0; h < 2; ++h)
  {
    float previous = 0.0;
    for (int piece = 0; piece < 4; ++piece)
    {
      float next = piece < 3 ? a[order[piece]] : 1.0;
      if (next > previous)
      {
        vec3 t = y - vec3(n) + float(h);
        float halfWidth = 0.5 * (next - previous), mid = 0.5 * (next + previous);
        for (int q = 0; q < 3; ++q)
        {
          float s = mid + halfWidth * node[q]; // s - h
          float w = halfWidth * weight[q] * (h == 0 ? s : 1.0 - s);
          vec3 u = t + s;
          if (derivatives)
          {
            sum += w * bccTrilinearWithDerivatives(c, u);
          }
          else
          {
            vec4 x = mix(vec4(c[0], c[2], c[4], c[6]), vec4(c[1], c[3], c[5], c[7]), u.x);
            vec2 yz = mix(x.xz, x.yw, u.y);
            sum.w += w * mix(yz.x, yz.y, u.z);
          }
        }
      }
      if (piece < 3)
      {
        int axis = order[piece];
        int bit = 1 << axis;
        n[axis] += 1;
        for (int e = 0; e < 8; ++e)
        {
          // e | bit > e: its old value is still there when e reads it.
          c[e] = (e & bit) == 0 ? c[e | bit]
                                : bccCoefficient(volume, n - ivec3(1) + ivec3(e & 1, (e >> 1) & 1, (e >> 2) & 1));
        }
      }
      previous = next;
    }
  }
  return sum;
}

#if BCC_BOX_SPLINE_SUB_LATTICES
// The same value with weights computed in the sorted frame, branch-free and with constant
// indices. In the frame P of the axes sorted by decreasing fraction F (m = n - 1 + P), the line
// y + S (1,1,1) crosses the cells (0,0,0), (1,0,0), (1,1,0), (1,1,1), (2,1,1), (2,2,1),
// (2,2,2) in every region, so the 32 sites are their corners and each site's weight is the sum
// of its corners' shares in those cells. All 32 weights are positive (box splines are): two
// neighbours of one sub-lattice block fold into one hardware linear fetch between them, weight
// w_a + w_b at the fraction w_b / (w_a + w_b) (Sigg and Hadwiger, GPU Gems 2, ch. 20, 2005).
// Searching groups that one lookup can cover, as Horacsek and Alim ("FastSpline: automatic
// generation of interpolants for lattice samplings", ACM TOMS 49(2), 2023) do: no 2x2 or 2x2x2
// block of the 32 sites has separable weights in any region (no bilinear or trilinear fetch is
// exact), but the 32 sites have a perfect matching into sub-lattice neighbours, along the face
// diagonals of P (the sub-lattice axes), the same in every region and parity: 16 linear
// fetches (scripts/quintic_fetch_pairs.py derives it and the lines of bccBoxSplineSorted).

/**
 * Adds the corner weights of cell C (sorted frame) of the piece [lo, hi] of
 * the line P(S) = F + S (1,1,1), hat weight S (rising) or 2 - S, exact by
 * 3-point Gauss-Legendre: corners e = ex + 2 ey to `low` (ez = 0) and `high`.
 */
void bccBoxSplinePiece(vec3 F, float lo, float hi, vec3 C, bool rising, inout vec4 low,
  inout vec4 high)
{
  const vec3 node = vec3(-0.7745966692414834, 0.0, 0.7745966692414834);
  const vec3 weight = vec3(5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0);
  float halfWidth = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
  for (int q = 0; q < 3; ++q)
  {
    float S = mid + halfWidth * node[q];
    float w = halfWidth * weight[q] * (rising ? S : 2.0 - S);
    vec3 t = F + S - C;
    vec3 r = 1.0 - t;
    vec4 xy = vec4(r.x * r.y, t.x * r.y, r.x * t.y, t.x * t.y);
    low += xy * (w * r.z);
    high += xy * (w * t.z);
  }
}

/**
 * wa c_a + wb c_b of the sites at texture coordinates a and a + d (texel centres, one block):
 * one linear fetch between them, or two texel fetches.
 */
float bccPairFetch(sampler3D volume, float wa, float wb, vec3 a, vec3 d)
{
#if BCC_BOX_SPLINE_LINEAR_FETCHES && BCC_HARDWARE_FILTERING
  float w = wa + wb;
  return w * texture(volume, a + (wb / max(w, 1e-30)) * d).r;
#else
  vec3 size = vec3(textureSize(volume, 0));
  return wa * texelFetch(volume, ivec3(a * size), 0).r +
    wb * texelFetch(volume, ivec3((a + d) * size), 0).r;
#endif
}

/** f at doubled lattice coordinates L (sub-lattice layout). */
float bccBoxSplineSorted(sampler3D volume, vec3 L)
{
  vec3 y = vec3(0.5 * (L.x + L.y), 0.5 * (L.x - L.z), 0.5 * (L.y - L.z));
  vec3 n = floor(y);
  vec3 f = y - n;
  // Rank of each axis by decreasing fraction (ties by axis order): sorted fractions F and the
  // steps v0, v1, v2 of the sorted axes in texture coordinates (m axes 1, 2, 3 are the doubled
  // lattice steps e1, e2, e3).
  bool xy = f.x >= f.y, xz = f.x >= f.z, yz = f.y >= f.z;
  ivec3 rank = ivec3((xy ? 0 : 1) + (xz ? 0 : 1), (xy ? 1 : 0) + (yz ? 0 : 1),
    (xz ? 1 : 0) + (yz ? 1 : 0));
  vec3 size = vec3(textureSize(volume, 0));
  vec3 r0 = vec3(equal(rank, ivec3(0))), r1 = vec3(equal(rank, ivec3(1)));
  vec3 r2 = vec3(equal(rank, ivec3(2)));
  vec3 F = vec3(dot(r0, f), dot(r1, f), dot(r2, f));
  const vec3 e1 = vec3(1.0, 1.0, 1.0), e2 = vec3(1.0, -1.0, -1.0), e3 = vec3(-1.0, 1.0, -1.0);
  vec3 v0 = (r0.x * e1 + r0.y * e2 + r0.z * e3) * 0.5 / size;
  vec3 v1 = (r1.x * e1 + r1.y * e2 + r1.z * e3) * 0.5 / size;
  vec3 v2 = (r2.x * e1 + r2.y * e2 + r2.z * e3) * 0.5 / size;
  // Corner weights of the seven cells (the fourth takes the last rising and first falling piece).
  vec4 l0 = vec4(0.0), l1 = l0, l2 = l0, l3 = l0, l4 = l0, l5 = l0, l6 = l0;
  vec4 h0 = l0, h1 = l0, h2 = l0, h3 = l0, h4 = l0, h5 = l0, h6 = l0;
  const vec3 one = vec3(1.0);
  bccBoxSplinePiece(F, 0.0, 1.0 - F.x, vec3(0.0), true, l0, h0);
  bccBoxSplinePiece(F, 1.0 - F.x, 1.0 - F.y, vec3(1.0, 0.0, 0.0), true, l1, h1);
  bccBoxSplinePiece(F, 1.0 - F.y, 1.0 - F.z, vec3(1.0, 1.0, 0.0), true, l2, h2);
  bccBoxSplinePiece(F, 1.0 - F.z, 1.0, one, true, l3, h3);
  bccBoxSplinePiece(F, 1.0, 2.0 - F.x, one, false, l3, h3);
  bccBoxSplinePiece(F, 2.0 - F.x, 2.0 - F.y, vec3(2.0, 1.0, 1.0), false, l4, h4);
  bccBoxSplinePiece(F, 2.0 - F.y, 2.0 - F.z, vec3(2.0, 2.0, 1.0), false, l5, h5);
  bccBoxSplinePiece(F, 2.0 - F.z, 2.0, vec3(2.0), false, l6, h6);
  // Texture coordinates of site n - 1 + P: at0 + P.x v0 + P.y v1 + P.z v2 when P.x + P.y + P.z
  // is even (the block of n - 1), at1 + ... when odd (the other block).
  vec3 m = n - 1.0;
  vec3 L0 = vec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z);
  int s0 = int(L0.z) & 1; // two's complement: negative planes too
  vec3 at0 = (bccSubLatticeTexel(L0, s0) + 0.5 + vec3(0.0, 0.0, float(s0) * 0.5 * size.z)) / size;
  vec3 at1 = (bccSubLatticeTexel(L0, 1 - s0) + 0.5 + vec3(0.0, 0.0, float(1 - s0) * 0.5 * size.z)) / size;
  float sum = 0.0;
  sum += bccPairFetch(volume, l0.x, l0.w + l1.z + l2.x, at0, v0 + v1);
  sum += bccPairFetch(volume, h0.x, h0.w + h1.z + h2.x + l3.x, at1 + v2, v0 + v1);
  sum += bccPairFetch(volume, l0.z, l2.z, at1 + v1, v0 + v1);
  sum += bccPairFetch(volume, h0.z, h2.z + l3.z, at0 + v1 + v2, v0 + v1);
  sum += bccPairFetch(volume, l0.y + l1.x, l1.w + l2.y, at1 + v0, v0 + v1);
  sum += bccPairFetch(volume, h0.y + h1.x, h3.x, at0 + v0 + v2, v1 + v2);
  sum += bccPairFetch(volume, h3.z, h5.z + l6.z, at1 + v0 + 2.0 * v1 + 2.0 * v2, v0 + v1);
  sum += bccPairFetch(volume, l1.y, h1.w + h2.y + l3.y + l4.x, at0 + 2.0 * v0, v1 + v2);
  sum += bccPairFetch(volume, h1.y, l4.y, at1 + 2.0 * v0 + v2, v0 + v1);
  sum += bccPairFetch(volume, h3.y + h4.x, h4.w + h5.y + l6.y, at1 + 2.0 * v0 + v1 + 2.0 * v2, v0 + v1);
  sum += bccPairFetch(volume, l2.w, l4.w + l5.y, at0 + 2.0 * v0 + 2.0 * v1, v0 + v2);
  sum += bccPairFetch(volume, h2.w + l3.w + l4.z + l5.x, l5.w, at1 + 2.0 * v0 + 2.0 * v1 + v2, v0 + v1);
  sum += bccPairFetch(volume, h3.w + h4.z + h5.x + l6.x, h6.z, at0 + 2.0 * v0 + 2.0 * v1 + 2.0 * v2, v1 + v2);
  sum += bccPairFetch(volume, h6.x, h6.w, at1 + 2.0 * v0 + 2.0 * v1 + 3.0 * v2, v0 + v1);
  sum += bccPairFetch(volume, l5.z, h5.w + l6.w, at0 + 2.0 * v0 + 3.0 * v1 + v2, v0 + v2);
  sum += bccPairFetch(volume, h4.y, h6.y, at0 + 3.0 * v0 + v1 + 2.0 * v2, v1 + v2);
  return sum;
}

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  return vec4(bccBoxSplineSorted(volume, bccLatticeCoordinates(tc)));
}
#else
vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  return vec4(bccBoxSplineIntegral(volume, bccLatticeCoordinates(tc), false).w);
}
#endif

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  vec4 d = bccBoxSplineIntegral(volume, bccLatticeCoordinates(tc), true);
  return vec3(0.5 * (d.x + d.y), 0.5 * (d.x + d.z), -0.5 * (d.y + d.z));
}
