//VTK::System::Dec
// vtkBCCTextureSlicingMapper, MIP / MinIP / additive: classifies what the
// slices left in the accumulation buffer (the extremum of the normalised
// scalar, or the additive sum; .y says whether a slice covered the pixel) and
// writes associated colour for (ONE, ONE_MINUS_SRC_ALPHA) over the scene.
// BCC_BLEND 1 maximum, 2 minimum, 3 additive (prepended by the mapper);
// 0: the accumulation is a front-to-back composite (associated colour), laid
// over the scene as it is; 5: early ray termination, the quad's depth (the
// near end: nothing behind it passes the depth test) where the composite's
// opacity has reached terminationOpacity, nothing elsewhere; 6: the same test
// on the accumulation buffer as the draw buffer, read in place
// (EXT_shader_framebuffer_fetch, enabled by the mapper; colour writes masked).
//VTK::BCCSlicingDefines::Dec
#if BCC_BLEND == 6
inout vec4 fragOutput0; // the accumulation buffer's value here (framebuffer fetch)
uniform float terminationOpacity;

void main()
{
  if (fragOutput0.a < terminationOpacity)
  {
    discard;
  }
}
#else
uniform sampler2D accumulation;
uniform sampler1D transferFunction; // bin b's centre at u = (b + 0.5) / N, clamp to edge
#if BCC_BLEND == 5
uniform float terminationOpacity;
#endif
out vec4 fragOutput0;

void main()
{
  vec4 acc = texelFetch(accumulation, ivec2(gl_FragCoord.xy), 0);
#if BCC_BLEND == 0 || BCC_BLEND == 5
#if BCC_BLEND == 5
  if (acc.a < terminationOpacity)
  {
    discard;
  }
#endif
  if (acc.a <= 0.0)
  {
    discard;
  }
  fragOutput0 = acc;
#else
#if BCC_BLEND == 2
  bool covered = acc.y < 0.5;
#else
  bool covered = acc.y > 0.5;
#endif
  if (!covered)
  {
    discard;
  }
#if BCC_BLEND == 3
  float a = clamp(acc.x, 0.0, 1.0);
  fragOutput0 = vec4(a, a, a, a);
#else
  vec4 c = texture(transferFunction, clamp(acc.x, 0.0, 1.0));
  fragOutput0 = vec4(c.rgb * c.a, c.a);
#endif
#endif
}
#endif
