//VTK::BCCReconstructionThesis::Dec
// The thesis's BCC schemes on the GPU (Mattausch 2003, chapter 3 and 4.5), in
// doubled lattice coordinates L (vtkBCCLatticeSampling.glsl). Each defines
// bccReconstruct(volume, tc) (all components) and bccReconstructGradient(volume,
// tc, c) (the exact derivative of component c with respect to L); the mapper
// selects one with BCC_SCHEME (the names are vtkBCCGLSLReconstruction::SchemeNames):
//   BCC_SCHEME_NEAREST, BCC_SCHEME_ALTERNATING_SHEARED_TRILINEAR (sheared
//   trilinear in index space, thesis 3.6 / 4.5), BCC_SCHEME_BARYCENTRIC (linear
//   box spline), BCC_SCHEME_TRILINEAR_2 (linear DC-spline).
// They follow the CPU kernels of the same names (Core/bccReconstructionThesis.h,
// Core/bccReconstructionSheared.h) formula by formula, so images agree.

#if BCC_SCHEME == BCC_SCHEME_NEAREST
/** Nearest site (physical metric; ties to the primary sub-lattice, as bcc::NearestSite). */
vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  vec3 L = bccLatticeCoordinates(tc);
  // Nearest integer of parity q per axis: 2 ceil((L - q)/2 - 1/2) + q.
  vec3 even = 2.0 * ceil(0.5 * L - 0.5);
  vec3 odd = 2.0 * ceil(0.5 * (L - 1.0) - 0.5) + 1.0;
  vec3 de = (L - even) * bccDoubledSpacing;
  vec3 dd = (L - odd) * bccDoubledSpacing;
  return bccSite(volume, ivec3(dot(dd, dd) < dot(de, de) ? odd : even));
}
#endif

#if BCC_SCHEME == BCC_SCHEME_ALTERNATING_SHEARED_TRILINEAR
/**
 * Thesis 3.6 / 4.5: the storage indices read as a Cartesian grid, the point
 * inverse-sheared (bccInverseShear), then trilinear interpolation on the
 * index grid: one hardware trilinear fetch.
 */
vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  float slope;
  return bccIndexTrilinear(volume, bccInverseShear(bccIndexCoordinates(tc), slope));
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  float slope, v[8];
  vec3 t;
  bccIndexCell(volume, bccInverseShear(bccIndexCoordinates(tc), slope), c, v, t);
  vec4 d = bccTrilinearWithDerivatives(v, t);
  // i = X/2, j = Y/2 and k = Z; the offset moves with k.
  return vec3(0.5 * d.x, 0.5 * d.y, d.z - slope * (d.x + d.y));
}
#endif

#if BCC_SCHEME == BCC_SCHEME_NEAREST || BCC_SCHEME == BCC_SCHEME_BARYCENTRIC
/**
 * The Delaunay tetrahedron holding L (the rule of bcc::LocateTetrahedron: the
 * primary cube's centre, the dominant axis b, the second c, the smallest a;
 * ties to the lower axis): its vertices V[0..3] and, in (ua, ub, uc) with the
 * axes (a, b, c) and side S, the coordinates of the barycentric weights
 * w = ((1 - uc - ua), (1 - uc + ua), (uc - ub), (uc + ub)) / 2.
 */
void bccLocateTetrahedron(vec3 L, out ivec3 V[4], out ivec3 abc, out int S, out vec3 uvw)
{
  vec3 base = 2.0 * floor(0.5 * L);
  vec3 r = L - (base + 1.0);
  vec3 m = abs(r);
  int b = 0;
  if (m.y > m[b]) b = 1;
  if (m.z > m[b]) b = 2;
  int o1 = (b + 1) % 3, o2 = (b + 2) % 3;
  int c = o1, a = o2;
  if (!(m[o1] > m[o2] || (m[o1] == m[o2] && o1 < o2)))
  {
    c = o2;
    a = o1;
  }
  int sigma = r[b] >= 0.0 ? 1 : -1;
  int tau = r[c] >= 0.0 ? 1 : -1;
  S = -tau;
  ivec3 P = ivec3(base) + ivec3(1);
  P[a] -= 1;
  P[b] += sigma;
  P[c] += tau;
  uvw = vec3(L[a] - (float(P[a]) + 1.0), L[b] - float(P[b]), (L[c] - float(P[c])) * float(S));
  V[0] = P;
  V[1] = P;
  V[1][a] += 2;
  V[2] = P;
  V[2][a] += 1;
  V[2][b] -= 1;
  V[2][c] += S;
  V[3] = V[2];
  V[3][b] += 2;
  abc = ivec3(a, b, c);
}

/**
 * The exact derivative of the barycentric reconstruction (constant per
 * tetrahedron). The nearest scheme is piecewise constant; it is shaded with
 * this (linear) gradient of the same samples.
 */
vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  ivec3 V[4], abc;
  int S;
  vec3 uvw;
  bccLocateTetrahedron(bccLatticeCoordinates(tc), V, abc, S, uvw);
  float f0 = bccSite(volume, V[0])[c], f1 = bccSite(volume, V[1])[c];
  float f2 = bccSite(volume, V[2])[c], f3 = bccSite(volume, V[3])[c];
  vec3 g;
  g[abc.x] = 0.5 * (f1 - f0);
  g[abc.y] = 0.5 * (f3 - f2);
  g[abc.z] = 0.5 * float(S) * (f2 + f3 - f0 - f1);
  return g;
}
#endif

