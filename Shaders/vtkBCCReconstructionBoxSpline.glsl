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
// evaluation in the sorted frame (below) on the sub-lattices' coefficients: with
// BCC_BOX_SPLINE_PAIRED the paired layout (a site and its partner in one texel, 22 texel
// fetches), else two float grids (32 texel fetches, with BCC_BOX_SPLINE_LINEAR_FETCHES the
// value as 16 hardware linear fetches); without it, the coefficients lie in the samples'
// layout and the value is summed cell by cell along the diagonal. Every layout is padded by
// BCC_BOX_SPLINE_PAD sites per side with the CPU evaluator's coefficients there.
#ifndef BCC_BOX_SPLINE_SUB_LATTICES
#define BCC_BOX_SPLINE_SUB_LATTICES 0
#endif
#ifndef BCC_BOX_SPLINE_LINEAR_FETCHES
#define BCC_BOX_SPLINE_LINEAR_FETCHES 0
#endif
#ifndef BCC_BOX_SPLINE_PAIRED
#define BCC_BOX_SPLINE_PAIRED 0
#endif
#ifndef BCC_BOX_SPLINE_PAD
#define BCC_BOX_SPLINE_PAD 0
#endif

#if BCC_BOX_SPLINE_SUB_LATTICES
// Sub-lattice layout (vtkBCCGLSLReconstruction::BoxSplineCoefficients): the two Cartesian
// sub-lattices' coefficients stacked along texture z (sub-lattice s = Z mod 2 in planes
// [s B, (s + 1) B), B = size.z / 2), each padded by BCC_BOX_SPLINE_PAD sites per side with the
// CPU evaluator's coefficients there (its boundary extension); texel (x, y, z) of block s
// holds the site L = 2 ((x, y, z + m0_s) - pad) + s, m0_s = (bccFirstParity - s + 1) / 2.
// Neighbouring texels of a block are sites 2 apart along one axis.
//
// The sorted frame. With P the axes of y sorted by decreasing fraction F (m = n - 1 + P), the
// line y + S (1,1,1) crosses the cells (0,0,0), (1,0,0), (1,1,0), (1,1,1), (2,1,1), (2,2,1),
// (2,2,2) of P in every region, at S = 1 - F.x, 1 - F.y, 1 - F.z, 1 (the hat's apex, inside
// the fourth cell), 2 - F.x, 2 - F.y, 2 - F.z: the 32 sites are the corners of those cells at
// fixed positions, and no index depends on the region. Value and gradient share the frame
// and the fetches (bccBoxSplineSorted, bccBoxSplinePaired); the 16 linear fetches fold the
// sites' weights (bccBoxSplineLinear). scripts/quintic_fetch_pairs.py derives the cells, the
// site and cell lines of bccBoxSplineSorted and bccBoxSplinePaired and the pairs of
// bccBoxSplineLinear.

/** The sorted frame of doubled lattice coordinates L in the sub-lattice texture. */
struct bccBoxSplineFrame
{
  vec3 F;       // the fractions of y, sorted decreasingly
  mat3 Axes;    // column k: the axis of y of rank k (one-hot)
  ivec3 E[3];   // the steps of L along the sorted axes (m axes 1, 2, 3: e1, e2, e3)
  ivec3 Base[2]; // texels of the sites P = (0,0,0) and P = (1,0,0) (the two blocks)
  ivec3 H[3];   // the texel steps of P along (1,1,0), (1,0,1), (0,1,1): (E0 + E1) / 2, ...
  bool Odd;     // paired layout: L0 odd (Base[0] is then the texel of P = (1,0,0))
};

