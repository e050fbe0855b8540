//VTK::BCCEmptySpaceSkipping::Impl
    // Empty-space skipping (vtkBCCGPURayCastMapper, Core/bccOccupancyGrid.h): bccOccupancy holds
    // one byte per brick of bccSkipBrickSize^3 storage samples (0: no sample inside can change
    // the image under the current transfer functions and blend mode). A sample in an empty
    // brick is skipped, and the ray leaps over the brick's remaining samples by whole steps
    // (g_dataPos and VTK's step counter g_currentT together, with VTK's rounding), so every
    // later sample lies exactly where it would without skipping: images, jittering and a
    // piece's ownership of samples (vtkBCCOwnedRegion.glsl) do not change.
    // u = g_dataPos * bccSkipScale + bccSkipOffset is
    // the continuous storage index; the first and last brick of an axis extend beyond the
    // volume. Iso-surfaces (bccSkipIso): VTK compares every sample's interval between
    // iso-values with the previous sample's; a leap starts only where the previous sample was
    // taken (bccPreviousTaken, set after VTK's cropping) and lies in the same empty brick,
    // whose values are all on one side of every iso-value.
    // The brick's occupancy is fetched once per brick the ray enters (bccBrickSeen).
    if (g_currentT == 0.0)
    {
      bccPreviousTaken = false;
      bccBrickSeen = vec3(-1.0);
    }
    if (bccSkipOn != 0)
    {
      vec3 bccU = g_dataPos * bccSkipScale + bccSkipOffset;
      vec3 bccLast = bccSkipBricks - vec3(1.0);
      vec3 bccBrick = clamp(floor(bccU / bccSkipBrickSize), vec3(0.0), bccLast);
      if (any(notEqual(bccBrick, bccBrickSeen)))
      {
        bccBrickSeen = bccBrick;
        bccBrickEmpty = texelFetch(bccOccupancy, ivec3(bccBrick), 0).r < 0.5;
      }
      if (bccBrickEmpty)
      {
        vec3 bccStepU = g_dirStep * bccSkipScale;
        bool bccLeap = true;
        if (bccSkipIso != 0)
        {
          vec3 bccPrevious =
            clamp(floor((bccU - bccStepU) / bccSkipBrickSize), vec3(0.0), bccLast);
          bccLeap = bccPreviousTaken && g_currentT > 0.0 && all(equal(bccPrevious, bccBrick));
        }
        if (bccLeap)
        {
          g_skip = true;
          vec3 bccLo = bccBrick * bccSkipBrickSize;
          vec3 bccHi = bccLo + vec3(bccSkipBrickSize);
          float bccSteps = 1.0e6;
          for (int a = 0; a < 3; ++a)
          {
            if (bccStepU[a] > 0.0 && bccBrick[a] < bccLast[a])
            {
              bccSteps = min(bccSteps, (bccHi[a] - bccU[a]) / bccStepU[a]);
            }
            else if (bccStepU[a] < 0.0 && bccBrick[a] > 0.0)
            {
              bccSteps = min(bccSteps, (bccLo[a] - bccU[a]) / bccStepU[a]);
            }
          }
          // The samples strictly inside the brick (a margin for rounding: a sample on its far
          // face is taken); never beyond the ray's end.
          float bccLeapSteps = min(floor(bccSteps - 1.0e-3),
            max(0.0, floor(g_terminatePointMax - g_currentT)));
          if (bccLeapSteps >= 1.0)
          {
            // One addition per step, as VTK's loop advances: g_dataPos += n * g_dirStep would
            // round differently, and the later samples would move by a few ulps (enough to
            // change a pixel by 2/255 on the quintic box spline).
            for (int bccN = 0; bccN < int(bccLeapSteps); ++bccN)
            {
              g_dataPos += g_dirStep;
            }
            g_currentT += bccLeapSteps;
          }
        }
      }
    }
