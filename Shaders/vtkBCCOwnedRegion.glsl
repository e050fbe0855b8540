//VTK::BCCOwnedRegion::Start
  // Every sample on the serial ray's grid (vtkBCCGlobalSampleGrid.glsl): the first sample's
  // index is the first grid point at or after its position (so VTK's clipping, which may
  // move the start, is honoured), the following ones count VTK's steps, and each sample's
  // position for the decisions below is computed from its index and the ray alone,
  // identical in every piece. A piece of a split volume composites only the
  // samples of its owned region [bccOwnedMinData, bccOwnedMaxData) (dataset coordinates;
  // infinite where the piece ends with the volume), so each sample of the serial ray is
  // composited by exactly one piece. On a BCC volume (bccInsideOnly 1) which samples the
  // ray has is decided from the ray and the whole volume's box alone, not from the
  // rasterised box (which the mapper draws a little larger, so that every pixel whose ray
  // meets the volume has a fragment in every render): those inside the box; a ray that
  // crosses the box for less than its first sample's offset has one sample, at the middle
  // of the crossing (where VTK takes one a step past its entry, outside the volume). On a
  // Cartesian piece (bccInsideOnly 0) VTK's own rule stays, as in the serial render the
  // superclass draws. The ownership test runs for pieces only (BCC_PIECE); a whole volume
  // compares VTK's step count with the last sample that the same test keeps (bccLastT, found
  // per ray with that test), so both take the same samples. All that needs the ray alone is
  // found here, before VTK's loop (after its clipping moved the start): a SIMD software
  // rasteriser runs all the code of every iteration, taken branch or not.
  {
    vec3 bccPos = (bccTexToData * vec4(g_dataPos, 1.0)).xyz;
    float bccIndex = max(0.0, ceil((dot(bccPos - bccRayOrigin, bccRayDir) - bccRayEnter) /
      in_sampleDistance - bccRayOffset - 1.0e-3));
    float bccFirstT = bccRayEnter + (bccRayOffset + bccIndex) * in_sampleDistance;
    bccGrazing = bccInsideOnly != 0 && bccIndex == 0.0 && bccFirstT > bccRayExit &&
      bccRayExit >= bccRayEnter;
    if (bccGrazing)
    {
      bccFirstT = 0.5 * (bccRayEnter + bccRayExit);
    }
    g_dataPos =
      (ip_inverseTextureDataAdjusted * vec4(bccRayOrigin + bccFirstT * bccRayDir, 1.0)).xyz;
    bccIndexBase = bccIndex - g_currentT;
    // The last sample that bccSampleOutside keeps on a whole volume (BCC_PIECE 0), as VTK's
    // step count: its test, t <= bccLastT, is then one comparison per sample. The samples it
    // keeps are a prefix of the ray (the sample's position rises with t), found from the
    // estimate and its exact test at the neighbours.
    bccLastT = 1.0e30;
    if (bccInsideOnly != 0)
    {
      bccLastT = -bccIndexBase; // a grazing ray's one sample
      if (!bccGrazing)
      {
        float bccLast = floor((bccRayExit - bccRayEnter) / in_sampleDistance - bccRayOffset -
          bccIndexBase);
        if (!bccSampleOutside(bccLast + 1.0, in_sampleDistance))
        {
          bccLast += 1.0;
        }
        if (bccSampleOutside(bccLast, in_sampleDistance))
        {
          bccLast -= 1.0;
        }
        bccLastT = bccLast;
      }
    }
  }
//VTK::BCCOwnedRegion::Impl
    // Per sample (see above; BCC_PIECE: the mapper draws a piece of a split volume).
#if BCC_PIECE
    if (bccSampleOutside(g_currentT, in_sampleDistance))
#else
    if (g_currentT > bccLastT)
#endif
    {
      g_skip = true;
    }
