//VTK::BCCGlobalSampleGrid::Dec
// The serial ray of this pixel (vtkBCCGPURayCastMapper): origin and unit direction in dataset
// coordinates, from the camera's matrices and the pixel alone, so every piece of a split
// volume and the serial render compute the same ray bit for bit; its parameters of entry
// into and exit from the whole volume's box (exit < entry: the ray misses it), and the
// offset of the first sample in steps (1, or the jitter fraction). Sample k of the serial
// ray lies at bccRayEnter + (bccRayOffset + k) * in_sampleDistance.
vec3 bccRayOrigin;
vec3 bccRayDir;
float bccRayEnter;
float bccRayExit;
float bccRayOffset;
mat4 bccTexToData;
// Index on that grid of the ray's first sample, less VTK's step counter g_currentT at it
// (found before VTK's loop, after its clipping may have moved the start).
float bccIndexBase;
// On a whole volume, the last of VTK's step counts whose sample is inside (vtkBCCOwnedRegion.glsl).
float bccLastT;
// Whether the ray crosses the whole box for less than its first sample's offset, so that no
// sample of the grid lies inside: its one sample is then taken at the crossing's midpoint.
bool bccGrazing;

/**
 * Whether the ray's sample at VTK's step counter `currentT` is left out
 * (vtkBCCOwnedRegion.glsl): beyond the whole box's exit (bccInsideOnly), or,
 * in a piece (bccPiece), outside its owned region. `sampleDistance`: VTK's
 * in_sampleDistance (declared after this).
 */
bool bccSampleOutside(float currentT, float sampleDistance)
{
  float bccT = bccRayEnter + (bccRayOffset + bccIndexBase + currentT) * sampleDistance;
  if (bccGrazing && bccIndexBase + currentT == 0.0)
  {
    bccT = 0.5 * (bccRayEnter + bccRayExit);
  }
  if (bccInsideOnly != 0 && bccT > bccRayExit)
  {
    return true;
  }
  if (bccPiece != 0)
  {
    vec3 bccSample = bccRayOrigin + bccT * bccRayDir;
    return any(lessThan(bccSample, bccOwnedMinData)) ||
      any(greaterThanEqual(bccSample, bccOwnedMaxData));
  }
  return false;
}
//VTK::BCCGlobalSampleGrid::Init
  // Samples where the whole volume's rays take them. VTK starts every ray one step (or the
  // jitter fraction of one) after its entry into the box it draws, along the direction to
  // the rasterised entry point. A piece's box is not the whole volume's, so its samples
  // would be offset from the serial ray's (and tiny differences in the rasterised entry
  // would decide differently which samples near a face or the piece boundary are taken).
  // Instead the pixel's ray is found from the camera (same on every rank), its entry into
  // the WHOLE volume's box [bccWholeMin, bccWholeMax] (dataset coordinates) analytically,
  // and the first sample is the first of the serial ray's samples that lies at or after
  // the entry into this box. The per-sample code (vtkBCCOwnedRegion.glsl) keeps every sample
  // on that grid and decides ownership from the grid position.
  {
    bccTexToData = inverse(ip_inverseTextureDataAdjusted);
    mat4 bccNDCToData = in_inverseVolumeMatrix[0] * in_inverseModelViewMatrix *
      in_inverseProjectionMatrix;
    vec4 bccNear = bccNDCToData * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, 0.0);
    vec4 bccFar = bccNDCToData * WindowToNDC(gl_FragCoord.x, gl_FragCoord.y, 1.0);
    bccRayOrigin = bccNear.xyz / bccNear.w;
    bccRayDir = normalize(bccFar.xyz / bccFar.w - bccRayOrigin);
    bccRayEnter = -1.0e30;
    bccRayExit = 1.0e30;
    for (int a = 0; a < 3; ++a)
    {
      if (bccRayDir[a] != 0.0)
      {
        float t0 = (bccWholeMin[a] - bccRayOrigin[a]) / bccRayDir[a];
        float t1 = (bccWholeMax[a] - bccRayOrigin[a]) / bccRayDir[a];
        bccRayEnter = max(bccRayEnter, min(t0, t1));
        bccRayExit = min(bccRayExit, max(t0, t1));
      }
      else if (bccRayOrigin[a] < bccWholeMin[a] || bccRayOrigin[a] > bccWholeMax[a])
      {
        bccRayExit = -1.0e30;
      }
    }
    // VTK's offset of the first sample, in steps: the jitter fraction, else one step.
    bccRayOffset = bccJittering != 0 ? jitterValue : 1.0;
    // This fragment's entry into the box it draws (VTK's ray origin less its offset).
    vec3 bccEntry = (bccTexToData * vec4(g_rayOrigin - g_rayJitter, 1.0)).xyz;
    float bccEntryT = dot(bccEntry - bccRayOrigin, bccRayDir);
    float bccFirst = max(0.0,
      ceil((bccEntryT - bccRayEnter) / in_sampleDistance - bccRayOffset - 1.0e-3));
    vec3 bccFirstPos = bccRayOrigin +
      (bccRayEnter + (bccRayOffset + bccFirst) * in_sampleDistance) * bccRayDir;
    g_rayOrigin = (ip_inverseTextureDataAdjusted * vec4(bccFirstPos, 1.0)).xyz;
    g_dirStep = (ip_inverseTextureDataAdjusted * vec4(bccRayDir * in_sampleDistance, 0.0)).xyz;
    g_lengthStep = length(g_dirStep);
  }
