//VTK::BCCGlobalSampleGrid::Init
  // Samples of a piece of a split volume where the whole volume's ray takes them
  // (vtkBCCGPURayCastMapper): VTK starts every ray one step (or the jitter fraction of one)
  // after its entry into the box it draws. A piece's box is not the whole volume's, so its
  // samples would be offset from the serial ray's and the pieces would composite with a
  // seam. Instead, the ray's entry into the WHOLE volume's box [bccWholeMin, bccWholeMax]
  // (dataset coordinates) is found, and the first sample is the first of the serial ray's,
  // entry + (offset + m) steps, that lies at or after the entry into this box. For a whole
  // volume this is VTK's own first sample.
  {
    mat4 bccTexToData = inverse(ip_inverseTextureDataAdjusted);
    vec3 bccEntryTex = g_rayOrigin - g_rayJitter;
    vec3 bccEntry = (bccTexToData * vec4(bccEntryTex, 1.0)).xyz;
    vec3 bccStep = (bccTexToData * vec4(g_dirStep, 0.0)).xyz;
    float bccStepLength2 = dot(bccStep, bccStep);
    if (bccStepLength2 > 0.0)
    {
      // VTK's offset from the entry, in steps (1 without jittering).
      float bccOffset = dot((bccTexToData * vec4(g_rayJitter, 0.0)).xyz, bccStep) / bccStepLength2;
      // Entry parameter (in steps from this entry, <= 0) of the ray into the whole box.
      float bccWholeEntry = -1.0e30;
      for (int a = 0; a < 3; ++a)
      {
        if (abs(bccStep[a]) > 0.0)
        {
          float t0 = (bccWholeMin[a] - bccEntry[a]) / bccStep[a];
          float t1 = (bccWholeMax[a] - bccEntry[a]) / bccStep[a];
          bccWholeEntry = max(bccWholeEntry, min(t0, t1));
        }
      }
      float bccFirst = bccWholeEntry + bccOffset;
      float bccStart = bccFirst + max(0.0, ceil(-bccFirst - 1.0e-4));
      g_rayOrigin = bccEntryTex + bccStart * g_dirStep;
    }
  }