bccBoxSplineFrame bccBoxSplineSortedFrame(sampler3D volume, vec3 L)
{
  bccBoxSplineFrame frame;
  vec3 y = vec3(0.5 * (L.x + L.y), 0.5 * (L.x - L.z), 0.5 * (L.y - L.z));
  vec3 n = floor(y);
  vec3 f = y - n;
  // Rank of each axis by decreasing fraction (ties by axis order).
  bool xy = f.x >= f.y, xz = f.x >= f.z, yz = f.y >= f.z;
  ivec3 rank = ivec3((xy ? 0 : 1) + (xz ? 0 : 1), (xy ? 1 : 0) + (yz ? 0 : 1),
    (xz ? 1 : 0) + (yz ? 1 : 0));
  ivec3 m = ivec3(n) - 1;
  ivec3 L0 = ivec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z);
  for (int k = 0; k < 3; ++k)
  {
    ivec3 r = ivec3(equal(rank, ivec3(k)));
    frame.Axes[k] = vec3(r);
    frame.E[k] = ivec3(r.x + r.y - r.z, r.x - r.y + r.z, r.x - r.y - r.z);
  }
  frame.F = f * frame.Axes; // (dot(Axes[0], f), dot(Axes[1], f), dot(Axes[2], f))
  frame.H[0] = (frame.E[0] + frame.E[1]) >> 1;
  frame.H[1] = (frame.E[0] + frame.E[2]) >> 1;
  frame.H[2] = (frame.E[1] + frame.E[2]) >> 1;
  int s0 = L0.z & 1; // two's complement: negative planes too
#if BCC_BOX_SPLINE_PAIRED
  // Texel of the even site L (the paired layout below): (L >> 1) + (pad, pad, pad - m0_0); the
  // even one of P = (0,0,0), (1,0,0) is the base, every other texel a step H from it.
  frame.Odd = s0 == 1;
  frame.Base[0] = ((frame.Odd ? L0 + frame.E[0] : L0) >> 1) +
    ivec3(BCC_BOX_SPLINE_PAD, BCC_BOX_SPLINE_PAD, BCC_BOX_SPLINE_PAD - ((bccFirstParity + 1) >> 1));
  frame.Base[1] = frame.Base[0];
#else
  // Texel of site L of block s (the layout above): (L >> 1) + (pad, pad, pad - m0_s + s B).
  frame.Odd = false;
  int block = textureSize(volume, 0).z / 2;
  for (int s = 0; s < 2; ++s)
  {
    int parity = s0 ^ s;
    ivec3 site = s == 0 ? L0 : L0 + frame.E[0];
    frame.Base[s] = (site >> 1) + ivec3(BCC_BOX_SPLINE_PAD, BCC_BOX_SPLINE_PAD,
      BCC_BOX_SPLINE_PAD - ((bccFirstParity - parity + 1) >> 1) + parity * block);
  }
#endif
  return frame;
}

/**
 * The coefficient of the site P of block `block` (0: P.x + P.y + P.z even, from Base[0]; 1:
 * odd, from Base[1]) that lies steps.x H[0] + steps.y H[1] + steps.z H[2] from its block's base.
 */
float bccBoxSplineSite(sampler3D volume, bccBoxSplineFrame frame, int block, ivec3 steps)
{
  return texelFetch(volume,
    frame.Base[block] + steps.x * frame.H[0] + steps.y * frame.H[1] + steps.z * frame.H[2], 0).r;
}

/**
 * Adds the integral over the piece [lo, hi] of hat(S) g(F + S (1,1,1) - C), g the trilinear
 * form of cell C of the sorted frame with corners c0 (ex = 0) and c1 (ex = 1), each in the
 * order (ey, ez) = (0,0), (1,0), (0,1), (1,1); hat(S) = S (rising) or 2 - S. The integrand is
 * a quartic whose S^4 coefficient is +-d, d = g's trilinear coefficient (the alternating sum
 * of the corners): 2-point Gauss-Legendre plus its error term (width^5 / 4320) 24 (+-d) is
 * exact (the n-point rule's remainder, Abramowitz and Stegun 25.4.30, is a constant times the
 * 2n-th derivative). With `derivatives`, sum.xyz takes the same integral of g's gradient (d/dF: the
 * integrand is continuous across the cell crossings, so the moving bounds add nothing; a
 * cubic, which the 2 points integrate exactly).
 */
