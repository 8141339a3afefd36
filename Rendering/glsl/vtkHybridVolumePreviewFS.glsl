//VTK::System::Dec
// The interactive preview of vtkHybridVolumeMapper (paper section 4, Figure 6): texture-based
// volume rendering of the scalar slices with the property's transfer functions, back to front,
// premultiplied, each slice's opacity corrected for the distance between slices along the ray.

uniform sampler3D scalars;
uniform sampler2D transfer;     // row 0: colour + opacity (per unit distance)
uniform vec2 scalarToTable;     // table coordinate = x + y * texture value
uniform mat3 worldToIndex;      // linear part
uniform int stackAxis;
uniform float sliceSpacing;     // index distance between slices along the stack axis
uniform float unitDistance;     // the property's ScalarOpacityUnitDistance
uniform int parallelProjection;
uniform vec3 viewDirection;     // parallel projection: the direction of projection
uniform vec3 cameraPosition;    // perspective: the eye

in vec3 textureCoord;
in vec3 indexPosition;
in vec3 worldPosition;

//VTK::Output::Dec
//HV::KeptRegion::Dec

void main()
{
  // Cropping and clipping planes: only the kept region is shown.
  if (!isKept(indexPosition, 0.0))
  {
    discard;
  }
  float u = scalarToTable.x + scalarToTable.y * texture(scalars, textureCoord).r;
  // Non-finite voxels are uploaded far below the range (u < 0): empty space.
  if (!(u >= 0.0))
  {
    discard;
  }
  vec4 classified = texture(transfer, vec2(u, 0.25));
  if (classified.a <= 0.0)
  {
    discard;
  }
  vec3 direction = parallelProjection == 1 ? viewDirection : normalize(worldPosition - cameraPosition);
  vec3 indexDirection = worldToIndex * direction;
  float along = max(abs(indexDirection[stackAxis]), 1e-6);
  float distanceBetweenSlices = sliceSpacing / along; // world units along the ray
  float alpha = 1.0 - pow(1.0 - min(classified.a, 0.999999), distanceBetweenSlices / unitDistance);
  gl_FragData[0] = vec4(classified.rgb * alpha, alpha);
}
