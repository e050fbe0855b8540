//VTK::BCCToneShading::Dec
// Tone shading (Gooch, Gooch, Shirley, Cohen, "A non-photorealistic lighting model for
// automatic technical illustration", SIGGRAPH 1998; the thesis's NPR mode, sec. 4.6/7.4) on
// top of VTK's lighting: placed after VTK's computeLighting(), it keeps that function's
// opacity (gradient opacity included) and replaces the colour by the blend of a cool and a
// warm tone, k_cool = (0, 0, b) + alpha c and k_warm = (y, y, 0) + beta c (c: the transfer
// function's colour), weighted by t = (1 + n.l) / 2 with n the gradient direction and l the
// direction towards the camera; then routes VTK's callers to it.
const float bccToneBlue = 0.4, bccToneYellow = 0.4, bccToneAlpha = 0.2, bccToneBeta = 0.6;

vec4 bccToneLighting(vec4 color, int component, float label)
{
  vec4 lit = computeLighting(color, component, label);
  vec3 g = computeGradient(g_dataPos, component, in_volume[0], 0).xyz;
  float len = length(g);
  if (len == 0.0)
  {
    return lit;
  }
  vec4 position = in_textureDatasetMatrix[0] * vec4(g_dataPos, 1.0);
  vec3 towardsEye = normalize(g_eyePosObj.xyz / g_eyePosObj.w - position.xyz / position.w);
  float t = 0.5 * (1.0 + dot(g / len, towardsEye));
  vec3 cool = vec3(0.0, 0.0, bccToneBlue) + bccToneAlpha * color.rgb;
  vec3 warm = vec3(bccToneYellow, bccToneYellow, 0.0) + bccToneBeta * color.rgb;
  return vec4(mix(cool, warm, t), lit.a);
}
#define computeLighting bccToneLighting