void bccBoxSplineCell(vec3 F, vec3 C, float lo, float hi, bool rising, vec4 c0, vec4 c1,
  bool derivatives, inout vec4 sum)
{
  const float node = 0.5773502691896258; // 1 / sqrt(3)
  float halfWidth = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
  vec3 FC = F - C;
  vec4 dx = c1 - c0;
  vec2 dxy = dx.yw - dx.xz;
  float value = 0.0;
  vec3 gradient = vec3(0.0);
  for (int q = 0; q < 2; ++q)
  {
    float S = mid + (q == 0 ? -node : node) * halfWidth;
    float hat = rising ? S : 2.0 - S;
    vec3 t = FC + S;
    vec4 gx = c0 + t.x * dx;
    vec2 ey = gx.yw - gx.xz;
    vec2 gy = gx.xz + t.y * ey;
    float ez = gy.y - gy.x;
    value += hat * (gy.x + t.z * ez);
    if (derivatives)
    {
      vec2 gxy = dx.xz + t.y * dxy;
      gradient += hat * vec3(gxy.x + t.z * (gxy.y - gxy.x), ey.x + t.z * (ey.y - ey.x), ez);
    }
  }
  // (2 h)^5 / 4320 * 24 = h^5 * 8 / 45 for the half width h.
  float h2 = halfWidth * halfWidth;
  float d = dxy.y - dxy.x;
  value += (rising ? 8.0 / 45.0 : -8.0 / 45.0) * (h2 * h2) * d;
  sum += halfWidth * vec4(gradient, value);
}

/**
 * (df/dy1, df/dy2, df/dy3, f) at doubled lattice coordinates L (sub-lattice layout), 32
 * texel fetches; with `derivatives` false only f (the other components 0).
 */
