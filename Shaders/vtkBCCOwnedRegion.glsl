//VTK::BCCOwnedRegion::Impl
    // A piece of a split volume composites only the samples of its owned region
    // [bccOwnedMin, bccOwnedMax) (texture coordinates; the bounds are infinite where the
    // piece ends with the volume); the samples in its ghost planes belong to a neighbour.
    if (any(lessThan(g_dataPos, bccOwnedMin)) || any(greaterThanEqual(g_dataPos, bccOwnedMax)))
    {
      g_skip = true;
    }
