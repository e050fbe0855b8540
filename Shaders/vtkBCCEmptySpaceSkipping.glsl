//VTK::BCCEmptySpaceSkipping::Impl
    // Empty-space skipping (vtkBCCGPURayCastMapper, Core/bccOccupancyGrid.h): bccOccupancy holds
    // one byte per brick of bccSkipBrickSize^3 storage samples (0: no sample inside can change
    // the image under the current transfer functions and blend mode). A sample in an empty
    // brick is skipped, and the ray leaps over the remaining samples of the empty run by whole
    // steps (g_dataPos and VTK's step counter g_currentT together, with VTK's rounding), so
    // every later sample lies exactly where it would without skipping: images, jittering and a
    // piece's ownership of samples (vtkBCCOwnedRegion.glsl) do not change.
    // u = g_dataPos * bccSkipScale + bccSkipOffset is the continuous storage index; the first
    // and last brick of an axis extend beyond the volume.
    // One leap crosses every empty brick the ray meets in a row (one occupancy fetch per brick,
    // within this one iteration of VTK's loop): it leaps to the brick's last sample, steps to
    // the next sample as VTK's loop would (ending where VTK's loop ends: beyond the texture
    // box or the termination point), and goes on while that sample's brick is empty.
    // Iso-surfaces (bccSkipIso): VTK compares every sample's interval between iso-values with
    // the previous sample's; a leap starts only where the previous sample was taken
    // (bccPreviousTaken, set after VTK's cropping) and lies in the same empty brick, whose
    // values are all on one side of every iso-value, and it stays in that brick.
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
          // Per axis: the brick faces ahead (none at an end brick, which extends beyond the
          // volume) and the texture box's face ahead, where VTK's loop ends the ray.
          vec3 bccAhead = step(vec3(0.0), bccStepU); // 1 where the ray moves up
          vec3 bccMoves = vec3(notEqual(bccStepU, vec3(0.0)));
          vec3 bccInverse = bccMoves / (bccStepU + (vec3(1.0) - bccMoves));
          vec3 bccBoxFace = mix(in_texMin[0], in_texMax[0], bccAhead);
          vec3 bccBoxSteps = mix(vec3(1.0e6),
            (bccBoxFace - g_dataPos) * (bccMoves / (g_dirStep + (vec3(1.0) - bccMoves))), bccMoves);
          float bccToBox = max(0.0, floor(min(min(bccBoxSteps.x, bccBoxSteps.y), bccBoxSteps.z)) + 1.0);
          float bccEnd = g_currentT + bccToBox; // a step at which the ray has ended either way
          for (int bccRun = 0; bccRun < 4096; ++bccRun)
          {
            vec3 bccFace = (bccBrick + bccAhead) * bccSkipBrickSize;
            vec3 bccInner = mix(vec3(0.0), bccLast, bccAhead); // no face ahead there
            vec3 bccSteps3 = mix((bccFace - bccU) * bccInverse, vec3(1.0e6),
              max(vec3(equal(bccBrick, bccInner)), vec3(1.0) - bccMoves));
            float bccSteps = min(min(bccSteps3.x, bccSteps3.y), bccSteps3.z);
            // The samples strictly inside the brick (a margin for rounding: a sample on its
            // far face is taken); never beyond the ray's end.
            float bccLeapSteps = max(0.0, min(floor(bccSteps - 1.0e-3),
              floor(min(g_terminatePointMax, bccEnd) - g_currentT)));
            // One addition per step, as VTK's loop advances: g_dataPos += n * g_dirStep would
            // round differently, and the later samples would move by a few ulps (enough to
            // change a pixel by 2/255 on the quintic box spline).
            for (int bccN = 0; bccN < int(bccLeapSteps); ++bccN)
            {
              g_dataPos += g_dirStep;
            }
            g_currentT += bccLeapSteps;
            // The next sample, where VTK's loop takes it (its termination test: the ray ends
            // at g_terminatePointMax and beyond the box, bccEnd).
            if (bccSkipIso != 0 || g_currentT >= min(g_terminatePointMax, bccEnd))
            {
              break;
            }
            vec3 bccNextU = (g_dataPos + g_dirStep) * bccSkipScale + bccSkipOffset;
            vec3 bccNext = clamp(floor(bccNextU / bccSkipBrickSize), vec3(0.0), bccLast);
            if (any(notEqual(bccNext, bccBrickSeen)))
            {
              bccBrickSeen = bccNext;
              bccBrickEmpty = texelFetch(bccOccupancy, ivec3(bccNext), 0).r < 0.5;
            }
            if (!bccBrickEmpty)
            {
              break;
            }
            g_dataPos += g_dirStep;
            g_currentT += 1.0;
            bccU = g_dataPos * bccSkipScale + bccSkipOffset;
            bccBrick = bccNext;
          }
        }
      }
    }