vec4 bccBoxSplineSorted(sampler3D volume, vec3 L, bool derivatives)
{
  bccBoxSplineFrame frame = bccBoxSplineSortedFrame(volume, L);
  // Each cell's new corners are fetched just before its pieces: few values live at once.
  vec3 F = frame.F;
  vec4 sum = vec4(0.0);
  float c000 = bccBoxSplineSite(volume, frame, 0, ivec3(0, 0, 0));
  float c010 = bccBoxSplineSite(volume, frame, 1, ivec3(0, -1, 1));
  float c001 = bccBoxSplineSite(volume, frame, 1, ivec3(-1, 0, 1));
  float c011 = bccBoxSplineSite(volume, frame, 0, ivec3(0, 0, 1));
  float c100 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 0, 0));
  float c110 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 0, 0));
  float c101 = bccBoxSplineSite(volume, frame, 0, ivec3(0, 1, 0));
  float c111 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 0, 1));
  bccBoxSplineCell(F, vec3(0.0, 0.0, 0.0), 0.0, 1.0 - F.x, true,
    vec4(c000, c010, c001, c011), vec4(c100, c110, c101, c111), derivatives, sum);
  float c200 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 1, -1));
  float c210 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 0, 0));
  float c201 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 1, 0));
  float c211 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 1, 0));
  bccBoxSplineCell(F, vec3(1.0, 0.0, 0.0), 1.0 - F.x, 1.0 - F.y, true,
    vec4(c100, c110, c101, c111), vec4(c200, c210, c201, c211), derivatives, sum);
  float c120 = bccBoxSplineSite(volume, frame, 1, ivec3(1, -1, 1));
  float c121 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 0, 1));
  float c220 = bccBoxSplineSite(volume, frame, 0, ivec3(2, 0, 0));
  float c221 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 0, 1));
  bccBoxSplineCell(F, vec3(1.0, 1.0, 0.0), 1.0 - F.y, 1.0 - F.z, true,
    vec4(c110, c120, c111, c121), vec4(c210, c220, c211, c221), derivatives, sum);
  float c112 = bccBoxSplineSite(volume, frame, 0, ivec3(0, 1, 1));
  float c122 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 0, 2));
  float c212 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 1, 1));
  float c222 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 1, 1));
  bccBoxSplineCell(F, vec3(1.0, 1.0, 1.0), 1.0 - F.z, 1.0, true,
    vec4(c111, c121, c112, c122), vec4(c211, c221, c212, c222), derivatives, sum);
  bccBoxSplineCell(F, vec3(1.0, 1.0, 1.0), 1.0, 2.0 - F.x, false,
    vec4(c111, c121, c112, c122), vec4(c211, c221, c212, c222), derivatives, sum);
  float c311 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 1, 0));
  float c321 = bccBoxSplineSite(volume, frame, 0, ivec3(2, 1, 0));
  float c312 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 2, 0));
  float c322 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 1, 1));
  bccBoxSplineCell(F, vec3(2.0, 1.0, 1.0), 2.0 - F.x, 2.0 - F.y, false,
    vec4(c211, c221, c212, c222), vec4(c311, c321, c312, c322), derivatives, sum);
  float c231 = bccBoxSplineSite(volume, frame, 0, ivec3(2, 0, 1));
  float c232 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 0, 2));
  float c331 = bccBoxSplineSite(volume, frame, 1, ivec3(2, 0, 1));
  float c332 = bccBoxSplineSite(volume, frame, 0, ivec3(2, 1, 1));
  bccBoxSplineCell(F, vec3(2.0, 2.0, 1.0), 2.0 - F.y, 2.0 - F.z, false,
    vec4(c221, c231, c222, c232), vec4(c321, c331, c322, c332), derivatives, sum);
  float c223 = bccBoxSplineSite(volume, frame, 1, ivec3(0, 1, 2));
  float c233 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 1, 2));
  float c323 = bccBoxSplineSite(volume, frame, 0, ivec3(1, 2, 1));
  float c333 = bccBoxSplineSite(volume, frame, 1, ivec3(1, 1, 2));
  bccBoxSplineCell(F, vec3(2.0, 2.0, 2.0), 2.0 - F.z, 2.0, false,
    vec4(c222, c232, c223, c233), vec4(c322, c332, c323, c333), derivatives, sum);
  sum.xyz = frame.Axes * sum.xyz; // d/dF of rank k is d/dy of the axis of rank k
  return sum;
}

#if BCC_BOX_SPLINE_PAIRED
// Paired layout (vtkBCCGLSLReconstruction::BoxSplineCoefficients, BoxSplineTexelFetches): one
// grid of texels, texel (x, y, z) for the even site L = 2 ((x, y, z + m0_0) - pad) and its odd
// partner L + (1, 1, -1), the site P + (1,1,1) in every sorted frame (m + (1,1,1)). Each texel
// holds the two coefficients as 12-bit fixed point, q_even + 4096 q_odd (an integer below 2^24,
// exact in a float texel), coefficient = bccBoxSplineMap.x + bccBoxSplineMap.y q: 22 texel
// fetches per sample for the 32 sites in every region and parity (the lines of P along
// (1,1,1) pair up; scripts/quintic_fetch_pairs.py lists them and checks the addressing).

/**
 * The two coefficients (even site, odd partner) of the texel of the site that lies `even`
 * (L0 even) or `odd` (L0 odd) steps H[0], H[1], H[2] from the frame's base.
 */
vec2 bccBoxSplinePair(sampler3D volume, bccBoxSplineFrame frame, ivec3 even, ivec3 odd)
{
  ivec3 steps = frame.Odd ? odd : even;
  float v = texelFetch(volume,
    frame.Base[0] + steps.x * frame.H[0] + steps.y * frame.H[1] + steps.z * frame.H[2], 0).r;
  float high = floor(v * (1.0 / 4096.0));
  return vec2(v - 4096.0 * high, high);
}

/**
 * (df/dy1, df/dy2, df/dy3, f) at doubled lattice coordinates L (paired layout), 22 texel
 * fetches; with `derivatives` false only f (the other components 0).
 */
