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
uniform float transferFunctionSize;
#if BCC_SHADING
uniform mat3 normalMatrix;
uniform vec3 lightDirection; // eye space, towards the light
uniform float ambient;
uniform float diffuse;
uniform float specular;
uniform float specularPower;
#endif

out vec3 fragRamp;
out vec4 fragColour;
#if BCC_SHADING == 1
out vec2 fragLight;
#elif BCC_SHADING == 2
out vec3 fragNormal;
out vec3 fragView;
#elif BCC_SHADING == 3
out vec4 fragShadingRamp; // (n.l)_f, (n.l)_b, (n.h)^k_f, (n.h)^k_b
#endif

vec4 TransferFunction(float u)
{
  float t = (clamp(u, 0.0, 1.0) * (transferFunctionSize - 1.0) + 0.5) / transferFunctionSize;
  return texture(transferFunction, vec2(t, 0.5));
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
  vec4 tf = TransferFunction(0.5 * (ramp.x + ramp.y));
#if BCC_OPTICAL_MODEL == 0
  // Original projected tetrahedra: colour and opacity interpolated.
  fragColour = vec4(tf.rgb, 1.0 - exp(-tf.a * ramp.z));
#else
  fragColour = tf;
#endif
#if BCC_SHADING
  vec3 v = perspective != 0 ? normalize(-vertexEye) : vec3(0.0, 0.0, 1.0);
  vec3 nf = normalMatrix * normalFront;
  vec3 nb = normalMatrix * normalBack;
#endif
#if BCC_SHADING == 1
  vec3 n = ViewerNormal(nf + nb, v);
  if (n == vec3(0.0))
  {
    fragLight = vec2(ambient + diffuse, 0.0);
  }
  else
  {
    float nl = max(dot(n, lightDirection), 0.0);
    vec3 r = 2.0 * nl * n - lightDirection;
    float rv = max(dot(r, v), 0.0);
    fragLight = vec2(ambient + diffuse * nl, nl > 0.0 && rv > 0.0 ? specular * pow(rv, specularPower) : 0.0);
  }
#elif BCC_SHADING == 2
  fragNormal = nf + nb;
  fragView = v;
#elif BCC_SHADING == 3
  vec3 h = normalize(lightDirection + v);
  vec3 f = ViewerNormal(nf, v);
  vec3 b = ViewerNormal(nb, v);
  fragShadingRamp = vec4(max(dot(f, lightDirection), 0.0), max(dot(b, lightDirection), 0.0),
    pow(max(dot(f, h), 0.0), specularPower), pow(max(dot(b, h), 0.0), specularPower));
#endif
}
