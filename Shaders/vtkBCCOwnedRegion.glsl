//VTK::BCCOwnedRegion::Impl
    // Every sample on the serial ray's grid (vtkBCCGlobalSampleGrid.glsl): the sample's index
    // is the first grid point at or after the current position (so VTK's clipping, which
    // may move the start, is honoured), and its position is computed from the index and the
    // ray alone, identical in every piece. A piece of a split volume composites only the
    // samples of its owned region [bccOwnedMinData, bccOwnedMaxData) (dataset coordinates;
    // infinite where the piece ends with the volume), so each sample of the serial ray is
    // composited by exactly one piece. On a BCC volume (bccInsideOnly 1) which samples the
    // ray has is decided from the ray and the whole volume's box alone, not from the
    // rasterised box (which the mapper draws a little larger, so that every pixel whose ray
    // meets the volume has a fragment in every render): those inside the box. (VTK takes a
    // ray's first sample even when it lies past the box, on rays that cross less than a step
    // of it; that sample's value comes from outside the volume.) On a Cartesian piece
    // (bccInsideOnly 0) VTK's own rule stays, as in the serial render the superclass draws.
    {
      vec3 bccPos = (bccTexToData * vec4(g_dataPos, 1.0)).xyz;
      float bccIndex = ceil((dot(bccPos - bccRayOrigin, bccRayDir) - bccRayEnter) /
        in_sampleDistance - bccRayOffset - 1.0e-3);
      float bccT = bccRayEnter + (bccRayOffset + bccIndex) * in_sampleDistance;
      vec3 bccSample = bccRayOrigin + bccT * bccRayDir;
      g_dataPos = (ip_inverseTextureDataAdjusted * vec4(bccSample, 1.0)).xyz;
      if ((bccInsideOnly != 0 && bccT > bccRayExit) ||
        any(lessThan(bccSample, bccOwnedMinData)) ||
        any(greaterThanEqual(bccSample, bccOwnedMaxData)))
      {
        g_skip = true;
      }
    }
