//VTK::System::Dec
// vtkBCCTextureSlicingMapper: one fragment of a slice (thesis chapter 4).
// The mapper substitutes the defines tag below with the variant:
//   BCC_SLICING_MODE 3 (view-aligned slices through a 3D texture) or 2
//     (axis-aligned stacks of 2D textures, one GL 2D texture array);
//   BCC_LATTICE 1 BCC, 0 Cartesian; BCC_SCHEME (3D, BCC: the GLSL library's
//     scheme, vtkBCCReconstruction*.glsl); BCC_HARDWARE_FILTERING;
//   BCC_NEAREST_LAYER (2D: slices on the planes, no multi-texture blending);
//   BCC_CLASSIFICATION 0 post, 1 pre (the texture holds associated RGBA),
//     2 pre-integrated slabs;
//   BCC_BLEND 0 composite, 1 maximum, 2 minimum, 3 additive (these three
//     write the scalar into an offscreen buffer, classified by the resolve
//     pass), 4 iso-surface;
//   BCC_SHADING 0 none, 1 Phong, 2 Gooch tone shading;
//   BCC_GRADIENT 0 the scheme's derivative, 1 the gradient texture (channels
//     1-3 of the volume texture, reconstructed like the scalar);
//   BCC_PERSPECTIVE 1 rays from the camera, 0 parallel rays (every slab
//     slabLength long);
//   BCC_SLAB_TABLE 1: the transfer function's opacity is corrected for
//     slabLength already (post-classified composite, parallel rays).
// and then the lattice uniforms (vtkBCCLatticeUniforms.glsl), the sampling
// library and the scheme (the library tag below).
//VTK::BCCSlicingDefines::Dec
//VTK::BCCLibrary::Dec

in vec3 dataPos;
out vec4 fragOutput0;

#if BCC_SLICING_MODE == 3
uniform sampler3D bccVolume;
uniform int bccAxes[3]; // texture axis t reads data axis bccAxes[t] (a re-laid lattice)

/** Data position -> the texture's (re-laid) axes, and a gradient back. */
vec3 toTexture(vec3 pos)
{
  return vec3(pos[bccAxes[0]], pos[bccAxes[1]], pos[bccAxes[2]]);
}
vec3 fromTexture(vec3 g)
{
  vec3 d;
  d[bccAxes[0]] = g.x;
  d[bccAxes[1]] = g.y;
  d[bccAxes[2]] = g.z;
  return d;
}
#else
uniform sampler2DArray bccStack;
uniform int stackAxis;          // the stack's axis (0 x, 1 y, 2 z)
uniform ivec2 stackPlaneAxes;   // data axes of the texture's s and t
uniform float stackPlaneOrigin; // position of layer 0 along stackAxis
uniform float stackPlaneSpacing;
uniform int stackLayers;
uniform int stackParityBase;    // layer l has parity (l + base) & 1
uniform vec2 stackScale;        // data -> texel index in the plane
uniform vec2 stackOffset[2];    // per layer parity: the odd planes' half shift
uniform vec2 stackSize;         // texels of a layer
#endif

uniform vec3 sliceNormal;       // unit, data space, away from the viewer
uniform float sliceSpacing;     // between slices along sliceNormal (data units)
uniform vec3 cameraData;        // camera position (data coordinates)
uniform vec3 viewDirection;     // orthographic ray direction (data, unit)
uniform float slabLength;       // orthographic: sliceSpacing / |viewDirection . sliceNormal|
uniform float unitDistance;     // ScalarOpacityUnitDistance
uniform vec3 boundsLo;          // the samples' box (slightly grown): the slice polygons
uniform vec3 boundsHi;          // reach beyond it, its faces are decided per fragment
uniform float scalarShift;      // normalised scalar u = (s - shift) * scale
uniform float scalarScale;
uniform sampler1D transferFunction; // RGBA (colour, opacity per unit distance), texel b at u = (b + 0.5) / N
#if BCC_CLASSIFICATION == 2
uniform sampler3D preIntegration;   // bccPreIntegration.h table over (u_f, u_b, l)
uniform vec3 preIntegrationSize;
uniform float preIntegrationMaxLength;
#endif
#if BCC_BLEND == 4
uniform float isoValue;         // normalised
#endif
#if BCC_SHADING != 0
const int maxLights = 8;
uniform int lightCount;
uniform int lightPositional[maxLights];
uniform vec3 lightVector[maxLights]; // towards a directional light, or a point light's position
uniform vec3 lightDiffuse[maxLights];
uniform vec3 lightSpecular[maxLights];
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;
#endif

