//VTK::BCCOwnedRegion::Impl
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
    // superclass draws. The ownership test runs for pieces only (bccPiece, a uniform: the same
    // program, so the same rounding, draws pieces and whole volumes).
    {
      if (!bccIndexKnown)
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
        bccIndexKnown = true;
      }
      float bccT = bccRayEnter + (bccRayOffset + bccIndexBase + g_currentT) * in_sampleDistance;
      if (bccGrazing && bccIndexBase + g_currentT == 0.0)
      {
        bccT = 0.5 * (bccRayEnter + bccRayExit);
      }
      if (bccInsideOnly != 0 && bccT > bccRayExit)
      {
        g_skip = true;
      }
      else if (bccPiece != 0)
      {
        vec3 bccSample = bccRayOrigin + bccT * bccRayDir;
        if (any(lessThan(bccSample, bccOwnedMinData)) ||
          any(greaterThanEqual(bccSample, bccOwnedMaxData)))
        {
          g_skip = true;
        }
      }
    }
