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

float bccCoefficient(sampler3D volume, ivec3 m)
{
  return bccSite(volume, ivec3(m.x + m.y - m.z, m.x - m.y + m.z, m.x - m.y - m.z)).r;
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