bool bccFinite(float x)
{
  return !(isnan(x) || isinf(x));
}

#if BCC_SLICING_MODE == 2
/** Layer l of the stack at data position pos (the layer's parity shift applied). */
vec4 stackLayer(vec3 pos, int l)
{
  int parity = (l + stackParityBase) & 1;
  vec2 uv = vec2(pos[stackPlaneAxes.x], pos[stackPlaneAxes.y]) * stackScale + stackOffset[parity];
  return texture(bccStack, vec3((uv + 0.5) / stackSize, float(l)));
}
#endif

/** The reconstructed texture (scalar in .x) at data position pos. */
vec4 sampleVolume(vec3 pos)
{
#if BCC_SLICING_MODE == 3
#if BCC_LATTICE == 1
  vec4 v = bccReconstruct(bccVolume, toTexture(pos));
#else
  vec4 v = bccIndexTrilinear(bccVolume, bccIndexCoordinates(toTexture(pos)));
#endif
#if BCC_GRADIENT == 1
  v.yzw = fromTexture(v.yzw);
#endif
  return v;
#else
  float lambda = clamp((pos[stackAxis] - stackPlaneOrigin) / stackPlaneSpacing, 0.0,
    float(stackLayers - 1));
#if BCC_NEAREST_LAYER
  return stackLayer(pos, int(floor(lambda + 0.5)));
#else
  // Thesis 4.3, eq. 4.1: the two neighbouring planes blended by position.
  int l0 = min(int(floor(lambda)), stackLayers - 1);
  int l1 = min(l0 + 1, stackLayers - 1);
  return mix(stackLayer(pos, l0), stackLayer(pos, l1), lambda - float(l0));
#endif
#endif
}

#ifndef BCC_BOX_SPLINE_PAIRED
#define BCC_BOX_SPLINE_PAIRED 0
#endif
// The quintic box spline's sorted-frame form (vtkBCCReconstructionBoxSpline.glsl, paired layout)
// is long, and every inlined copy adds to llvmpipe's compile time: a fragment that needs it at
// several points (slab back, iso-surface hit, gradient) reconstructs them in one loop whose trip
// count, the uniform bccEvaluations, the compiler cannot know (no unrolled copies).
#define BCC_ONE_EVALUATION (BCC_SLICING_MODE == 3 && BCC_LATTICE == 1 && BCC_BOX_SPLINE_PAIRED)
#if BCC_ONE_EVALUATION
uniform int bccEvaluations; // 1, 2 (slab back) or 3 (and the iso-surface hit)

/**
 * (gradient in data coordinates, value) of the quintic at data position pos; a point beyond the
 * samples' box (a slab's back) takes the value on its face, so the fetches stay in the padding.
 */
vec4 quinticAt(vec3 pos, bool gradient)
{
  vec3 L = bccLatticeCoordinates(toTexture(clamp(pos, boundsLo, boundsHi)));
  vec4 d = bccBoxSplinePaired(bccVolume, L, gradient);
  vec3 g = vec3(0.5 * (d.x + d.y), 0.5 * (d.x + d.z), -0.5 * (d.y + d.z));
  return vec4(fromTexture(g / bccDoubledSpacing), d.w);
}
#endif