vec4 bccBoxSplinePaired(sampler3D volume, vec3 L, bool derivatives)
{
  bccBoxSplineFrame frame = bccBoxSplineSortedFrame(volume, L);
  vec3 F = frame.F;
  vec4 sum = vec4(0.0);
  vec2 u0 = bccBoxSplinePair(volume, frame, ivec3(0, 0, 0), ivec3(-1, -1, 0));
  float c000 = frame.Odd ? u0.y : u0.x;
  vec2 u1 = bccBoxSplinePair(volume, frame, ivec3(0, -1, 0), ivec3(0, -1, 1));
  float c010 = frame.Odd ? u1.x : u1.y;
  vec2 u2 = bccBoxSplinePair(volume, frame, ivec3(-1, 0, 0), ivec3(-1, 0, 1));
  float c001 = frame.Odd ? u2.x : u2.y;
  vec2 u3 = bccBoxSplinePair(volume, frame, ivec3(0, 0, 1), ivec3(-1, -1, 1));
  float c011 = frame.Odd ? u3.y : u3.x;
  vec2 u4 = bccBoxSplinePair(volume, frame, ivec3(0, 0, -1), ivec3(0, 0, 0));
  float c100 = frame.Odd ? u4.x : u4.y;
  vec2 u5 = bccBoxSplinePair(volume, frame, ivec3(1, 0, 0), ivec3(0, -1, 0));
  float c110 = frame.Odd ? u5.y : u5.x;
  vec2 u6 = bccBoxSplinePair(volume, frame, ivec3(0, 1, 0), ivec3(-1, 0, 0));
  float c101 = frame.Odd ? u6.y : u6.x;
  vec2 u7 = bccBoxSplinePair(volume, frame, ivec3(1, 1, -1), ivec3(0, 0, 1));
  float c111 = frame.Odd ? u7.x : u0.y;
  bccBoxSplineCell(F, vec3(0.0, 0.0, 0.0), 0.0, 1.0 - F.x, true,
    vec4(c000, c010, c001, c011), vec4(c100, c110, c101, c111), derivatives, sum);
  vec2 u8 = bccBoxSplinePair(volume, frame, ivec3(1, 0, -1), ivec3(0, 0, -1));
  float c200 = frame.Odd ? u8.y : u7.x;
  vec2 u9 = bccBoxSplinePair(volume, frame, ivec3(0, 1, -1), ivec3(1, 0, 0));
  float c210 = frame.Odd ? u9.x : u8.y;
  vec2 u10 = bccBoxSplinePair(volume, frame, ivec3(1, 1, 0), ivec3(0, 1, 0));
  float c201 = frame.Odd ? u10.x : u9.y;
  float c211 = frame.Odd ? u4.y : u10.x;
  bccBoxSplineCell(F, vec3(1.0, 0.0, 0.0), 1.0 - F.x, 1.0 - F.y, true,
    vec4(c100, c110, c101, c111), vec4(c200, c210, c201, c211), derivatives, sum);
  vec2 u11 = bccBoxSplinePair(volume, frame, ivec3(1, -1, 0), ivec3(1, -1, 1));
  float c120 = frame.Odd ? u11.x : u11.y;
  vec2 u12 = bccBoxSplinePair(volume, frame, ivec3(1, 0, 1), ivec3(1, -1, 0));
  float c121 = frame.Odd ? u1.y : u12.x;
  vec2 u13 = bccBoxSplinePair(volume, frame, ivec3(2, 0, 0), ivec3(1, 0, 1));
  float c220 = frame.Odd ? u12.y : u13.x;
  float c221 = frame.Odd ? u13.x : u5.y;
  bccBoxSplineCell(F, vec3(1.0, 1.0, 0.0), 1.0 - F.y, 1.0 - F.z, true,
    vec4(c110, c120, c111, c121), vec4(c210, c220, c211, c221), derivatives, sum);
  vec2 u14 = bccBoxSplinePair(volume, frame, ivec3(0, 1, 1), ivec3(0, 0, 2));
  float c112 = frame.Odd ? u2.y : u14.x;
  float c122 = frame.Odd ? u14.x : u3.y;
  vec2 u15 = bccBoxSplinePair(volume, frame, ivec3(1, 1, 1), ivec3(0, 1, 1));
  float c212 = frame.Odd ? u15.x : u6.y;
  float c222 = frame.Odd ? u7.y : u15.x;
  bccBoxSplineCell(F, vec3(1.0, 1.0, 1.0), 1.0 - F.z, 1.0, true,
    vec4(c111, c121, c112, c122), vec4(c211, c221, c212, c222), derivatives, sum);
  bccBoxSplineCell(F, vec3(1.0, 1.0, 1.0), 1.0, 2.0 - F.x, false,
    vec4(c111, c121, c112, c122), vec4(c211, c221, c212, c222), derivatives, sum);
  vec2 u16 = bccBoxSplinePair(volume, frame, ivec3(2, 1, 0), ivec3(1, 1, 0));
  float c311 = frame.Odd ? u16.x : u7.y;
  float c321 = frame.Odd ? u9.y : u16.x;
  vec2 u17 = bccBoxSplinePair(volume, frame, ivec3(1, 2, 0), ivec3(1, 1, 1));
  float c312 = frame.Odd ? u10.y : u17.x;
  float c322 = frame.Odd ? u17.x : u10.y;
  bccBoxSplineCell(F, vec3(2.0, 1.0, 1.0), 2.0 - F.x, 2.0 - F.y, false,
    vec4(c211, c221, c212, c222), vec4(c311, c321, c312, c322), derivatives, sum);
  vec2 u18 = bccBoxSplinePair(volume, frame, ivec3(2, 0, 1), ivec3(1, 0, 2));
  float c231 = frame.Odd ? u11.y : u18.x;
  float c232 = frame.Odd ? u18.x : u12.y;
  vec2 u19 = bccBoxSplinePair(volume, frame, ivec3(2, 1, 1), ivec3(2, 0, 1));
  float c331 = frame.Odd ? u19.x : u13.y;
  float c332 = frame.Odd ? u13.y : u19.x;
  bccBoxSplineCell(F, vec3(2.0, 2.0, 1.0), 2.0 - F.y, 2.0 - F.z, false,
    vec4(c221, c231, c222, c232), vec4(c321, c331, c322, c332), derivatives, sum);
  vec2 u20 = bccBoxSplinePair(volume, frame, ivec3(1, 1, 2), ivec3(0, 1, 2));
  float c223 = frame.Odd ? u20.x : u14.y;
  float c233 = frame.Odd ? u14.y : u20.x;
  vec2 u21 = bccBoxSplinePair(volume, frame, ivec3(1, 2, 1), ivec3(1, 1, 2));
  float c323 = frame.Odd ? u15.y : u21.x;
  float c333 = frame.Odd ? u21.x : u15.y;
  bccBoxSplineCell(F, vec3(2.0, 2.0, 2.0), 2.0 - F.z, 2.0, false,
    vec4(c222, c232, c223, c233), vec4(c322, c332, c323, c333), derivatives, sum);
  sum.xyz = frame.Axes * sum.xyz; // d/dF of rank k is d/dy of the axis of rank k
  // The weights sum to 1: the map of the fixed-point coefficients applies once.
  sum *= bccBoxSplineMap.y;
  sum.w += bccBoxSplineMap.x;
  return sum;
}
#endif

