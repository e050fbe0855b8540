//VTK::System::Dec
// Fragment shader of vtkBCCProjectedTetrahedraMapper: the optical model of
// one ray segment through a tetrahedron, written as an associated
// (premultiplied) colour for blending with (ONE, ONE_MINUS_SRC_ALPHA).
//VTK::BCCDefines::Dec

in vec3 fragRamp;
in vec4 fragColour;
#if BCC_SHADING == 1
in vec3 fragLightDiffuse;
in vec3 fragLightSpecular;
#elif BCC_SHADING == 2
in vec3 fragNormal;
in vec3 fragView;
in vec3 fragEye;
#elif BCC_SHADING == 3
in vec4 fragShadingRamp;
#endif

// (u_front, u_back, length / maxLength) -> premultiplied RGBA.
uniform sampler3D preIntegration;
uniform vec3 preIntegrationSize; // texels along (u_f, u_b, l)
uniform float maxLength;
#if BCC_SHADING == 3
uniform sampler3D diffuseTable;
uniform sampler3D specularTable;
uniform vec3 shadingTableSize;
#endif
#if BCC_SHADING
//VTK::BCCLights::Dec
#endif

out vec4 fragOutput0;

vec3 TableCoordinates(vec3 p, vec3 size)
{
  return (clamp(p, 0.0, 1.0) * (size - 1.0) + 0.5) / size;
}

void main()
{
  vec4 c;
#if BCC_OPTICAL_MODEL == 0
  c = vec4(fragColour.rgb * fragColour.a, fragColour.a);
#elif BCC_OPTICAL_MODEL == 1
  float alpha = 1.0 - exp(-fragColour.a * fragRamp.z);
  c = vec4(fragColour.rgb * alpha, alpha);
#else
  c = texture(preIntegration,
    TableCoordinates(vec3(fragRamp.xy, fragRamp.z / maxLength), preIntegrationSize));
#endif
#if BCC_SHADING == 1
  c.rgb = c.rgb * fragLightDiffuse + fragLightSpecular * c.a;
#elif BCC_SHADING == 2
  vec3 v = normalize(fragView);
  float len = length(fragNormal);
  vec3 lit = vec3(ambient);
  vec3 highlight = vec3(0.0);
  vec3 n = len < 1e-12 ? vec3(0.0) : fragNormal / len;
  n = dot(n, v) < 0.0 ? -n : n;
  for (int i = 0; i < lightCount; ++i)
  {
    if (len < 1e-12)
    {
      lit += diffuse * lightDiffuse[i]; // as if lit head-on
      continue;
    }
    vec3 l = TowardsLight(i, fragEye);
    float nl = max(dot(n, l), 0.0);
    vec3 r = 2.0 * nl * n - l;
    float rv = max(dot(r, v), 0.0);
    lit += diffuse * nl * lightDiffuse[i];
    highlight += (nl > 0.0 && rv > 0.0 ? specular * pow(rv, specularPower) : 0.0) * lightSpecular[i];
  }
  c.rgb = c.rgb * lit + highlight * c.a;
#elif BCC_SHADING == 3
  float l = fragRamp.z / maxLength;
  vec4 d = texture(diffuseTable, TableCoordinates(vec3(fragShadingRamp.xy, l), shadingTableSize));
  vec4 s = texture(specularTable, TableCoordinates(vec3(fragShadingRamp.zw, l), shadingTableSize));
  c.rgb = ambient * c.rgb + (diffuse * d.rgb + specular * s.rgb) * c.a;
#endif
  fragOutput0 = c;
}