#if BCC_SHADING != 0
/** Gradient of the scalar in data coordinates at pos. */
vec3 gradientAt(vec3 pos)
{
#if BCC_GRADIENT == 1 || BCC_SLICING_MODE == 2
  return sampleVolume(pos).yzw;
#elif BCC_LATTICE == 1
  return fromTexture(bccReconstructGradient(bccVolume, toTexture(pos), 0) / bccDoubledSpacing);
#else
  float v[8];
  vec3 t;
  bccIndexCell(bccVolume, bccIndexCoordinates(toTexture(pos)), 0, v, t);
  return fromTexture(bccTrilinearWithDerivatives(v, t).xyz * bccIndexScale);
#endif
}

/**
 * Lighting of colour c (not premultiplied) with gradient g at pos, viewer
 * towards -dir: Phong as vtkBCCRayCastMapper (two-sided), or Gooch tone
 * shading. `weight` scales the specular term (alpha for associated colour).
 */
vec3 shade(vec3 c, vec3 g, vec3 dir, vec3 pos, float weight)
{
  float magnitude = length(g);
  if (!(magnitude > 1e-12) || !bccFinite(magnitude))
  {
    return min(c * (ambient + diffuse), vec3(weight));
  }
  vec3 n = g / magnitude;
  vec3 v = -dir;
  if (dot(n, v) < 0.0)
  {
    n = -n;
  }
#if BCC_SHADING == 2
  vec3 l = lightCount > 0 ? (lightPositional[0] != 0 ? normalize(lightVector[0] - pos) : lightVector[0]) : v;
  float k = 0.5 * (1.0 + dot(n, l));
  vec3 warm = vec3(0.4, 0.4, 0.0) * weight + 0.6 * c;
  vec3 cool = vec3(0.0, 0.0, 0.4) * weight + 0.2 * c;
  return clamp(mix(cool, warm, k), 0.0, weight);
#else
  vec3 diffuseSum = vec3(0.0), specularSum = vec3(0.0);
  for (int i = 0; i < lightCount; ++i)
  {
    vec3 l = lightVector[i];
    if (lightPositional[i] != 0)
    {
      l = lightVector[i] - pos;
      if (dot(l, l) == 0.0)
      {
        continue;
      }
      l = normalize(l);
    }
    float nl = dot(n, l);
    if (nl <= 0.0)
    {
      continue;
    }
    vec3 r = 2.0 * nl * n - l;
    float rv = max(0.0, dot(r, v));
    float s = rv > 0.0 ? pow(rv, specularPower) : 0.0;
    diffuseSum += nl * lightDiffuse[i];
    specularSum += s * lightSpecular[i];
  }
  return clamp(c * (ambient + diffuse * diffuseSum) + specular * specularSum * weight, 0.0, weight);
#endif
}
#endif

/** The transfer function at normalised scalar u (bin b's centre at (b + 0.5) / N, clamp to edge). */
vec4 classify(float u)
{
  return texture(transferFunction, clamp(u, 0.0, 1.0));
}

/** Opacity of a slab of length `len` from opacity `a` per unit distance. */
float correctOpacity(float a, float len)
{
  if (a >= 1.0)
  {
    return 1.0;
  }
  return a > 0.0 ? 1.0 - exp(log(1.0 - a) * len / unitDistance) : 0.0;
}

bool insideBounds(vec3 pos)
{
  return !(any(lessThan(pos, boundsLo)) || any(greaterThan(pos, boundsHi)));
}

// A fragment composites bccSlabs slabs along its ray, front to back: its own (from its slice)
// and, in a slice group (vtkBCCTextureSlicingMapper's SlicesPerFragment), the ones behind it,
// whose fronts lie on the next slices. Each slab's colour is what its own slice's fragment
// would write, and they are combined as the framebuffer's blending would combine those
// fragments (under; MIP / MinIP their extremum, additive their sum), so the image is that of
// the single slices. A slab whose front lies outside the samples' box adds nothing (its
// slice's fragment is discarded there). BCC_SLABS (the mapper's define) slabs are compiled in,
// straight-line: llvmpipe runs a loop's or a branch's body masked, so the variant's count is
// fixed and bccSlabs (<= BCC_SLABS, the farthest group's) only masks slabs out.
uniform int bccSlabs;

