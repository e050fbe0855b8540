//VTK::BCCEmptySpaceSkipping::Dec
// Empty-space skipping (vtkBCCGPURayCastMapper, Core/bccOccupancyGrid.h): bccOccupancy holds
// two bytes per brick of bccSkipBrickSize^3 storage samples, the chessboard distances in
// bricks to the nearest occupied brick (r; 0: the brick is occupied, some sample inside may
// change the image under the current transfer functions and blend mode) and to the nearest
// empty brick (g). A brick at distance d from the other state lies in a box of bricks
// b +- (d - 1) of its own state (OccupancyGrid::StateDistances). u = g_dataPos * bccSkipScale
// + bccSkipOffset is the continuous storage index; the first and last brick of an axis extend
// beyond the volume.

/** The brick's distances (to the nearest occupied brick, to the nearest empty brick). */
vec2 bccBrickDistances(vec3 brick)
{
  return floor(texelFetch(bccOccupancy, ivec3(brick), 0).rg * 255.0 + 0.5);
}

// Per ray (set before VTK's loop): the step in storage indices, its inverse per axis (0 where
// the ray does not move along it), 1 where it moves up, and the step at which the ray has ended
// (VTK's termination point, or the first step beyond the texture box).
vec3 bccStepU;
vec3 bccInverseStepU;
vec3 bccAhead;
float bccEnd;

/**
 * The number of steps from u (in brick `brick`) whose samples stay strictly inside the box of
 * bricks brick +- radius (a margin for rounding: a sample on a face counts as outside). No
 * face where the box reaches an end brick, nor along an axis the ray does not move on.
 */
float bccStepsInside(vec3 u, vec3 brick, float radius)
{
  vec3 face = (brick + mix(vec3(-radius), vec3(radius + 1.0), bccAhead)) * bccSkipBrickSize;
  vec3 open = mix(vec3(lessThanEqual(brick - vec3(radius), vec3(0.0))),
    vec3(greaterThanEqual(brick + vec3(radius), bccSkipBricks - vec3(1.0))), bccAhead);
  vec3 steps = mix((face - u) * bccInverseStepU, vec3(1.0e6),
    max(open, vec3(equal(bccInverseStepU, vec3(0.0)))));
  return max(0.0, floor(min(min(steps.x, steps.y), steps.z) - 1.0e-3));
}

//VTK::BCCEmptySpaceSkipping::Start
  // Per ray, before VTK's loop (after its clipping moved the start; declarations above).
  bccPreviousTaken = false;
  bccCheckT = 0.0;
  if (bccSkipOn != 0)
  {
    bccStepU = g_dirStep * bccSkipScale;
    vec3 bccMoves = vec3(notEqual(bccStepU, vec3(0.0)));
    bccInverseStepU = bccMoves / (bccStepU + (vec3(1.0) - bccMoves));
    bccAhead = step(vec3(0.0), bccStepU);
    vec3 bccBoxSteps = mix(vec3(1.0e6), (mix(in_texMin[0], in_texMax[0], bccAhead) - g_dataPos) *
      (bccMoves / (g_dirStep + (vec3(1.0) - bccMoves))), bccMoves);
    bccEnd = min(g_terminatePointMax,
      max(0.0, floor(min(min(bccBoxSteps.x, bccBoxSteps.y), bccBoxSteps.z)) + 1.0));
  }
//VTK::BCCEmptySpaceSkipping::Impl
    // Empty-space skipping (declarations above). The occupancy is tested only where the ray
    // may leave the box of bricks of one state it is in (bccCheckT: the step of the next
    // test): inside an occupied box every sample is taken without a test. A sample in an
    // empty brick is skipped, and the ray leaps over the samples of the empty box by whole
    // steps (g_dataPos and VTK's step counter g_currentT together, with VTK's rounding), steps
    // to the next sample as VTK's loop would, and goes on while that sample's brick is empty,
    // within this one iteration of VTK's loop; it ends where VTK's loop ends (the termination
    // point, or beyond the texture box). Every later sample lies exactly where it would
    // without skipping: images, jittering and a piece's ownership of samples
    // (vtkBCCOwnedRegion.glsl) do not change.
    // Iso-surfaces (BCC_SKIP_ISO): VTK compares every sample's interval between iso-values with
    // the previous sample's; a leap starts only where the previous sample was taken
    // (bccPreviousTaken, set after VTK's cropping) and lies in the same empty brick, whose
    // values are all on one side of every iso-value, and it stays in that brick.
    // (A SIMD software rasteriser runs both sides of every branch and leaves a loop when its
    // last lane does: each of VTK's iterations costs all the code below, skipped or not, and
    // only fewer iterations save time. The per-ray set-up is therefore done before VTK's loop,
    // in the Start part.)
    if (bccSkipOn != 0 && g_currentT >= bccCheckT)
    {
      vec3 bccLast = bccSkipBricks - vec3(1.0);
      vec3 bccBackPos = g_dataPos;
      // Each pass tests the brick of the sample the ray is at: the first is VTK's sample; a
      // later one is the sample after a leap, where an occupied brick ends the run one
      // sample back (restored exactly), at the last skipped sample, for VTK's loop to take the
      // next.
      for (int bccRun = 0; bccRun < 4096; ++bccRun)
      {
        vec3 bccU = g_dataPos * bccSkipScale + bccSkipOffset;
        vec3 bccBrick = clamp(floor(bccU / bccSkipBrickSize), vec3(0.0), bccLast);
        vec2 bccDistance = bccBrickDistances(bccBrick);
        // An empty brick whose samples are skipped (iso-surfaces: the rule above).
        bool bccEmpty = bccDistance.x > 0.5;
#if BCC_SKIP_ISO
        bccEmpty = bccEmpty && bccPreviousTaken && g_currentT > 0.0 &&
          all(equal(clamp(floor((bccU - bccStepU) / bccSkipBrickSize), vec3(0.0), bccLast), bccBrick));
        const bool bccIso = true;
#else
        const bool bccIso = false;
#endif
        // The steps inside the box of the brick's state: without a test (occupied), or to leap.
        float bccInside = bccStepsInside(bccU, bccBrick,
          bccEmpty ? (bccIso ? 0.0 : bccDistance.x - 1.0) : bccDistance.y - 1.0);
        bccCheckT = g_currentT + 1.0 + (bccEmpty ? 0.0 : bccInside);
        if (!bccEmpty)
        {
          if (bccRun > 0)
          {
            g_dataPos = bccBackPos;
            g_currentT -= 1.0;
          }
          break;
        }
        g_skip = true;
        float bccLeapSteps = min(bccInside, max(0.0, floor(bccEnd - g_currentT)));
        // One addition per step, as VTK's loop advances: g_dataPos += n * g_dirStep would
        // round differently, and the later samples would move by a few ulps (enough to
        // change a pixel by 2/255 on the quintic box spline).
        // (Four to a loop iteration: the loop's own cost counts on software GL.)
        int bccN = int(bccLeapSteps);
        for (; bccN >= 4; bccN -= 4)
        {
          g_dataPos += g_dirStep;
          g_dataPos += g_dirStep;
          g_dataPos += g_dirStep;
          g_dataPos += g_dirStep;
        }
        for (; bccN > 0; --bccN)
        {
          g_dataPos += g_dirStep;
        }
        g_currentT += bccLeapSteps;
        bccCheckT = g_currentT + 1.0;
        if (bccIso || g_currentT >= bccEnd)
        {
          break;
        }
        // On to the next sample, skipped too where its brick is empty.
        bccBackPos = g_dataPos;
        g_dataPos += g_dirStep;
        g_currentT += 1.0;
      }
    }
