// The kept region of cropping and clipping planes in voxel index space (hv::IndexKeptRegion),
// shared by the slice shaders of vtkHybridVolumeMapper: substituted for //HV::KeptRegion::Dec.
#define HV_MAX_CLIPPING_PLANES 16
uniform int clippingPlaneCount;
uniform vec4 clippingPlanes[HV_MAX_CLIPPING_PLANES]; // kept where dot(xyz, p) + w >= 0
uniform int cropping;                                // 1: cropping on
uniform vec4 croppingAxes[3];  // cropping coordinate a of index point p: dot(xyz, p) + w
uniform vec3 croppingLow;      // per axis: region 0 below, 1 up to croppingHigh, 2 from there
uniform vec3 croppingHigh;
uniform int croppingFlags;     // bit x + 3 y + 9 z: region (x, y, z) kept

int croppingRegion(int axis, float x)
{
  return x < croppingLow[axis] ? 0 : (x < croppingHigh[axis] ? 1 : 2);
}

// Whether a point within `margin` index units of p may be kept (margin 0: p itself).
bool isKept(vec3 p, float margin)
{
  for (int i = 0; i < clippingPlaneCount; ++i)
  {
    vec4 plane = clippingPlanes[i];
    if (dot(plane.xyz, p) + plane.w < -margin * length(plane.xyz))
    {
      return false;
    }
  }
  if (cropping == 0)
  {
    return true;
  }
  ivec3 first;
  ivec3 last;
  for (int a = 0; a < 3; ++a)
  {
    float c = dot(croppingAxes[a].xyz, p) + croppingAxes[a].w;
    float reach = margin * length(croppingAxes[a].xyz);
    first[a] = croppingRegion(a, c - reach);
    last[a] = croppingRegion(a, c + reach);
  }
  for (int z = first.z; z <= last.z; ++z)
  {
    for (int y = first.y; y <= last.y; ++y)
    {
      for (int x = first.x; x <= last.x; ++x)
      {
        if (((croppingFlags >> (x + 3 * y + 9 * z)) & 1) != 0)
        {
          return true;
        }
      }
    }
  }
  return false;
}
