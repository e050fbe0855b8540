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
uniform sampler2D transferFunction; // RGBA (colour, opacity per unit distance), texel b at u = (b + 0.5) / N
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
  return texture(transferFunction, vec2(clamp(u, 0.0, 1.0), 0.5));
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

void main()
{
  if (any(lessThan(dataPos, boundsLo)) || any(greaterThan(dataPos, boundsHi)))
  {
    discard;
  }
  // The ray and the length of this fragment's slab along it.
#if BCC_PERSPECTIVE
  vec3 dir = normalize(dataPos - cameraData);
  float len = sliceSpacing / max(abs(dot(dir, sliceNormal)), 1e-3);
#else
  vec3 dir = viewDirection;
  float len = slabLength;
#endif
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
  vec4 v = vec4(at0.w);
#else
  vec4 v = sampleVolume(dataPos);
#endif

#if BCC_CLASSIFICATION == 1
  // Pre-classified: v is associated (colour x opacity, opacity) per unit distance.
  if (!(bccFinite(v.x) && bccFinite(v.y) && bccFinite(v.z) && bccFinite(v.w)) || v.w <= 0.0)
  {
    discard;
  }
  float a = correctOpacity(min(v.w, 1.0), len);
  fragOutput0 = vec4(clamp(v.rgb / v.w, 0.0, 1.0) * a, a);
  return;
#else
  float s = v.x;
  if (!bccFinite(s))
  {
    discard;
  }
  float u = (s - scalarShift) * scalarScale;

#if BCC_BLEND == 1 || BCC_BLEND == 2
  // The scalar itself; the resolve pass classifies the extremum.
  fragOutput0 = vec4(u, BCC_BLEND == 1 ? 1.0 : 0.0, 0.0, 0.0);
#elif BCC_BLEND == 3
  fragOutput0 = vec4(classify(u).a * clamp(u, 0.0, 1.0) * len / unitDistance, 1.0, 0.0, 0.0);
#elif BCC_BLEND == 4
  // The surface crosses this slab when the iso value lies between the front
  // and the back scalar (half-open, so a crossing on a slice counts once).
  vec3 back = dataPos + dir * len;
#if BCC_ONE_EVALUATION
  float ub = (at1.w - scalarShift) * scalarScale;
#else
  float ub = (sampleVolume(back).x - scalarShift) * scalarScale;
#endif
  if (!bccFinite(ub) || ((u < isoValue) == (ub < isoValue)))
  {
    discard;
  }
  vec3 hit = dataPos + dir * len * clamp((isoValue - u) / (ub - u), 0.0, 1.0);
  vec4 c = classify(isoValue);
  if (c.a <= 0.0)
  {
    discard;
  }
#if BCC_SHADING != 0 && BCC_ONE_EVALUATION
  c.rgb = shade(c.rgb, at2.xyz, dir, hit, 1.0);
#elif BCC_SHADING != 0
  c.rgb = shade(c.rgb, gradientAt(hit), dir, hit, 1.0);
#endif
  fragOutput0 = vec4(c.rgb * c.a, c.a);
#elif BCC_CLASSIFICATION == 2
  // Thesis 4.4: the slab between this slice and the next one behind it.
#if BCC_ONE_EVALUATION
  float ub = (at1.w - scalarShift) * scalarScale;
#else
  float ub = (sampleVolume(dataPos + dir * len).x - scalarShift) * scalarScale;
#endif
  if (!bccFinite(ub))
  {
    discard;
  }
  vec3 tc = vec3(clamp(u, 0.0, 1.0), clamp(ub, 0.0, 1.0), clamp(len / preIntegrationMaxLength, 0.0, 1.0));
  vec4 c = texture(preIntegration, (tc * (preIntegrationSize - 1.0) + 0.5) / preIntegrationSize);
  if (c.a <= 0.0)
  {
    discard;
  }
#if BCC_SHADING != 0 && BCC_ONE_EVALUATION
  c.rgb = shade(c.rgb, at0.xyz, dir, dataPos, c.a);
#elif BCC_SHADING != 0
  c.rgb = shade(c.rgb, gradientAt(dataPos), dir, dataPos, c.a);
#endif
  fragOutput0 = c;
#else
  vec4 c = classify(u);
#if BCC_SLAB_TABLE
  float a = c.a;
#else
  float a = correctOpacity(c.a, len);
#endif
  if (a <= 0.0)
  {
    discard;
  }
#if BCC_SHADING != 0 && BCC_ONE_EVALUATION
  c.rgb = shade(c.rgb, at0.xyz, dir, dataPos, 1.0);
#elif BCC_SHADING != 0
  c.rgb = shade(c.rgb, gradientAt(dataPos), dir, dataPos, 1.0);
#endif
  fragOutput0 = vec4(c.rgb * a, a);
#endif
#endif
}
