//VTK::BCCEmptySpaceSkipping::Dec
// Empty-space skipping (vtkBCCGPURayCastMapper, Core/bccOccupancyGrid.h): bccOccupancy holds
// one byte per brick of bccSkipBrickSize^3 storage samples, the chessboard distance in bricks to
// the nearest occupied brick (0: the brick is occupied, some sample inside may change the image
// under the current transfer functions and blend mode). An empty brick at distance d lies in a
// box of empty bricks b +- (d - 1) (OccupancyGrid::StateDistances). u = g_dataPos *
// bccSkipScale + bccSkipOffset is the continuous storage index; the first and last brick of an
// axis extend beyond the volume.

/** The brick's chessboard distance to the nearest occupied brick (0: occupied). */
float bccBrickDistance(vec3 brick)
{
  return floor(texelFetch(bccOccupancy, ivec3(brick), 0).r * 255.0 + 0.5);
}

/** The brick of storage index u, clamped to the grid. */
vec3 bccBrickOf(vec3 u)
{
  return clamp(floor(u / bccSkipBrickSize), vec3(0.0), bccSkipBricks - vec3(1.0));
}

/**
 * The number of steps from u (in brick `brick`) whose samples stay strictly inside the box of
 * bricks brick +- radius (a margin for rounding: a sample on a face counts as outside), walking
 * by `stepU` (storage indices per step; `ahead` 1 where it moves up an axis, `inverseStepU` its
 * inverse, 0 where it does not move). No face where the box reaches an end brick, nor along an
 * axis the walk does not move on.
 */
float bccStepsInside(vec3 u, vec3 brick, float radius, vec3 ahead, vec3 inverseStepU)
{
  vec3 face = (brick + mix(vec3(-radius), vec3(radius + 1.0), ahead)) * bccSkipBrickSize;
  vec3 open = mix(vec3(lessThanEqual(brick - vec3(radius), vec3(0.0))),
    vec3(greaterThanEqual(brick + vec3(radius), bccSkipBricks - vec3(1.0))), ahead);
  vec3 steps = mix((face - u) * inverseStepU, vec3(1.0e6),
    max(open, vec3(equal(inverseStepU, vec3(0.0)))));
  return max(0.0, floor(min(min(steps.x, steps.y), steps.z) - 1.0e-3));
}

//VTK::BCCEmptySpaceSkipping::Start
  // Per ray, before VTK's loop (after its clipping moved the start, and after the sample grid's
  // set-up where the mapper installs it: BCC_SAMPLE_GRID). The ray is cut to its samples from
  // the first to the last one whose brick is occupied: the samples before and after lie in
  // empty bricks and change nothing, and they cost no iteration of VTK's loop (a SIMD software
  // rasteriser runs all the code of every iteration for every lane, and leaves the loop when
  // its last lane does, so only fewer iterations save time). Every sample taken lies exactly
  // where it would without skipping: the start leaps over the leading boxes of empty bricks by
  // whole steps, one addition per step as VTK's loop advances, and VTK's step counter starts
  // again at 0 there (a piece's ownership of samples, vtkBCCOwnedRegion.glsl, counts from the
  // shifted base); the end is the last sample whose brick is occupied, found walking back from
  // the ray's last step over the trailing boxes (positions from the first sample and the step
  // count, a few ulps off the loop's: within bccStepsInside's margin). Samples between the
  // first and the last are all taken.
  // Iso-surfaces (BCC_SKIP_ISO): VTK finds the ray's surface index at its first sample (step
  // counter 0) and compares every later sample with the one before. No iso-value lies in the
  // range of a box of empty bricks, and the reconstruction is continuous, so no two samples
  // inside one box are on different sides of one: the ray may start at the last sample of the
  // box its first sample is in, and end at the first sample of the box its last sample is in
  // (one box at each end; the mapper does not skip iso-surfaces where cropping or a piece's
  // owned region leaves samples out, since VTK then compares across the gap).
  if (bccSkipOn != 0)
  {
    vec3 bccStepU = g_dirStep * bccSkipScale;
    vec3 bccMoves = vec3(notEqual(bccStepU, vec3(0.0)));
    vec3 bccInverseStepU = bccMoves / (bccStepU + (vec3(1.0) - bccMoves));
    vec3 bccAhead = step(vec3(0.0), bccStepU);
    // The ray's last step: VTK's termination point, or the first step beyond the texture box.
    vec3 bccBoxSteps = mix(vec3(1.0e6), (mix(in_texMin[0], in_texMax[0], bccAhead) - g_dataPos) *
      (bccMoves / (g_dirStep + (vec3(1.0) - bccMoves))), bccMoves);
    float bccEnd = ceil(min(g_terminatePointMax,
      max(0.0, floor(min(min(bccBoxSteps.x, bccBoxSteps.y), bccBoxSteps.z)) + 1.0)));
    float bccLead = 0.0;
    for (int bccRun = 0; bccRun < 4096; ++bccRun)
    {
      vec3 bccU = g_dataPos * bccSkipScale + bccSkipOffset;
      vec3 bccBrick = bccBrickOf(bccU);
      float bccDistance = bccBrickDistance(bccBrick);
      if (bccDistance < 0.5 || bccLead >= bccEnd)
      {
        break;
      }
      // On to the first sample beyond the box of empty bricks (iso-surfaces: its last one),
      // or beyond the ray's last step.
      int bccN = int(min(bccStepsInside(bccU, bccBrick, bccDistance - 1.0, bccAhead,
        bccInverseStepU), bccEnd - bccLead)) + (BCC_SKIP_ISO != 0 ? 0 : 1);
      bccLead += float(bccN);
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
#if BCC_SKIP_ISO
      break;
#endif
    }
    vec3 bccFirstU = g_dataPos * bccSkipScale + bccSkipOffset;
    float bccLast = bccEnd - bccLead;
    for (int bccRun = 0; bccRun < 4096; ++bccRun)
    {
      vec3 bccU = bccFirstU + bccLast * bccStepU;
      vec3 bccBrick = bccBrickOf(bccU);
      float bccDistance = bccBrickDistance(bccBrick);
      if (bccDistance < 0.5 || bccLast < 0.0)
      {
        break;
      }
#if BCC_SKIP_ISO
      bccLast = max(0.0, bccLast - bccStepsInside(bccU, bccBrick, bccDistance - 1.0,
        vec3(1.0) - bccAhead, -bccInverseStepU));
      break;
#else
      bccLast -= bccStepsInside(bccU, bccBrick, bccDistance - 1.0, vec3(1.0) - bccAhead,
        -bccInverseStepU) + 1.0;
#endif
    }
    g_exit = g_exit || bccLast < 0.0; // every sample lies in an empty brick
    g_terminatePointMax = min(g_terminatePointMax - bccLead, bccLast);
#if BCC_SAMPLE_GRID
    bccIndexBase += bccLead;
    bccLastT -= bccLead;
#endif
  }