#if BCC_BOX_SPLINE_LINEAR_FETCHES
// All 32 weights of the sorted frame are positive (box splines are): two neighbours of one
// sub-lattice block fold into one hardware linear fetch between them, weight w_a + w_b at the
// fraction w_b / (w_a + w_b) (Sigg and Hadwiger, GPU Gems 2, ch. 20, 2005). Searching groups
// that one lookup can cover, as Horacsek and Alim ("FastSpline: automatic generation of
// interpolants for lattice samplings", ACM TOMS 49(2), 2023) do: no 2x2 or 2x2x2 block of the
// 32 sites has separable weights in any region (no bilinear or trilinear fetch is exact), but
// the 32 sites have a perfect matching into sub-lattice neighbours, along the face diagonals
// of P (the sub-lattice axes), the same in every region and parity: 16 linear fetches.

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
#if 0 && BCC_HARDWARE_FILTERING
  float w = wa + wb;
  return w * texture(volume, a + (wb / max(w, 1e-30)) * d).r;
#else
  vec3 size = vec3(textureSize(volume, 0));
  return wa * texelFetch(volume, ivec3(a * size), 0).r +
    wb * texelFetch(volume, ivec3((a + d) * size), 0).r;
#endif
}

/** f at doubled lattice coordinates L (sub-lattice layout), 16 linear fetches. */
float bccBoxSplineLinear(sampler3D volume, vec3 L)
{
  bccBoxSplineFrame frame = bccBoxSplineSortedFrame(volume, L);
  vec3 F = frame.F;
  vec3 size = vec3(textureSize(volume, 0));
  // Texture coordinates of site P: at0 + P.x v0 + P.y v1 + P.z v2 when P.x + P.y + P.z is
  // even, at1 + ... when odd (at1 half a step off the texels of the odd block).
  vec3 v0 = 0.5 * vec3(frame.E[0]) / size, v1 = 0.5 * vec3(frame.E[1]) / size;
  vec3 v2 = 0.5 * vec3(frame.E[2]) / size;
  vec3 at0 = (vec3(frame.Base[0]) + 0.5) / size;
  vec3 at1 = (vec3(frame.Base[1]) + 0.5) / size - v0;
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
#endif

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
#if BCC_BOX_SPLINE_PAIRED
  return vec4(bccBoxSplinePaired(volume, bccLatticeCoordinates(tc), false).w);
#elif BCC_BOX_SPLINE_LINEAR_FETCHES
  return vec4(bccBoxSplineLinear(volume, bccLatticeCoordinates(tc)));
#else
  return vec4(bccBoxSplineSorted(volume, bccLatticeCoordinates(tc), false).w);
#endif
}

