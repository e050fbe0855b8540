//VTK::System::Dec
// Vertex shader of vtkBCCProjectedTetrahedraMapper (thesis chapter 5).
// One vertex of a tetrahedron's fan: an outline vertex (ramp = (u, u, 0)) or
// the thick vertex (ramp = (u_front, u_back, chord length)). Scalars u are
// normalised to [0, 1] over the mapped range; lengths are in eye units.
//VTK::BCCDefines::Dec

in vec3 vertexEye;
in vec3 ramp;
#if BCC_SHADING
in vec3 normalFront;
in vec3 normalBack;
#endif

uniform mat4 projection;
uniform int perspective;
// Transfer function over the normalised scalar: rgb colour, a extinction.
uniform sampler2D transferFunction;
#if BCC_SHADING
uniform mat3 normalMatrix;
//VTK::BCCLights::Dec
#endif

out vec3 fragRamp;
out vec4 fragColour;
#if BCC_SHADING == 1
out vec3 fragLightDiffuse;  // multiplies the colour
out vec3 fragLightSpecular; // added, times the opacity
#elif BCC_SHADING == 2
out vec3 fragNormal;
out vec3 fragView;
out vec3 fragEye;
#elif BCC_SHADING == 3
out vec4 fragShadingRamp; // (n.l)_f, (n.l)_b, (n.h)^k_f, (n.h)^k_b, summed over the lights
#endif

// The table's bins cover u in [0, 1] with their values at the texel centres
// (vtkBCCTransferFunctionTable): linear filtering and clamp-to-edge at u.
vec4 TransferFunction(float u)
{
  return texture(transferFunction, vec2(clamp(u, 0.0, 1.0), 0.5));
}

#if BCC_SHADING
// Two-sided normal turned towards the viewer; zero when undefined.
vec3 ViewerNormal(vec3 n, vec3 v)
{
  float len = length(n);
  if (len < 1e-12)
  {
    return vec3(0.0);
  }
  n /= len;
  return dot(n, v) < 0.0 ? -n : n;
}
#endif

void main()
{
  gl_Position = projection * vec4(vertexEye, 1.0);
  fragRamp = ramp;
#if BCC_OPTICAL_MODEL == 0
  // Original projected tetrahedra: colour and opacity interpolated.
  vec4 tf = TransferFunction(0.5 * (ramp.x + ramp.y));
  fragColour = vec4(tf.rgb, 1.0 - exp(-tf.a * ramp.z));
#elif BCC_OPTICAL_MODEL == 1
  // Exponential transparency: colour and extinction interpolated.
  fragColour = TransferFunction(0.5 * (ramp.x + ramp.y));
#else
  fragColour = vec4(0.0); // the pre-integration table holds everything
#endif
#if BCC_SHADING
  vec3 v = perspective != 0 ? normalize(-vertexEye) : vec3(0.0, 0.0, 1.0);
  vec3 nf = normalMatrix * normalFront;
  vec3 nb = normalMatrix * normalBack;
#endif
#if BCC_SHADING == 1
  vec3 n = ViewerNormal(nf + nb, v);
  fragLightDiffuse = vec3(ambient);
  fragLightSpecular = vec3(0.0);
  for (int i = 0; i < lightCount; ++i)
  {
    if (n == vec3(0.0))
    {
      fragLightDiffuse += diffuse * lightDiffuse[i]; // as if lit head-on
      continue;
    }
    vec3 l = TowardsLight(i, vertexEye);
    float nl = max(dot(n, l), 0.0);
    vec3 r = 2.0 * nl * n - l;
    float rv = max(dot(r, v), 0.0);
    fragLightDiffuse += diffuse * nl * lightDiffuse[i];
    fragLightSpecular += (nl > 0.0 && rv > 0.0 ? specular * pow(rv, specularPower) : 0.0) * lightSpecular[i];
  }
#elif BCC_SHADING == 2
  fragNormal = nf + nb;
  fragView = v;
  fragEye = vertexEye;
#elif BCC_SHADING == 3
  vec3 f = ViewerNormal(nf, v);
  vec3 b = ViewerNormal(nb, v);
  vec4 ramp4 = vec4(0.0);
  for (int i = 0; i < lightCount; ++i)
  {
    vec3 l = TowardsLight(i, vertexEye);
    if (l == vec3(0.0))
    {
      continue;
    }
    vec3 h = normalize(l + v);
    float wd = dot(lightDiffuse[i], vec3(1.0 / 3.0));
    float ws = dot(lightSpecular[i], vec3(1.0 / 3.0));
    ramp4 += vec4(wd * max(dot(f, l), 0.0), wd * max(dot(b, l), 0.0),
      ws * pow(max(dot(f, h), 0.0), specularPower), ws * pow(max(dot(b, h), 0.0), specularPower));
  }
  fragShadingRamp = min(ramp4, vec4(1.0));
#endif
}