#if BCC_BLEND == 4 || BCC_CLASSIFICATION == 2
#define BCC_READS_BACK 1 // a slab reads the scalar at its back (the next slab's front) too
#else
#define BCC_READS_BACK 0
#endif

#if BCC_ONE_EVALUATION && BCC_SHADING != 0
vec3 quinticFrontGradient, quinticHitGradient; // the quintic's gradients (main's one loop)
#endif

#if BCC_SHADING != 0
/** The gradient at a slab's front or (`hit`) at its iso-surface crossing, `pos`. */
vec3 slabGradient(vec3 pos, bool hit)
{
#if BCC_ONE_EVALUATION
  return hit ? quinticHitGradient : quinticFrontGradient;
#else
  return gradientAt(pos);
#endif
}
#endif

/**
 * The output of the slab whose front is `pos` (reconstruction v there; sBack the scalar at its
 * back, for iso-surfaces and pre-integration) along dir, `len` long: false where its slice's
 * fragment would be discarded.
 */
bool slabColour(vec4 v, float sBack, vec3 pos, vec3 dir, float len, out vec4 c)
{
  c = vec4(0.0);
#if BCC_CLASSIFICATION == 1
  // Pre-classified: v is associated (colour x opacity, opacity) per unit distance.
  if (!(bccFinite(v.x) && bccFinite(v.y) && bccFinite(v.z) && bccFinite(v.w)) || v.w <= 0.0)
  {
    return false;
  }
  float a = correctOpacity(min(v.w, 1.0), len);
  c = vec4(clamp(v.rgb / v.w, 0.0, 1.0) * a, a);
  return true;
#else
  float s = v.x;
  if (!bccFinite(s))
  {
    return false;
  }
  float u = (s - scalarShift) * scalarScale;
#if BCC_BLEND == 1 || BCC_BLEND == 2
  // The scalar itself; the resolve pass classifies the extremum.
  c = vec4(u, BCC_BLEND == 1 ? 1.0 : 0.0, 0.0, 0.0);
  return true;
#elif BCC_BLEND == 3
  c = vec4(classify(u).a * clamp(u, 0.0, 1.0) * len / unitDistance, 1.0, 0.0, 0.0);
  return true;
#elif BCC_BLEND == 4
  // The surface crosses this slab when the iso value lies between the front
  // and the back scalar (half-open, so a crossing on a slice counts once).
  float ub = (sBack - scalarShift) * scalarScale;
  if (!bccFinite(ub) || ((u < isoValue) == (ub < isoValue)))
  {
    return false;
  }
  vec3 hit = pos + dir * len * clamp((isoValue - u) / (ub - u), 0.0, 1.0);
  vec4 k = classify(isoValue);
  if (k.a <= 0.0)
  {
    return false;
  }
#if BCC_SHADING != 0
  k.rgb = shade(k.rgb, slabGradient(hit, true), dir, hit, 1.0);
#endif
  c = vec4(k.rgb * k.a, k.a);
  return true;
#elif BCC_CLASSIFICATION == 2
  // Thesis 4.4: the slab between this slice and the next one behind it.
  float ub = (sBack - scalarShift) * scalarScale;
  if (!bccFinite(ub))
  {
    return false;
  }
  vec3 tc = vec3(clamp(u, 0.0, 1.0), clamp(ub, 0.0, 1.0), clamp(len / preIntegrationMaxLength, 0.0, 1.0));
  c = texture(preIntegration, (tc * (preIntegrationSize - 1.0) + 0.5) / preIntegrationSize);
  if (c.a <= 0.0)
  {
    return false;
  }
#if BCC_SHADING != 0
  c.rgb = shade(c.rgb, slabGradient(pos, false), dir, pos, c.a);
#endif
  return true;
#else
  vec4 k = classify(u);
#if BCC_SLAB_TABLE
  float a = k.a;
#else
  float a = correctOpacity(k.a, len);
#endif
  if (a <= 0.0)
  {
    return false;
  }
#if BCC_SHADING != 0
  k.rgb = shade(k.rgb, slabGradient(pos, false), dir, pos, 1.0);
#endif
  c = vec4(k.rgb * a, a);
  return true;
#endif
#endif
}