#if BCC_SCHEME == BCC_SCHEME_BARYCENTRIC
/**
 * Linear in the Delaunay tetrahedron holding the point (thesis 3.3), 4 samples.
 * The tetrahedron of bccLocateTetrahedron in closed form, without indexing by
 * axis: with r = L - (primary cube's centre), m = |r|, s = sign r (+1 at 0),
 * b the axis of the largest m, a of the smallest and c the other, its vertices
 * are the centre C (weight 1 - (m_b + m_c)/2), the next cube's centre
 * C + 2 s_b e_b ((m_b - m_c)/2), the cube's corner K = C + s ((m_c + m_a)/2)
 * and K - 2 s_a e_a ((m_c - m_a)/2). The reconstruction is continuous, so
 * where |r| ties the choice of axes does not change the value.
 */
vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  vec3 L = bccLatticeCoordinates(tc);
  vec3 cube = floor(0.5 * L);
  vec3 r = L - (2.0 * cube + 1.0);
  vec3 m = abs(r);
  vec3 s = 2.0 * step(vec3(0.0), r) - 1.0;
  bool bx = m.x >= m.y && m.x >= m.z;
  bool by = !bx && m.y >= m.z;
  vec3 eb = vec3(bx, by, !(bx || by));
  bool az = m.z <= m.x && m.z <= m.y;
  bool ay = !az && m.y <= m.x;
  vec3 ea = vec3(!(az || ay), ay, az);
  float mb = dot(m, eb), ma = dot(m, ea), mc = m.x + m.y + m.z - mb - ma;
  // Texels (bccSiteTexel): an odd site (2 i + 1, 2 j + 1, Z) at (i, j, Z - p0), an even
  // one (2 i, 2 j, Z) at (i, j, Z - p0); a step of 2 along z is two planes.
  const vec3 planes = vec3(1.0, 1.0, 2.0);
  vec3 centre = vec3(cube.xy, 2.0 * cube.z + 1.0 - float(bccFirstParity));
  vec3 corner = centre + vec3(0.5 * (s.xy + 1.0), s.z);
  vec3 last = vec3(textureSize(volume, 0) - ivec3(1));
  vec4 fC = texelFetch(volume, ivec3(clamp(centre, vec3(0.0), last)), 0);
  vec4 fN = texelFetch(volume, ivec3(clamp(centre + s * eb * planes, vec3(0.0), last)), 0);
  vec4 fK = texelFetch(volume, ivec3(clamp(corner, vec3(0.0), last)), 0);
  vec4 fA = texelFetch(volume, ivec3(clamp(corner - s * ea * planes, vec3(0.0), last)), 0);
  return (1.0 - 0.5 * (mb + mc)) * fC + 0.5 * ((mb - mc) * fN + (mc + ma) * fK + (mc - ma) * fA);
}
#endif

#if BCC_SCHEME == BCC_SCHEME_TRILINEAR_2
/**
 * Trilinear in the unit cube (edge T/2) shared by a primary and a secondary
 * cell (thesis 3.4, two samples per missing corner): its all-even corner e
 * and the opposite all-odd corner o are sites; every other corner is the mean
 * of its two neighbours along its odd-one-out axis, so eight sites in all.
 * `corner` receives the corner values q = e + g * (n & 1, n & 2, n & 4) for
 * n = 0..7 (g points from e to o), `t` the weights from e.
 */
void bccDCSplineCell(sampler3D volume, vec3 L, out vec4 corner[8], out vec3 t, out ivec3 g)
{
  ivec3 c = ivec3(floor(L));
  ivec3 d = c & ivec3(1);            // 1 where the lower corner is odd
  ivec3 e = c + d;                   // the all-even corner
  g = ivec3(1) - 2 * d;              // from e towards o along each axis
  ivec3 o = e + g;                   // the all-odd corner
  t = (L - vec3(e)) * vec3(g);
  vec4 fe = bccSite(volume, e), fo = bccSite(volume, o);
  corner[0] = fe;
  corner[7] = fo;
  corner[1] = 0.5 * (fe + bccSite(volume, e + ivec3(2 * g.x, 0, 0)));
  corner[2] = 0.5 * (fe + bccSite(volume, e + ivec3(0, 2 * g.y, 0)));
  corner[4] = 0.5 * (fe + bccSite(volume, e + ivec3(0, 0, 2 * g.z)));
  corner[6] = 0.5 * (fo + bccSite(volume, o - ivec3(2 * g.x, 0, 0)));
  corner[5] = 0.5 * (fo + bccSite(volume, o - ivec3(0, 2 * g.y, 0)));
  corner[3] = 0.5 * (fo + bccSite(volume, o - ivec3(0, 0, 2 * g.z)));
}

vec4 bccReconstruct(sampler3D volume, vec3 tc)
{
  vec4 q[8];
  vec3 t;
  ivec3 g;
  bccDCSplineCell(volume, bccLatticeCoordinates(tc), q, t, g);
  vec4 y0 = mix(mix(q[0], q[1], t.x), mix(q[2], q[3], t.x), t.y);
  vec4 y1 = mix(mix(q[4], q[5], t.x), mix(q[6], q[7], t.x), t.y);
  return mix(y0, y1, t.z);
}

vec3 bccReconstructGradient(sampler3D volume, vec3 tc, int c)
{
  vec4 q[8];
  vec3 t;
  ivec3 g;
  bccDCSplineCell(volume, bccLatticeCoordinates(tc), q, t, g);
  float v[8];
  for (int n = 0; n < 8; ++n)
  {
    v[n] = q[n][c];
  }
  return bccTrilinearWithDerivatives(v, t).xyz * vec3(g);
}
#endif