/** (df/dX, df/dY, df/dZ, f) at doubled lattice coordinates L: value and gradient in one pass. */
vec4 bccBoxSplineValueGradient(sampler3D volume, vec3 L)
{
#if BCC_BOX_SPLINE_PAIRED
  vec4 d = bccBoxSplinePaired(volume, L, true);
#else
  vec4 d = bccBoxSplineSorted(volume, L, true);
#endif
  return vec4(0.5 * (d.x + d.y), 0.5 * (d.x + d.z), -0.5 * (d.y + d.z), d.w);
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  return bccBoxSplineValueGradient(volume, bccLatticeCoordinates(tc)).xyz;
}
#else
// Samples' layout: the coefficients stored like the samples, padded by BCC_BOX_SPLINE_PAD sites
// per side (2 BCC_BOX_SPLINE_PAD planes along z) holding the CPU evaluator's coefficients there
// (its boundary extension; bccSiteTexel clamps beyond the padding).
float bccCoefficient(sampler3D volume, ivec3 m)
{
  ivec3 L = ivec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z);
  const ivec3 pad = ivec3(BCC_BOX_SPLINE_PAD, BCC_BOX_SPLINE_PAD, 2 * BCC_BOX_SPLINE_PAD);
  return texelFetch(volume, bccSiteTexel(volume, L, pad), 0).r;
}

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

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  return vec4(bccBoxSplineIntegral(volume, bccLatticeCoordinates(tc), false).w);
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  vec4 d = bccBoxSplineIntegral(volume, bccLatticeCoordinates(tc), true);
  return vec3(0.5 * (d.x + d.y), 0.5 * (d.x + d.z), -0.5 * (d.y + d.z));
}
#endif
