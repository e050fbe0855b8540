//VTK::BCCGlobalSampleGrid::Init
  // Global sample grid along each ray (vtkBCCGPURayCastMapper, pieces of a split volume):
  // VTK starts every ray one step (or a jittered fraction of it) after the entry into the
  // box it draws, so two pieces that share a boundary plane would sample a ray at points
  // offset from each other and from the serial ray, and composite with a seam. Instead, the
  // samples sit at the points n = N + j (N integer, j the jitter fraction) of the ray's own
  // parameter n = ((p - eye) . s) / (s . s), p and the step s in dataset coordinates: the
  // same points for every piece and for the whole volume, each inside exactly one piece. The
  // first one is the grid point nearest to where VTK would start (within half a step).
  {
    vec3 bccTexToData = 1.0 / vec3(ip_inverseTextureDataAdjusted[0][0],
      ip_inverseTextureDataAdjusted[1][1], ip_inverseTextureDataAdjusted[2][2]);
    vec4 bccEyeTex = ip_inverseTextureDataAdjusted * g_eyePosObj;
    vec3 bccEntry = g_rayOrigin - g_rayJitter;
    vec3 bccFromEye = (bccEntry - bccEyeTex.xyz / bccEyeTex.w) * bccTexToData;
    vec3 bccStep = g_dirStep * bccTexToData;
    float bccStep2 = dot(bccStep, bccStep);
    if (bccStep2 > 0.0)
    {
      // VTK's offset from the entry in steps (1, or the jitter value) and its fraction.
      float bccOffset = dot(g_rayJitter * bccTexToData, bccStep) / bccStep2;
      float bccJitter = fract(bccOffset);
      float bccN = dot(bccFromEye, bccStep) / bccStep2;
      // The grid point nearest to VTK's own first sample.
      float bccStart = floor(bccN + bccOffset - bccJitter + 0.5) + bccJitter;
      g_rayOrigin = bccEntry + (bccStart - bccN) * g_dirStep;
    }
  }