/** `acc` (the slabs in front) with slab colour c behind them. */
vec4 combine(vec4 acc, vec4 c)
{
#if BCC_BLEND == 1
  return max(acc, c);
#elif BCC_BLEND == 2
  return min(acc, c);
#elif BCC_BLEND == 3
  return acc + c;
#else
  return acc + (1.0 - acc.a) * c;
#endif
}

/**
 * Slab j (< BCC_SLABS) of the fragment, its front `pos` (v: the reconstruction there, from the
 * previous slab's back, or read here; it becomes the next slab's front) behind acc.
 */
void addSlab(int j, vec3 pos, vec3 dir, float len, inout vec4 v, inout vec4 acc, inout bool drawn)
{
#if !BCC_READS_BACK
  if (j > 0)
  {
    v = sampleVolume(pos);
  }
#else
  vec4 vb = sampleVolume(pos + dir * len);
#endif
  vec4 c;
#if BCC_READS_BACK
  bool added = slabColour(v, vb.x, pos, dir, len, c);
  v = vb;
#else
  bool added = slabColour(v, 0.0, pos, dir, len, c);
#endif
  if (added && (j == 0 || j < bccSlabs) && insideBounds(pos))
  {
    acc = drawn ? combine(acc, c) : c;
    drawn = true;
  }
}

void main()
{
  // The ray and the length of a slab along it (the same for all slabs of a group).
#if BCC_PERSPECTIVE
  vec3 dir = normalize(dataPos - cameraData);
  float len = sliceSpacing / max(abs(dot(dir, sliceNormal)), 1e-3);
#else
  vec3 dir = viewDirection;
  float len = slabLength;
#endif
#if BCC_SLABS == 1
  if (!insideBounds(dataPos))
  {
    discard;
  }
#endif
  vec4 acc = vec4(0.0);
  bool drawn = false;
#if BCC_ONE_EVALUATION
  // Point 0 the fragment's (with the gradient for shaded composite and pre-integration), 1 the
  // slab's back, 2 the iso-surface's hit between them (the gradient).
  vec4 at0 = vec4(0.0), at1 = vec4(0.0), at2 = vec4(0.0);
  vec3 point = dataPos;
  for (int e = 0; e < bccEvaluations; ++e)
  {
    vec4 r = quinticAt(point, e == 2 || (e == 0 && BCC_SHADING != 0 && BCC_BLEND == 0));
    if (e == 0)
    {
      at0 = r;
      point = dataPos + dir * len;
    }
    else if (e == 1)
    {
      at1 = r;
#if BCC_BLEND == 4
      float u0 = (at0.w - scalarShift) * scalarScale, u1 = (at1.w - scalarShift) * scalarScale;
      point = dataPos + dir * len * clamp(u1 != u0 ? (isoValue - u0) / (u1 - u0) : 0.0, 0.0, 1.0);
#endif
    }
    else
    {
      at2 = r;
    }
  }
#if BCC_SHADING != 0
  quinticFrontGradient = at0.xyz;
  quinticHitGradient = at2.xyz;
#endif
  drawn = slabColour(vec4(at0.w), at1.w, dataPos, dir, len, acc);
#else
  // One reconstruction per point, at one call site per slab.
  vec4 v = sampleVolume(dataPos);
  addSlab(0, dataPos, dir, len, v, acc, drawn);
#if BCC_SLABS >= 2
  addSlab(1, dataPos + dir * len, dir, len, v, acc, drawn);
#endif
#if BCC_SLABS >= 3
  addSlab(2, dataPos + 2.0 * dir * len, dir, len, v, acc, drawn);
#endif
#if BCC_SLABS >= 4
  addSlab(3, dataPos + 3.0 * dir * len, dir, len, v, acc, drawn);
#endif
#endif
  if (!drawn)
  {
    discard;
  }
  fragOutput0 = acc;
}
